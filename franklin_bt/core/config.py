"""Named parameters with units, read from YAML: the only place numbers come from.

The packaged files give every parameter as `{value, unit, why}` and optionally
`min`/`max`: `params/robot.yaml` the robot software's, `params/simulator.yaml` the
simulator's and the benchmarks' (left out on the lab robot, `robot_only`). A plugin
package adds a section of its own, in the same form: the entry point group
`franklin_bt.params` maps the section's name to a file in the package
(`spin = "franklin_spin:params.yaml"`). A user file overrides plain values by the same
names, a plugin's section's as franklin's. Lookups are attribute-style:
`config.robot.radius`.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from importlib import resources
from importlib.metadata import EntryPoint, entry_points
from pathlib import Path
from typing import Any

from franklin_bt.core.errors import InputError
from franklin_bt.core.schema import LIST, Field, check
from franklin_bt.core.yamlfile import (
    KeyPath,
    ReadLimits,
    YamlDocument,
    dotted,
    load_yaml_file,
    load_yaml_text,
)

_LEAF_KEYS = {"value", "unit", "why", "min", "max"}


@dataclass(frozen=True)
class Parameter:
    value: Any
    unit: str
    why: str
    minimum: float | None = None
    maximum: float | None = None


class Config:
    """A read-only section of parameters; sub-sections and values by attribute."""

    def __init__(self, params: dict[str, Any], name: str = "") -> None:
        object.__setattr__(self, "_params", params)
        object.__setattr__(self, "_name", name)

    def __getattr__(self, key: str) -> Any:
        """The first lookup of a name; its answer is kept on the instance, so the next is
        an ordinary attribute read (perception reads a few hundred a frame)."""
        params = object.__getattribute__(self, "_params")
        if key not in params:
            name = object.__getattribute__(self, "_name")
            raise AttributeError(f"config has no parameter {name + '.' if name else ''}{key}")
        item = params[key]
        found = item.value if isinstance(item, Parameter) else \
            Config(item, f"{self._name}.{key}" if self._name else key)
        object.__setattr__(self, key, found)
        return found

    def __setattr__(self, key: str, value: Any) -> None:
        raise AttributeError("config is read-only")

    def parameter(self, dotted_name: str) -> Parameter:
        node: Any = self._params
        for part in dotted_name.split("."):
            node = node[part]
        if not isinstance(node, Parameter):
            raise KeyError(dotted_name)
        return node

    def items(self) -> list[tuple[str, Parameter]]:
        """Every parameter below this section, by dotted name."""
        out: list[tuple[str, Parameter]] = []

        def walk(node: dict[str, Any], prefix: str) -> None:
            for key, item in node.items():
                name = f"{prefix}{key}"
                if isinstance(item, Parameter):
                    out.append((name, item))
                else:
                    walk(item, name + ".")

        walk(self._params, "")
        return out

    def with_values(self, overrides: dict[str, Any]) -> Config:
        """A copy with dotted-name values replaced (for tests and tools)."""
        params = _deep_copy(self._params)
        for name, value in overrides.items():
            *head, last = name.split(".")
            node = params
            for part in head:
                node = node[part]
            old = node[last]
            node[last] = Parameter(value, old.unit, old.why, old.minimum, old.maximum)
        return Config(params, self._name)


def _deep_copy(node: dict[str, Any]) -> dict[str, Any]:
    return {k: (_deep_copy(v) if isinstance(v, dict) else v) for k, v in node.items()}


def _parse_defaults(doc: YamlDocument) -> dict[str, Any]:
    def walk(node: Any, path: KeyPath) -> dict[str, Any]:
        if not isinstance(node, dict):
            raise doc.error(path, "expected a section or {value, unit, why}")
        out: dict[str, Any] = {}
        for key, item in node.items():
            sub = (*path, key)
            if isinstance(item, dict) and "value" in item:
                extra = set(item) - _LEAF_KEYS
                if extra or "unit" not in item or "why" not in item:
                    raise doc.error(sub, "a parameter needs exactly value, unit, why (and min/max)")
                out[key] = Parameter(item["value"], str(item["unit"]), str(item["why"]),
                                     item.get("min"), item.get("max"))
            else:
                out[key] = walk(item, sub)
        return out

    return walk(doc.data, ())


def check_value(doc: YamlDocument, path: KeyPath, value: Any, default: Parameter) -> Any:
    field = Field.like(default.value, default.unit, default.minimum, default.maximum)
    if field.kind == LIST and default.value and isinstance(default.value[0], list):
        # A list of lists (colour bands): each one a list of numbers of the default's length.
        if not isinstance(value, list) or not value:
            raise doc.error(path, f"expected a list of lists of numbers in {default.unit}, "
                            f"got {value!r}")
        inner = Field(LIST, default.unit, length=len(default.value[0]))
        return [check(doc, (*path, i), v, inner) for i, v in enumerate(value)]
    return check(doc, path, value, field)


def _apply_overrides(params: dict[str, Any], doc: YamlDocument) -> None:
    def walk(node: Any, target: dict[str, Any], path: KeyPath) -> None:
        if not isinstance(node, dict):
            raise doc.error(path, "expected a section of parameters")
        for key, value in node.items():
            sub = (*path, key)
            if key not in target:
                if not path and (unloaded := unloaded_section(key)):
                    raise doc.error(sub, unloaded.removeprefix("; "))
                known = ", ".join(sorted(target)) or "none"
                raise doc.error(sub, f"unknown parameter (known here: {known})")
            default = target[key]
            if isinstance(default, Parameter):
                checked = check_value(doc, sub, value, default)
                target[key] = Parameter(checked, default.unit, default.why,
                                        default.minimum, default.maximum)
            else:
                walk(value, default, sub)

    if doc.data is not None:
        walk(doc.data, params, ())


@functools.cache
def _parsed_package_file(name: str) -> dict[str, Any]:
    return _parse_defaults(_packaged(name))


def _packaged_defaults(name: str) -> dict[str, Any]:
    """A fresh copy of a packaged file's parameters: read and checked once per process,
    since every world file and command needs them. Parameters are frozen, so copying the
    sections is enough for overrides not to leak between configs."""
    def copy(node: dict[str, Any]) -> dict[str, Any]:
        return {k: copy(v) if isinstance(v, dict) else v for k, v in node.items()}

    return copy(_parsed_package_file(name))


def _packaged(name: str) -> YamlDocument:
    text = resources.files("franklin_bt.params").joinpath(name).read_text(encoding="utf-8")
    return load_yaml_text(text, f"franklin_bt/params/{name}")


ROBOT_FILE, SIMULATOR_FILE = "robot.yaml", "simulator.yaml"
PARAMS_GROUP = "franklin_bt.params"


@dataclass(frozen=True)
class PluginSection:
    """A plugin's config section as its entry point names it; `problem` says why it is not
    loaded (one line, with the file and line), else empty."""

    name: str
    package: str
    file: str
    params: dict[str, Any]
    problem: str = ""


def _plugin_section(ep: EntryPoint, taken: set[str]) -> PluginSection:
    package = ep.dist.name if ep.dist is not None else ep.module.split(".")[0]
    source = f"{ep.module}:{ep.attr or ''}"
    try:
        if ep.name in taken:
            raise InputError(source, ep.name, "the section name is taken (franklin's own, or "
                             "another plugin's): name the entry point differently")
        if not ep.attr:
            raise InputError(source, ep.name, "expected PACKAGE:FILE.yaml")
        text = resources.files(ep.module).joinpath(ep.attr).read_text(encoding="utf-8")
        shown = f"{ep.module.replace('.', '/')}/{ep.attr}"
        return PluginSection(ep.name, package, shown,
                             _parse_defaults(load_yaml_text(text, shown)))
    except Exception as exc:  # a plugin's fault: set its section aside, say why
        problem = str(exc) if isinstance(exc, InputError) else f"{type(exc).__name__}: {exc}"
        return PluginSection(ep.name, package, source, {}, " ".join(problem.split()))


@functools.cache
def plugin_sections() -> tuple[PluginSection, ...]:
    """Every plugin's section, read and checked once per process; one that cannot be read
    is listed with its problem and left out of the config."""
    taken = set(_parsed_package_file(ROBOT_FILE)) | set(_parsed_package_file(SIMULATOR_FILE))
    found = []
    for ep in sorted(entry_points(group=PARAMS_GROUP), key=lambda e: e.name):
        section = _plugin_section(ep, taken)
        taken.add(section.name)
        found.append(section)
    return tuple(found)


def unloaded_section(dotted_name: str) -> str:
    """Why a parameter's plugin section is missing ("" when it is not a plugin's): for the
    error that names a parameter nobody could find."""
    section = dotted_name.split(".")[0]
    for plugin in plugin_sections():
        if plugin.problem and plugin.name == section:
            return f"; the section of plugin {plugin.package} is not loaded: {plugin.problem}"
    return ""


def load_config(path: str | Path | None = None) -> Config:
    """The robot software's, the simulator's and the plugins' parameters, with a user
    file's values laid over them."""
    params = {**_packaged_defaults(ROBOT_FILE), **_packaged_defaults(SIMULATOR_FILE)}
    for section in plugin_sections():
        if not section.problem:
            params[section.name] = _deep_copy(section.params)
    if path is not None:
        limits = ReadLimits.from_config(Config(params).input)
        _apply_overrides(params, load_yaml_file(path, limits))
    return Config(params)


def robot_only(config: Config) -> Config:
    """The config without the simulator's sections: what the lab robot runs on. A user
    file may hold both kinds (they were checked when it was loaded)."""
    simulator = set(_parsed_package_file(SIMULATOR_FILE))
    params = object.__getattribute__(config, "_params")
    return Config({k: v for k, v in params.items() if k not in simulator})


def world_defaults() -> Config:
    """The world format's own defaults (not user-configurable)."""
    return Config(_packaged_defaults("world_defaults.yaml"))


def describe(config: Config) -> str:
    """Every parameter as `name = value unit  # why`, for `franklin config`."""
    return "\n".join(f"{name} = {p.value} {p.unit}  # {p.why}" for name, p in config.items())


__all__ = ["Config", "InputError", "Parameter", "describe", "dotted", "load_config",
           "robot_only", "world_defaults"]
