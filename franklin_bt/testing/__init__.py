"""franklin_bt's testing kit, for franklin's own tests and for a plugin's.

    from franklin_bt.testing import Harness, node, seen

    def test_spins_once(config):                     # `config`: this kit's pytest fixture
        h = Harness(node("SpinInPlace", {"turns": 1}, config), config)
        assert h.run() == Status.SUCCESS

- `node(name, params, config)`: a registered node built with a tree file's parameter
  checks and defaults.
- `Harness(node, config, pose=..., view=..., gate=...)`: ticks it on a scripted robot
  (`ScriptedRobot`) and clock (`ScriptedClock`); the pose follows what it commands, the
  camera shows what `view(pose)` returns. `check(name, config, **board)`: one tick of a
  condition.
- `seen`, `blob`, `pillars_in_view`, `with_map`: detections and a map to script with.
- `run_scene(node, world_yaml, config, seconds=...)`: the node on the real simulated
  TurtleBot for a few seconds, after the sensing leaves; `world_from`, `simulated_robot`,
  `sensing_tree`, `NOISELESS`, `FIRST_FRAMES` for scenes of one's own.
- The pytest plugin (`franklin_bt.testing.pytest_plugin`, registered as pytest11) gives
  the fixtures `config`, `make_sim` and `harness` to any test run where franklin_bt is
  installed.

The guide: docs/writing-behaviours.md.
"""

from franklin_bt.testing.detections import blob, pillars_in_view, seen, with_map
from franklin_bt.testing.doubles import ScriptedClock, ScriptedRobot
from franklin_bt.testing.harness import ORIGIN, Harness, check, node
from franklin_bt.testing.scene import (
    FIRST_FRAMES,
    NOISELESS,
    SceneResult,
    run_scene,
    sensing_tree,
    simulated_robot,
    world_from,
)

__all__ = ["FIRST_FRAMES", "NOISELESS", "ORIGIN", "Harness", "SceneResult", "ScriptedClock",
           "ScriptedRobot", "blob", "check", "node", "pillars_in_view", "run_scene", "seen",
           "sensing_tree", "simulated_robot", "with_map", "world_from"]
