"""A file argument is a path, or the name of a file shipped in one of franklin's packages
(the trees in franklin_bt.trees, the worlds in franklin_bt.worlds)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from franklin_bt.core.errors import InputError


def packaged_names(package: str) -> list[str]:
    """The YAML files at the top of `package`, by name (a sub-folder's, such as
    `hard/hard-01`, resolve by that path but are not listed)."""
    return sorted(p.name[:-5] for p in resources.files(package).iterdir()
                  if p.name.endswith(".yaml"))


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
    raise InputError(name, argument, f"no such {what} file (packaged {what}s: "
                     f"{', '.join(packaged_names(package))})")
