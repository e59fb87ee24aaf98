"""`franklin run`, `render` and `validate` as a user calls them."""

from __future__ import annotations

import json
import subprocess
import sys

import cv2
import pytest

from franklin_bt.cli import main

RESULT_KEYS = {"outcome", "reason", "parked", "contacts", "faults", "sim_time_s", "wall_time_s",
               "distance_m", "ticks", "final_pose", "garage_offset", "world", "tree", "seed"}


def franklin(*args):
    return subprocess.run([sys.executable, "-m", "franklin_bt.cli", *args],
                          capture_output=True, text=True)


@pytest.mark.slow
def test_run_writes_result_and_trajectory(tmp_path, capsys):
    code = main(["run", "park_visible", "--world", "worlds/visible_entrance.yaml",
                 "--out", str(tmp_path), "--seed", "4"])
    out = capsys.readouterr().out
    assert code == 0, out
    data = json.loads((tmp_path / "result.json").read_text())
    assert set(data) == RESULT_KEYS
    assert data["outcome"] == "parked" and data["parked"] and data["seed"] == 4
    assert len(data["final_pose"]) == 3 and len(data["garage_offset"]) == 3
    picture = cv2.imread(str(tmp_path / "trajectory.png"))
    assert picture is not None and picture.shape[0] > 200
    robot_map = cv2.imread(str(tmp_path / "map.png"))
    assert robot_map is not None and (robot_map == (40, 200, 230)).all(axis=2).any()  # garage
    assert "WaitForButton" in out and "parked" in out


@pytest.mark.slow
def test_run_that_fails_exits_1_with_a_reason(tmp_path):
    done = franklin("run", "trees/park_visible.yaml", "--world", "worlds/visible_entrance.yaml",
                    "--time-limit", "3", "--out", str(tmp_path), "--quiet")
    assert done.returncode == 1
    data = json.loads((tmp_path / "result.json").read_text())
    assert data["outcome"] == "failed" and data["reason"] == "time limit"


def test_run_bad_input_exits_2_in_one_line(tmp_path):
    bad = tmp_path / "t.yaml"
    bad.write_text("version: 1\nroot:\n  SearchRotate: {step: many}\n")
    done = franklin("run", str(bad), "--world", "worlds/visible_entrance.yaml")
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and "t.yaml:3: root.SearchRotate.step: expected a " \
        "number in deg" in done.stderr
    done = franklin("run", "no_such_tree", "--world", "worlds/visible_entrance.yaml")
    assert done.returncode == 2 and "packaged trees: find_and_park" in done.stderr


@pytest.mark.slow
def test_validate_and_render(tmp_path):
    done = franklin("validate", "trees/park_with_obstacles.yaml")
    assert done.returncode == 0 and "valid" in done.stdout
    ascii_tree = franklin("render", "park_with_obstacles", "--format", "ascii").stdout
    assert "BumperGuard" in ascii_tree and "DriveAroundGarage" in ascii_tree
    dot = franklin("render", "park_with_obstacles", "--format", "dot").stdout
    assert dot.lstrip().startswith("digraph") and "VerifyEntrance" in dot
    for fmt in ("svg", "png"):
        out = tmp_path / f"tree.{fmt}"
        done = franklin("render", "park_visible", "-o", str(out))
        assert done.returncode == 0, done.stderr
        data = out.read_bytes()
        assert data.startswith(b"\x89PNG") if fmt == "png" else b"<svg" in data
