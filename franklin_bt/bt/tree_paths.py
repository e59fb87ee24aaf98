"""A tree argument is a file path, or the name of a tree shipped in franklin_bt.trees."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from franklin_bt.core.errors import InputError


def packaged_trees() -> list[str]:
    return sorted(p.name[:-5] for p in resources.files("franklin_bt.trees").iterdir()
                  if p.name.endswith(".yaml"))


def resolve_tree(name: str) -> Path:
    path = Path(name)
    if path.exists():  # a file, or something the reader refuses by name (a folder, a FIFO)
        return path
    packaged = resources.files("franklin_bt.trees").joinpath(f"{path.stem}.yaml")
    if path.suffix in ("", ".yaml") and len(path.parts) == 1 and packaged.is_file():
        return Path(str(packaged))
    raise InputError(name, "TREE", f"no such tree file (packaged trees: "
                     f"{', '.join(packaged_trees())})")
