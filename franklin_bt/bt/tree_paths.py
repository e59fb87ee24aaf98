"""A tree argument is a file path, or the name of a tree shipped in franklin_bt.trees."""

from __future__ import annotations

from pathlib import Path

from franklin_bt.core.packaged import packaged_names, resolve_packaged


def packaged_trees() -> list[str]:
    return packaged_names("franklin_bt.trees")


def resolve_tree(name: str) -> Path:
    return resolve_packaged(name, "franklin_bt.trees", "tree", "TREE")
