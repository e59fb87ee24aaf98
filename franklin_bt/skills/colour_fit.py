"""Fitting the perception's HSV bands to a few labelled frames of the day's light
(`franklin calibrate`).

The labels are what a person can write in a minute a frame: is the garage in view, how
many entrance pillars, which colours of cylinder stand on the floor. They say nothing of
pixels, so a band is judged by what the detector then reports. Each colour's band decides
one column of the labels alone (yellow the garage, violet the pillars, each cylinder
colour its own presence), so the colours are fitted one at a time:

1. Start from today's band, and keep it where it agrees with every label of its column.
2. Move one bound at a time (the hue's two ends, saturation's and value's lower ends, and
   an upper end where today's band has one) by a step, each way, and keep a move that
   scores better; when none does, halve the step (`calibrate.steps`, in hue steps; S and V
   move `calibrate.sv_scale` times as far). A hue that wraps (red: two bands meeting at
   0) moves its two inner ends, the bands' S and V together.
3. A score is, first, how many labels of the colour's column the detections agree with;
   then, of equals, the band's share of the frames labelled with the colour less
   `calibrate.background_weight` times its share of those labelled without: a move onto
   the paint gains, a move onto what every frame shows (floor, shadows, furniture) loses.
4. Refusal: a band is never taken where it shares a colour with another colour's band (a
   pixel is of one colour at most: a garage band reaching into green would see the garage
   in every green cylinder), nor when, in a frame labelled without its colour, it holds
   more than `calibrate.max_floor_share` of the floor (the bottom `calibrate.floor_rows`
   rows) or more than `calibrate.max_frame_share` of the whole frame: it would swallow the
   floor or the walls, which frame-level labels alone cannot forbid.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.core.yamlfile import ReadLimits, load_yaml_file
from franklin_bt.skills.perception import OBSTACLE_COLOURS, Detections, Perception

COLUMNS = ("garage", "pillars", "obstacles")
COLOURS = ("yellow", "violet", *OBSTACLE_COLOURS)
_COLUMN_OF = {"yellow": "garage", "violet": "pillars", **{c: "obstacles" for c in
                                                          OBSTACLE_COLOURS}}
Band = list[int]  # [h0, s0, v0, h1, s1, v1]
REFUSED = "onto another colour, the floor or the walls"  # what a refused move would take


@dataclass(frozen=True)
class Label:
    """A frame's labels; None where the frame does not say."""

    garage: bool | None
    pillars: int | None
    obstacles: frozenset[str] | None

    def has(self, colour: str) -> bool | None:
        """Whether the frame shows something of the colour; None: not labelled."""
        if colour == "yellow":
            return self.garage
        if colour == "violet":
            return None if self.pillars is None else self.pillars > 0
        return None if self.obstacles is None else colour in self.obstacles


@dataclass(frozen=True)
class ColourFit:
    colour: str
    today: list[Band]
    fitted: list[Band]
    agree_before: tuple[int, int]  # (labels agreed with, labels of its column)
    agree_after: tuple[int, int]
    refused: int  # moves refused: onto another colour's band, the floor or the walls


def read_labels(path: Path, frames: list[Path], config: Config) -> dict[str, Label]:
    """`frame.png: {garage: bool, pillars: int, obstacles: [colour, ...]}` for every frame
    given; each problem is one line naming the file, the line and key, and what was
    expected."""
    doc = load_yaml_file(path, ReadLimits.from_config(config.input))
    if not isinstance(doc.data, dict):
        raise doc.error((), "expected a mapping of frame file names to their labels")
    labels = {}
    for frame in frames:
        entry = doc.data.get(frame.name)
        if entry is None:
            raise doc.error((), f"no labels for {frame.name}")
        if not isinstance(entry, dict) or set(entry) - {"garage", "pillars", "obstacles"}:
            raise doc.error((frame.name,), "expected {garage: true|false, pillars: a count "
                            "or null, obstacles: [colours]}")
        garage, pillars, obstacles = (entry.get(k) for k in ("garage", "pillars", "obstacles"))
        if garage is not None and not isinstance(garage, bool):
            raise doc.error((frame.name, "garage"), "expected true or false")
        if pillars is not None and (isinstance(pillars, bool) or not isinstance(pillars, int)
                                    or not 0 <= pillars <= 2):
            raise doc.error((frame.name, "pillars"), "expected 0, 1, 2 or null")
        if obstacles is not None and (not isinstance(obstacles, list) or
                                      set(obstacles) - set(OBSTACLE_COLOURS)):
            raise doc.error((frame.name, "obstacles"), "expected a list of colours from "
                            f"{', '.join(OBSTACLE_COLOURS)}")
        labels[frame.name] = Label(garage, pillars,
                                   None if obstacles is None else frozenset(obstacles))
    return labels


