"""`run --view FILE.rrd` and `replay --view`: the .rrd, read back with Rerun's own reader,
holds every entity docs/live-view.md lists, on the run's clock, with what the run saw and
did in it."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import pytest

pytest.importorskip("rerun", reason="rerun-sdk is not installed (the view extra)")

from rerun.chunk import RrdReader

DOC = Path(__file__).parent.parent / "docs" / "live-view.md"
WORLD = "worlds/visible_entrance.yaml"


def franklin(*args):
    return subprocess.run([sys.executable, "-m", "franklin_bt.cli", *args],
                          capture_output=True, text=True)


def documented_paths() -> set[str]:
    rows = [line for line in DOC.read_text().splitlines() if line.startswith("| `")]
    return {"/" + path for row in rows for path in re.findall(r"`([a-z_/]+)`", row.split("|")[1])}


def read(path: Path) -> dict[str, list]:
    """Entity path -> its rows as (mission_time seconds, {component: value}), by time."""
    import pyarrow as pa

    rows: dict[str, list] = defaultdict(list)
    for chunk in RrdReader(path).stream():
        batch = chunk.to_record_batch()
        if "mission_time" not in batch.schema.names:
            continue
        seconds = [ns / 1e9 for ns in batch.column("mission_time").cast(pa.int64()).to_pylist()]
        names = [n for n in batch.schema.names if ":" in n]  # the components
        values = {n: batch.column(n).to_pylist() for n in names}
        for k, t in enumerate(seconds):
            rows[chunk.entity_path].append((t, {n: values[n][k] for n in names}))
    for entity in rows.values():
        entity.sort(key=lambda item: item[0])
    return rows


@pytest.mark.slow
def test_run_and_replay_stream_every_documented_entity_on_the_run_s_clock(tmp_path):
    rrd, out, bag = tmp_path / "run.rrd", tmp_path / "out", tmp_path / "run.bag"
    done = franklin("run", "park_visible", "--world", WORLD, "--out", str(out),
                    "--record", str(bag), "--view", str(rrd))
    assert done.returncode == 0, done.stderr
    assert f"view: writing {rrd}" in done.stdout
    result = json.loads((out / "result.json").read_text())
    rows = read(rrd)
    static = {"/world/robot/body"}  # logged once, with no time
    assert documented_paths() - static <= set(rows), documented_paths() - set(rows)
    assert {c.entity_path for c in RrdReader(rrd).stream() if c.is_static} >= static
    # On the simulated clock, from the first tick to the last, at the view's rate.
    last = max(t for entity in rows.values() for t, _ in entity)
    assert last == pytest.approx(result["sim_time_s"], abs=0.11)
    images = rows["/camera/image"]
    assert len(images) >= 0.8 * 5.0 * result["sim_time_s"]
    # The true path ends where the simulator parked the robot.
    _, final = rows["/world/trajectory/true"][-1]
    x, y, _ = final["LineStrips3D:strips"][-1][-1]
    assert (x, y) == pytest.approx(tuple(result["final_pose"][:2]), abs=0.02)
    # The garage's pillars were boxed and labelled; the tree ends with Park done.
    labels = [label for _, row in rows["/camera/image/detections"]
              for label in (row["Boxes2D:labels"] or [])]
    assert any(label.startswith("pillar") for label in labels)
    _, tree = rows["/tree"][-1]
    assert "Park [ok]" in tree["TextDocument:text"][0]
    assert rows["/cmd/linear"][-1][1]["Scalars:scalars"] == [0.0]  # stopped at the end

    replayed_rrd = tmp_path / "replay.rrd"
    replayed = franklin("replay", str(bag), "-o", str(tmp_path / "r.gif"), "--every", "10",
                        "--view", str(replayed_rrd))
    assert replayed.returncode == 0, replayed.stderr
    again = read(replayed_rrd)
    truth = {"/world/truth", "/world/trajectory/true"}  # only the simulator knows it
    assert documented_paths() - static - truth <= set(again)
    assert not truth & set(again)


def test_a_view_file_that_is_not_rrd_is_refused_before_the_run(tmp_path):
    done = franklin("run", "park_visible", "--world", WORLD, "--view", str(tmp_path / "v.txt"),
                    "--out", str(tmp_path / "out"))
    assert done.returncode == 2
    assert len(done.stderr.strip().splitlines()) == 1 and "v.txt" in done.stderr
    assert ".rrd" in done.stderr and not (tmp_path / "out").exists()


def test_a_slow_viewer_loses_views_never_ticks(config, tmp_path, monkeypatch):
    import threading
    import time
    from types import SimpleNamespace

    import py_trees

    from franklin_bt.viz import live_view

    release = threading.Event()
    logged = []
    monkeypatch.setattr(live_view.LiveView, "_log",
                        lambda self, snapshot: (release.wait(10), logged.append(snapshot.time)))
    robot = SimpleNamespace(get_rgb_image=lambda: None, get_point_cloud=lambda: None)
    view = live_view.LiveView(str(tmp_path / "v.rrd"), robot, config, name="t",
                              say=lambda text: None)
    root = py_trees.behaviours.Success(name="Done")
    started = time.perf_counter()
    for tick in range(100):  # 10 s of mission at 10 Hz: 50 views due, the viewer stuck
        view.tick(tick / 10, root, {})
    spent = time.perf_counter() - started
    release.set()
    view.close()
    assert spent < 1.0  # the ticks did not wait for the stuck viewer
    assert view.dropped >= 40 and logged[-1] == pytest.approx(9.9)  # the newest, and the last


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_view_connects_to_a_running_viewer_or_says_why_it_cannot(tmp_path):
    import os
    import shutil
    import time

    port = _free_port()
    config = tmp_path / "view.yaml"
    config.write_text(f"view:\n  viewer_port: {port}\n")
    args = ("--config", str(config), "run", "park_visible", "--world", WORLD,
            "--time-limit", "3", "--view")
    headless = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    nothing = subprocess.run([sys.executable, "-m", "franklin_bt.cli", *args],
                             capture_output=True, text=True, env=headless)
    assert nothing.returncode == 2 and len(nothing.stderr.strip().splitlines()) == 1
    assert f"no Rerun viewer listens on 127.0.0.1:{port}" in nothing.stderr
    rerun = shutil.which("rerun", path=str(Path(sys.executable).parent)) or "rerun"
    relay = subprocess.Popen([rerun, "--serve-relay", "--port", str(port)],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:  # until the relay listens
            import socket
            with socket.socket() as probe:
                if probe.connect_ex(("127.0.0.1", port)) == 0:
                    break
            time.sleep(0.2)
        done = subprocess.run([sys.executable, "-m", "franklin_bt.cli", *args],
                              capture_output=True, text=True, env=headless)
    finally:
        relay.terminate()
        relay.wait(timeout=30)
    assert done.returncode == 1, done.stderr  # the time limit, not the viewer
    assert done.stdout.startswith(f"view: connected to the Rerun viewer on 127.0.0.1:{port}")
    assert "Traceback" not in done.stderr
