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
                          "forbidden_contact_runs": 0, "median_sim_time_s": 21.5,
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
    assert "| 60 s (40 % of the CPU taken by the host) |" in markdown_table([result])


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
