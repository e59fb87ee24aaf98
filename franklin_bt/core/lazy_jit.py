"""Numba kernels that load numba at their first call, not when their module is imported,
and that say which argument types a mission calls them with, so that a warm-up can have
them compiled (or read from numba's cache) before the first tick that needs them.

Importing numba takes about 0.7 s, more than everything else a `franklin run` does
before its first tick, and the first ticks (waiting for odometry and the start button)
need no kernel. `@compiled(...)` takes the same options as `numba.njit`. The first call
of any kernel of a module compiles all of that module's kernels and puts them in its
globals in place of the wrappers, so a kernel calling another one of its module finds
a numba function there, as with `numba.njit` at import. `kernel.py_func` is the plain
Python function, as numba's own attribute.

`warm=` lists the kernel's signatures, each a tuple of numba types as numba prints them
(`array("float32", 3, "A", readonly=True)`, `"int64"`); `warm_all()` compiles every
registered kernel for its own (`franklin_bt.core.warm_up` runs it on a thread), and
`compiled_signatures()` says what each kernel has been compiled for since, which a test
holds to the declared ones: a call with other types would compile inside a tick.
"""

from __future__ import annotations

import functools
import threading
from collections.abc import Callable, Iterable
from typing import Any

Signature = tuple[str, ...]

_lock = threading.Lock()  # two threads' first calls compile once
_waiting: dict[str, list[tuple[Callable, dict[str, Any]]]] = {}  # module -> its kernels
_warm: dict[tuple[str, str], tuple[Signature, ...]] = {}  # (module, name) -> signatures
_functions: dict[tuple[str, str], Callable] = {}  # (module, name) -> the Python function


def array(dtype: str, ndim: int, layout: str = "C", readonly: bool = False) -> str:
    """A numba array type as numba prints it: `Array(float32, 3, 'A', True, aligned=True)`."""
    return f"Array({dtype}, {ndim}, {layout!r}, {readonly}, aligned=True)"


def compiled(*, warm: Iterable[Signature] = (), **options: Any) -> Callable[[Callable], Callable]:
    """`numba.njit(**options)`, applied when a kernel of the module is first called, or by
    the warm-up for each signature in `warm`."""

    def register(function: Callable) -> Callable:
        _waiting.setdefault(function.__module__, []).append((function, options))
        key = (function.__module__, function.__name__)
        _warm[key] = tuple(tuple(signature) for signature in warm)
        _functions[key] = function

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


def _dispatcher(key: tuple[str, str]):
    function = _functions[key]
    _compile_module(key[0])
    return function.__globals__[function.__name__]


def warm_all() -> int:
    """Compiles every registered kernel for each signature it declares (numba reads it
    from its cache where it can); returns how many signatures."""
    import numba

    names = {**vars(numba.types), "bool": numba.types.boolean}
    done = 0
    for key, signatures in list(_warm.items()):
        for signature in signatures:
            _dispatcher(key).compile(tuple(eval(t, names) for t in signature))
            done += 1
    return done


def declared_signatures() -> dict[str, set[str]]:
    """Each kernel's declared signatures, as numba prints a signature; kernels called only
    from other kernels declare none (they are compiled with their callers)."""
    return {f"{module}.{name}": {f"({', '.join(s)})" for s in signatures}
            for (module, name), signatures in _warm.items() if signatures}


def compiled_signatures() -> dict[str, set[str]]:
    """What each kernel of a module numba has loaded has been compiled for so far."""
    out = {}
    for (module, name), function in _functions.items():
        dispatcher = function.__globals__[function.__name__]
        if hasattr(dispatcher, "signatures"):
            out[f"{module}.{name}"] = {str(s) for s in dispatcher.signatures}
    return out
