"""Where trees come from: a file path, a tree shipped in franklin_bt.trees, or a tree of
a named collection.

A collection is a package of tree files named in the entry point group `franklin_bt.trees`
(franklin's own is `franklin`, the packaged trees and their subtrees). `NAME:PATH` names
a file of one, from anywhere: `franklin:subtrees/park.yaml` on the command line or as an
include of a tree kept in any folder.
"""

from __future__ import annotations

import re
from importlib import resources
from importlib.metadata import entry_points
from pathlib import Path

from franklin_bt.core.errors import InputError
from franklin_bt.core.packaged import packaged_names, resolve_packaged

COLLECTION_GROUP = "franklin_bt.trees"
_COLLECTION_PATH = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*):(?!//)(.+)$")


def packaged_trees() -> list[str]:
    return packaged_names("franklin_bt.trees")


def collections() -> dict[str, str]:
    """Each tree collection's name and the package its files are in."""
    found = {ep.name: ep.value for ep in entry_points(group=COLLECTION_GROUP)}
    found.setdefault("franklin", "franklin_bt.trees")  # a source tree that was never installed
    return found


def split_collection(target: str) -> tuple[str, str] | None:
    """("franklin", "subtrees/park.yaml") for "franklin:subtrees/park.yaml", else None."""
    match = _COLLECTION_PATH.match(target)
    return (match.group(1), match.group(2)) if match else None


def collection_folder(name: str) -> Path:
    """The folder of a collection's tree files; a one-line error for an unknown name."""
    known = collections()
    if name not in known:
        raise InputError(name, "collection", f"no tree collection {name!r} (collections: "
                         f"{', '.join(sorted(known))}; a package names its own in the entry "
                         f"point group {COLLECTION_GROUP})")
    return Path(str(resources.files(known[name]))).resolve()


def collection_file(target: str) -> tuple[Path, Path] | None:
    """For "NAME:PATH", the collection's folder and the file (with or without .yaml) it
    names, not yet checked; None for a plain path."""
    parts = split_collection(target)
    if parts is None:
        return None
    folder = collection_folder(parts[0])
    rest = parts[1] if parts[1].endswith((".yaml", ".yml")) else f"{parts[1]}.yaml"
    return folder, (folder / rest).resolve()


def include_file(target: str, here: Path) -> Path:
    """The file an include names: a collection's, or relative to the including file's
    folder `here`."""
    named = collection_file(target)
    return named[1] if named is not None else (here / target).resolve()


def resolve_tree(name: str) -> Path:
    """A command's tree argument: a path, a packaged tree's name or `NAME:PATH`."""
    if not Path(name).exists() and (named := collection_file(name)) is not None:
        folder, file = named
        if not file.is_relative_to(folder) or not file.is_file():
            raise InputError(name, "TREE", f"no such tree in the collection (in {folder})")
        return file
    return resolve_packaged(name, "franklin_bt.trees", "tree", "TREE")
