"""Tree files as BehaviorTree.CPP v4 XML, both ways (docs/tree-format.md, "XML").

    <root BTCPP_format="4" main_tree_to_execute="park_visible">
      <BehaviorTree ID="park_visible" _description="...">
        <ReactiveSequence name="Franklin">          <!-- Sequence, memory: false -->
          <Localise/>
          <SubTree ID="park" speed="0.05" goal="{parking_goal}" _autoremap="true"/>
      ...
      <TreeNodesModel>                              <!-- what Groot2 needs to edit it -->
        <Action ID="SearchRotate"><input_port name="step" type="double" default="20">...

A subtree's parameters are its SubTree ports: a value sets one, `{name}` passes on a
parameter of the including tree (YAML's `$name`), and `key="{new_key}"` on a blackboard
key remaps it. The blackboard is shared, as `_autoremap="true"` says. Reading gives the
same plain data as a YAML file, line numbers included, so one loader checks both. The
reader refuses a DOCTYPE (so no entity can expand) and holds the file to the same size,
depth and count limits as YAML.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
import xml.parsers.expat
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from franklin_bt.bt.blackboard import KEYS
from franklin_bt.bt.btcpp_nodes import (
    BTCPP_IDS,
    PORT_TYPES,
    RENAMED,
    Builtin,
    builtin_for,
    builtin_named,
)
from franklin_bt.bt.node_spec import NodeSpec, Param, bounds, config_value, parameter_default
from franklin_bt.bt.registry import lookup
from franklin_bt.bt.tree_sources import Definitions
from franklin_bt.core.config import Config
from franklin_bt.core.errors import InputError
from franklin_bt.core.input_files import read_bounded
from franklin_bt.core.schema import UNITLESS
from franklin_bt.core.yamlfile import KeyPath, ReadLimits, YamlDocument

FORMAT = "4"
_REFERENCE = re.compile(r"^\{([A-Za-z_][A-Za-z0-9_]*)\}$")
_DOLLAR = re.compile(r"^\$([A-Za-z_][A-Za-z0-9_]*)$")
_MODEL_TAGS = {"behaviour": "Action", "condition": "Condition", "decorator": "Decorator",
               "composite": "Control"}


# -- reading ---------------------------------------------------------------------------

@dataclass
class _Element:
    tag: str
    attrs: dict[str, str]
    line: int
    children: list[_Element] = field(default_factory=list)
    text: str = ""


def _parse(data: bytes, source: str, limits: ReadLimits) -> _Element:
    parser = xml.parsers.expat.ParserCreate()
    stack: list[_Element] = []
    top: list[_Element] = []
    count = [0]

    def refuse(problem: str) -> InputError:
        return InputError(source, "", problem, parser.CurrentLineNumber)

    def start(tag: str, attrs: dict[str, str]) -> None:
        count[0] += 1
        if count[0] > limits.nodes:
            raise refuse(f"more than {limits.nodes} XML elements (input.yaml_nodes)")
        if len(stack) >= limits.depth:
            raise refuse(f"nested deeper than {limits.depth} levels (input.yaml_depth)")
        for name, value in attrs.items():
            if len(value) > limits.text:
                raise refuse(f"attribute {name} of {len(value)} characters, more than the "
                             f"limit of {limits.text} (input.text_chars)")
        element = _Element(tag, dict(attrs), parser.CurrentLineNumber)
        (stack[-1].children if stack else top).append(element)
        stack.append(element)

    def end(tag: str) -> None:
        stack.pop()

    def text(data: str) -> None:
        if stack:
            stack[-1].text += data

    def doctype(*_args) -> None:
        raise refuse("a DOCTYPE is not allowed in a tree file")

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = text
    parser.StartDoctypeDeclHandler = doctype
    try:
        parser.Parse(data, True)
    except xml.parsers.expat.ExpatError as exc:
        problem = xml.parsers.expat.errors.messages[exc.code]
        raise InputError(source, "", f"not valid XML: {problem}", exc.lineno) from None
    return top[0]


def read_xml_definitions(path: str | Path, limits: ReadLimits) -> Definitions:
    """Every BehaviorTree of a BT.CPP v4 file, as tree-file data; InputError names the
    file, line and what was expected."""
    source = str(path)
    root = _parse(read_bounded(path, limits.file_bytes), source, limits)

    def error(element: _Element, problem: str) -> InputError:
        return InputError(source, element.tag, problem, element.line)

    if root.tag != "root":
        raise error(root, "expected a BehaviorTree.CPP file: <root BTCPP_format=\"4\">")
    if root.attrs.get("BTCPP_format") != FORMAT:
        raise error(root, f"expected BTCPP_format=\"{FORMAT}\", got "
                    f"{root.attrs.get('BTCPP_format')!r}")
    trees = [e for e in root.children if e.tag == "BehaviorTree"]
    for element in root.children:
        if element.tag == "include":
            raise error(element, "includes of other XML files are not read: export the tree "
                        "as one file (franklin export)")
        if element.tag not in ("BehaviorTree", "TreeNodesModel"):
            raise error(element, "expected <BehaviorTree> or <TreeNodesModel>")
    if not trees:
        raise error(root, "no <BehaviorTree> in the file")
    ids = [t.attrs.get("ID", "") for t in trees]
    for tree, name in zip(trees, ids, strict=True):
        if not name:
            raise error(tree, "a BehaviorTree needs an ID")
        if ids.count(name) > 1:
            raise error(tree, f"two BehaviorTrees with ID {name!r}")
    main = root.attrs.get("main_tree_to_execute") or (ids[0] if len(ids) == 1 else "")
    if main not in ids:
        raise error(root, f"main_tree_to_execute: expected one of {', '.join(ids)}, got "
                    f"{main!r}")
    models = next((e for e in root.children if e.tag == "TreeNodesModel"), None)
    parameters = _subtree_ports(models, source)
    out = Definitions(main=main)
    for tree, name in zip(trees, ids, strict=True):
        if len(tree.children) != 1:
            raise error(tree, "a BehaviorTree holds exactly one root node")
        doc = YamlDocument(source, None)
        doc.lines[()] = tree.line
        root_data = _ReadNode(doc, parameters).node(tree.children[0], ("root",))
        doc.data = {"version": 1, "name": name,
                    "description": tree.attrs.get("_description", ""),
                    "parameters": parameters.get(name, {}), "root": root_data}
        if not doc.data["parameters"]:
            del doc.data["parameters"]
        out.docs[name] = doc
        out.targets[name] = {i: i for i in ids}
    return out


def _subtree_ports(models: _Element | None, source: str) -> dict[str, dict[str, Any]]:
    """Each subtree's parameters with their defaults, from its TreeNodesModel entry."""
    out: dict[str, dict[str, Any]] = {}
    for model in models.children if models is not None else ():
        if model.tag != "SubTree":
            continue
        ports = {}
        for port in model.children:
            if port.tag == "input_port" and "name" in port.attrs:
                if "default" not in port.attrs:
                    raise InputError(source, model.attrs.get("ID", ""), f"port {port.attrs['name']}"
                                     " of a subtree needs a default", port.line)
                ports[port.attrs["name"]] = _typed(port.attrs["default"],
                                                   _TYPE_NAMES.get(port.attrs.get("type")))
        out[model.attrs.get("ID", "")] = ports
    return out


