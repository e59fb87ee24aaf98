"""`franklin bench`: runs in parallel, summarises, compares, writes the README table."""

from __future__ import annotations

import json

import pytest

from franklin_bt.cli import main
from franklin_bt.cli.bench import markdown_table

SUMMARY_KEYS = {"count", "parked", "success_rate", "contacts", "obstacle_contacts",
                "median_sim_time_s", "p90_abs_lateral_m", "p90_abs_yaw_deg", "wall_time_s"}


@pytest.mark.slow
def test_bench_runs_worlds_in_parallel_and_writes_json_and_plots(tmp_path, capsys):
    out = tmp_path / "b.json"
    code = main(["bench", "park_visible", "--worlds", "worlds/visible_entrance.yaml",
                 "worlds/oblique_two_obstacles.yaml", "--jobs", "2", "--out", str(out),
                 "--no-progress"])
    assert code == 0
    data = json.loads(out.read_text())
    assert set(data["summary"]) >= SUMMARY_KEYS
    assert data["summary"]["count"] == 2 and len(data["runs"]) == 2
    assert [r["world"] for r in data["runs"]] == ["worlds/visible_entrance.yaml",
                                                  "worlds/oblique_two_obstacles.yaml"]
    assert data["summary"]["parked"] == 2
    assert data["summary"]["frozen_frame_runs"] == 0  # no run took its camera for frozen
    assert all(r["frames"]["fresh"] > 0 for r in data["runs"])
    for name in ("success.png", "time_to_park.png", "final_poses.png"):
        assert (tmp_path / "b" / name).stat().st_size > 1000
    text = capsys.readouterr().out
    assert "parked" in text and "2 (100.0 %)" in text

    # Compare against a doctored copy in which one run had failed.
    old = json.loads(out.read_text())
    old["runs"][0]["outcome"], old["runs"][0]["reason"] = "failed", "time limit"
    old["summary"]["success_rate"] = 0.5
    (tmp_path / "old.json").write_text(json.dumps(old))
    main(["bench", "park_visible", "--worlds", "worlds/visible_entrance.yaml", "--jobs", "1",
          "--compare", str(tmp_path / "old.json"), "--no-progress"])
    text = capsys.readouterr().out
    assert "success_rate: 0.5 -> 1.0" in text
    assert "worlds/visible_entrance.yaml: failed (time limit) -> parked (parked)" in text


@pytest.mark.slow
def test_failures_are_plotted_with_their_trajectory(tmp_path, capsys):
    cfg = tmp_path / "short.yaml"
    cfg.write_text("runner: {time_limit: 4.0}\n")
    out = tmp_path / "f.json"
    assert main(["--config", str(cfg), "bench", "find_and_park", "--variant", "2", "--count",
                 "2", "--seed", "3", "--jobs", "2", "--out", str(out), "--no-progress"]) == 0
    data = json.loads(out.read_text())
    assert data["summary"]["parked"] == 0
    assert all(r["reason"] == "time limit" and len(r["trajectory"]) > 5 for r in data["runs"])
    assert (tmp_path / "f" / "failures.png").stat().st_size > 1000


def test_readme_table_is_written_between_its_markers(tmp_path):
    result = {"summary": {"title": "variant 1", "count": 10, "success_rate": 0.9,
                          "forbidden_contact_runs": 0, "contacts": 0, "median_sim_time_s": 21.5,
                          "well_placed_rate": 0.8, "p90_abs_lateral_m": 0.02,
                          "p90_abs_yaw_deg": 3.0, "wall_time_s": 60}}
    path = tmp_path / "r.json"
    path.write_text(json.dumps(result))
    readme = tmp_path / "README.md"
    readme.write_text("intro\n<!-- bench-table -->\nold\n<!-- /bench-table -->\nend\n")
    assert main(["bench-table", str(path), "--readme", str(readme)]) == 0
    text = readme.read_text()
    assert "old" not in text and "| parked | 90.0 % |" in text and text.endswith("end\n")
    assert markdown_table([result]).startswith("| | variant 1 |")
    result["summary"]["cpu_stolen_share"] = 0.4
    table = markdown_table([result])
    assert "| wall time (2 cores) | 60 s |" in table
    assert "| CPU time lost to the host's other virtual machines | 40 % |" in table