def agrees(detections: Detections, label: Label, column: str,
           colour: str | None = None) -> bool | None:
    """Whether a frame's detections agree with its label in `column` (for obstacles, in
    `colour`'s presence, or in the whole set); None where the label does not say."""
    if column == "garage":
        return None if label.garage is None else detections.garage_seen == label.garage
    if column == "pillars":
        return None if label.pillars is None else len(detections.pillars) == label.pillars
    if label.obstacles is None:
        return None
    seen = {o.colour for o in detections.obstacles}
    if colour is not None:
        return (colour in seen) == (colour in label.obstacles)
    return seen == set(label.obstacles)


def agreement(config: Config, images: dict[str, np.ndarray], labels: dict[str, Label]
              ) -> dict[str, tuple[int, int]]:
    """Per column, (frames that agree, frames labelled in it)."""
    perception = Perception(config)
    counts = {column: [0, 0] for column in COLUMNS}
    for name, image in images.items():
        detections = perception.detect(image)
        for column in COLUMNS:
            verdict = agrees(detections, labels[name], column)
            if verdict is not None:
                counts[column][0] += verdict
                counts[column][1] += 1
    return {column: (a, n) for column, (a, n) in counts.items()}


def fit(config: Config, images: dict[str, np.ndarray], labels: dict[str, Label]
        ) -> tuple[Config, list[ColourFit]]:
    """Every colour's band fitted in turn; the config with them, and what each fit did."""
    hsv = {name: cv2.cvtColor(image, cv2.COLOR_BGR2HSV) for name, image in images.items()}
    fits = []
    for colour in COLOURS:
        result = _fit_colour(config, colour, images, hsv, labels)
        fits.append(result)
        config = config.with_values({f"perception.{colour}": result.fitted})
    return config, fits


def _fit_colour(config: Config, colour: str, images: dict[str, np.ndarray],
                hsv: dict[str, np.ndarray], labels: dict[str, Label]) -> ColourFit:
    c = config.calibrate
    today = [list(map(int, band)) for band in getattr(config.perception, colour)]
    positives = [hsv[n] for n in images if labels[n].has(colour)]
    negatives = [hsv[n] for n in images if labels[n].has(colour) is False]
    others = [list(map(int, band)) for other in COLOURS if other != colour
              for band in getattr(config.perception, other)]

    def score(bands: list[Band], agree: int) -> tuple[int, float]:
        return agree, _share(bands, positives) - c.background_weight * _share(bands, negatives)

    before, total = _column_agreement(config, colour, today, images, labels)
    if before == total:  # today's band agrees with every label: nothing to mend
        return ColourFit(colour, today, today, (total, total), (total, total), 0)
    best, best_score, refused = today, score(today, before), 0
    for step in c.steps:
        moved = True
        while moved:
            moved = False
            for bound in _bounds(today):
                for sign in (-1, 1):
                    candidate = _moved(best, bound, sign * float(step), float(c.sv_scale))
                    if candidate is None or candidate == best:
                        continue
                    if _overlaps(candidate, others) or \
                            _swallows_background(candidate, negatives, c):
                        refused += 1
                        continue
                    agree, _ = _column_agreement(config, colour, candidate, images, labels)
                    candidate_score = score(candidate, agree)
                    if candidate_score > best_score:
                        best, best_score, moved = candidate, candidate_score, True
    return ColourFit(colour, today, best, (before, total), (best_score[0], total), refused)


