"""Plugins as first-class as franklin's own nodes: their keys, their config section, a
clash or a broken import named in one line, and what validate, render, export and
`franklin nodes` say of every node.

Each plugin here is a real distribution on sys.path (a dist-info folder beside its
module), found through importlib.metadata as an installed one is.
"""

from __future__ import annotations

import json
import sys
import textwrap
from importlib import invalidate_caches
from pathlib import Path

import pytest
from py_trees.common import Status

from franklin_bt.bt import blackboard, registry
from franklin_bt.bt.tree_file import load_tree
from franklin_bt.cli import main
from franklin_bt.core import config as config_module
from franklin_bt.core.config import load_config
from franklin_bt.testing import Harness

COUNTER = '''
from py_trees.common import Status
from franklin_bt.behaviours.base import FranklinBehaviour
from franklin_bt.bt.blackboard import Key, declare_keys
from franklin_bt.bt.node_spec import Param
from franklin_bt.bt.registry import register

declare_keys({"ticks_counted": Key("int", "CountTicks", "ticks this leaf has run")})


@register
class CountTicks(FranklinBehaviour):
    """Succeeds after a number of ticks, counting them on its own key."""
    PARAMS = (Param("ticks", int, "count", "ticks to run", default="config:counter.ticks"),)
    WRITES = ("ticks_counted",)

    def initialise(self):
        self.bb.ticks_counted = 0

    def update(self):
        self.bb.ticks_counted += 1
        return Status.SUCCESS if self.bb.ticks_counted >= self.params["ticks"] \\
            else Status.RUNNING
'''

COUNTER_PARAMS = """
ticks: {min: 1, max: 100, value: 3, unit: count, why: "three ticks: long enough to see it run"}
"""


