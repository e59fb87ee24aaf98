"""Safe YAML reading that remembers the line of every key, so errors can point at it.

Only plain data is built (mappings, sequences, scalars): a YAML file can never run code.
Duplicate keys are refused, since PyYAML would silently keep the last one. Files travel
between users, so a file built to be expensive is refused before anything walks it: only
regular files, within a size, UTF-8 text without NUL bytes, no anchors or aliases (an
alias bomb expands a few hundred bytes into millions of nodes), and nesting, node counts
and list lengths within `ReadLimits`. The event stream is checked first, so the
(recursive) composer never sees a file that could exhaust the stack or the memory.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from franklin_bt.core.errors import InputError
from franklin_bt.core.input_files import read_bounded

KeyPath = tuple[str | int, ...]
# libyaml's parser where PyYAML was built with it (its wheels are): the same events and
# nodes, scanned in C, so a long value or a large file is refused in milliseconds.
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


@dataclass(frozen=True)
class ReadLimits:
    """What a YAML file may hold before it is walked (the config's `input` section)."""

    file_bytes: int
    depth: int
    nodes: int
    items: int
    text: int

    @classmethod
    def from_config(cls, section: Any) -> ReadLimits:
        return cls(int(section.file_bytes), int(section.yaml_depth), int(section.yaml_nodes),
                   int(section.list_items), int(section.text_chars))


@dataclass
class YamlDocument:
    """Parsed data plus the 1-based line of each key path."""

    source: str
    data: Any
    lines: dict[KeyPath, int] = field(default_factory=dict)

    def line_of(self, path: KeyPath) -> int | None:
        """Line of the deepest known prefix of `path`."""
        for cut in range(len(path), -1, -1):
            if path[:cut] in self.lines:
                return self.lines[path[:cut]]
        return None

    def error(self, path: KeyPath, problem: str) -> InputError:
        return InputError(self.source, dotted(path), problem, self.line_of(path))


def dotted(path: KeyPath) -> str:
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text


def load_yaml_text(text: str, source: str, limits: ReadLimits | None = None) -> YamlDocument:
    """`limits` None: trusted text (the packaged defaults); anchors are refused all the
    same."""
    try:
        _check_events(text, source, limits)
        node = yaml.compose(text, Loader=_LOADER)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark is not None else None
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise InputError(source, "", f"not valid YAML: {problem}", line) from None
    doc = YamlDocument(source=source, data=None)
    if node is None:
        return doc
    doc.data = _build(node, (), doc)
    return doc


def load_yaml_file(path: str | Path, limits: ReadLimits) -> YamlDocument:
    data = read_bounded(path, limits.file_bytes)
    if b"\0" in data:
        line = data[:data.index(b"\0")].count(b"\n") + 1
        raise InputError(str(path), "", "a NUL byte: not a text file", line)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[:exc.start].count(b"\n") + 1
        raise InputError(str(path), "", f"not UTF-8 text (byte {exc.start})", line) from None
    return load_yaml_text(text, str(path), limits)


def _check_events(text: str, source: str, limits: ReadLimits | None) -> None:
    """One pass over the parser's events, before anything is built: no anchors or
    aliases, and within the limits of nesting, values and items per collection."""
    nodes = 0
    open_counts: list[int] = []  # events so far in each open collection
    open_sizes: list[int] = []  # events per item: 2 in a mapping (key, value), 1 in a list
    for event in yaml.parse(text, Loader=_LOADER):
        line = event.start_mark.line + 1
        if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None):
            raise InputError(source, "", "YAML anchors and aliases (&name, *name) are not "
                             "allowed", line)
        if isinstance(event, yaml.CollectionEndEvent):
            open_counts.pop()
            open_sizes.pop()
            continue
        if not isinstance(event, yaml.NodeEvent):
            continue
        nodes += 1
        if limits is not None and isinstance(event, yaml.ScalarEvent) and \
                len(event.value) > limits.text:
            raise InputError(source, "", f"a value of {len(event.value)} characters, more "
                             f"than the limit of {limits.text} (input.text_chars)", line)
        if limits is not None and nodes > limits.nodes:
            raise InputError(source, "", f"more than {limits.nodes} YAML values "
                             "(input.yaml_nodes)", line)
        if open_counts:
            open_counts[-1] += 1
            if limits is not None and open_counts[-1] > open_sizes[-1] * limits.items:
                raise InputError(source, "", f"a list or mapping of more than "
                                 f"{limits.items} items (input.list_items)", line)
        if isinstance(event, yaml.CollectionStartEvent):
            open_counts.append(0)
            open_sizes.append(2 if isinstance(event, yaml.MappingStartEvent) else 1)
            if limits is not None and len(open_counts) > limits.depth:
                raise InputError(source, "", f"nested deeper than {limits.depth} levels "
                                 "(input.yaml_depth)", line)


_SCALARS = yaml.SafeLoader("")


def _build(node: yaml.Node, path: KeyPath, doc: YamlDocument) -> Any:
    doc.lines.setdefault(path, node.start_mark.line + 1)
    if node.tag not in _PLAIN_TAGS:
        raise InputError(doc.source, dotted(path), f"unsupported YAML tag {node.tag}",
                         node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        out: dict[str, Any] = {}
        for key_node, value_node in node.value:
            if not isinstance(key_node, yaml.ScalarNode):
                raise InputError(doc.source, dotted(path), "keys must be plain words",
                                 key_node.start_mark.line + 1)
            key = str(_SCALARS.construct_object(key_node))
            if key in out:
                raise InputError(doc.source, dotted((*path, key)), "duplicate key",
                                 key_node.start_mark.line + 1)
            doc.lines[(*path, key)] = key_node.start_mark.line + 1
            out[key] = _build(value_node, (*path, key), doc)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_build(item, (*path, i), doc) for i, item in enumerate(node.value)]
    try:
        return _SCALARS.construct_object(node)
    except (ValueError, OverflowError) as exc:  # an integer of thousands of digits
        raise InputError(doc.source, dotted(path), f"cannot read the value "
                         f"({str(exc).split(':')[0]})", node.start_mark.line + 1) from None


_PLAIN_TAGS = {
    "tag:yaml.org,2002:map",
    "tag:yaml.org,2002:seq",
    "tag:yaml.org,2002:str",
    "tag:yaml.org,2002:int",
    "tag:yaml.org,2002:float",
    "tag:yaml.org,2002:bool",
    "tag:yaml.org,2002:null",
}
