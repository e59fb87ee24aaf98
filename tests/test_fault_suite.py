"""The benchmark's fault suite: one fault of a kind added to a generated world."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.bench.fault_suite import with_fault
from franklin_bt.cli.bench import markdown_table
from franklin_bt.core.errors import InputError
from franklin_bt.robot.sim.faults import KINDS
from franklin_bt.robot.sim.generator import WorldGenerator
from franklin_bt.robot.sim.solvability import is_solvable
from franklin_bt.skills.goals import staging_point


@pytest.mark.parametrize("kind", KINDS)
def test_each_kind_is_added_once_and_timed_ones_fall_in_the_window(kind, config):
    world = WorldGenerator(3, 11, config).generate(0)
    faulty = with_fault(world, kind, np.random.default_rng([11, 0, KINDS.index(kind)]), config)
    assert [f.kind for f in faulty.faults] == [kind]
    fault = faulty.faults[0]
    if fault.at is not None:
        lo, hi = config.bench.fault_window
        assert lo <= fault.at <= hi


def test_an_appearing_obstacle_stands_in_the_way_and_keeps_the_world_solvable(config):
    from dataclasses import replace

    from franklin_bt.robot.sim.world import Obstacle

    placed = 0
    for index in range(4):
        world = WorldGenerator(3, 11, config).generate(index)
        fault = with_fault(world, "obstacle", np.random.default_rng(index), config).faults[0]
        if fault.near is None:
            continue  # no place on the way kept it solvable: a timed fault instead
        placed += 1
        x, y = fault.settings["position"]
        sx, sy = staging_point(world.garage_pose, world.garage, config)
        rx, ry = world.robot_pose.x, world.robot_pose.y
        # Near the straight line from the start to the staging point, between them.
        length = math.hypot(sx - rx, sy - ry)
        along = ((x - rx) * (sx - rx) + (y - ry) * (sy - ry)) / length
        across = abs((x - rx) * (sy - ry) - (y - ry) * (sx - rx)) / length
        assert 0.3 * length < along < 0.7 * length and across <= 0.1 + 1e-9
        with_it = replace(world, obstacles=(*world.obstacles, Obstacle(
            x, y, fault.settings["colour"], 0.0265, 0.35)))
        assert is_solvable(with_it, config)
        assert fault.settings["in_view"] is True  # in the robot's way, not its blind spot
    assert placed >= 3


def test_bench_refuses_an_unknown_fault_kind():
    from franklin_bt.cli.bench import _fault_kinds

    with pytest.raises(InputError, match="--fault"):
        _fault_kinds("earthquake")
    assert _fault_kinds("all") == list(KINDS) and _fault_kinds(None) == [None]


def test_a_fault_suite_gives_one_table_column_per_kind():
    part = {"count": 30, "success_rate": 0.9, "forbidden_contact_runs": 0, "contacts": 0,
            "median_sim_time_s": 40.0, "well_placed_rate": 1.0, "p90_abs_lateral_m": 0.02,
            "p90_abs_yaw_deg": 2.0, "wall_time_s": 0.0}
    suite = {"summary": {**part, "title": "fault suite",
                         "by_fault": {"push": part, "lighting": part}}}
    head = markdown_table([suite]).splitlines()[0]
    assert head == "| | push | lighting |"


def test_a_fault_suite_table_says_in_how_many_runs_the_fault_fired():
    base = {"count": 30, "success_rate": 1.0, "forbidden_contact_runs": 0, "contacts": 0,
            "median_sim_time_s": 40.0, "well_placed_rate": 1.0, "p90_abs_lateral_m": 0.02,
            "p90_abs_yaw_deg": 2.0, "wall_time_s": 0.0}
    fired = {"push": {**base, "faults_fired": 30}, "obstacle": {**base, "faults_fired": 23}}
    suite = {"summary": {**base, "faults_fired": 53, "title": "fault suite", "by_fault": fired}}
    assert "| runs in which the fault fired | 30 | 23 |" in markdown_table([suite])
    plain = {"summary": {**base, "title": "variant 3"}}
    assert "fired" not in markdown_table([plain])