_TYPE_NAMES = {v: k for k, v in PORT_TYPES.items()} | {"unsigned int": int, "float": float}


def _typed(text: str, kind: type | None) -> Any:
    """An attribute's value as the parameter's type; `{name}` is a reference, `config:`
    text stays. A value that does not read as the type stays text, for the loader's
    one-line error."""
    if m := _REFERENCE.match(text):
        return f"${m.group(1)}"
    if text.startswith("config:"):
        return text
    words = {"true": True, "false": False}
    if kind is bool or (kind is None and text in words):
        return words.get(text, text)
    for number in ((int,) if kind is int else (float,) if kind is float else
                   (int, float) if kind is None else ()):
        try:
            return number(text)
        except ValueError:
            pass
    return text


class _ReadNode:
    def __init__(self, doc: YamlDocument, parameters: dict[str, dict[str, Any]]) -> None:
        self.doc = doc
        self.parameters = parameters

    def node(self, e: _Element, path: KeyPath) -> Any:
        self.doc.lines[path] = e.line
        if e.tag == "SubTree":
            return self._subtree(e, path)
        builtin = builtin_named(e.tag, e.attrs)
        kind = builtin.kind if builtin else e.tag
        npath = (*path, kind)
        self.doc.lines[npath] = e.line
        if builtin is None and e.tag in RENAMED:
            raise self.doc.error(npath, f"{e.tag} is franklin's name: BehaviorTree.CPP XML "
                                 "names it as BT.CPP does (Fallback, ReactiveFallback, "
                                 "RetryUntilSuccessful, ...)")
        spec = lookup(kind)
        body: dict[str, Any] = dict(builtin.fixed) if builtin else {}
        if "name" in e.attrs:
            body["name"] = e.attrs["name"]
        params = {p.name: p for p in spec.params} if spec else {}
        for attr, text in e.attrs.items():
            self.doc.lines[(*npath, attr)] = e.line
            if attr == "name" or attr.startswith("_"):
                continue
            if builtin is not None:
                body.update(self._port(builtin, attr, text, (*npath, attr)))
            else:
                p = params.get(attr)
                body[attr] = _typed(text, p.type if p is not None and p.type is not dict
                                    else None)
        children = [self.node(c, (*npath, "children", i)) for i, c in enumerate(e.children)]
        if spec is not None and spec.kind == "decorator":
            if len(children) != 1:
                raise self.doc.error(npath, f"a decorator holds exactly one child, got "
                                     f"{len(children)}")
            body["child"] = self._moved(children[0], (*npath, "children", 0), (*npath, "child"))
        elif children:
            body["children"] = children
        return {kind: body} if body else kind

    def _port(self, builtin: Builtin, attr: str, text: str, path: KeyPath) -> dict[str, Any]:
        fixed = builtin.fixed_ports
        if attr in fixed:
            if text != fixed[attr]:
                raise self.doc.error(path, f"franklin runs {builtin.btcpp} with "
                                     f"{', '.join(f'{k}={v!r}' for k, v in fixed.items())}"
                                     f" only, got {text!r}")
            return {}
        port = next((p for p in builtin.ports if p.name == attr), None)
        if port is None:
            known = ", ".join([*fixed, *(p.name for p in builtin.ports)]) or "none"
            raise self.doc.error(path, f"unknown port of {builtin.btcpp} (its ports: {known})")
        if _REFERENCE.match(text):
            if port.converts:
                raise self.doc.error(path, f"{builtin.btcpp}'s {attr} is converted to "
                                     "franklin's unit: give a number, not a reference")
            return {port.param: _typed(text, None)}
        try:
            return {port.param: port.from_port(text)}
        except ValueError:
            raise self.doc.error(path, f"expected a whole number ({port.type}), got "
                                 f"{text!r}") from None

    def _subtree(self, e: _Element, path: KeyPath) -> dict[str, Any]:
        if "ID" not in e.attrs:
            raise self.doc.error(path, "a SubTree needs the ID of a BehaviorTree")
        target = e.attrs["ID"]
        declared = self.parameters.get(target, {})
        include: dict[str, Any] = {"include": target}
        overrides, remap = {}, {}
        for attr, text in e.attrs.items():
            self.doc.lines[(*path, "with" if attr not in KEYS else "remap", attr)] = e.line
            if attr in ("ID", "name") or attr.startswith("_"):
                continue
            if attr in KEYS and attr not in declared:
                m = _REFERENCE.match(text)
                if not m:
                    raise self.doc.error((*path, "remap", attr), f"blackboard key {attr} is "
                                         "remapped with {new_key}, got " + repr(text))
                remap[attr] = m.group(1)
            else:
                default = declared.get(attr)
                kind = type(default) if default is not None and not isinstance(default, str) \
                    else None
                overrides[attr] = _typed(text, kind)
        if overrides:
            include["with"] = overrides
        if remap:
            include["remap"] = remap
        if "name" in e.attrs:
            include["name"] = e.attrs["name"]
        return include

    def _moved(self, value: Any, old: KeyPath, new: KeyPath) -> Any:
        """A decorator's child sits under `child`, not `children[0]`: move its lines."""
        for key in [k for k in self.doc.lines if k[:len(old)] == old]:
            self.doc.lines[(*new, *key[len(old):])] = self.doc.lines.pop(key)
        return value


