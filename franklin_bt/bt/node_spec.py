"""What a tree file may say of a node: its name, kind, factory and typed parameters."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from franklin_bt.core.config import Config
from franklin_bt.core.schema import FLAG, NUMBER, TEXT, WHOLE, Field


@dataclass(frozen=True)
class Param:
    """One parameter of a node: its type, unit and default (a config name or a value)."""

    name: str
    type: type | tuple[type, ...]
    unit: str
    doc: str
    default: Any = None  # a value, or "config:section.name"
    minimum: float | None = None
    maximum: float | None = None
    choices: tuple[str, ...] = ()
    required: bool = False

    @property
    def config_name(self) -> str | None:
        """The config parameter the default names ("section.name"), or None."""
        if isinstance(self.default, str) and self.default.startswith("config:"):
            return self.default[len("config:"):]
        return None

    @property
    def field(self) -> Field:
        """What the parameter may be, for the one check every file goes through."""
        kind = {float: NUMBER, int: WHOLE, bool: FLAG, str: TEXT}.get(self.type, TEXT)
        return Field(kind, self.unit, self.minimum, self.maximum, choices=self.choices)


@dataclass(frozen=True)
class NodeSpec:
    name: str
    kind: str  # "behaviour", "condition", "decorator", "composite"
    factory: Any
    params: tuple[Param, ...]
    doc: str
    reads: tuple[str, ...] = ()  # keys the node needs some node of the tree to write
    writes: tuple[str, ...] = ()
    optional_reads: tuple[str, ...] = ()  # keys it reads when some node writes them
    package: str = "franklin_bt"  # the top-level module the node comes from

    @property
    def source(self) -> str:
        """Where the node is defined: module.Class, or the package for a factory."""
        factory = self.factory
        if isinstance(factory, type):
            return f"{factory.__module__}.{factory.__qualname__}"
        return getattr(factory, "__module__", self.package)


def bounds(p: Param, config: Config) -> tuple[float | None, float | None]:
    """A parameter's bounds: a parameter whose default is a config parameter has that
    one's, which are stated once, in the config file."""
    if p.config_name is not None:
        try:
            named = config.parameter(p.config_name)
        except (KeyError, TypeError):
            return p.minimum, p.maximum
        return named.minimum, named.maximum
    return p.minimum, p.maximum


def parameter_default(p: Param, config: Config) -> Any:
    """A parameter's default: its value, or the config parameter it names."""
    return p.default if p.config_name is None else config_value(p.default, config)


def shown_value(value: Any) -> str:
    """A parameter's value as a tree file would write it: true/false, 0.15, text."""
    if isinstance(value, bool):
        return "true" if value else "false"
    return f"{value:g}" if isinstance(value, float) else str(value)


def config_value(reference: str, config: Config) -> Any:
    """The value of "config:section.name"; AttributeError when there is none."""
    node: Any = config
    for part in reference[len("config:"):].split("."):
        node = getattr(node, part)
    if isinstance(node, Config):
        raise AttributeError(reference)
    return node
