"""An obstacle may stand 0.5 m in front of the entrance (task.md): the mission parks
there, and where no way in exists at all it stops and says so, touching nothing."""

from __future__ import annotations

import math
from importlib import resources

import pytest

from franklin_bt.missions.mission import run_simulated
from franklin_bt.robot.sim.solvability import is_solvable
from franklin_bt.robot.sim.world import load_world
from franklin_bt.testing import world_from

pytestmark = pytest.mark.slow  # whole missions

TREE = "trees/park_with_obstacles.yaml"
FORBIDDEN = ("obstacle", "side_wall", "pillar")


def blocked_world(name: str, config):
    return load_world(str(resources.files("franklin_bt.worlds") / "blocked" / f"{name}.yaml"),
                      config)


def test_the_blocked_suite_has_twenty_solvable_worlds_at_the_limit(config):
    names = [p.name for p in (resources.files("franklin_bt.worlds") / "blocked").iterdir()
             if p.name.endswith(".yaml")]
    assert len(names) >= 20
    for name in names:
        world = blocked_world(name[:-5], config)
        assert is_solvable(world, config), name
        front = world.garage.outer_depth / 2
        gaps = []
        for ob in world.obstacles:
            x, y = world.garage_pose.inverse_transform(ob.x, ob.y)
            gaps.append((x - front - ob.radius, abs(y)))
        assert 1 <= len(gaps) <= 3
        assert all(0.5 - 1e-3 <= out <= 0.7 + 1e-3 and side < 0.4 for out, side in gaps), name


@pytest.mark.parametrize("name", ["axis-50-beside", "flanking-front", "row-of-three-behind"])
def test_parks_with_an_obstacle_at_the_limit_in_front_of_the_entrance(config, name):
    d = run_simulated(TREE, name, config, world=blocked_world(name, config)).data
    assert d["outcome"] == "parked", d["reason"]
    assert not any(c["object"] in FORBIDDEN for c in d["contacts"])
    lateral, _, yaw = d["garage_offset"]
    assert abs(lateral) < 0.03 and abs(yaw) < 5


def test_a_garage_walled_in_fails_stopped_with_its_reason_and_no_contact(config):
    """Eighteen cylinders 1.05 m round the garage centre, 0.36 m apart: 0.31 m between
    two, less than the robot's 0.354 m. No robot can get in; this one must say so."""
    ring = "\n".join(f"  - {{position: [{2.5 + 1.05 * math.cos(2 * math.pi * k / 18):.4f}, "
                     f"{1.05 * math.sin(2 * math.pi * k / 18):.4f}], "
                     f"colour: {('red', 'green', 'blue')[k % 3]}}}" for k in range(18))
    world = world_from("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [2.5, 0, 180]}\n"
                       f"obstacles:\n{ring}\nroom: {{size: [6.0, 4.0], centre: [1.6, 0]}}\n"
                       "seed: 5\n")
    assert not is_solvable(world, config)
    result = run_simulated(TREE, "<walled in>", config, world=world)
    d = result.data
    assert d["outcome"] != "parked"
    assert d["reason"] == "no way into the garage"
    assert not d["contacts"]
    assert result.sim.commands[-1][1:] == (0.0, 0.0)
