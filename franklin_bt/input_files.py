"""Reading a file the user names, bounded before anything is read: only a regular file
(a FIFO would block, a directory cannot be read), and only up to a size."""

from __future__ import annotations

import os
import stat
from pathlib import Path

from franklin_bt.errors import InputError


def read_bounded(path: str | Path, max_bytes: int, what: str = "",
                 limit: str = "input.file_bytes") -> bytes:
    """A regular file's bytes, refused in one line when it is missing, not a regular file
    (a directory, or a FIFO that would block), or larger than `max_bytes` (the config
    parameter `limit`). `what`: the argument or key that named the file."""
    path = Path(path)
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise InputError(str(path), what, "no such file") from None
    except OSError as exc:
        raise InputError(str(path), what, f"cannot be read ({exc.__class__.__name__})") from None
    if not stat.S_ISREG(info.st_mode):
        kind = "a directory" if stat.S_ISDIR(info.st_mode) else \
            "a FIFO" if stat.S_ISFIFO(info.st_mode) else "a device or socket"
        raise InputError(str(path), what, f"expected a regular file, got {kind}")
    if info.st_size > max_bytes:
        raise InputError(str(path), what, f"{info.st_size} bytes, more than the limit of "
                         f"{max_bytes} ({limit})")
    try:
        with open(path, "rb") as handle:  # read() preallocates what it is asked for
            data = handle.read(min(max_bytes, info.st_size) + 1)
    except OSError as exc:
        raise InputError(str(path), what, f"cannot be read ({exc.__class__.__name__})") from None
    if len(data) > max_bytes:  # grew since stat
        raise InputError(str(path), what, f"more than the limit of {max_bytes} bytes "
                         f"({limit})")
    return data