# -- writing ---------------------------------------------------------------------------

class ExportError(InputError):
    """A tree that BT.CPP XML cannot say as it is."""


def write_xml(definitions: Definitions, config: Config) -> str:
    """The definitions as one BT.CPP v4 file with a TreeNodesModel."""
    root = ET.Element("root", {"BTCPP_format": FORMAT,
                               "main_tree_to_execute": definitions.main})
    used: dict[str, NodeSpec] = {}
    writer = _WriteNode(config, used)
    for name in definitions.order():
        doc = definitions.docs[name]
        attrs = {"ID": name}
        if doc.data.get("description"):
            attrs["_description"] = " ".join(str(doc.data["description"]).split())
        tree = ET.SubElement(root, "BehaviorTree", attrs)
        writer.doc, writer.targets = doc, definitions.targets[name]
        tree.append(writer.node(doc.data["root"], ("root",)))
    models = ET.SubElement(root, "TreeNodesModel")
    for kind in sorted(used):
        _model(models, used[kind], config)
    for name in definitions.order():
        parameters = definitions.docs[name].data.get("parameters") or {}
        if parameters:
            model = ET.SubElement(models, "SubTree", {"ID": name})
            for key, value in parameters.items():
                ET.SubElement(model, "input_port", {
                    "name": key, "type": PORT_TYPES.get(type(value), "std::string"),
                    "default": _text(value)})
    ET.indent(root, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, "unicode") + "\n"


