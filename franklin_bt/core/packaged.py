"""A file argument is a path, or the name of a file shipped in one of franklin's packages
(the trees in franklin_bt.trees, the worlds in franklin_bt.worlds)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from franklin_bt.core.errors import InputError


def packaged_names(package: str) -> list[str]:
    """The YAML files of `package` by name, sub-folders included (`hard/hard-01`)."""
    root = resources.files(package)
    names = []
    for entry in root.iterdir():
        if entry.name.endswith(".yaml"):
            names.append(entry.name[:-5])
        elif entry.is_dir() and not entry.name.startswith("__"):
            names += [f"{entry.name}/{p.name[:-5]}" for p in entry.iterdir()
                      if p.name.endswith(".yaml")]
    return sorted(names)


def resolve_packaged(name: str, package: str, what: str, argument: str) -> Path:
    """`name` as a path when it exists, else the packaged file of that name (with or
    without `.yaml`); else a one-line error listing the packaged names at the top level."""
    path = Path(name)
    if path.exists():  # a file, or something the reader refuses by name (a folder, a FIFO)
        return path
    stem = name[:-5] if name.endswith(".yaml") else name
    parts = Path(stem).parts
    if parts and not path.is_absolute() and ".." not in parts:
        packaged = resources.files(package).joinpath(*parts[:-1], f"{parts[-1]}.yaml")
        if packaged.is_file():
            return Path(str(packaged))
    top = [n for n in packaged_names(package) if "/" not in n]
    raise InputError(name, argument, f"no such {what} file (packaged {what}s: "
                     f"{', '.join(top)})")
