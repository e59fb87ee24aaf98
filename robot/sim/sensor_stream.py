"""When a simulated sensor's messages are captured and when they arrive.

A message is captured every `period` and reaches the program `latency` plus up to
`jitter` later. One topic is never reordered: a message that would overtake the one
before it arrives with it instead. The draws come from the stream's own generator, so
the same seed gives the same arrivals; without a generator there is no jitter.
"""

from __future__ import annotations

import numpy as np

_EPS = 1e-9  # s: an arrival at a step's time belongs to that step


class SensorStream:
    def __init__(self, period: float, latency: float, jitter: float,
                 rng: np.random.Generator | None) -> None:
        self.period = period
        self.latency = latency
        self.jitter = jitter
        self._rng = rng
        self.newest: int | None = None  # capture number of the newest arrived message
        self._next = 1  # capture k is taken at k * period: none at time 0
        self._next_arrival = self._arrival(1, 0.0)

    def _arrival(self, k: int, previous: float) -> float:
        delay = self.latency
        if self._rng is not None and self.jitter > 0.0:
            delay += self.jitter * float(self._rng.random())
        return max(k * self.period + delay, previous)

    def advance(self, now: float) -> bool:
        """Messages that have arrived by `now`; True when a new one did."""
        arrived = False
        while self._next_arrival <= now + _EPS:
            self.newest = self._next
            self._next += 1
            self._next_arrival = self._arrival(self._next, self._next_arrival)
            arrived = True
        return arrived

    def capture_time(self, k: int) -> float:
        return k * self.period

    @property
    def reach(self) -> float:
        """The oldest capture a message arriving now can carry, as an age (s)."""
        return self.latency + self.jitter + self.period
