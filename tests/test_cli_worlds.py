"""`franklin worlds ...` and the command's error contract."""

from __future__ import annotations

import subprocess
import sys

import cv2

from franklin_bt.cli import main
from franklin_bt.robot.sim.world import load_world


def test_generate_writes_loadable_worlds(tmp_path, capsys):
    assert main(["worlds", "generate", "--variant", "3", "--count", "3", "--seed", "9",
                 "--out", str(tmp_path)]) == 0
    files = sorted(tmp_path.glob("*.yaml"))
    assert len(files) == 3
    assert all(2 <= len(load_world(f).obstacles) <= 6 for f in files)
    assert capsys.readouterr().out.splitlines()[-1].startswith(
        "3 worlds; 0 unsolvable draws rejected")


def test_show_writes_arena_beside_camera_view(tmp_path):
    assert main(["worlds", "generate", "--variant", "1", "--count", "1", "--seed", "2",
                 "--out", str(tmp_path)]) == 0
    world = next(tmp_path.glob("*.yaml"))
    out = tmp_path / "view.png"
    assert main(["worlds", "show", str(world), "-o", str(out)]) == 0
    image = cv2.imread(str(out))
    assert image.shape[0] == 480 and image.shape[1] > 640 + 300
    camera = image[:, -640:]
    hsv = cv2.cvtColor(camera, cv2.COLOR_BGR2HSV)
    yellow = cv2.inRange(hsv, (22, 120, 85), (35, 255, 255))
    assert (yellow > 0).sum() > 2000  # variant 1: the garage is in the first view


def test_bad_world_exits_2_with_one_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [2, 0, 0]}\nwind: 3\n")
    result = subprocess.run([sys.executable, "-m", "franklin_bt.cli", "worlds", "show",
                             str(bad)], capture_output=True, text=True)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "bad.yaml:4: wind: unknown key" in lines[0]
    assert result.stdout == ""


def test_bad_arguments_exit_2_with_one_line():
    result = subprocess.run([sys.executable, "-m", "franklin_bt.cli", "worlds", "generate",
                             "--variant", "4", "--count", "1", "--seed", "1", "--out", "x"],
                            capture_output=True, text=True)
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1 and "variant" in result.stderr


def test_bad_config_file_names_key_and_line(tmp_path):
    cfg = tmp_path / "my.yaml"
    cfg.write_text("robot:\n  radius: 0.2\n  wheels: 2\n")
    result = subprocess.run([sys.executable, "-m", "franklin_bt.cli", "--config", str(cfg),
                             "config"], capture_output=True, text=True)
    assert result.returncode == 2
    assert "my.yaml:3: robot.wheels: unknown parameter" in result.stderr


def test_generate_tight_rooms(tmp_path, capsys):
    assert main(["worlds", "generate", "--variant", "3", "--count", "2", "--seed", "9",
                 "--tight-room", "--out", str(tmp_path)]) == 0
    files = sorted(tmp_path.glob("*-tight.yaml"))
    assert len(files) == 2
    wide = tmp_path / "wide"
    assert main(["worlds", "generate", "--variant", "3", "--count", "2", "--seed", "9",
                 "--out", str(wide)]) == 0
    for tight, plain in zip(files, sorted(wide.glob("*.yaml")), strict=True):
        assert load_world(tight).room.size_x < load_world(plain).room.size_x


def test_the_arena_has_metres_a_legend_and_every_clutter_item_whole(config, monkeypatch):
    import io

    import matplotlib.pyplot as plt
    import numpy as np

    from franklin_bt.testing import world_from
    from franklin_bt.viz.run_figures import Title, arena_figure

    world = world_from("""version: 1
robot: {pose: [0, 0, 0]}
garage: {pose: [1.5, 0, 180]}
room: {size: [3.0, 2.0], centre: [0.8, 0]}
clutter:
  - {kind: box, pose: [3.2, 0.65, 30], size: [0.8, 0.5, 0.7], colour: chipboard}
""", config=config)
    figures = []
    close = plt.close
    monkeypatch.setattr(plt, "close", lambda fig: (figures.append(fig), close(fig)))
    legend = arena_figure(io.BytesIO(), world, Title("t", "laid out"), robot_radius=0.18,
                          field_of_view=1.2)
    assert {"room walls", "clutter on the floor", "garage", "pillars", "robot (start)",
            "camera's field of view"} <= set(legend)
    ax = figures[0].axes[0]
    assert ax.get_xlabel() == "x (m)" and ax.get_ylabel() == "y (m)"
    # The box stands 0.9 m past the right wall; all of it is in the picture.
    corners = np.array([c for item in world.clutter for s in item.solids()
                        for c in s.rectangle().corners()])
    (x_lo, x_hi), (y_lo, y_hi) = ax.get_xlim(), ax.get_ylim()
    assert x_lo < corners[:, 0].min() and corners[:, 0].max() < x_hi
    assert y_lo < corners[:, 1].min() and corners[:, 1].max() < y_hi
