"""Stops the base when the control loop falls silent.

The Kobuki keeps driving its last command for half a second; a tree stuck in a slow
tick (a long plan, a swapped-out process) must not get that long. A thread checks, on
the robot's clock, when the last command was sent, and stops the base once the next one
is later than the tick period plus the allowance. The loop's next command re-arms it.
"""

from __future__ import annotations

import threading
from collections.abc import Callable


class Watchdog:
    def __init__(self, now: Callable[[], float], stop: Callable[[], None], period: float,
                 late: float, poll: float) -> None:
        self._now = now
        self._stop = stop
        self.deadline_after = period + late
        self._poll = poll
        self._last_feed: float | None = None
        self._tripped = False
        self.trips = 0
        self._lock = threading.Lock()
        self._done = threading.Event()
        self._thread: threading.Thread | None = None

    def feed(self) -> None:
        """The control loop sent a command: it is alive."""
        with self._lock:
            self._last_feed = self._now()
            self._tripped = False

    def check(self) -> bool:
        """Stop the base if the loop is late; True when this check stopped it."""
        with self._lock:
            if self._last_feed is None or self._tripped:
                return False
            if self._now() - self._last_feed <= self.deadline_after:
                return False
            self._tripped = True
            self.trips += 1
        self._stop()
        return True

    def start(self) -> None:
        self._thread = threading.Thread(target=self._run, name="franklin-watchdog", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._done.wait(self._poll):
            self.check()

    def close(self) -> None:
        self._done.set()
        if self._thread is not None and self._thread is not threading.current_thread():
            self._thread.join(timeout=1.0)
