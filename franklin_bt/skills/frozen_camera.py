"""A frozen camera told from a still scene: what a hung driver looks like, and what it does not.

A driver that hangs may keep publishing its last picture: new messages, new stamps, the
very same pixels. Sensor noise makes two real pictures of a still scene differ, so the
same pixels twice mean the stream is stuck, with two exceptions, both views without
structure: a uniform view (the wall close up, a dark room) and a saturated one, whose
noise is clipped away. The rules, on every `freeze_stride`-th row and column:

- a picture unlike the one before is fresh;
- a picture identical to the one before, in a view whose pixels spread less than
  `freeze_min_contrast` (a standard deviation, in 8-bit levels), is fresh too: nothing
  tells it from a live camera;
- otherwise it is a repeat, and is not used: it holds nothing the one before did not;
- repeats for longer than `freeze_window` (capture time from the first picture of the
  run) are a frozen camera: counted, and shown on the tree.

A message sent twice (the same stamp) is not a new frame at all; the caller drops it before
asking here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from franklin_bt.core.config import Config

FRESH, REPEATED, FROZEN = "fresh", "repeated", "frozen"


@dataclass
class FrameCounts:
    """New frames by verdict, for result.json."""

    fresh: int = 0
    repeated: int = 0
    frozen: int = 0

    def to_json(self) -> dict[str, int]:
        return {"fresh": self.fresh, "frozen": self.frozen, "repeated": self.repeated}


class FrozenCamera:
    def __init__(self, config: Config) -> None:
        s = config.safety
        self.stride = int(s.freeze_stride)
        self.window = float(s.freeze_window)
        self.min_contrast = float(s.freeze_min_contrast)
        self.counts = FrameCounts()
        self._sample: np.ndarray | None = None
        self._since: float | None = None  # capture of the picture the repeats repeat

    def judge(self, image: np.ndarray, captured: float) -> str:
        """FRESH, REPEATED or FROZEN for a new frame captured at `captured` (s)."""
        sample = np.asarray(image)[::self.stride, ::self.stride]
        if self._sample is None or not np.array_equal(sample, self._sample) or \
                float(sample.std()) < self.min_contrast:
            self._sample, self._since = sample.copy(), captured
            self.counts.fresh += 1
            return FRESH
        if captured - self._since > self.window:
            self.counts.frozen += 1
            return FROZEN
        self.counts.repeated += 1
        return REPEATED
