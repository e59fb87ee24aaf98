"""A tree as the files that define it, before anything is built: the main definition and
every subtree it includes, each as plain data in the tree-file form (tree_file).

A YAML tree is one file per definition, an include naming a file by its path; a
BehaviorTree.CPP XML file holds every definition as a `<BehaviorTree ID=...>`, an include
naming one by its ID. Both read into `Definitions`, and both are written from them, so a
tree converts either way (`franklin export`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from franklin_bt.bt.tree_paths import include_file
from franklin_bt.core.yamlfile import ReadLimits, YamlDocument, load_yaml_file


@dataclass
class Definitions:
    """`docs[id]` holds one definition; `targets[id]` maps each include target written in
    it to the id of the definition it names."""

    main: str
    docs: dict[str, YamlDocument] = field(default_factory=dict)
    targets: dict[str, dict[str, str]] = field(default_factory=dict)

    def order(self) -> list[str]:
        """The main definition, then each subtree where it is first included."""
        seen: list[str] = []

        def visit(name: str) -> None:
            if name in seen:
                return
            seen.append(name)
            for include in includes(self.docs[name].data.get("root")):
                visit(self.targets[name][include["include"]])

        visit(self.main)
        return seen


def includes(node: Any):
    """Every include node under `node`, in file order."""
    if isinstance(node, dict):
        if "include" in node:
            yield node
            return
        for body in node.values():
            if isinstance(body, dict):
                for key in ("child", "condition"):
                    if key in body:
                        yield from includes(body[key])
                for child in body.get("children", ()) or ():
                    yield from includes(child)


def read_yaml_definitions(path: Path, limits: ReadLimits) -> Definitions:
    """A YAML tree and the files it includes, by their paths; each definition's id is its
    `name` (else its file's stem), made unique. Read after the tree loaded, so every
    include resolves."""
    ids: dict[Path, str] = {}
    out = Definitions(main="")

    def visit(file: Path) -> str:
        file = file.resolve()
        if file in ids:
            return ids[file]
        doc = load_yaml_file(file, limits)
        name = doc.data.get("name") if isinstance(doc.data.get("name"), str) else file.stem
        while name in out.docs:
            name += "_"
        ids[file] = name
        out.docs[name], out.targets[name] = doc, {}
        for include in includes(doc.data.get("root")):
            target = include["include"]
            out.targets[name][target] = visit(include_file(target, file.parent))
        return name

    out.main = visit(Path(path))
    return out


def yaml_texts(definitions: Definitions) -> dict[str, str]:
    """Each definition as the text of `<id>.yaml`, its includes naming those files; the
    main definition first."""
    return {f"{name}.yaml": yaml.safe_dump(
        _with_targets(definitions.docs[name].data, definitions.targets[name]),
        sort_keys=False, allow_unicode=True, width=92) for name in definitions.order()}


def write_yaml_definitions(definitions: Definitions, output: Path) -> list[Path]:
    """The main definition to `output`, each subtree beside it as `<id>.yaml`."""
    written = []
    for k, (name, text) in enumerate(yaml_texts(definitions).items()):
        path = output if k == 0 else output.parent / name
        path.write_text(text, encoding="utf-8")
        written.append(path)
    return written


def _with_targets(data: Any, targets: dict[str, str]) -> Any:
    """A copy of `data` whose includes name files `<id>.yaml`."""
    if isinstance(data, dict):
        if "include" in data:
            return {**data, "include": f"{targets[data['include']]}.yaml"}
        return {k: _with_targets(v, targets) for k, v in data.items()}
    if isinstance(data, list):
        return [_with_targets(v, targets) for v in data]
    return data