def test_the_hosts_share_of_the_cpu_comes_from_proc_stat(tmp_path, monkeypatch):
    from franklin_bt.bench import host_cpu

    stat = tmp_path / "stat"
    monkeypatch.setattr(host_cpu, "PROC_STAT", stat)
    stat.write_text("cpu  100 0 50 800 0 0 0 50 0 0\ncpu0 1 2 3\n")
    before = host_cpu.cpu_ticks()
    stat.write_text("cpu  160 0 70 900 0 0 0 70 0 0\n")  # 200 jiffies, 20 of them stolen
    assert before == (50, 1000)
    assert host_cpu.stolen_share(before, host_cpu.cpu_ticks()) == 0.1
    stat.unlink()
    assert host_cpu.cpu_ticks() is None and host_cpu.stolen_share(before, None) is None


def test_bench_refuses_bad_input_before_running(tmp_path, capsys):
    assert main(["bench", "park_visible", "--variant", "1", "--jobs", "1"]) == 2
    assert "--count" in capsys.readouterr().err
    bad = tmp_path / "w.yaml"
    bad.write_text("version: 1\nrobot: {pose: [0, 0, 0]}\n")
    assert main(["bench", "park_visible", "--worlds", str(bad)]) == 2
    assert "garage: required key is missing" in capsys.readouterr().err


def test_clutter_and_tight_rooms_are_only_drawn_round_generated_arenas(capsys):
    assert main(["bench", "park_visible", "--worlds", "worlds/visible_entrance.yaml",
                 "--clutter", "3"]) == 2
    assert "--clutter: only with --variant" in capsys.readouterr().err
    assert main(["bench", "park_visible", "--worlds", "worlds/visible_entrance.yaml",
                 "--tight-room"]) == 2
    assert "--tight-room: only with --variant" in capsys.readouterr().err


@pytest.mark.slow
def test_a_cluttered_arena_parks_without_touching_anything_and_maps_no_phantom(tmp_path):
    """A variant-3 arena with five distractors round it (chairs, legs, tables, tape, boxes,
    task colours among them): parked, nothing touched, no obstacle in the map away from the
    world's cylinders."""
    out = tmp_path / "c.json"
    assert main(["bench", "park_with_obstacles", "--variant", "3", "--count", "1",
                 "--seed", "22", "--clutter", "5", "--jobs", "1", "--out", str(out),
                 "--no-progress"]) == 0
    data = json.loads(out.read_text())
    run = data["runs"][0]
    assert run["case"].endswith("+ clutter")
    assert run["outcome"] == "parked" and run["contacts"] == []
    assert run["map"]["phantoms"] == 0 and run["map"]["obstacles"] > 0
    assert data["summary"]["phantom_obstacle_runs"] == 0


def _fake_run(case):
    """Stands in for a mission in a bench worker: instant, or the worker dies."""
    import os

    if case.index == 2:
        os._exit(9)  # as a worker killed by the kernel would end
    return {"outcome": "parked", "reason": "parked", "case": case.label}


def test_a_worker_that_dies_fails_its_run_and_the_bench_goes_on(monkeypatch):
    """The pool's workers fork with the stand-in: the run that kills its worker is
    tried again on its own, dies again, and is a failed run saying so; every other run
    is there once."""
    from franklin_bt.bench import runs

    monkeypatch.setattr(runs, "run_case", _fake_run)
    cases = [runs.Case("park_visible", variant=1, seed=1, index=i) for i in range(6)]
    batch = runs.run_cases(cases, jobs=2, progress=False)
    assert not batch.interrupted and len(batch.runs) == 6
    assert [r["case"] for r in batch.runs] == [c.label for c in cases]
    died = batch.runs[2]
    assert died["outcome"] == "failed" and "worker process running it died" in died["reason"]
    assert all(r["outcome"] == "parked" for k, r in enumerate(batch.runs) if k != 2)


@pytest.mark.slow
def test_ctrl_c_during_a_bench_writes_the_finished_runs(tmp_path):
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "b.json"
    # As from a terminal: Ctrl-C's default action, even where this runner was started in
    # the background (a shell's background job inherits SIGINT ignored).
    bench = subprocess.Popen(
        [sys.executable, "-m", "franklin_bt.cli", "bench", "park_visible", "--variant", "1",
         "--count", "8", "--jobs", "2", "--out", str(out)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    progress = ""
    deadline = time.monotonic() + 300
    while "1/8" not in progress and time.monotonic() < deadline:
        progress += bench.stderr.read(1)
    bench.send_signal(signal.SIGINT)
    _, err = bench.communicate(timeout=60)
    assert bench.returncode == 130, err
    data = json.loads(out.read_text())
    finished = data["summary"]["incomplete"]["finished"]
    assert 1 <= finished < 8 and len(data["runs"]) == finished
    assert "interrupted after" in err and "Traceback" not in err