@pytest.fixture
def install(tmp_path, monkeypatch):
    """install(dist, files, entry_points): a distribution on sys.path, and the registry and
    plugin config sections loaded anew; all as before once the test ends."""
    registry.load_plugins()
    nodes, keys = dict(registry._NODES), dict(blackboard.KEYS)
    broken, loaded = list(registry._BROKEN), registry._loaded
    site = tmp_path / "site"
    added: list[str] = []

    def make(dist: str, files: dict[str, str], entry_points: dict[str, dict[str, str]]):
        info = site / f"{dist}-0.1.dist-info"
        info.mkdir(parents=True)
        (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: 0.1\n")
        (info / "entry_points.txt").write_text("".join(
            f"[{group}]\n" + "".join(f"{k} = {v}\n" for k, v in points.items()) + "\n"
            for group, points in entry_points.items()))
        for name, text in files.items():
            (site / name).parent.mkdir(parents=True, exist_ok=True)
            (site / name).write_text(textwrap.dedent(text))
            added.append(Path(name).with_suffix("").as_posix().replace("/", "."))
        if str(site) not in sys.path:
            monkeypatch.syspath_prepend(str(site))
        invalidate_caches()
        registry._loaded = False
        config_module.plugin_sections.cache_clear()

    yield make
    for module in added:
        sys.modules.pop(module.removesuffix(".__init__"), None)
    registry._NODES.clear()
    registry._NODES.update(nodes)
    registry._BROKEN[:] = broken
    registry._loaded = loaded
    blackboard.KEYS.clear()
    blackboard.KEYS.update(keys)
    config_module.plugin_sections.cache_clear()


def counter_plugin(install) -> None:
    install("franklin_counter", {"franklin_counter/__init__.py": "",
                                 "franklin_counter/leaves.py": COUNTER,
                                 "franklin_counter/params.yaml": COUNTER_PARAMS},
            {"franklin_bt.behaviours": {"counter": "franklin_counter.leaves"},
             "franklin_bt.params": {"counter": "franklin_counter:params.yaml"}})


def write(path: Path, text: str) -> Path:
    path.write_text(textwrap.dedent(text))
    return path


def franklin(capsys, *argv: str) -> tuple[int, str, list[str]]:
    """cli.main in this process: exit code, stdout, stderr lines."""
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err.splitlines()


def test_a_plugin_leaf_writes_its_own_key_and_reads_its_own_config_section(
        install, tmp_path, capsys):
    counter_plugin(install)
    tree = write(tmp_path / "count.yaml", "version: 1\nroot: CountTicks\n")
    assert franklin(capsys, "validate", str(tree))[0] == 0
    config = load_config()
    assert config.counter.ticks == 3
    h = Harness(load_tree(tree, config).root, config)
    assert h.tick(2) == Status.RUNNING
    assert h.tick() == Status.SUCCESS and h.read("ticks_counted") == 3
    # The section is overridden as franklin's own are, and checked as they are.
    override = write(tmp_path / "mine.yaml", "counter: {ticks: 5}\n")
    config = load_config(override)
    assert load_tree(tree, config).root.params == {"ticks": 5}
    bad = write(tmp_path / "bad.yaml", "robot: {radius: 0.18}\ncounter: {ticks: 0}\n")
    code, _, err = franklin(capsys, "--config", str(bad), "validate", str(tree))
    assert code == 2 and len(err) == 1
    assert "bad.yaml:2: counter.ticks: expected at least 1" in err[0]


def test_a_node_name_another_package_holds_is_refused_naming_both(install, tmp_path, capsys):
    install("franklin_beeps", {"franklin_beeps.py": '''
        from py_trees.common import Status
        from franklin_bt.behaviours.base import FranklinBehaviour
        from franklin_bt.bt.registry import register

        @register
        class Boop(FranklinBehaviour):
            """A sound of its own."""
            def update(self):
                return Status.SUCCESS

        @register
        class Beep(FranklinBehaviour):
            """Franklin has one already."""
            def update(self):
                return Status.SUCCESS
        '''}, {"franklin_bt.behaviours": {"beeps": "franklin_beeps"}})
    code, _, err = franklin(capsys, "validate", "park_visible")
    assert code == 0  # franklin's own trees are untouched; the plugin is set aside, said once
    assert len(err) == 1 and "franklin_beeps" in err[0] and "franklin_bt" in err[0]
    assert "'Beep'" in err[0]
    assert registry.lookup("Beep").package == "franklin_bt" and registry.lookup("Boop") is None
    tree = write(tmp_path / "boop.yaml", "version: 1\nroot: Boop\n")
    code, _, err = franklin(capsys, "validate", str(tree))
    assert code == 2 and len(err) == 1
    assert "boop.yaml:2: root.Boop: unknown node 'Boop'" in err[0]
    assert "franklin_beeps" in err[0] and "already franklin_bt's" in err[0]


def test_a_plugin_that_fails_to_import_is_named_and_breaks_nothing_else(
        install, tmp_path, capsys):
    install("franklin_broken", {"franklin_broken.py": "import a_module_nobody_installed\n"},
            {"franklin_bt.behaviours": {"broken": "franklin_broken"}})
    code, out, err = franklin(capsys, "validate", "park_visible")
    assert code == 0 and "valid" in out
    assert len(err) == 1 and "franklin_broken" in err[0] and "ModuleNotFoundError" in err[0]
    tree = write(tmp_path / "t.yaml", "version: 1\nroot: SpinTwice\n")
    code, _, err = franklin(capsys, "validate", str(tree))
    assert code == 2 and len(err) == 1
    assert "unknown node 'SpinTwice'" in err[0] and "franklin_broken" in err[0]
    code, out, _ = franklin(capsys, "nodes", "--json")
    listed = json.loads(out)["broken"]
    assert code == 0 and [b["package"] for b in listed] == ["franklin_broken"]
    assert "a_module_nobody_installed" in listed[0]["reason"]


@pytest.mark.parametrize(("leaves", "says"), [
    ("declare_keys({'pose': Key('str', 'Mine', 'not the pose')})",
     "blackboard key 'pose' of franklin_clash is already declared by franklin_bt"),
    ("@register\nclass Teleport(FranklinBehaviour):\n    '''Moves the pose.'''\n"
     "    WRITES = ('pose',)\n",
     "Teleport of franklin_clash writes 'pose', which Localise (franklin_bt) owns"),
])
def test_a_key_is_declared_once_and_written_by_its_owner_only(install, capsys, leaves, says):
    install("franklin_clash", {"franklin_clash.py": (
        "from franklin_bt.behaviours.base import FranklinBehaviour\n"
        "from franklin_bt.bt.blackboard import Key, declare_keys\n"
        "from franklin_bt.bt.registry import register\n" + leaves)},
        {"franklin_bt.behaviours": {"clash": "franklin_clash"}})
    code, _, err = franklin(capsys, "validate", "park_visible")
    assert code == 0 and len(err) == 1 and says in err[0]
    assert blackboard.KEYS["pose"].package == "franklin_bt"
    assert registry.lookup("Teleport") is None


def test_a_broken_config_section_is_named_where_it_is_used(install, tmp_path, capsys):
    install("franklin_counter", {"franklin_counter/__init__.py": "",
                                 "franklin_counter/leaves.py": COUNTER,
                                 "franklin_counter/params.yaml": "ticks: {value: 3}\n"},
            {"franklin_bt.behaviours": {"counter": "franklin_counter.leaves"},
             "franklin_bt.params": {"counter": "franklin_counter:params.yaml"}})
    mine = write(tmp_path / "mine.yaml", "counter: {ticks: 4}\n")
    code, _, err = franklin(capsys, "--config", str(mine), "validate", "park_visible")
    assert code == 2 and len(err) == 1
    assert "mine.yaml:1: counter: the section of plugin franklin_counter is not loaded" in err[0]
    assert "params.yaml:1: ticks: a parameter needs exactly value, unit, why" in err[0]
    tree = write(tmp_path / "count.yaml", "version: 1\nroot: CountTicks\n")
    code, _, err = franklin(capsys, "validate", str(tree))
    assert code == 2 and len(err) == 1
    assert "count.yaml:2: root.CountTicks.ticks: its default is counter.ticks, which is not " \
        "a config parameter; the section of plugin franklin_counter is not loaded" in err[0]


def test_validate_names_a_key_no_node_of_the_tree_writes_and_who_could(tmp_path, capsys):
    tree = write(tmp_path / "t.yaml", """
        version: 1
        root:
          Sequence:
            children:
              - Localise
              - Perceive
              - GoToGoal
        """)
    code, _, err = franklin(capsys, "validate", str(tree))
    assert code == 2 and len(err) == 1
    assert "t.yaml:8: root.Sequence.children[2].GoToGoal: GoToGoal reads 'goal', which no " \
           "node of this tree writes (written by SetApproachGoal)" in err[0]
    remapped = write(tmp_path / "sub.yaml", "version: 1\nroot: AtGoal\n")
    tree = write(tmp_path / "r.yaml", """
        version: 1
        root:
          Sequence:
            children:
              - Localise
              - Perceive
              - SetApproachGoal
              - include: sub.yaml
                remap: {goal: parking_goal}
        """)
    code, _, err = franklin(capsys, "validate", str(tree))
    assert code == 2 and f"{remapped}:2: root.AtGoal: AtGoal reads 'parking_goal' (its " \
        "'goal', remapped)" in err[0]
    # The runner's keys (bumper, button, cmd_sent, ...) need no node.
    assert franklin(capsys, "validate", str(write(tmp_path / "w.yaml",
                                                      "version: 1\nroot: WaitForButton\n")))[0] == 0


def test_render_shows_each_nodes_type_and_parameters(tmp_path, capsys, config):
    tree = write(tmp_path / "t.yaml", """
        version: 1
        root:
          Sequence:
            name: Sense and look
            children:
              - Localise
              - Perceive
              - SearchRotate: {name: Look for it, step: 30}
        """)
    code, out, _ = franklin(capsys, "render", str(tree), "--format", "ascii")
    assert code == 0
    assert "{-} Sense and look (Sequence, M)" in out
    assert "--> Look for it (SearchRotate)  {step: 30 deg}" in out
    assert "max_steps" not in out
    out = franklin(capsys, "render", str(tree), "--format", "ascii", "--params", "all")[1]
    assert f"step: 30 deg, max_steps: {config.behaviours.search_max_steps}, settle: 0.15 s" in out
    out = franklin(capsys, "render", str(tree), "--format", "ascii", "--params", "none")[1]
    assert "--> Look for it (SearchRotate)\n" in out
    out = franklin(capsys, "render", str(tree), "--format", "dot")[1]
    assert 'label="Look for it (SearchRotate)\\nstep: 30 deg"' in out


def test_the_nodes_model_gives_each_port_its_bounds_and_whether_it_is_required(tmp_path,
                                                                                capsys):
    import xml.etree.ElementTree as ET

    tree = write(tmp_path / "t.yaml", "version: 1\nroot:\n  Sequence:\n    children:\n"
                 "      - Localise\n      - Perceive\n      - TurnBy: {angle: 90}\n"
                 "      - SearchRotate\n")
    assert franklin(capsys, "export", str(tree), "-o", str(tmp_path / "t.xml"))[0] == 0
    models = ET.parse(tmp_path / "t.xml").getroot().find("TreeNodesModel")
    port = {(m.get("ID"), p.get("name")): p.text for m in models for p in m}
    assert port["TurnBy", "angle"] == "how far to turn [deg]; at least -360 and at most 360; " \
        "required"
    assert "at least 1 and at most 90; default from behaviours.search_step" in \
        port["SearchRotate", "step"]


def test_nodes_lists_every_registered_node_with_its_parameters_and_keys(capsys, config):
    code, out, _ = franklin(capsys, "nodes", "--json")
    data = json.loads(out)
    assert code == 0
    entries = {n["name"]: n for n in data["nodes"]}
    assert set(entries) == set(registry.nodes())
    for entry in entries.values():
        assert set(entry) >= {"kind", "package", "doc", "params", "reads", "writes"}
        assert entry["doc"] and entry["package"]
        for p in entry["params"]:
            assert set(p) >= {"type", "unit", "default", "minimum", "maximum", "required"}
    step = next(p for p in entries["SearchRotate"]["params"] if p["name"] == "step")
    assert step == {"name": "step", "type": "number", "unit": "deg",
                    "doc": step["doc"], "required": False,
                    "default": config.behaviours.search_step,
                    "config": "behaviours.search_step", "minimum": 1.0, "maximum": 90.0,
                    "choices": []}
    assert entries["Perceive"]["optional_reads"] == ["hazards", "looks"]
    assert "pose" in entries["Localise"]["writes"]
    assert {k["name"] for k in data["keys"]} == set(blackboard.KEYS)
    text = franklin(capsys, "nodes")[1]
    assert "TurnBy  [behaviour, franklin_bt]  Turn in place by an angle" in text
    assert "    angle: number, deg, required, -360..360. how far to turn" in text


def test_a_tree_anywhere_includes_the_packaged_subtrees_by_collection_name(tmp_path, capsys,
                                                                         config):
    tree = write(tmp_path / "mine.yaml", """
        version: 1
        root:
          Sequence:
            name: Mine
            children:
              - Localise
              - Perceive
              - include: franklin:subtrees/reach_entrance.yaml
              - include: franklin:subtrees/park
        """)
    loaded = load_tree(tree, config)
    assert [c.name for c in loaded.root.children[2:]] == ["Reach the entrance", "Park in time"]
    code = franklin(capsys, "export", str(tree), "-o", str(tmp_path / "out/mine.yaml"))[0]
    assert code == 0 and load_tree(tmp_path / "out/mine.yaml", config).name == "mine"
    for target, says in (("nowhere:park.yaml", "no tree collection 'nowhere' (collections: "
                          "franklin"),
                         ("franklin:../bt/tree_file.py", "lies outside the tree's folder"),
                         ("franklin:subtrees/none.yaml", "no such tree file")):
        bad = write(tmp_path / "bad.yaml", f"version: 1\nroot:\n  include: {target}\n")
        code, _, err = franklin(capsys, "validate", str(bad))
        assert code == 2 and len(err) == 1 and "bad.yaml:3: root.include" in err[0], err
        assert says in err[0], err
    assert franklin(capsys, "validate", "franklin:park_visible")[0] == 0
