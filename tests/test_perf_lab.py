"""`franklin perf lab` and `perf latency` as a user calls them: the figures they promise."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

pytestmark = pytest.mark.slow  # whole missions


def franklin(*args):
    return subprocess.run([sys.executable, "-m", "franklin_bt.cli", *args],
                          capture_output=True, text=True)


def test_perf_lab_json_has_the_timing_figures_of_whole_missions():
    result = franklin("perf", "lab", "--json", "--minutes", "0.1")
    assert result.returncode == 0, result.stderr
    figures = json.loads(result.stdout)
    for key in ("tick_p99_s", "cloud_convert_ms", "watchdog_trips", "frames_processed_twice",
                "slowest_tick_s"):
        assert key in figures
    assert figures["cold"] is False and figures["slowest_tick_s"] >= figures["tick_p99_s"]
    # The runner waited for the warm-up, which compiled every kernel for what it is called
    # with: nothing compiled inside a tick.
    assert figures["kernels_compiled_in_ticks"] == []
    assert figures["ticks"] > 100 and figures["sim_time_s"] >= 6.0
    assert figures["frames_processed"] > 50
    # The library's own per-point conversion, timed in the same process, is the slow one.
    assert figures["robolab_cloud_convert_ms"] > 5 * figures["cloud_convert_ms"]
    assert sum(figures["outcomes"].values()) >= 1


def test_perf_latency_json_reports_the_map_error_with_and_without_compensation():
    result = franklin("perf", "latency", "--json", "--seconds", "7")
    assert result.returncode == 0, result.stderr
    figures = json.loads(result.stdout)
    assert set(figures) == {"compensated", "uncompensated", "uncompensated_paired"}
    assert figures["compensated"]["error_m"] <= 0.03
    assert figures["uncompensated_paired"]["error_m"] > 0.15


@pytest.mark.slow
def test_perf_mission_says_where_the_time_goes(tmp_path):
    quick = tmp_path / "one-launch.yaml"  # one timed start, not the median of five
    quick.write_text("bench:\n  start_launches: 1\n")
    # seed 7's first world parks in 29 s of simulated time
    result = franklin("--config", str(quick), "perf", "mission", "--json", "--count", "1",
                      "--seed", "7")
    assert result.returncode == 0, result.stderr
    figures = json.loads(result.stdout)
    assert figures["missions"] == 1 and figures["outcomes"] == {"parked": 1}
    # A figure to report, not a target to test: how fast a mission runs is the machine's
    # (results/README.md gives the measured one); on a loaded machine it falls below 1.
    assert figures["median_sim_per_wall"] > 0.0
    assert 0.0 < figures["start_to_first_tick_s"] < 30.0
    shares = figures["time_shares"]
    assert {"render", "perception", "map", "planning", "viewed area", "emergency stop",
            "cloud carry", "garage estimate", "odometry filter", "unseen-motion check",
            "the tree itself", "recording", "physics and sensors", "the runner"} == set(shares)
    assert shares["recording"] == 0.0  # not recorded
    assert shares["render"] > 0.05 and shares["perception"] > 0.05
    assert 0.9 < sum(shares.values()) < 1.1  # the components cover the wall time once
