"""Trees as BehaviorTree.CPP v4 XML: export, the same tree read back, the real BT.CPP
loading what we write, and XML errors that name the file and line."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import pytest

from franklin_bt.bt.tree_file import load_tree, read_definitions
from franklin_bt.bt.tree_paths import packaged_trees, resolve_tree
from franklin_bt.bt.tree_sources import write_yaml_definitions
from franklin_bt.bt.tree_xml import write_xml
from franklin_bt.core.errors import InputError

_PLAIN = (int, float, str, bool)


def signature(node) -> tuple:
    """What makes a built node the node it is: its class, name, parameters, memory and
    policy, its blackboard remappings, and its children's signatures."""
    fields = {k: v for k, v in vars(node).items() if isinstance(v, _PLAIN) and
              k in ("name", "memory", "duration", "retries", "num_failures", "num_success")}
    params = getattr(node, "params", None)
    policy = type(getattr(node, "policy", None)).__name__
    remap = dict(getattr(getattr(node, "bb", None), "remappings", {}) or {})
    return (type(node).__name__, tuple(sorted(fields.items())),
            tuple(sorted((params or {}).items())), policy, tuple(sorted(remap.items())),
            tuple(signature(c) for c in node.children))


def exported(name: str, config, folder):
    path = folder / f"{name}.xml"
    path.write_text(write_xml(read_definitions(resolve_tree(name), config), config))
    return path


@pytest.mark.parametrize("name", packaged_trees())
def test_yaml_to_xml_to_yaml_is_the_same_tree(name, config, tmp_path):
    yaml_tree = load_tree(resolve_tree(name), config)
    xml_path = exported(name, config, tmp_path)
    xml_tree = load_tree(xml_path, config)
    assert signature(xml_tree.root) == signature(yaml_tree.root)
    assert xml_tree.name == yaml_tree.name
    back = tmp_path / "yaml" / f"{name}.yaml"
    back.parent.mkdir()
    write_yaml_definitions(read_definitions(xml_path, config), back)
    assert signature(load_tree(back, config).root) == signature(yaml_tree.root)
    # And once more to XML: the same text, so nothing drifts with each conversion.
    again = write_xml(read_definitions(back, config), config)
    assert again == xml_path.read_text()


def test_the_xml_uses_bt_cpp_s_names_ports_and_subtrees(config, tmp_path):
    root = ET.parse(exported("park_with_obstacles", config, tmp_path)).getroot()
    assert root.get("BTCPP_format") == "4"
    assert root.get("main_tree_to_execute") == "park_with_obstacles"
    trees = {t.get("ID"): t for t in root.iter("BehaviorTree")}
    assert set(trees) == {"park_with_obstacles", "find_garage", "reach_entrance",
                          "see_the_gate", "park"}
    main = trees["park_with_obstacles"][0]
    assert main.tag == "ReactiveSequence" and main.get("name") == "Franklin"
    subtrees = {s.get("ID"): s for s in root.iter("SubTree") if s.get("_autoremap")}
    assert subtrees["reach_entrance"].get("recoveries") == "3"
    timeout = trees["find_garage"][0]
    assert timeout.tag == "Timeout" and timeout.get("msec") == str(
        round(config.behaviours.find_time_limit * 1000))
    assert timeout[0].tag == "Fallback"  # Selector with memory
    search = next(trees["find_garage"].iter("SearchRotate"))
    assert search.get("step") == "{step}"  # the subtree's parameter, as a BT.CPP port
    models = {m.get("ID"): m for m in root.find("TreeNodesModel")}
    port = next(p for p in models["SearchRotate"] if p.get("name") == "step")
    assert port.get("type") == "double" and port.get("default") == \
        str(config.behaviours.search_step) and "deg" in port.text
    assert models["Recovery"].tag == "Control" and models["GarageSeen"].tag == "Condition"
    step = next(p for p in models["find_garage"] if p.get("name") == "step")
    assert step.get("default") == "20.0"


# -- the real BehaviorTree.CPP -----------------------------------------------------

