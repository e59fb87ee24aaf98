"""What a mission's ticks would otherwise load at their first need, loaded on a thread
from the mission's start: filterpy (the odometry filter's) and every numba kernel, for
the signatures it declares, compiled or read from numba's cache (`lazy_jit.warm_all`).

On a fresh install numba has no cache and compiling takes seconds: inside a tick that
is seconds late, and on the lab robot the watchdog stops the base for it. The lab
robot's runner therefore starts ticking once the warm-up is done, as it waits for its
first odometry and frames; in the simulator, whose clock stands still while a tick
computes, the first tick comes at once and a tick that needs a kernel still warming waits
for it, which changes no run. Neither `franklin --help` nor a tree's loading waits for it.
"""

from __future__ import annotations

import threading
import time

_lock = threading.Lock()
_done = threading.Event()
_thread: threading.Thread | None = None
_error: BaseException | None = None
_report: dict[str, float] = {}


def start() -> None:
    """Starts the warm-up once per process (later calls do nothing)."""
    global _thread
    with _lock:
        if _thread is not None:
            return
        _thread = threading.Thread(target=_run, name="franklin-warm-up", daemon=True)
        _thread.start()


def _run() -> None:
    global _error
    try:
        began = time.perf_counter()
        import filterpy.kalman  # noqa: F401 - the import is the work

        _report["filterpy_s"] = time.perf_counter() - began
        from franklin_bt.core.lazy_jit import warm_all

        _report["signatures"] = warm_all()
        _report["seconds"] = time.perf_counter() - began
    except BaseException as exc:  # said by wait(), in the thread that needs it
        _error = exc
    finally:
        _done.set()


def wait(timeout: float | None = None) -> bool:
    """Starts the warm-up if need be and waits for it; True once it is done. A warm-up
    that failed raises its error here."""
    start()
    finished = _done.wait(timeout)
    if _error is not None:
        raise _error
    return finished


def report() -> dict[str, float]:
    """How long it took (s) and how many kernel signatures it compiled or loaded."""
    return dict(_report)
