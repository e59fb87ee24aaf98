"""A JSON-lines record of every tick: node statuses that changed and blackboard writes,
enough to replay the decision history later."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import IO, Any

import numpy as np
import py_trees

from franklin_bt.bt import blackboard
from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.skills.mapping import WorldMap
from franklin_bt.skills.perception import Detections


def jsonable(value: Any) -> Any:
    """A compact, plain-JSON view of a blackboard value."""
    if isinstance(value, Pose2D):
        return [round(value.x, 4), round(value.y, 4), round(math.degrees(value.yaw), 2)]
    if isinstance(value, GarageEstimate):
        return {"pose": jsonable(value.pose), "sigma_m": round(value.sigma_xy, 4),
                "source": value.source, "views": value.views, "gate_views": value.gate_views}
    if isinstance(value, Detections):
        return value.to_json()
    if isinstance(value, WorldMap):
        return {"obstacles": [[lm.colour, round(lm.x, 3), round(lm.y, 3)] for lm in
                              value.obstacles], "version": value.version}
    if isinstance(value, np.ndarray):
        return {"points": len(value), "end": np.round(value[-1], 3).tolist()} if value.ndim == 2 \
            and len(value) else value.round(4).tolist()
    if isinstance(value, float):
        return round(value, 4)
    if isinstance(value, tuple | list):
        return [jsonable(v) for v in value]
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if value is None or isinstance(value, bool | int | str):
        return value
    return repr(value)


def node_paths(root: py_trees.behaviour.Behaviour) -> dict[Any, str]:
    """A unique, readable path for every node: `Franklin/Mission/GoToGoal`."""
    out: dict[Any, str] = {}

    def walk(node, prefix: str) -> None:
        path = f"{prefix}/{node.name}" if prefix else node.name
        while path in out.values():
            path += "'"
        out[node.id] = path
        for child in node.children:
            walk(child, path)

    walk(root, "")
    return out


class TickLog:
    def __init__(self, paths: tuple[Path, ...], root: py_trees.behaviour.Behaviour,
                 sinks: tuple[IO[str], ...] = ()) -> None:
        """`sinks`: open line writers besides the files (a bag's ticks topic)."""
        self.files: list[IO[str]] = [path.open("w", encoding="utf-8") for path in paths]
        self.files.extend(sinks)
        if self.files:  # blackboard writes are recorded only when logged
            py_trees.blackboard.Blackboard.enable_activity_stream(maximum_size=100000)
        self.paths = node_paths(root)
        self.root = root
        self.last: dict[Any, str] = {}
        self.versions: dict[str, int] = {}  # of the values changed in place, as last logged

    def record(self, tick: int, time: float, command: tuple[float, float]) -> None:
        if not self.files:
            return
        statuses = {}
        for node in self.root.iterate():
            status = node.status.value
            if self.last.get(node.id) != status:
                statuses[self.paths[node.id]] = status
                self.last[node.id] = status
        writes = {}
        for item in py_trees.blackboard.Blackboard.activity_stream.data:
            if item.activity_type in ("WRITE", "INITIALISED"):
                writes[item.key.lstrip("/")] = jsonable(item.current_value)
        py_trees.blackboard.Blackboard.activity_stream.clear()
        for key, value in blackboard.values().items():  # changed in place: by its version
            version = getattr(value, "version", None)
            if version is not None and self.versions.get(key) != version:
                self.versions[key] = version
                writes[key] = jsonable(value)
        writes.pop("cmd_vel", None)  # logged as `cmd`
        line = {"tick": tick, "t": round(time, 3), "cmd": [round(c, 4) for c in command],
                "status": statuses, "blackboard": writes}
        text = json.dumps(line) + "\n"
        for file in self.files:
            file.write(text)

    def close(self) -> None:
        for file in self.files:
            file.close()
