"""Kernels compile at their first call: a run starts without importing numba."""

from __future__ import annotations

import subprocess
import sys
import textwrap


def _run(code: str) -> str:
    done = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout.strip()


def test_a_run_ticks_first_without_numba_and_its_first_kernel_call_loads_it():
    out = _run("""
        import sys
        import numpy as np
        import py_trees
        at_first_tick = []
        tick = py_trees.trees.BehaviourTree.tick
        def recording_tick(self, *args, **kwargs):
            at_first_tick.append("numba" in sys.modules)
            return tick(self, *args, **kwargs)
        py_trees.trees.BehaviourTree.tick = recording_tick
        from franklin_bt.cli import main
        main(["run", "park_with_obstacles", "--world", "obstacle_course", "--time-limit", "1",
              "--quiet"])
        from franklin_bt.skills.planning import astar_cells
        free, penalty = np.ones((20, 20), dtype=bool), np.zeros((20, 20))
        same = np.array_equal(astar_cells(free, penalty, 0, 0, 19, 19, 1),
                              astar_cells.py_func(free, penalty, 0, 0, 19, 19, 1))
        print(at_first_tick[0], "numba" in sys.modules, same)
    """).splitlines()
    assert out[-1].split() == ["False", "True", "True"]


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
