"""Short scenes on the real simulated TurtleBot: a world written inline, the sensing leaves,
and a node or tree ticked by the mission runner for a few simulated seconds."""

from __future__ import annotations

import textwrap
from dataclasses import dataclass

import py_trees

from franklin_bt.behaviours.sensing import Localise, Perceive
from franklin_bt.bt import blackboard
from franklin_bt.bt.runner import MissionRunner, RunOutcome
from franklin_bt.bt.tree_file import Tree
from franklin_bt.core.config import Config
from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
from franklin_bt.robot.sim.world import World, parse_world_text

# s: a robot standing still has its first colour frame and cloud by then (the first cloud
# is captured at 1/15 s and arrives up to 0.12 s later)
FIRST_FRAMES = 0.2

# A world's `sensors:` and `odometry:` for a clean camera and exact wheels.
NOISELESS = """
sensors: {depth_model: ideal, depth_noise: 0.0, depth_dropout: 0.0, registration_shift: [0, 0],
          colour_jitter: 4}
odometry: {scale_error: 0.0, yaw_drift: 0.0}
"""


def world_from(text: str, source: str = "test.yaml", config: Config | None = None) -> World:
    """A world from YAML text written inline (indented as in a test: dedented first)."""
    return parse_world_text(textwrap.dedent(text), source, config)


def simulated_robot(text: str, config: Config, seed: int | None = None
                    ) -> SimulatedTurtlebot:
    """The simulated TurtleBot in a world written inline."""
    return SimulatedTurtlebot(world_from(text, config=config), config, seed=seed)


def sensing_tree(config: Config, sim):
    """Localise and Perceive alone on `sim`, set up; with a client reading what they
    write (pose, garage, map, detections, garage_heading)."""
    blackboard.reset()
    root = py_trees.composites.Sequence("Sense", memory=False,
                                        children=[Localise("Localise"), Perceive("Perceive")])
    tree = py_trees.trees.BehaviourTree(root)
    tree.setup(robot=sim, clock=sim.clock, config=config)
    reader = py_trees.blackboard.Client(name="reader")
    for key in ("pose", "garage", "map", "detections", "garage_heading"):
        reader.register_key(key=key, access=py_trees.common.Access.READ)
    return tree, root, reader


@dataclass
class SceneResult:
    outcome: RunOutcome  # the runner's: status, reason, ticks, every key's value at the end
    robot: SimulatedTurtlebot  # where it really is (`robot.pose`), what it touched

    @property
    def status(self) -> str:
        return self.outcome.status


def run_scene(behaviour: py_trees.behaviour.Behaviour, world: str, config: Config, *,
              seconds: float = 5.0, seed: int | None = 0, sense: bool = True,
              button: bool = True) -> SceneResult:
    """Ticks `behaviour` on the simulated TurtleBot in `world` (YAML text) as a mission
    would, for at most `seconds` of simulated time: after Localise and Perceive on every
    tick (`sense`), with the start button pressed at once (`button`), the velocity it
    asks for sent after each tick, the robot stopped at the end."""
    sim = simulated_robot(world, config, seed)
    root = behaviour
    if sense:
        root = py_trees.composites.Sequence("Scene", memory=False, children=[
            Localise("Localise"), Perceive("Perceive"), behaviour])
    pressed: list[float] = []

    def press(now: float) -> None:
        if button and not pressed:
            pressed.append(now)
            sim.press_button(0)

    runner = MissionRunner(Tree(root, "scene", ""), sim, config, time_limit=seconds,
                           out=None, before_tick=press)
    outcome = runner.run()
    return SceneResult(outcome, sim)
