"""The layers hold: every import, top-level or inside a function, and every module named
to import_module, goes to the module's own layer or one below; no module imports itself
round a circle.

    core <- skills <- robot <- robot.sim, bt <- behaviours, viz <- missions, testing
         <- bench <- cli
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
# Source folders and the package each installs as (pyproject.toml's package-dir).
FOLDERS = {"franklin_bt": "franklin_bt", "behaviours": "franklin_bt.behaviours",
           "robot": "franklin_bt.robot"}
LAYERS = (  # (package prefix, rank): a module may import ranks up to its own
    ("franklin_bt.core", 0), ("franklin_bt.skills", 1), ("franklin_bt.robot.sim", 3),
    ("franklin_bt.robot", 2), ("franklin_bt.bt", 3), ("franklin_bt.behaviours", 4),
    ("franklin_bt.viz", 4), ("franklin_bt.missions", 5), ("franklin_bt.testing", 5),
    ("franklin_bt.bench", 6),
    ("franklin_bt.cli", 7), ("franklin_bt", 0))


def source_modules() -> dict[str, Path]:
    modules = {}
    for folder, package in FOLDERS.items():
        for path in (ROOT / folder).rglob("*.py"):
            parts = list(path.relative_to(ROOT / folder).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            modules[".".join([package, *parts])] = path
    return modules


MODULES = source_modules()


def imported(module: str, path: Path) -> set[str]:
    """The project's modules that `module` imports, however it does it."""
    tree = ast.parse(path.read_text(), str(path))
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, base] if base else anchor)
            submodules = {f"{base}.{alias.name}" for alias in node.names}
            names.update(submodules & MODULES.keys())
            if not submodules <= MODULES.keys():  # names defined in `base` itself
                names.add(base)
        elif isinstance(node, ast.Call) and getattr(node.func, "id", getattr(
                node.func, "attr", None)) in ("import_module", "__import__") and node.args \
                and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value,
                                                                          str):
            names.add(node.args[0].value)
    found = set()
    for name in names:
        while name and name not in MODULES:
            name = name.rpartition(".")[0]
        if name and name != module and name != "franklin_bt":
            found.add(name)
    return found


GRAPH = {module: imported(module, path) for module, path in MODULES.items()}


def rank(module: str) -> tuple[str, int]:
    for prefix, value in LAYERS:
        if module == prefix or module.startswith(prefix + "."):
            return prefix, value
    raise AssertionError(f"{module} is in no layer")


def test_every_import_goes_down_the_layers():
    upward = []
    for module, targets in GRAPH.items():
        layer, level = rank(module)
        for target in targets:
            target_layer, target_level = rank(target)
            if target_layer != layer and target_level >= level:
                upward.append(f"{module} -> {target}")
    assert not upward, "imports against the layers:\n" + "\n".join(sorted(upward))


def test_no_import_cycles():
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    cycles: list[list[str]] = []

    def visit(node: str) -> None:  # Tarjan's strongly connected components
        index[node] = low[node] = len(index)
        stack.append(node)
        for target in GRAPH[node]:
            if target not in index:
                visit(target)
                low[node] = min(low[node], low[target])
            elif target in stack:
                low[node] = min(low[node], index[target])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                cycles.append(sorted(component))

    for module in GRAPH:
        if module not in index:
            visit(module)
    assert not cycles, f"import cycles: {cycles}"


def test_the_core_package_is_a_handful_of_modules_beside_its_sub_packages():
    top = [p for p in (ROOT / "franklin_bt").glob("*.py")]
    assert len(top) <= 8, sorted(p.name for p in top)


@pytest.mark.parametrize("module", ["franklin_bt.bt.registry", "franklin_bt.bt.tree_file"])
def test_the_tree_loader_names_no_module_of_the_leaves(module):
    assert not any(rank(t)[0] == "franklin_bt.behaviours" for t in GRAPH[module])


def test_each_blackboard_key_is_written_only_by_its_owner():
    """KEYS names each key's writer; no node of the registry writes a key it does not own
    (`the active leaf` keys excepted: whichever leaf runs writes them, one at a time), and
    every key a node reads or writes is declared."""
    from franklin_bt.bt.blackboard import KEYS
    from franklin_bt.bt.registry import nodes

    strays = [f"{name} writes {key} (owner: {KEYS[key].owner})"
              for name, spec in nodes().items() for key in spec.writes
              if not KEYS[key].written_by(name)]
    assert not strays, strays
    undeclared = [(name, key) for name, spec in nodes().items()
                  for key in (*spec.reads, *spec.optional_reads, *spec.writes) if key not in KEYS]
    assert not undeclared
