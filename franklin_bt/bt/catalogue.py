"""The catalogue of every registered node, franklin's and the plugins': what `franklin
nodes` prints, and what a reader of a tree needs to know of each node without its source.

Each entry gives the node's kind, package, one-line doc, every parameter (type, unit,
default, where a config default comes from, bounds, choices, required) and the
blackboard keys it reads and writes; beside them the declared keys, and the plugins and
plugin config sections that could not be loaded, each with its reason.
"""

from __future__ import annotations

from typing import Any

from franklin_bt.bt.blackboard import KEYS
from franklin_bt.bt.node_spec import NodeSpec, Param, bounds, parameter_default, shown_value
from franklin_bt.bt.registry import broken, nodes
from franklin_bt.core.config import Config, plugin_sections
from franklin_bt.core.schema import UNITLESS


def param_type(p: Param) -> str:
    """The parameter's type as the tree-file errors name it."""
    return "node" if p.type is dict else p.field.kind


def param_entry(p: Param, config: Config) -> dict[str, Any]:
    minimum, maximum = bounds(p, config)
    return {"name": p.name, "type": param_type(p), "unit": p.unit, "doc": p.doc,
            "required": p.required,
            "default": None if p.required else parameter_default(p, config),
            "config": p.config_name, "minimum": minimum, "maximum": maximum,
            "choices": list(p.choices)}


def node_entry(spec: NodeSpec, config: Config) -> dict[str, Any]:
    return {"name": spec.name, "kind": spec.kind, "package": spec.package,
            "source": spec.source, "doc": spec.doc,
            "params": [param_entry(p, config) for p in spec.params],
            "reads": list(spec.reads), "optional_reads": list(spec.optional_reads),
            "writes": list(spec.writes)}


def catalogue(config: Config) -> dict[str, Any]:
    """Every node by name, every key, and what was not loaded."""
    registered = nodes()
    problems = [{"package": b.package, "entry_point": b.entry_point, "reason": b.reason}
                for b in broken()]
    problems += [{"package": s.package, "entry_point": f"config section {s.name} = {s.file}",
                  "reason": s.problem} for s in plugin_sections() if s.problem]
    return {"nodes": [node_entry(registered[name], config) for name in sorted(registered)],
            "keys": [{"name": name, "type": key.type, "owner": key.owner,
                      "meaning": key.meaning, "package": key.package}
                     for name, key in sorted(KEYS.items())],
            "broken": problems}


def _param_line(p: dict[str, Any]) -> str:
    words = [p["type"]] + ([p["unit"]] if p["unit"] not in UNITLESS else [])
    if p["required"]:
        words.append("required")
    else:
        source = f" ({p['config']})" if p["config"] else ""
        words.append(f"default {shown_value(p['default'])}{source}")
    if p["choices"]:
        words.append("one of " + "|".join(p["choices"]))
    if p["minimum"] is not None or p["maximum"] is not None:
        low = shown_value(p["minimum"]) if p["minimum"] is not None else ""
        high = shown_value(p["maximum"]) if p["maximum"] is not None else ""
        words.append(f"{low}..{high}")
    return f"    {p['name']}: {', '.join(words)}. {p['doc']}"


def catalogue_text(data: dict[str, Any]) -> str:
    """The catalogue for a terminal: a node a paragraph."""
    lines = []
    for n in data["nodes"]:
        lines.append(f"{n['name']}  [{n['kind']}, {n['package']}]  {n['doc']}")
        lines += [_param_line(p) for p in n["params"]]
        keys = [f"{what} {', '.join(n[field])}" for what, field in (
            ("reads", "reads"), ("reads if written", "optional_reads"), ("writes", "writes"))
            if n[field]]
        if keys:
            lines.append("    keys: " + "; ".join(keys))
    for b in data["broken"]:
        lines.append(f"BROKEN {b['package']} ({b['entry_point']}): {b['reason']}")
    return "\n".join(lines) + "\n"
