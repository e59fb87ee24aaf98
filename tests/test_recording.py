"""Recording a mission and replaying it offline through the same interface."""

from __future__ import annotations

import itertools
import json
import subprocess
import sys

import cv2
import numpy as np
import pytest

from franklin_bt.bt.tree_paths import resolve_tree
from franklin_bt.core.errors import InputError
from franklin_bt.robot.recording import decode_cloud, encode_cloud
from franklin_bt.robot.replay import Recording, ReplayTurtlebot

pytestmark = pytest.mark.slow  # whole missions

WORLD = "worlds/visible_entrance.yaml"


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """A short simulated mission, recorded, and its tick log."""
    from franklin_bt.core.config import load_config
    from franklin_bt.missions.mission import run_simulated

    folder = tmp_path_factory.mktemp("rec") / "mission"
    result = run_simulated(resolve_tree("park_visible"), WORLD, load_config(), time_limit=6.0,
                           record_dir=folder)
    return folder, result


def ticks(path):
    return [json.loads(line) for line in path.read_text().splitlines()]


def test_cloud_codec_keeps_holes_and_millimetres():
    rng = np.random.default_rng(0)
    cloud = rng.uniform(-4, 4, (480, 640, 3)).astype(np.float32)
    cloud[10:20, 30:40] = np.nan
    back = decode_cloud(encode_cloud(cloud, 0.001), 0.001)
    assert back.dtype == np.float32 and back.shape == cloud.shape
    assert np.array_equal(np.isnan(back), np.isnan(cloud))
    assert np.nanmax(np.abs(back - cloud)) <= 0.0005 + 1e-6


def test_recording_holds_every_reading_with_its_time(recorded):
    folder, result = recorded
    manifest = json.loads((folder / "manifest.json").read_text())
    assert manifest["format"] == "franklin-recording" and manifest["robot"] == "sim"
    assert manifest["counts"]["dropped"] == 0
    assert manifest["counts"]["images"] > 40 and manifest["counts"]["clouds"] > 40
    events = [json.loads(line) for line in (folder / "events.jsonl").read_text().splitlines()]
    kinds = {e["kind"] for e in events}
    assert {"cmd", "odometry", "image", "cloud", "button"} <= kinds
    assert all(a["t"] <= b["t"] for a, b in itertools.pairwise(events))
    assert sum(e["kind"] == "cmd" for e in events) == len(result.sim.commands)
    with np.load(folder / "images" / "000000.npz", allow_pickle=False) as data:
        assert data["bgr"].shape == (480, 640, 3) and data["bgr"].dtype == np.uint8
    assert (folder / "ticks.jsonl").is_file()


def test_replay_gives_the_same_detections_map_and_decisions(recorded, tmp_path, config):
    from franklin_bt.missions.replay_video import replay

    folder, _ = recorded
    log = tmp_path / "ticks.jsonl"
    result = replay(folder, tmp_path / "replay.gif", config, every=10, log_path=log)
    live, again = ticks(folder / "ticks.jsonl"), ticks(log)
    assert len(again) == len(live)
    compared, cmd_errors = 0, []
    for a, b in zip(live, again, strict=True):
        assert a["status"] == b["status"], f"tick {a['tick']}: the replay decided otherwise"
        cmd_errors.append(max(np.abs(np.subtract(a["cmd"], b["cmd"]))))
        da, db = a["blackboard"].get("detections"), b["blackboard"].get("detections")
        assert (da is None) == (db is None)
        if da:
            compared += 1
            assert da["garage"] == db["garage"]
            assert len(da["pillars"]) == len(db["pillars"])
            for p, q in zip(da["pillars"], db["pillars"], strict=True):
                assert (p["u"], p["v"], p["area"]) == (q["u"], q["v"], q["area"])
                # Clouds are stored to the millimetre; carried to the colour frame's capture,
                # a millimetre may move a point to the next pixel, and the median with it.
                if "x" in p:
                    assert abs(p["x"] - q["x"]) < 0.005 and abs(p["y"] - q["y"]) < 0.005
        ga, gb = a["blackboard"].get("garage"), b["blackboard"].get("garage")
        if ga and gb:  # its points are binned in 1 cm cells, and a pixel moves a point
            assert np.allclose(ga["pose"][:2], gb["pose"][:2], atol=0.015)
    assert compared > 40
    # Clouds are stored to the millimetre, so a command may differ in its last digits, and
    # a replan that a moved garage estimate triggers may come one tick earlier or later.
    cmd_errors = np.array(cmd_errors)
    assert np.mean(cmd_errors < 0.01) >= 0.95, np.sort(cmd_errors)[-10:]
    assert np.count_nonzero(cmd_errors >= 0.05) <= 3, np.sort(cmd_errors)[-10:]
    # Every 10th tick is drawn, from the first with a camera frame: tick 1, at 0 s, has none.
    assert result.pictures == len(live) // 10 + (len(live) % 10 > 0) - 1
    assert (tmp_path / "replay.gif").stat().st_size > 10_000


def test_replay_robot_serves_the_newest_reading_and_the_same_frame_object(recorded):
    folder, _ = recorded
    robot = ReplayTurtlebot(Recording(folder))
    first_odometry = min(e["t"] for e in Recording(folder).events if e["kind"] == "odometry")
    assert robot.clock.now() < first_odometry and robot.get_odometry() is None
    robot.clock.sleep(0.5)
    assert robot.get_odometry().shape == (3,)
    first = robot.get_rgb_image()
    assert first is robot.get_rgb_image()  # one frame is one array, as on the robot
    robot.clock.sleep(0.1)
    assert robot.get_rgb_image() is not first
    robot.cmd_velocity(0.3, 0.0)
    assert robot.commands[-1][1:] == (0.3, 0.0)  # logged, not acted on
    robot.clock.sleep(1000.0)
    assert robot.is_shutting_down()


def test_replay_cli_writes_a_video(recorded, tmp_path):
    folder, _ = recorded
    out = tmp_path / "replay.mp4"
    run = subprocess.run([sys.executable, "-m", "franklin_bt.cli", "replay", str(folder),
                          "-o", str(out), "--every", "5", "--quiet"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    # The recording stops at 6 s with the tree still running: a replay says so, and names
    # the recorded run's own end.
    assert "the recording ended with the tree running" in run.stdout
    assert "recorded run: failure (time limit)" in run.stdout
    video = cv2.VideoCapture(str(out))
    assert int(video.get(cv2.CAP_PROP_FRAME_COUNT)) >= 10
    ok, picture = video.read()
    assert ok and picture.shape == (560, 1280, 3)


def test_not_a_recording_is_refused_naming_the_file(tmp_path):
    with pytest.raises(InputError, match=r"manifest\.json"):
        Recording(tmp_path)
    (tmp_path / "manifest.json").write_text('{"format": "franklin-recording", "version": 1, '
                                            '"cloud_unit": 0.001}')
    (tmp_path / "events.jsonl").write_text('{"t": 0, "kind": "cmd"}\nnot json\n')
    with pytest.raises(InputError, match=r"events.jsonl:2"):
        Recording(tmp_path)


def test_recording_into_a_used_folder_is_refused_before_the_run(tmp_path):
    (tmp_path / "old.txt").write_text("x")
    run = subprocess.run([sys.executable, "-m", "franklin_bt.cli", "run", "park_visible",
                          "--world", WORLD, "--record", str(tmp_path)],
                         capture_output=True, text=True)
    assert run.returncode == 2
    assert "--record" in run.stderr and "empty folder" in run.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["old.txt"]
