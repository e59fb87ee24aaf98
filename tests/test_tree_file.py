"""Tree files: what loads, and every way a bad one is refused before anything runs."""

from __future__ import annotations

import textwrap

import py_trees
import pytest
from py_trees.common import Status

from franklin_bt.bt.registry import nodes
from franklin_bt.bt.tree_file import load_tree
from franklin_bt.bt.tree_paths import packaged_trees, resolve_tree
from franklin_bt.core.errors import InputError


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def names(root):
    return [n.name for n in root.iterate()]


@pytest.mark.parametrize("tree", ["park_visible", "find_and_park", "park_with_obstacles"])
def test_packaged_trees_load(tree, config):
    loaded = load_tree(resolve_tree(tree), config)
    assert {"Localise", "Perceive", "BumperGuard", "WaitForButton", "Park"} <= \
        set(names(loaded.root))
    assert len(loaded.files) >= 3  # shared subtrees are included, not copied


def test_the_three_variants_are_shipped():
    assert {"park_visible", "find_and_park", "park_with_obstacles"} <= set(packaged_trees())


def test_include_with_overrides_and_remap(tmp_path, config):
    write(tmp_path, "sub.yaml", """
        version: 1
        parameters: {step: 20.0}
        root:
          Sequence:
            children:
              - SearchRotate: {step: $step}
              - SetApproachGoal
        """)
    main = write(tmp_path, "main.yaml", """
        version: 1
        root:
          Sequence:
            children:
              - Localise
              - Perceive
              - include: sub.yaml
                name: Find
                with: {step: 35.0}
                remap: {goal: parking_goal}
        """)
    find = load_tree(main, config).root.children[2]
    assert find.name == "Find"
    search, approach = find.children
    assert search.params["step"] == 35.0
    assert search.params["max_steps"] == config.behaviours.search_max_steps  # config default
    assert approach.bb.remappings["/goal"].lstrip("/") == "parking_goal"


def test_decorators_and_composites_from_py_trees(tmp_path, config):
    path = write(tmp_path, "t.yaml", """
        version: 1
        root:
          Parallel:
            policy: success_on_one
            children:
              - Localise
              - Perceive
              - Retry: {num_failures: 2, child: GarageSeen}
              - Inverter: {child: GateKnown}
              - OneShot: {child: Stop}
              - EternalGuard:
                  condition: {PillarsSeen: {count: 1}}
                  child: {TurnBy: {angle: 10}}
              - Timeout: {duration: 5, child: WaitForButton}
        """)
    root = load_tree(path, config).root
    kinds = [type(c).__name__ for c in root.children[2:]]
    assert kinds == ["Retry", "Inverter", "OneShot", "EternalGuard", "ClockTimeout"]


BAD = [
    ("root: {Stop: {}}\n", r"t.yaml:\d+: version: expected 1"),
    ("version: 1\nroot:\n  TurnBye: {angle: 3}\n", r"t.yaml:3: root.TurnBye: unknown node "
     r"'TurnBye' \(closest: TurnBy"),
    ("version: 1\nroot:\n  TurnBy: {angle: fast}\n",
     r"t.yaml:3: root.TurnBy.angle: expected a number in deg, got 'fast'"),
    ("version: 1\nroot:\n  TurnBy: {angle: 400}\n",
     r"root.TurnBy.angle: expected at most 360 deg"),
    ("version: 1\nroot:\n  TurnBy: {}\n", r"root.TurnBy.angle: required parameter of TurnBy"),
    ("version: 1\nroot:\n  TurnBy: {angle: 3, speed: 2}\n",
     r"root.TurnBy.speed: unknown parameter of TurnBy \(its parameters: angle\)"),
    ("version: 1\nroot:\n  SearchRotate: {max_steps: 2.5}\n",
     r"max_steps: expected a whole number"),
    ("version: 1\nroot:\n  Beep: {sound: trumpet}\n", r"sound: expected one of on, off"),
    ("version: 1\nroot:\n  Sequence: {children: []}\n",
     r"root.Sequence.children: a composite needs"),
    ("version: 1\nroot:\n  Retry: {num_failures: 2}\n",
     r"root.Retry.child: a decorator needs one child"),
    ("version: 1\nroot:\n  Stop: {child: Beep}\n", r"root.Stop.child: Stop is a leaf"),
    ("version: 1\nroot:\n  TurnBy: {angle: $turn}\n", r"\$turn is not a parameter of this file"),
    ("version: 1\nroot:\n  Stop: {}\n  Beep: {}\n", r"a node has exactly one key"),
    ("version: 1\nroot:\n  include: missing.yaml\n",
     r"root.include: no such tree file 'missing.yaml'"),
    ("version: 1\nroot:\n  EternalGuard: {condition: Stop, child: Beep}\n",
     r"expected a condition node"),
    ("version: 1\nroot: !!python/object/apply:os.system [ls]\n", r"unsupported YAML tag"),
    ("version: 1\nroots: {Stop: {}}\n", r"t.yaml:2: roots: unknown key"),
]


