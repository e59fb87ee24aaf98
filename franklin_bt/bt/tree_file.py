"""Tree files: YAML (or BehaviorTree.CPP XML, read into the same data by tree_xml) that
describes a py_trees tree, checked whole before anything runs.

    version: 1
    name: park_visible
    parameters: {search_step: 20}        # values this file may use as "$search_step"
    root:
      Sequence:                          # a node is a mapping with one key: its type
        name: Mission
        memory: true
        children:
          - WaitForButton                # no parameters: the bare name will do
          - SearchRotate: {step: $search_step}
          - include: subtrees/park.yaml  # another file, with parameter overrides
            with: {speed: 0.05}
            remap: {goal: parking_goal}  # its blackboard key `goal` is ours `parking_goal`

Loading never runs code from the file: it is read as plain data (see yamlfile), and node
types come only from the registry. Includes stay where trees live: under the folder of the
tree file being loaded, among the packaged trees, or in a named collection
(`include: franklin:subtrees/park.yaml`, tree_paths); an absolute path, a `..` out of
those folders or a symlink that leaves them is refused. Node counts and include depth are
bounded (`input.tree_nodes`, `input.include_depth`).

A tree that loads has a writer for every key its nodes need (`READS`): a node of the
tree, or the runner. Each built node carries what a picture of it says: `tree_type`, the
type the file names, and `tree_params`, its parameters with the names the file set.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import Any

import py_trees
import yaml

from franklin_bt.bt.blackboard import KEYS, RUNNER_KEYS
from franklin_bt.bt.node_spec import NodeSpec, Param, bounds, config_value, parameter_default
from franklin_bt.bt.registry import broken, closest, load_plugins, lookup, writers
from franklin_bt.bt.tree_paths import collection_file
from franklin_bt.bt.tree_sources import Definitions, read_yaml_definitions
from franklin_bt.bt.tree_xml import read_xml_definitions
from franklin_bt.core.config import Config, unloaded_section
from franklin_bt.core.errors import InputError
from franklin_bt.core.schema import check
from franklin_bt.core.yamlfile import (
    KeyPath,
    ReadLimits,
    YamlDocument,
    load_yaml_file,
    load_yaml_text,
)

TREE_VERSION = 1
_REFERENCE = re.compile(r"^\$([A-Za-z_][A-Za-z0-9_]*)$")
_NODE_KEYS = {"name", "children", "child"}


@dataclass
class Tree:
    root: py_trees.behaviour.Behaviour
    name: str
    description: str
    files: list[str] = field(default_factory=list)


@dataclass(frozen=True)
class TreeParams:
    """A node's parameters as built: every value, and which of them the file set."""

    values: dict[str, Any]
    given: tuple[str, ...]
    spec: NodeSpec


@dataclass(frozen=True)
class _Built:
    """A node as the loader built it, for the blackboard check: where the file says it."""

    spec: NodeSpec
    remap: dict[str, str]
    doc: YamlDocument
    path: KeyPath


@dataclass
class _Scope:
    doc: YamlDocument
    parameters: dict[str, Any]
    remap: dict[str, str]
    stack: tuple[str, ...]
    xml: Definitions | None = None  # an XML file's BehaviorTrees, which includes name


