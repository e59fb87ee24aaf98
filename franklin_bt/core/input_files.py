"""Reading a file the user names, bounded before anything is read: only a regular file
(a FIFO would block, a directory cannot be read), and only up to a size; a .npy array
only once its header has been checked (a header may claim any size)."""

from __future__ import annotations

import os
import stat
from collections.abc import Callable
from pathlib import Path
from typing import BinaryIO

import numpy as np

from franklin_bt.core.errors import InputError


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


def read_npy(stream: BinaryIO, check: Callable[[tuple[int, ...], bool, np.dtype], None]
             ) -> np.ndarray:
    """A .npy array from `stream`. `check(shape, fortran_order, dtype)` sees its header
    first and raises ValueError to refuse it; then exactly its data is read. ValueError
    or EOFError when the stream is not a .npy array or ends early."""
    version = np.lib.format.read_magic(stream)
    read_header = np.lib.format.read_array_header_1_0 if version == (1, 0) else \
        np.lib.format.read_array_header_2_0
    shape, fortran, dtype = read_header(stream)
    check(shape, fortran, dtype)
    if dtype.hasobject:
        raise ValueError("an array of Python objects")
    size = int(np.prod(shape)) * dtype.itemsize
    data = stream.read(size)
    if len(data) != size:
        raise EOFError(f"the data ends after {len(data)} of {size} bytes")
    return np.frombuffer(data, dtype=dtype).reshape(shape, order="F" if fortran else "C").copy()