def _text(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str) and (m := _DOLLAR.match(value)):
        return "{" + m.group(1) + "}"
    if isinstance(value, int | float | str):
        return str(value)
    raise TypeError(value)


def _model(models: ET.Element, spec: NodeSpec, config: Config) -> None:
    model = ET.SubElement(models, _MODEL_TAGS[spec.kind], {"ID": spec.name})
    for p in spec.params:
        if p.type is dict:
            continue
        attrs = {"name": p.name, "type": PORT_TYPES.get(p.type, "std::string")}
        if not p.required:
            attrs["default"] = _text(parameter_default(p, config))
        port = ET.SubElement(model, "input_port", attrs)
        port.text = _port_doc(p, config)


def _port_doc(p: Param, config: Config) -> str:
    """The port's description as Groot2 shows it: meaning, unit, choices or bounds, where
    the default comes from, and whether a tree must set it."""
    unit = f" [{p.unit}]" if p.unit not in UNITLESS else ""
    source = f"; default from {p.config_name}" if p.config_name is not None else ""
    choices = f"; one of {', '.join(p.choices)}" if p.choices else ""
    low, high = bounds(p, config)
    limits = [f"at least {low:g}"] if low is not None else []
    limits += [f"at most {high:g}"] if high is not None else []
    limit = f"; {' and '.join(limits)}" if limits else ""
    required = "; required" if p.required else ""
    return f"{p.doc}{unit}{choices}{limit}{source}{required}"


class _WriteNode:
    def __init__(self, config: Config, used: dict[str, NodeSpec]) -> None:
        self.config = config
        self.used = used
        self.doc: YamlDocument | None = None
        self.targets: dict[str, str] = {}

    def error(self, path: KeyPath, problem: str) -> ExportError:
        base = self.doc.error(path, problem)
        return ExportError(base.source, base.key, problem, base.line)

    def node(self, value: Any, path: KeyPath) -> ET.Element:
        if isinstance(value, str):
            value = {value: None}
        if "include" in value:
            return self._subtree(value)
        (kind, body), = value.items()
        body = body or {}
        spec = lookup(kind)
        npath = (*path, kind)
        params = {k: v for k, v in body.items() if k not in ("name", "children", "child")}
        resolved = {p.name: params.get(p.name, p.default) for p in spec.params}
        builtin = builtin_for(kind, resolved)
        if builtin is None and any(p.type is dict for p in spec.params):
            raise self.error(npath, f"{kind} takes a node as a parameter, which BT.CPP's "
                             "ports cannot carry: write it as a ReactiveSequence of the "
                             "condition and the child")
        if builtin is None and (kind in RENAMED or kind in BTCPP_IDS):
            fixed = {k: resolved.get(k) for k in ("memory", "policy", "synchronise")
                     if k in resolved}
            raise self.error(npath, f"BT.CPP has no node for {kind} with {fixed}: give "
                             "literal values BT.CPP has a name for (docs/tree-format.md)")
        attrs = {"name": body["name"]} if "name" in body else {}
        if builtin is not None:
            attrs.update(builtin.fixed_ports)
            for port in builtin.ports:
                if port.param in params:
                    attrs[port.name] = self._port(port, params[port.param],
                                                  (*npath, port.param))
            element = ET.Element(builtin.btcpp, attrs)
        else:
            self.used[kind] = spec
            attrs.update({k: _text(v) for k, v in params.items()})
            element = ET.Element(kind, attrs)
        if "child" in body:
            element.append(self.node(body["child"], (*npath, "child")))
        for i, child in enumerate(body.get("children", ()) or ()):
            element.append(self.node(child, (*npath, "children", i)))
        return element

    def _port(self, port, value: Any, path: KeyPath) -> str:
        if isinstance(value, str) and value.startswith("config:"):
            value = config_value(value, self.config)
        elif isinstance(value, str) and _DOLLAR.match(value):
            if not port.converts:
                return _text(value)
            raise self.error(path, f"a reference ({value}) cannot be converted to BT.CPP's "
                             f"{port.name}: give the value")
        try:
            return port.to_port(value)
        except ValueError as exc:
            raise self.error(path, str(exc)) from None

    def _subtree(self, value: dict[str, Any]) -> ET.Element:
        attrs = {"ID": self.targets[value["include"]]}
        if "name" in value:
            attrs["name"] = value["name"]
        for key, v in (value.get("with") or {}).items():
            attrs[key] = _text(v)
        for key, new in (value.get("remap") or {}).items():
            attrs[key] = "{" + new + "}"
        attrs["_autoremap"] = "true"
        return ET.Element("SubTree", attrs)
