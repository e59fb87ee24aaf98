"""Numba kernels that load numba at their first call, not when their module is imported.

Importing numba takes about 0.7 s, more than everything else a `franklin run` does
before its first tick, and the first ticks (waiting for odometry and the start button)
need no kernel. `@compiled(...)` takes the same options as `numba.njit`. The first call
of any kernel of a module compiles all of that module's kernels and puts them in its
globals in place of the wrappers, so a kernel calling another one of its module finds
a numba function there, as with `numba.njit` at import. `kernel.py_func` is the plain
Python function, as numba's own attribute.
"""

from __future__ import annotations

import functools
import threading
from collections.abc import Callable
from typing import Any

_lock = threading.Lock()  # two threads' first calls compile once
_waiting: dict[str, list[tuple[Callable, dict[str, Any]]]] = {}  # module -> its kernels


def compiled(**options: Any) -> Callable[[Callable], Callable]:
    """`numba.njit(**options)`, applied when a kernel of the module is first called."""

    def register(function: Callable) -> Callable:
        _waiting.setdefault(function.__module__, []).append((function, options))

        @functools.wraps(function)
        def call(*args: Any, **kwargs: Any) -> Any:
            _compile_module(function.__module__)
            return function.__globals__[function.__name__](*args, **kwargs)

        call.py_func = function
        return call

    return register


def _compile_module(module: str) -> None:
    with _lock:
        kernels = _waiting.pop(module, None)
        if not kernels:
            return
        import numba

        for function, options in kernels:
            function.__globals__[function.__name__] = numba.njit(**options)(function)
