"""The three variants' trees park in the simulator on generated worlds of their variant.

A handful per variant here; `franklin bench` runs the hundreds."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.missions.mission import run_simulated
from franklin_bt.robot.sim.generator import WorldGenerator

pytestmark = pytest.mark.slow  # whole missions

TREES = {1: "trees/park_visible.yaml", 2: "trees/find_and_park.yaml",
         3: "trees/park_with_obstacles.yaml"}
CASES = [(v, i) for v in (1, 2, 3) for i in range(2)]


@pytest.mark.parametrize(("variant", "index"), CASES)
def test_tree_parks_on_a_generated_world(config, variant, index):
    world = WorldGenerator(variant, seed=2026, config=config).generate(index)
    result = run_simulated(TREES[variant], f"<variant {variant} #{index}>", config, world=world)
    d = result.data
    assert d["outcome"] == "parked", d["reason"]
    assert d["parked"] and not any(c["object"] in ("obstacle", "side_wall", "pillar")
                                   for c in d["contacts"])
    assert result.sim.sounds and result.sim.sounds[-1][1] == 6  # beeped at the end
    # No fault: no picture taken for frozen. The simulator's grain repeats a picture of a
    # robot at rest once in 3,840 frames (8 grains from any of 480 rows), and the tree
    # skips such a repeat; a run may meet one.
    frames = d["frames"]
    assert frames["frozen"] == 0 and frames["repeated"] <= 1 and frames["fresh"] > 100
    assert result.sim.commands[-1][1:] == (0.0, 0.0)
    lateral, _, yaw = d["garage_offset"]
    assert abs(lateral) < 0.05 and abs(yaw) < 8


def test_same_world_and_seed_same_mission(config):
    world = WorldGenerator(3, seed=2026, config=config).generate(0)
    a = run_simulated(TREES[3], "<w>", config, world=world, time_limit=15).data
    b = run_simulated(TREES[3], "<w>", config, world=world, time_limit=15).data
    for key in ("final_pose", "garage_offset", "ticks", "distance_m", "reason"):
        assert a[key] == b[key]


@pytest.mark.parametrize(("kind", "seed", "index"), [
    ("odometry_slip", 11, 2), ("push", 11, 2), ("push", 12, 3), ("odometry_slip", 11, 17),
    ("push", 11, 4), ("bumper_glitch", 11, 23), ("camera_freeze", 11, 5)])
def test_a_fault_while_driving_in_still_parks_without_contact(config, kind, seed, index):
    """Fault-suite worlds where the wheels slip, the robot is pushed, its bumper glitches
    or its camera freezes while it drives: the map, the garage estimate and the inner walls
    must put it right, and nothing may be touched on the way."""
    import numpy as np

    from franklin_bt.bench.fault_suite import with_fault
    from franklin_bt.robot.sim.faults import KINDS

    world = WorldGenerator(3, seed=seed, config=config).generate(index)
    world = with_fault(world, kind, np.random.default_rng([seed, index, KINDS.index(kind)]),
                       config)
    d = run_simulated(TREES[3], f"<{kind} #{index}>", config, world=world).data
    assert d["outcome"] == "parked", (d["reason"], d["garage_offset"])
    assert not d["contacts"]
    assert [f["fault"].split()[0] for f in d["faults"]] == [kind]
    # a frozen camera is told from a live one: its frames are judged frozen, no others are
    assert (d["frames"]["frozen"] > 0) == (kind == "camera_freeze")
    lateral, depth, yaw = d["garage_offset"]
    assert abs(lateral) < 0.03 and abs(depth) < 0.03 and abs(yaw) < 5


@pytest.mark.parametrize("index", range(2))
def test_in_a_tight_room_the_walls_are_seen_and_never_touched(config, index):
    """The room's walls 0.25-0.6 m beyond the arena: the depth layer maps them, and the
    robot parks touching nothing, walls included."""
    world = WorldGenerator(3, seed=2026, config=config, tight_room=True).generate(index)
    result = run_simulated(TREES[3], f"<tight #{index}>", config, world=world)
    d = result.data
    assert d["contacts"] == []
    assert d["outcome"] == "parked", d["reason"]
    cells = result.outcome.board["map"].layer.occupied_points()
    assert len(cells) > 50
    # In the world, through the start pose (where odometry began): the cells are on a
    # wall, a cylinder or the garage, to within the odometry's drift and depth noise.
    start, room = world.robot_pose, world.room
    footprint = world.garage.footprint(world.garage_pose)
    gaps = []
    for x, y in start.transform_points(cells):
        walls = min(abs(x - (room.centre_x + sx * room.size_x / 2)) for sx in (-1, 1))
        walls = min(walls, *(abs(y - (room.centre_y + sy * room.size_y / 2)) for sy in (-1, 1)))
        cylinders = min((math.hypot(x - o.x, y - o.y) - o.radius for o in world.obstacles),
                        default=math.inf)
        gaps.append(min(walls, cylinders, footprint.distance(x, y)))
    median, high = np.percentile(gaps, [50, 95])
    assert median < 0.03 and high < 0.08
    assert result.sim.commands[-1][1:] == (0.0, 0.0)
