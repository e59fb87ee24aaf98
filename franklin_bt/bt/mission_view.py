"""What a running mission shows its user, tick by tick.

On a terminal: one status line redrawn in place (time, phase, active leaf, speed,
distance to the goal), and with `--show-tree` the tree above it, statuses coloured,
messages only from nodes that are running or just ended (rich's Live display). A tree
taller than the terminal is folded (`folded_rows`) so that the running leaf and the
status line always show. Anywhere
else (a pipe, a file, a CI log): a plain line whenever the phase or the active leaf
changes, at most `LINE` characters, and with `--show-tree` the tree once, as it ended.

The phase is the outermost included subtree the active leaf lies in ("Reach the
entrance"); in a tree without includes, the active leaf's parent.
"""

from __future__ import annotations

import math
import time
from typing import IO, Any

import py_trees
from py_trees.common import Status

from franklin_bt.bt.tree_render import tree_rows

LINE = 100  # characters: a plain line fits a terminal, a CI log, a diff
_STYLES = {Status.SUCCESS: "green", Status.FAILURE: "bold red", Status.RUNNING: "yellow",
           Status.INVALID: "dim"}
_MARKS = {Status.SUCCESS: "ok", Status.FAILURE: "FAILED", Status.RUNNING: "..."}


def phase_and_leaf(root: py_trees.behaviour.Behaviour) -> tuple[str, str, str]:
    """(phase, active leaf, its message) from the tip of the last tick."""
    tip = root.tip()
    if tip is None:
        return "", "", ""
    phase, node = "", tip
    while node is not None:
        if getattr(node, "included_from", None):
            phase = node.name
        node = node.parent
    if not phase and tip.parent is not None:
        phase = tip.parent.name
    return phase, tip.name, tip.feedback_message or ""


def _where(phase: str, leaf: str) -> str:
    return f"{phase} > {leaf}" if phase and phase != leaf else leaf


def status_line(now: float, root, board: dict[str, Any]) -> str:
    phase, leaf, message = phase_and_leaf(root)
    parts = [f"{now:6.1f} s", _where(phase, leaf)]
    linear, angular = board.get("cmd_sent") or (0.0, 0.0)
    parts.append(f"{linear:+.2f} m/s {math.degrees(angular):+4.0f} deg/s")
    goal, pose = board.get("goal"), board.get("pose")
    if goal is not None and pose is not None:
        parts.append(f"goal {math.hypot(goal[0] - pose.x, goal[1] - pose.y):.2f} m")
    if message:
        parts.append(message)
    return " | ".join(parts)


def folded_rows(root: py_trees.behaviour.Behaviour, height: int
                ) -> list[tuple[int, str, py_trees.behaviour.Behaviour]]:
    """At most `height` of `tree_rows`' (depth, line, node), the running leaf always among
    them. The whole tree where it fits; else the active branch (root to the running leaf)
    with its nodes' other children folded into one line each, "(+N)" counting what each
    hides; where even that is too tall, the folded siblings nearest the running leaf are
    kept first, and the active branch's deepest nodes last of all."""
    rows = list(tree_rows(root, files=False))
    if len(rows) <= height:
        return rows
    branch = active_branch(root) or [root]
    on_branch = {id(node) for node in branch}
    keep = {id(node) for node in branch[-height:]}
    # Siblings of the branch's nodes, nearest the running leaf first.
    for node in reversed(branch[:-1]):
        for child in node.children:
            if len(keep) >= height:
                break
            keep.add(id(child))
    out = []
    for depth, line, node in rows:
        if id(node) not in keep:
            continue
        hidden = 0 if id(node) in on_branch else sum(1 for _ in node.iterate()) - 1
        out.append((depth, f"{line}  (+{hidden})" if hidden else line, node))
    return out


def active_branch(root: py_trees.behaviour.Behaviour) -> list[py_trees.behaviour.Behaviour]:
    """The nodes from the root to the last tick's running leaf, root first; empty before
    the first tick."""
    branch = []
    node = root.tip()
    while node is not None:
        branch.append(node)
        node = node.parent
    return branch[::-1]


def _short(text: str) -> str:
    return text if len(text) <= LINE else text[:LINE - 3] + "..."


class PlainView:
    """Lines for a pipe or a file."""

    def __init__(self, out: IO[str], show_tree: bool) -> None:
        self.out = out
        self.show_tree = show_tree
        self._last: tuple[str, str] | None = None

    def say(self, now: float, text: str) -> None:
        print(_short(f"[{now:7.2f} s] {text}"), file=self.out, flush=True)

    def tick(self, now: float, root, board: dict[str, Any]) -> None:
        phase, leaf, message = phase_and_leaf(root)
        if (phase, leaf) != self._last and leaf:
            self._last = (phase, leaf)
            self.say(now, _where(phase, leaf) + (f" - {message}" if message else ""))

    def finish(self, root) -> None:
        if self.show_tree:
            for depth, line, node in tree_rows(root):
                mark = _MARKS.get(node.status, "")
                print(_short(f"{'  ' * depth}{line}{'  [' + mark + ']' if mark else ''}"),
                      file=self.out)

    def close(self) -> None:
        pass


class LiveView:
    """rich's Live display on a terminal, redrawn at most `refresh` times a second."""

    def __init__(self, out: IO[str], show_tree: bool, refresh: float = 8.0) -> None:
        from rich.console import Console
        from rich.live import Live

        self.console = Console(file=out)
        self.show_tree = show_tree
        self.period = 1.0 / refresh
        self._drawn = -math.inf
        self._latest: tuple[float, Any, dict[str, Any]] | None = None
        self._live = Live(console=self.console, refresh_per_second=refresh, transient=False)
        self._live.start()

    def say(self, now: float, text: str) -> None:
        self._live.console.print(f"[{now:7.2f} s] {text}", highlight=False)

    def tick(self, now: float, root, board: dict[str, Any]) -> None:
        self._latest = (now, root, board)
        wall = time.perf_counter()
        if wall - self._drawn < self.period:
            return
        self._drawn = wall
        self._live.update(self._picture(now, root, board))

    def _picture(self, now: float, root, board):
        from rich.console import Group
        from rich.text import Text

        # One terminal row each, cut at its width: a wrapped row would push the status
        # line off the screen.
        line = Text(status_line(now, root, board), style="bold", no_wrap=True,
                    overflow="ellipsis")
        if not self.show_tree:
            return line
        rows = []
        room = max(1, self.console.size.height - 2)  # below it: a blank line, the status line
        for depth, label, node in folded_rows(root, room):
            text = Text("  " * depth + label, style=_STYLES.get(node.status, ""),
                        no_wrap=True, overflow="ellipsis")
            if node.status in (Status.RUNNING, Status.FAILURE) and node.feedback_message:
                text.append(f"  {node.feedback_message}", style="italic")
            rows.append(text)
        return Group(*rows, Text(""), line)

    def finish(self, root) -> None:
        """The last tick as it ended, whether or not it was due for a redraw."""
        if self._latest is not None:
            self._live.update(self._picture(*self._latest))

    def close(self) -> None:
        self._live.stop()


def make_view(out: IO[str] | None, show_tree: bool):
    """A live view on a terminal, plain lines elsewhere, none without an output."""
    if out is None:
        return None
    if out.isatty():
        return LiveView(out, show_tree)
    return PlainView(out, show_tree)