@pytest.mark.parametrize(("text", "message"), BAD)
def test_bad_tree_is_refused_with_file_line_and_key(tmp_path, config, text, message):
    path = write(tmp_path, "t.yaml", text)
    with pytest.raises(InputError, match=message) as info:
        load_tree(path, config)
    assert "\n" not in str(info.value)


def test_include_errors_name_the_including_line(tmp_path, config):
    write(tmp_path, "sub.yaml", "version: 1\nparameters: {step: 1.0}\nroot: Stop\n")
    main = write(tmp_path, "main.yaml", "version: 1\nroot:\n  include: sub.yaml\n"
                 "  with: {stride: 2}\n")
    with pytest.raises(InputError, match=r"main.yaml:4: root.with.stride: sub.yaml has no "
                                         r"parameter 'stride' \(its parameters: step\)"):
        load_tree(main, config)
    write(tmp_path, "loop.yaml", "version: 1\nroot:\n  include: loop.yaml\n")
    with pytest.raises(InputError, match="includes itself"):
        load_tree(tmp_path / "loop.yaml", config)
    remap = write(tmp_path, "r.yaml", "version: 1\nroot:\n  include: sub.yaml\n"
                  "  remap: {gaol: x}\n")
    with pytest.raises(InputError, match="unknown blackboard key 'gaol'"):
        load_tree(remap, config)


def test_timeout_follows_the_injected_clock(tmp_path, config):
    from franklin_bt.testing import Harness
    path = write(tmp_path, "t.yaml", "version: 1\nroot:\n  Timeout: {duration: 1.0, "
                 "child: WaitForButton}\n")
    h = Harness(load_tree(path, config).root, config)
    assert h.tick(10) == Status.RUNNING  # 1.0 s of scripted time
    assert h.tick(2) == Status.FAILURE


def test_other_packages_can_register_behaviours(tmp_path, config):
    from franklin_bt.behaviours.base import FranklinBehaviour
    from franklin_bt.bt.node_spec import Param
    from franklin_bt.bt.registry import register

    @register
    class Wave(FranklinBehaviour):
        """A behaviour from another package."""
        PARAMS = (Param("times", int, "count", "how often", default=1, minimum=1),)

        def update(self):
            return py_trees.common.Status.SUCCESS

    assert "Wave" in nodes()
    path = write(tmp_path, "t.yaml", "version: 1\nroot:\n  Wave: {times: 3}\n")
    assert load_tree(path, config).root.params == {"times": 3}


def test_every_registered_node_is_documented():
    for name, spec in nodes().items():
        assert spec.doc, name
        for p in spec.params:
            # A number has a unit; flags, names and nodes are unitless.
            assert p.doc and (p.unit or p.type in (bool, str, dict)), (name, p.name)


def test_entry_point_modules_are_imported_into_the_registry(monkeypatch, tmp_path, config):
    import sys
    from importlib.metadata import EntryPoint

    from franklin_bt.bt import registry

    module = tmp_path / "franklin_extra_leaves.py"
    module.write_text(
        "from py_trees.common import Status\n"
        "from franklin_bt.behaviours.base import FranklinBehaviour\n"
        "from franklin_bt.bt.registry import register\n\n"
        "@register\nclass Dance(FranklinBehaviour):\n"
        "    '''Dances.'''\n"
        "    def update(self):\n        return Status.SUCCESS\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    point = EntryPoint("extra", "franklin_extra_leaves", registry.ENTRY_POINT_GROUP)
    monkeypatch.setattr(registry, "entry_points",
                        lambda group: [point] if group == registry.ENTRY_POINT_GROUP else [])
    monkeypatch.setattr(registry, "_loaded", False)
    assert "Dance" in registry.nodes()
    tree = write(tmp_path, "t.yaml", "version: 1\nroot: Dance\n")
    assert load_tree(tree, config).root.name == "Dance"
    sys.modules.pop("franklin_extra_leaves", None)
