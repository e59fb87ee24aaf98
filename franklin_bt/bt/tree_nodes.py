"""py_trees' composites and decorators as tree-file nodes.

Timeout is reimplemented on the injected clock (py_trees' own reads time.monotonic(), so
it would not follow simulated time); EternalGuard takes one of our conditions.
"""

from __future__ import annotations

import py_trees
from py_trees.common import OneShotPolicy, ParallelPolicy, Status

from franklin_bt.bt.blackboard import declare
from franklin_bt.bt.node_spec import NodeSpec, Param


class ClockTimeout(py_trees.decorators.Decorator):
    """FAILURE if the child is still running `duration` seconds of mission time after it
    started; the child is halted."""

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour, duration: float) -> None:
        super().__init__(name=name, child=child)
        self.duration = duration
        self.clock = None
        self.deadline = 0.0
        self.bb = self.attach_blackboard_client(name=name)
        declare(self.bb, "Timeout", (), ("failure_reason",))

    def setup(self, **kwargs) -> None:
        self.clock = kwargs["clock"]

    def initialise(self) -> None:
        self.deadline = self.clock.now() + self.duration

    def update(self) -> Status:
        if self.decorated.status == Status.RUNNING and self.clock.now() > self.deadline:
            self.feedback_message = f"timed out after {self.duration:g} s"
            self.bb.failure_reason = f"{self.name}: {self.feedback_message}"
            self.decorated.stop(Status.INVALID)
            return Status.FAILURE
        return self.decorated.status


class RecoveryNode(py_trees.composites.Composite):
    """Nav2's recovery node: the first child is the task, the second its recovery. When
    the task fails, the recovery runs, then the task again from the start, at most
    `retries` times; a failed recovery, or a task failing once more, fails the node."""

    def __init__(self, name: str, children: list, retries: int) -> None:
        if len(children) != 2:
            raise ValueError("a Recovery node has two children: the task and its recovery")
        super().__init__(name=name, children=children)
        self.retries = retries
        self.attempts = 0
        self.recovering = False

    def tick(self):
        if self.status != Status.RUNNING:
            self.attempts, self.recovering = 0, False
        task, recovery = self.children
        if not self.recovering:
            self.current_child = task
            yield from task.tick()
            if task.status != Status.FAILURE:
                yield from self._finish(task.status)
                return
            if self.attempts >= self.retries:
                self.feedback_message = f"failed after {self.attempts} recoveries"
                yield from self._finish(Status.FAILURE)
                return
            self.attempts += 1
            self.recovering = True
        self.current_child = recovery
        yield from recovery.tick()
        if recovery.status == Status.SUCCESS:
            self.recovering = False  # the task restarts on the next tick
            yield from self._finish(Status.RUNNING)
        else:
            yield from self._finish(recovery.status)

    def _finish(self, status: Status):
        if status != Status.RUNNING:
            self.stop(status)
        self.status = status
        yield self


def _sequence(name, children, memory=True):
    return py_trees.composites.Sequence(name=name, memory=memory, children=children)


def _selector(name, children, memory=False):
    return py_trees.composites.Selector(name=name, memory=memory, children=children)


_PARALLEL_POLICIES = {
    "success_on_all": lambda sync: ParallelPolicy.SuccessOnAll(synchronise=sync),
    "success_on_one": lambda sync: ParallelPolicy.SuccessOnOne(),
}


def _parallel(name, children, policy="success_on_all", synchronise=True):
    return py_trees.composites.Parallel(name=name, children=children,
                                        policy=_PARALLEL_POLICIES[policy](synchronise))


def _one_shot(name, child, policy="on_successful_completion"):
    return py_trees.decorators.OneShot(name=name, child=child, policy={
        "on_successful_completion": OneShotPolicy.ON_SUCCESSFUL_COMPLETION,
        "on_completion": OneShotPolicy.ON_COMPLETION}[policy])


def _eternal_guard(name, child, condition):
    return py_trees.decorators.EternalGuard(name=name, child=child, condition=condition.check)


def _memory(default: bool) -> Param:
    return Param("memory", bool, "", "resume at the running child (true) or re-check every "
                 "child from the first on each tick (false)", default=default)


COMPOSITES = [
    NodeSpec("Sequence", "composite", _sequence, (_memory(True),),
             "Children in order until one fails"),
    NodeSpec("Selector", "composite", _selector, (_memory(False),),
             "Children in order until one succeeds (a fallback)"),
    NodeSpec("Parallel", "composite", _parallel, (
        Param("policy", str, "name", "when the parallel succeeds", default="success_on_all",
              choices=tuple(_PARALLEL_POLICIES)),
        Param("synchronise", bool, "", "with success_on_all: children that succeeded are "
              "not ticked again", default=True)), "All children every tick"),
    NodeSpec("Recovery", "composite", RecoveryNode, (
        Param("retries", int, "count", "recoveries before failing", required=True, minimum=0,
              maximum=20),), "The task; on failure its recovery, then the task again"),
]

DECORATORS = [
    NodeSpec("Retry", "decorator",
             lambda name, child, num_failures: py_trees.decorators.Retry(
                 name=name, child=child, num_failures=num_failures),
             (Param("num_failures", int, "count", "failures allowed before failing",
                    required=True, minimum=1, maximum=100),), "Run the child again on failure"),
    NodeSpec("Timeout", "decorator",
             lambda name, child, duration: ClockTimeout(name, child, duration),
             (Param("duration", float, "s", "mission time the child may run", required=True,
                    minimum=0.0, maximum=3600.0),), "Fail if the child runs too long"),
    NodeSpec("Repeat", "decorator",
             lambda name, child, num_success: py_trees.decorators.Repeat(
                 name=name, child=child, num_success=num_success),
             (Param("num_success", int, "count", "successes needed (-1: forever)",
                    required=True, minimum=-1, maximum=1000),), "Run the child again on success"),
    NodeSpec("OneShot", "decorator", _one_shot,
             (Param("policy", str, "name", "when the result is latched",
                    default="on_successful_completion",
                    choices=("on_successful_completion", "on_completion")),),
             "Run the child to completion once, then keep returning its result"),
    NodeSpec("EternalGuard", "decorator", _eternal_guard,
             (Param("condition", dict, "node", "a condition node, checked every tick",
                    required=True),), "Halt the child as soon as the condition fails"),
]
for _name, _cls, _doc in (
        ("Inverter", py_trees.decorators.Inverter, "Swap SUCCESS and FAILURE"),
        ("FailureIsSuccess", py_trees.decorators.FailureIsSuccess, "FAILURE becomes SUCCESS"),
        ("SuccessIsFailure", py_trees.decorators.SuccessIsFailure, "SUCCESS becomes FAILURE"),
        ("FailureIsRunning", py_trees.decorators.FailureIsRunning, "FAILURE becomes RUNNING"),
        ("RunningIsFailure", py_trees.decorators.RunningIsFailure, "RUNNING becomes FAILURE"),
        ("RunningIsSuccess", py_trees.decorators.RunningIsSuccess, "RUNNING becomes SUCCESS"),
        ("SuccessIsRunning", py_trees.decorators.SuccessIsRunning, "SUCCESS becomes RUNNING")):
    DECORATORS.append(NodeSpec(_name, "decorator",
                               lambda name, child, _c=_cls: _c(name=name, child=child), (), _doc))

SPECS = (*COMPOSITES, *DECORATORS)