def _bounds(today: list[Band]) -> list[list[tuple[int, int]]]:
    """The bounds that may move, each as the (band, index) entries that move together."""
    every = range(len(today))
    lower_sv = [[(b, 1) for b in every], [(b, 2) for b in every]]
    upper_sv = [[(b, k) for b in every] for k in (4, 5)
                if all(band[k] < 255 for band in today)]
    if len(today) == 2 and today[0][0] == 0 and today[1][3] == 179:  # wraps through 0
        return [[(0, 3)], [(1, 0)], *lower_sv, *upper_sv]
    return [[(0, 0)], [(0, 3)], *lower_sv, *upper_sv]


def _moved(bands: list[Band], bound: list[tuple[int, int]], step: float,
           sv_scale: float) -> list[Band] | None:
    """The bands with one bound moved by `step` (S and V by `sv_scale` times it), or None
    where a band would turn inside out."""
    out = [list(band) for band in bands]
    for b, k in bound:
        delta = step if k in (0, 3) else step * sv_scale
        top = 179 if k in (0, 3) else 255
        out[b][k] = int(min(max(round(out[b][k] + delta), 0), top))
    if any(band[0] > band[3] or band[1] > band[4] or band[2] > band[5] for band in out):
        return None
    return out


def _share(bands: list[Band], frames_hsv: list[np.ndarray]) -> float:
    """The mean share of a frame's pixels in the bands."""
    if not frames_hsv:
        return 0.0
    return float(np.mean([_in_bands(bands, hsv).mean() for hsv in frames_hsv]))


def _in_bands(bands: list[Band], hsv: np.ndarray) -> np.ndarray:
    mask = np.zeros(hsv.shape[:2], bool)
    for band in bands:
        mask |= cv2.inRange(hsv, np.array(band[:3]), np.array(band[3:])) > 0
    return mask


def _overlaps(bands: list[Band], others: list[Band]) -> bool:
    """Whether a band shares a pixel colour with another colour's band: a pixel is of one
    colour at most."""
    return any(all(a[k] <= b[k + 3] and b[k] <= a[k + 3] for k in range(3))
               for a in bands for b in others)


def _swallows_background(bands: list[Band], negatives: list[np.ndarray], c: Config) -> bool:
    rows = int(c.floor_rows)
    for hsv in negatives:
        mask = _in_bands(bands, hsv)
        if mask[-rows:].mean() > c.max_floor_share or mask.mean() > c.max_frame_share:
            return True
    return False


def _column_agreement(config: Config, colour: str, bands: list[Band],
                      images: dict[str, np.ndarray], labels: dict[str, Label]
                      ) -> tuple[int, int]:
    perception = Perception(config.with_values({f"perception.{colour}": bands}))
    column = _COLUMN_OF[colour]
    agree = total = 0
    for name, image in images.items():
        verdict = agrees(perception.detect(image), labels[name], column,
                         colour if column == "obstacles" else None)
        if verdict is not None:
            agree += verdict
            total += 1
    return agree, total


def override_text(fitted: Config, fits: list[ColourFit], frames: int) -> str:
    """The fitted bands as a `--config` file, each with what it agreed with."""
    lines = [f"# franklin calibrate: HSV bands fitted to {frames} labelled frames.",
             "# Use with: franklin --config THIS_FILE run ...", "perception:"]
    for f in fits:
        (a0, n0), (a1, n1) = f.agree_before, f.agree_after
        lines.append(f"  # {f.colour}: {a0}/{n0} labels agreed with today's band, {a1}/{n1} "
                     f"with this one; {f.refused} moves refused ({REFUSED})")
        lines.append(f"  {f.colour}: {getattr(fitted.perception, f.colour)}")
    return "\n".join(lines) + "\n"