def bt_cpp_view(xml_text: str) -> tuple[str, dict[str, set[str]], list[tuple[str, str]]]:
    """The XML as the bindings can load it, what each of our nodes was given, and what was
    changed. The bindings register nodes without ports, so franklin's own nodes lose their
    attributes (kept for the check against the TreeNodesModel), and they register no
    control node, so franklin's Recovery is loaded as a Fallback of the same children."""
    from franklin_bt.bt.btcpp_nodes import BTCPP_IDS

    root = ET.fromstring(xml_text)
    models = {m.get("ID"): m for m in root.find("TreeNodesModel")}
    given: dict[str, set[str]] = {}
    changed: list[tuple[str, str]] = []
    for tree in root.iter("BehaviorTree"):
        for element in tree.iter():
            if element is tree or element.tag in BTCPP_IDS or element.tag == "SubTree":
                continue
            given.setdefault(element.tag, set()).update(k for k in element.attrib
                                                        if k != "name")
            for key in [k for k in element.attrib if k != "name"]:
                del element.attrib[key]
            if models[element.tag].tag == "Control":
                changed.append((element.tag, "Fallback"))
                element.tag = "Fallback"
    root.remove(root.find("TreeNodesModel"))
    return ET.tostring(root, "unicode"), given, changed


def bt_cpp_factory(bt, xml_text: str):
    """A BT.CPP factory with every action, condition and decorator of the file's
    TreeNodesModel registered under its ID."""
    factory = bt.BehaviorTreeFactory()
    status = bt.NodeStatus.SUCCESS
    for model in ET.fromstring(xml_text).find("TreeNodesModel"):
        if model.tag == "Condition":
            factory.register_simple_condition(model.get("ID"), lambda _n: status)
        elif model.tag == "Action":
            factory.register_simple_action(model.get("ID"), lambda _n: status)
        elif model.tag == "Decorator":
            factory.register_simple_decorator(model.get("ID"), lambda s, _n: s)
    return factory


@pytest.mark.parametrize("name", packaged_trees())
def test_bt_cpp_loads_every_exported_tree(name, config, tmp_path):
    bt = pytest.importorskip("behaviortreepy", reason="the groot extra (behaviortreepy, "
                             "BehaviorTree.CPP's bindings) is not installed")
    text = exported(name, config, tmp_path).read_text()
    root = ET.fromstring(text)
    models = {m.get("ID"): m for m in root.find("TreeNodesModel")}
    loadable, given, changed = bt_cpp_view(text)
    assert changed in ([], [("Recovery", "Fallback")] * len(changed))
    tree = bt_cpp_factory(bt, text).create_tree_from_text(loadable)  # BT.CPP's checks
    assert tree.root_node().name() == "Franklin"
    for node_id, attributes in given.items():  # ours: against the TreeNodesModel
        ports = {p.get("name") for p in models[node_id] if p.tag == "input_port"}
        assert attributes <= ports, (node_id, attributes - ports)
    for subtree in root.iter("SubTree"):
        ports = {p.get("name") for p in models.get(subtree.get("ID"), ())}
        ours = {k for k in subtree.attrib if k not in ("ID", "name", "_autoremap")}
        assert ours <= ports | {"goal", "garage", "map"}, ours - ports


def test_bt_cpp_refuses_a_port_its_node_lacks(config, tmp_path):
    """The check is the real one: BT.CPP's Timeout has msec, not duration."""
    bt = pytest.importorskip("behaviortreepy", reason="the groot extra is not installed")
    text = exported("park_visible", config, tmp_path).read_text()
    factory = bt_cpp_factory(bt, text)
    loadable, _, _ = bt_cpp_view(text)
    factory.create_tree_from_text(loadable)
    broken, _, _ = bt_cpp_view(re.sub(r'msec="(\d+)"', r'duration="\1"', text, count=1))
    with pytest.raises(RuntimeError, match="duration"):
        factory.create_tree_from_text(broken)


# -- errors ------------------------------------------------------------------------

def write(tmp_path, body: str, models: str = "") -> str:
    path = tmp_path / "tree.xml"
    path.write_text('<root BTCPP_format="4" main_tree_to_execute="t">\n'
                    f'<BehaviorTree ID="t">\n{body}\n</BehaviorTree>\n'
                    f"<TreeNodesModel>{models}</TreeNodesModel>\n</root>\n")
    return str(path)


