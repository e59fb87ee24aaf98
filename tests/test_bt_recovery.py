"""The Recovery node (Nav2's RecoveryNode): task, on failure its recovery, then the task
again, a bounded number of times."""

from __future__ import annotations

import py_trees
from py_trees.common import Status

from franklin_bt.bt.tree_nodes import RecoveryNode


class Scripted(py_trees.behaviour.Behaviour):
    """Returns its statuses in turn, one per tick, counting its starts."""

    def __init__(self, name, statuses):
        super().__init__(name)
        self.script, self.starts = list(statuses), 0

    def initialise(self):
        self.starts += 1

    def update(self):
        return self.script.pop(0) if self.script else Status.FAILURE


def run(node, ticks=20):
    tree = py_trees.trees.BehaviourTree(node)
    for _ in range(ticks):
        tree.tick()
        if node.status != Status.RUNNING:
            break
    return node.status


def test_the_task_is_tried_again_after_its_recovery():
    task = Scripted("task", [Status.RUNNING, Status.FAILURE, Status.SUCCESS])
    recovery = Scripted("recovery", [Status.RUNNING, Status.SUCCESS])
    assert run(RecoveryNode("r", [task, recovery], retries=1)) == Status.SUCCESS
    assert (task.starts, recovery.starts) == (2, 1)


def test_recoveries_are_bounded():
    task = Scripted("task", [Status.FAILURE] * 10)
    recovery = Scripted("recovery", [Status.SUCCESS] * 10)
    node = RecoveryNode("r", [task, recovery], retries=2)
    assert run(node) == Status.FAILURE
    assert (task.starts, recovery.starts) == (3, 2)
    assert "2 recoveries" in node.feedback_message


def test_a_failed_recovery_fails_the_node():
    task = Scripted("task", [Status.FAILURE, Status.SUCCESS])
    recovery = Scripted("recovery", [Status.FAILURE])
    assert run(RecoveryNode("r", [task, recovery], retries=3)) == Status.FAILURE
    assert task.starts == 1