class TreeLoader:
    def __init__(self, config: Config) -> None:
        self.config = config
        self.files: list[str] = []
        self.limits = ReadLimits.from_config(config.input)
        self.nodes = 0
        self.roots: tuple[Path, ...] = ()  # the folders includes may come from
        self.built: list[_Built] = []

    def load(self, path: str | Path) -> Tree:
        load_plugins()  # their keys too, before any remapping is checked
        path = Path(path)
        self.roots = (path.resolve().parent,
                      Path(str(resources.files("franklin_bt.trees"))).resolve())
        xml = read_xml_definitions(path, self.limits) if path.suffix.lower() == ".xml" \
            else None
        doc = xml.docs[xml.main] if xml else load_yaml_file(path, self.limits)
        top = self._top(doc)
        key = f"{path.resolve()}#{xml.main}" if xml else str(path.resolve())
        scope = _Scope(doc, self._parameters(doc, top, {}), {}, (key,), xml)
        root = self._node(top["root"], ("root",), scope, path.parent)
        self._check_keys()
        return Tree(root, top.get("name", path.stem), top.get("description", ""), self.files)

    def build_node(self, kind: str, params: dict[str, Any], source: str):
        """One node from its type and parameters, with every check a tree file's node
        gets but the blackboard's (franklin_bt.testing builds the node under test so)."""
        load_plugins()
        doc = load_yaml_text(yaml.safe_dump({kind: params or None}), source, self.limits)
        scope = _Scope(doc, {}, {}, (source,))
        return self._node(doc.data, (), scope, Path.cwd())

    def _check_keys(self) -> None:
        """Every key a node needs has a writer in the tree, or is the runner's."""
        written = set(RUNNER_KEYS)
        for built in self.built:
            written.update(built.remap.get(k, k) for k in built.spec.writes)
        for built in self.built:
            for key in built.spec.reads:
                name = built.remap.get(key, key)
                if name in written:
                    continue
                remapped = f" (its {key!r}, remapped)" if name != key else ""
                able = writers(key)
                hint = f"written by {', '.join(able)}" if able else \
                    "no registered node writes it"
                raise built.doc.error(built.path, f"{built.spec.name} reads {name!r}"
                                      f"{remapped}, which no node of this tree writes "
                                      f"({hint})")

    # -- file level ----------------------------------------------------------------

    def _top(self, doc: YamlDocument) -> dict[str, Any]:
        if doc.source not in self.files:
            self.files.append(doc.source)
        data = doc.data
        if not isinstance(data, dict):
            raise doc.error((), "expected a tree file: a mapping with version and root")
        allowed = {"version", "name", "description", "parameters", "root"}
        for key in data:
            if key not in allowed:
                raise doc.error((key,), "unknown key (expected one of: "
                                f"{', '.join(sorted(allowed))})")
        if data.get("version") != TREE_VERSION or isinstance(data.get("version"), bool):
            raise doc.error(("version",), f"expected {TREE_VERSION}, got {data.get('version')!r}")
        if "root" not in data:
            raise doc.error(("root",), "required key is missing")
        for key in ("name", "description"):
            if key in data and not isinstance(data[key], str):
                raise doc.error((key,), "expected text")
        return data

    def _parameters(self, doc: YamlDocument, top: dict[str, Any],
                    overrides: dict[str, Any]) -> dict[str, Any]:
        declared = top.get("parameters", {}) or {}
        if not isinstance(declared, dict):
            raise doc.error(("parameters",), "expected a mapping of name: value")
        out = dict(declared)
        for name, value in overrides.items():
            out[name] = value
        return out

    # -- nodes -----------------------------------------------------------------------

    def _node(self, value: Any, path: KeyPath, scope: _Scope, here: Path):
        doc = scope.doc
        if isinstance(value, str):
            value = {value: None}
        if not isinstance(value, dict) or not value:
            raise doc.error(path, "expected a node: a mapping with one key, its type")
        if "include" in value:
            return self._include(value, path, scope, here)
        node = self._typed_node(value, path, scope, here)
        node.tree_type = next(iter(value))  # its type as the tree file names it
        return node

    def _typed_node(self, value: dict[str, Any], path: KeyPath, scope: _Scope, here: Path):
        doc = scope.doc
        self.nodes += 1
        if self.nodes > self.config.input.tree_nodes:
            raise doc.error(path, f"more than {int(self.config.input.tree_nodes)} nodes "
                            "(input.tree_nodes)")
        if len(value) != 1:
            raise doc.error(path, f"a node has exactly one key, its type; got {', '.join(value)}")
        (kind, body), = value.items()
        spec = lookup(kind)
        if spec is None:
            near = closest(kind)
            hint = f" (closest: {', '.join(near)})" if near else ""
            unloaded = "".join(f"; {plugin.line()}" for plugin in broken())
            raise doc.error((*path, kind), f"unknown node {kind!r}{hint}{unloaded}")
        body = {} if body is None else body
        if not isinstance(body, dict):
            raise doc.error((*path, kind), "expected the node's parameters as a mapping")
        npath = (*path, kind)
        name = body.get("name", kind)
        if not isinstance(name, str):
            raise doc.error((*npath, "name"), "expected text")
        params = self._params(spec, body, npath, scope)
        node = self._build(spec, name, body, params, npath, scope, here)
        node.tree_params = TreeParams(dict(params), tuple(p.name for p in spec.params
                                                          if p.name in body), spec)
        self.built.append(_Built(spec, self._remap_for(spec, scope), doc, npath))
        return node

    def _build(self, spec: NodeSpec, name: str, body: dict[str, Any], params: dict[str, Any],
               npath: KeyPath, scope: _Scope, here: Path):
        doc, kind = scope.doc, spec.name
        if spec.kind == "composite":
            children = body.get("children")
            if not isinstance(children, list) or not children:
                raise doc.error((*npath, "children"), "a composite needs a list of children")
            built = [self._node(c, (*npath, "children", i), scope, here)
                     for i, c in enumerate(children)]
            return spec.factory(name, built, **params)
        if "children" in body:
            raise doc.error((*npath, "children"),
                            f"{kind} is not a composite: it takes no children")
        if spec.kind == "decorator":
            if "child" not in body:
                raise doc.error((*npath, "child"), "a decorator needs one child")
            child = self._node(body["child"], (*npath, "child"), scope, here)
            if "condition" in params:
                params["condition"] = self._condition(params["condition"],
                                                      (*npath, "condition"), scope, here)
            if isinstance(spec.factory, type):
                return spec.factory(name=name, child=child, params=params,
                                    remap=self._remap_for(spec, scope))
            return spec.factory(name, child, **params)
        if "child" in body:
            raise doc.error((*npath, "child"), f"{kind} is a leaf: it takes no child")
        return spec.factory(name, params=params, remap=self._remap_for(spec, scope))

    def _condition(self, value: Any, path: KeyPath, scope: _Scope, here: Path):
        node = self._node(value, path, scope, here)
        if not hasattr(node, "check"):
            raise scope.doc.error(path, "expected a condition node (GarageSeen, PillarsSeen, ...)")
        return node

    def _remap_for(self, spec: NodeSpec, scope: _Scope) -> dict[str, str]:
        keys = (*spec.reads, *spec.optional_reads, *spec.writes)
        return {k: v for k, v in scope.remap.items() if k in keys}

    def _params(self, spec: NodeSpec, body: dict[str, Any], path: KeyPath,
                scope: _Scope) -> dict[str, Any]:
        doc = scope.doc
        known = {p.name: p for p in spec.params}
        for key in body:
            if key in _NODE_KEYS:
                continue
            if key not in known:
                listed = ", ".join(sorted(known)) or "none"
                raise doc.error((*path, key), f"unknown parameter of {spec.name} "
                                f"(its parameters: {listed})")
        out = {}
        for p in spec.params:
            if p.name in body:
                value = self._resolve(body[p.name], (*path, p.name), scope)
            elif p.required:
                raise doc.error((*path, p.name), f"required parameter of {spec.name} is missing "
                                f"({_describe(p)})")
            else:
                value = self._default(p, (*path, p.name), doc)
            out[p.name] = self._check(p, value, (*path, p.name), doc) if p.type is not dict \
                else value
        return out

    def _resolve(self, value: Any, path: KeyPath, scope: _Scope) -> Any:
        if isinstance(value, str) and (m := _REFERENCE.match(value)):
            name = m.group(1)
            if name not in scope.parameters:
                known = ", ".join(sorted(scope.parameters)) or "none"
                raise scope.doc.error(path, f"${name} is not a parameter of this file "
                                      f"(declared: {known})")
            return scope.parameters[name]
        if isinstance(value, str) and value.startswith("config:"):
            try:
                return config_value(value, self.config)
            except AttributeError:
                name = value[len("config:"):]
                raise scope.doc.error(path, f"{name} is not a config parameter (franklin "
                                      f"config lists them){unloaded_section(name)}") from None
        return value

    def _default(self, p: Param, path: KeyPath, doc: YamlDocument) -> Any:
        try:
            return parameter_default(p, self.config)
        except AttributeError:  # a node whose config section is missing (a broken plugin's)
            raise doc.error(path, f"its default is {p.config_name}, which is not a config "
                            f"parameter{unloaded_section(p.config_name)}") from None

    def _check(self, p: Param, value: Any, path: KeyPath, doc: YamlDocument) -> Any:
        """A parameter whose default is a config parameter has that one's bounds: they are
        stated once, in the config file."""
        minimum, maximum = bounds(p, self.config)
        return check(doc, path, value, replace(p.field, minimum=minimum, maximum=maximum))

    # -- includes --------------------------------------------------------------------

    def _include(self, value: dict[str, Any], path: KeyPath, scope: _Scope, here: Path):
        doc = scope.doc
        allowed = {"include", "with", "remap", "name"}
        for key in value:
            if key not in allowed:
                raise doc.error((*path, key), f"unknown key of an include "
                                f"(expected: {', '.join(sorted(allowed))})")
        target = value["include"]
        if not isinstance(target, str):
            raise doc.error((*path, "include"), "expected the path of a tree file")
        sub_doc, stack_key, sub_here = self._include_target(target, path, scope, here)
        if stack_key in scope.stack:
            raise doc.error((*path, "include"), f"{target!r} includes itself")
        if len(scope.stack) > self.config.input.include_depth:
            raise doc.error((*path, "include"), f"includes nest deeper than "
                            f"{int(self.config.input.include_depth)} (input.include_depth)")
        top = self._top(sub_doc)
        overrides = value.get("with", {}) or {}
        if not isinstance(overrides, dict):
            raise doc.error((*path, "with"), "expected a mapping of parameter: value")
        declared = top.get("parameters", {}) or {}
        for key in overrides:
            if key not in declared:
                listed = ", ".join(sorted(declared)) or "none"
                raise doc.error((*path, "with", key), f"{target} has no parameter {key!r} "
                                f"(its parameters: {listed})")
        resolved = {k: self._resolve(v, (*path, "with", k), scope) for k, v in overrides.items()}
        remap = value.get("remap", {}) or {}
        if not isinstance(remap, dict):
            raise doc.error((*path, "remap"), "expected a mapping of key: new_key")
        for key, new in remap.items():
            if key not in KEYS:
                raise doc.error((*path, "remap", key), f"unknown blackboard key {key!r} "
                                f"(keys: {', '.join(sorted(KEYS))})")
            if not isinstance(new, str) or not new.isidentifier():
                raise doc.error((*path, "remap", key), "expected a key name")
        # An outer remapping applies to what the inner one maps to.
        merged = {k: scope.remap.get(v, v) for k, v in remap.items()}
        merged = {**scope.remap, **merged}
        sub = _Scope(sub_doc, self._parameters(sub_doc, top, resolved), merged,
                     (*scope.stack, stack_key), scope.xml)
        node = self._node(top["root"], ("root",), sub, sub_here)
        node.included_from = target  # drawn as a labelled group (tree_render)
        if "name" in value:
            if not isinstance(value["name"], str):
                raise doc.error((*path, "name"), "expected text")
            node.name = value["name"]
        return node


    def _include_target(self, target: str, path: KeyPath, scope: _Scope, here: Path
                        ) -> tuple[YamlDocument, str, Path]:
        """The included definition, its key against include loops, and the folder its own
        includes are relative to: a file beside this one, or a BehaviorTree of this XML."""
        doc = scope.doc
        if scope.xml is not None:
            if target not in scope.xml.docs:
                raise doc.error((*path, "include"), f"no BehaviorTree with ID {target!r} in "
                                f"this file (IDs: {', '.join(scope.xml.docs)})")
            return scope.xml.docs[target], f"{doc.source}#{target}", here
        if Path(target).is_absolute():
            raise doc.error((*path, "include"), f"{target!r} is an absolute path: include "
                            "a tree file by its path relative to this one, or NAME:PATH "
                            "of a collection")
        try:
            named = collection_file(target)
        except InputError as exc:
            raise doc.error((*path, "include"), str(exc).split(": ", 2)[-1]) from None
        if named is not None:
            self.roots = (*self.roots, named[0])  # its own includes may stay inside it
            file = named[1]
        else:
            file = (here / target).resolve()  # symlinks followed: where the file really is
        if not any(file.is_relative_to(root) for root in self.roots):
            raise doc.error((*path, "include"), f"{target!r} lies outside the tree's folder "
                            f"({self.roots[0]}) and the packaged trees")
        if not file.is_file():
            where = f"in {named[0]}" if named is not None else f"paths are relative to {here}"
            raise doc.error((*path, "include"), f"no such tree file {target!r} ({where})")
        if file.suffix.lower() == ".xml":
            raise doc.error((*path, "include"), "a YAML tree includes YAML files: export "
                            "the XML tree as YAML (franklin export)")
        return load_yaml_file(file, self.limits), str(file), file.parent


def _describe(p: Param) -> str:
    return "a node" if p.type is dict else p.field.describe()


def read_definitions(path: str | Path, config: Config) -> Definitions:
    """The files of a tree that loads (else InputError), as data: what export converts."""
    load_tree(path, config)
    limits = ReadLimits.from_config(config.input)
    if Path(path).suffix.lower() == ".xml":
        return read_xml_definitions(path, limits)
    return read_yaml_definitions(Path(path), limits)


def load_tree(path: str | Path, config: Config) -> Tree:
    """A built (not yet set-up) tree; raises InputError naming file, line and key."""
    try:
        return TreeLoader(config).load(path)
    except RecursionError:  # within the limits, but nested through includes past the stack
        raise InputError(str(path), "", "nodes nest too deeply through includes") from None