@pytest.mark.parametrize(("body", "line", "says"), [
    ("<Sequence>\n<Localise/>\n<Fly/>\n</Sequence>", 5, "unknown node 'Fly'"),
    ("<Sequence>\n<SearchRotate step='fast'/>\n</Sequence>", 4, "expected a number in deg"),
    ("<Sequence>\n<SearchRotate speed='1'/>\n</Sequence>", 4, "unknown parameter"),
    ("<Selector>\n<Localise/>\n</Selector>", 3, "Fallback"),
    ("<Timeout msec='soon'>\n<Localise/>\n</Timeout>", 3, "whole number"),
    ("<Parallel success_count='2'>\n<Localise/>\n</Parallel>", 3, "success_count"),
    ("<Sequence>\n<SubTree ID='nowhere'/>\n</Sequence>", 4, "no BehaviorTree with ID"),
    ("<Inverter>\n<Localise/>\n<Perceive/>\n</Inverter>", 3, "exactly one child"),
    ("<Sequence>\n<Localise>\n</Sequence>", 5, "not valid XML"),
])
def test_a_bad_xml_tree_names_the_file_and_line(tmp_path, config, body, line, says):
    path = write(tmp_path, body)
    with pytest.raises(InputError) as caught:
        load_tree(path, config)
    message = str(caught.value)
    assert message.startswith(f"{path}:{line}:"), message
    assert says in message and "\n" not in message


def test_an_xml_file_with_a_doctype_or_another_format_is_refused(tmp_path, config):
    bomb = tmp_path / "bomb.xml"
    bomb.write_text('<?xml version="1.0"?>\n<!DOCTYPE r [<!ENTITY a "aaaa">]>\n'
                    '<root BTCPP_format="4"><BehaviorTree ID="t"><Localise/></BehaviorTree>'
                    "</root>")
    with pytest.raises(InputError, match="DOCTYPE"):
        load_tree(bomb, config)
    old = tmp_path / "v3.xml"
    old.write_text('<root BTCPP_format="3"><BehaviorTree ID="t"><Localise/></BehaviorTree>'
                   "</root>")
    with pytest.raises(InputError, match='BTCPP_format="4"'):
        load_tree(old, config)


def test_a_subtree_port_sets_its_parameter_and_a_key_port_remaps(tmp_path, config):
    models = '<SubTree ID="s"><input_port name="step" type="double" default="20"/></SubTree>'
    path = tmp_path / "tree.xml"
    path.write_text('<root BTCPP_format="4" main_tree_to_execute="t">'
                    '<BehaviorTree ID="t"><Sequence><Localise/><Perceive/>'
                    '<SubTree ID="s" step="35" goal="{parking_goal}"/></Sequence></BehaviorTree>'
                    '<BehaviorTree ID="s"><Sequence><SearchRotate step="{step}"/>'
                    '<SetApproachGoal/></Sequence></BehaviorTree>'
                    f"<TreeNodesModel>{models}</TreeNodesModel></root>")
    tree = load_tree(path, config)
    search, set_goal = tree.root.children[2].children
    assert search.params["step"] == 35.0
    assert set_goal.bb.remappings["/goal"].lstrip("/") == "parking_goal"


def test_export_refuses_what_bt_cpp_cannot_say(tmp_path, config):
    tree = tmp_path / "guard.yaml"
    tree.write_text("version: 1\nroot:\n  EternalGuard:\n    condition: GarageSeen\n"
                    "    child: {Sequence: {children: [Localise, Perceive]}}\n")
    with pytest.raises(InputError, match=r"guard\.yaml:3: .*ReactiveSequence"):
        write_xml(read_definitions(tree, config), config)


@pytest.mark.slow
def test_the_readme_mission_parks_at_the_same_pose_from_xml(config, tmp_path):
    from franklin_bt.missions.mission import run_simulated

    world = "worlds/obstacle_course.yaml"
    from_yaml = run_simulated(resolve_tree("park_with_obstacles"), world, config)
    from_xml = run_simulated(exported("park_with_obstacles", config, tmp_path), world, config)
    assert from_yaml.parked and from_xml.parked
    a, b = from_yaml.data["final_pose"], from_xml.data["final_pose"]
    assert abs(a[0] - b[0]) < 0.001 and abs(a[1] - b[1]) < 0.001
    assert from_xml.data["ticks"] == from_yaml.data["ticks"]


def test_franklin_export_writes_xml_and_back_and_refuses_other_suffixes(tmp_path, capsys):
    from franklin_bt.cli import main

    xml_file = tmp_path / "mission.xml"
    assert main(["export", "park_visible", "-o", str(xml_file)]) == 0
    assert main(["validate", str(xml_file)]) == 0
    assert "valid (38 nodes from 1 file)" in capsys.readouterr().out
    yaml_file = tmp_path / "back" / "mission.yaml"
    assert main(["export", str(xml_file), "-o", str(yaml_file)]) == 0
    assert (yaml_file.parent / "reach_entrance.yaml").is_file()
    assert main(["export", "park_visible", "-o", str(tmp_path / "mission.txt")]) == 2
    assert "expected a .xml or .yaml file" in capsys.readouterr().err
