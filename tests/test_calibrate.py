"""`franklin calibrate`: bands fitted to labelled real frames under a changed light detect
the frames held out of the fit; under the usual light it does no harm; a band that would
swallow the floor is refused; bad labels are one line naming the file, key and line."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from franklin_bt.core.config import load_config
from franklin_bt.robot.sim.rendering import light_tint
from franklin_bt.skills.colour_fit import COLUMNS, agreement, fit, read_labels

REAL = Path(os.environ["FRANKLIN_REAL_FRAMES"]) if os.environ.get("FRANKLIN_REAL_FRAMES") \
    else None
NO_FRAMES = "no real frames: set FRANKLIN_REAL_FRAMES to the folder of the lab's labelled frames"
HAS_FRAMES = REAL is not None and (REAL / "labels.yaml").is_file()


def relit(image: np.ndarray, kelvin: float, exposure: float, config) -> np.ndarray:
    """The frame as the camera, balanced for the usual light, sees a warmer, dimmer one
    (the simulator's own light model)."""
    sim = config.simulator
    tint = light_tint(kelvin, sim.white_balance_reference, sim.channel_wavelengths)
    return np.clip(image.astype(np.float32) * tint * exposure + 0.5, 0, 255).astype(np.uint8)


def share(counts: dict[str, tuple[int, int]], column: str) -> float:
    agreed, labelled = counts[column]
    return agreed / labelled


@pytest.fixture(scope="module")
def real(config):
    frames = sorted(REAL.glob("*.jpg"))
    labels = read_labels(REAL / "labels.yaml", frames, config)
    images = {p.name: cv2.imread(str(p)) for p in frames}
    fitting = {p.name for k, p in enumerate(frames) if k % 2 == 0}  # 20 frames
    return images, labels, fitting


@pytest.mark.skipif(not HAS_FRAMES, reason=NO_FRAMES)
def test_bands_fitted_under_a_changed_light_detect_the_frames_held_out(config, real):
    images, labels, fitting = real
    evening = {n: relit(image, 4000.0, 0.65, config) for n, image in images.items()}
    fitted, _ = fit(config, {n: evening[n] for n in fitting}, labels)
    held_out = {n: evening[n] for n in evening if n not in fitting}
    before, after = agreement(config, held_out, labels), agreement(fitted, held_out, labels)
    labelled = [c for c in COLUMNS if after[c][1]]
    assert labelled == ["garage", "pillars"]  # the shared labels have no cylinder column
    assert min(share(before, c) for c in labelled) < 0.9  # the light did harm today's bands
    for column in labelled:
        assert share(after, column) >= 0.9, (column, after[column])


@pytest.mark.skipif(not HAS_FRAMES, reason=NO_FRAMES)
def test_under_the_usual_light_a_fit_is_no_worse_than_today_s_bands(config, real):
    images, labels, fitting = real
    fitted, _ = fit(config, {n: images[n] for n in fitting}, labels)
    held_out = {n: images[n] for n in images if n not in fitting}
    before, after = agreement(config, held_out, labels), agreement(fitted, held_out, labels)
    for column in COLUMNS:
        assert after[column][0] >= before[column][0], column


def test_a_band_that_would_swallow_the_floor_is_refused(config, tmp_path):
    """A frame with the garage (yellow fills its middle) and one without it whose floor
    is painted a yellow just outside today's band: no fitted band may take that floor."""
    from franklin_bt.skills.colour_fit import _swallows_background

    floor = cv2.cvtColor(np.uint8([[[20, 150, 140]]]), cv2.COLOR_HSV2BGR)[0, 0]
    garage = np.full((480, 640, 3), 120, np.uint8)
    garage[150:350, 150:500] = floor  # the garage, out of today's band (21 < 22)
    empty = np.full((480, 640, 3), 120, np.uint8)
    empty[400:] = floor  # the same colour on the floor of a frame without a garage
    c = config.calibrate
    assert _swallows_background([[18, 120, 85, 35, 255, 255]],
                                [cv2.cvtColor(empty, cv2.COLOR_BGR2HSV)], c)
    for name, image in (("garage.png", garage), ("empty.png", empty)):
        cv2.imwrite(str(tmp_path / name), image)
    (tmp_path / "labels.yaml").write_text("garage.png: {garage: true, pillars: 0}\n"
                                          "empty.png: {garage: false, pillars: 0}\n")
    out = tmp_path / "colours.yaml"
    done = subprocess.run([sys.executable, "-m", "franklin_bt.cli", "calibrate",
                           str(tmp_path / "garage.png"), str(tmp_path / "empty.png"),
                           "--labels", str(tmp_path / "labels.yaml"), "-o", str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "moves refused (onto another colour, the floor or the walls)" in done.stdout
    fitted = load_config(out)  # a plain --config file
    band = np.array(fitted.perception.yellow[0])
    floor_hsv = np.array([20, 150, 140])
    assert not ((band[:3] <= floor_hsv) & (floor_hsv <= band[3:])).all()


@pytest.mark.parametrize("labels, named", [
    ("a.png: {garage: true}\n", "b.png"),
    ("a.png: {garage: true}\nb.png: {garage: yes please}\n", "b.png.garage"),
    ("a.png: {garage: true}\nb.png: {pillars: 3}\n", "b.png.pillars"),
    ("a.png: {garage: true}\nb.png: {obstacles: [purple]}\n", "b.png.obstacles"),
])
def test_bad_labels_are_one_line_naming_the_key(tmp_path, labels, named):
    for name in ("a.png", "b.png"):
        cv2.imwrite(str(tmp_path / name), np.zeros((480, 640, 3), np.uint8))
    (tmp_path / "l.yaml").write_text(labels)
    done = subprocess.run([sys.executable, "-m", "franklin_bt.cli", "calibrate",
                           str(tmp_path / "a.png"), str(tmp_path / "b.png"), "--labels",
                           str(tmp_path / "l.yaml"), "-o", str(tmp_path / "c.yaml")],
                          capture_output=True, text=True)
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "l.yaml" in lines[0] and named in lines[0], lines
    assert not (tmp_path / "c.yaml").exists()
