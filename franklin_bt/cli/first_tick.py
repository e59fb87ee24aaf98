"""`python -m franklin_bt.cli.first_tick TREE`: a `franklin run` of TREE on a packaged
world, stopped after its first tick; the last line printed is the wall-clock time
(`time.time()`) at which that tick began. `perf mission` launches it in a fresh
interpreter (`perf.start_to_first_tick`) to time a process's start to its first tick,
as a user's `run` would see it."""

from __future__ import annotations

import sys
import time


def main(tree: str) -> None:
    import py_trees  # the run imports it anyway; here it is wrapped first

    first: list[float] = []
    tick = py_trees.trees.BehaviourTree.tick

    def timed_tick(self, *args, **kwargs):
        if not first:
            first.append(time.time())
        return tick(self, *args, **kwargs)

    py_trees.trees.BehaviourTree.tick = timed_tick
    from franklin_bt.cli import main as franklin

    franklin(["run", tree, "--world", "obstacle_course", "--time-limit", "0.1", "--quiet"])
    print(first[0])


if __name__ == "__main__":
    main(sys.argv[1])
