"""Kernels compile at their first call or in the warm-up, for the types they declare: a run
starts without waiting for either."""

from __future__ import annotations

import subprocess
import sys
import textwrap


def _run(code: str) -> str:
    done = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout.strip()


def test_a_simulated_run_ticks_before_the_warm_up_ends_and_calls_only_declared_kernels():
    """The first tick does not wait for the warm-up (filterpy and numba's kernels, on a
    thread); every kernel the mission then calls was called with the types it declares,
    so that the warm-up had compiled it: none compiled for other types."""
    out = _run("""
        import numpy as np
        import py_trees
        from franklin_bt.core import lazy_jit, warm_up
        at_first_tick = []
        tick = py_trees.trees.BehaviourTree.tick
        def recording_tick(self, *args, **kwargs):
            if not at_first_tick:
                at_first_tick.append(warm_up._done.is_set())
            return tick(self, *args, **kwargs)
        py_trees.trees.BehaviourTree.tick = recording_tick
        from franklin_bt.cli import main
        main(["run", "park_with_obstacles", "--world", "obstacle_course", "--time-limit",
              "12", "--quiet"])
        warm_up.wait()
        declared, compiled = lazy_jit.declared_signatures(), lazy_jit.compiled_signatures()
        extra = {k: compiled.get(k, set()) - v for k, v in declared.items()}
        from franklin_bt.skills.planning import astar_cells
        free, penalty = np.ones((20, 20), dtype=bool), np.zeros((20, 20))
        same = np.array_equal(astar_cells(free, penalty, 0, 0, 19, 19, 1),
                              astar_cells.py_func(free, penalty, 0, 0, 19, 19, 1))
        print(at_first_tick[0], sorted(k for k, v in extra.items() if v), same,
              warm_up.report()["signatures"] == sum(map(len, declared.values())))
    """).splitlines()
    assert out[-1] == "False [] True True"


def test_the_lab_robots_first_tick_waits_for_the_warm_up_and_the_simulators_does_not(
        monkeypatch, config):
    from franklin_bt.bt.runner import MissionRunner
    from franklin_bt.bt.tree_file import load_tree
    from franklin_bt.bt.tree_paths import resolve_tree
    from franklin_bt.core import warm_up
    from franklin_bt.testing import simulated_robot

    order: list[str] = []
    monkeypatch.setattr(warm_up, "wait", lambda timeout=None: order.append("wait") or True)
    world = "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [1.6, 0.1, 175]}\n"
    for first in (True, False):
        tree = load_tree(resolve_tree("park_visible"), config)
        MissionRunner(tree, simulated_robot(world, config), config, time_limit=0.2, out=None,
                      before_tick=lambda now: order.append("tick"),
                      warm_up_first=first).run()
        order.append("end")
    lab, sim = order[:order.index("end")], order[order.index("end") + 1:]
    assert lab[0] == "wait" and lab.count("wait") == 1 and "tick" in lab
    assert "wait" not in sim and "tick" in sim


def test_a_kernel_calling_another_of_its_module_finds_it_compiled(tmp_path):
    (tmp_path / "two_kernels.py").write_text(textwrap.dedent("""
        from franklin_bt.core.lazy_jit import compiled

        @compiled(cache=False)
        def square(x):
            return x * x

        @compiled(cache=False)
        def sum_of_squares(n):
            total = 0
            for k in range(n):
                total += square(k)
            return total
    """))
    out = _run(f"""
        import sys
        sys.path.insert(0, {str(tmp_path)!r})
        import two_kernels
        print(two_kernels.sum_of_squares(4), two_kernels.square(3),
              type(vars(two_kernels)["square"]).__name__)
    """)
    assert out.split() == ["14", "9", "CPUDispatcher"]
