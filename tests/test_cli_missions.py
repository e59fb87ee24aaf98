"""`franklin run`, `render` and `validate` as a user calls them."""

from __future__ import annotations

import json
import subprocess
import sys

import cv2
import pytest

from franklin_bt.cli import main

GARAGE_BGR = (0x27, 0xc2, 0xe9)  # run_figures' garage yellow, #e9c227
RESULT_KEYS = {"outcome", "reason", "parked", "contacts", "faults", "sim_time_s", "wall_time_s",
               "distance_m", "ticks", "frames", "map", "final_pose", "garage_offset", "world",
               "tree", "seed"}


def franklin(*args):
    return subprocess.run([sys.executable, "-m", "franklin_bt.cli", *args],
                          capture_output=True, text=True)


@pytest.mark.slow
def test_run_writes_result_and_trajectory(tmp_path, capsys):
    code = main(["run", "park_visible", "--world", "worlds/visible_entrance.yaml",
                 "--out", str(tmp_path), "--seed", "4"])
    out = capsys.readouterr().out
    assert code == 0, out
    data = json.loads((tmp_path / "result.json").read_text())
    assert set(data) == RESULT_KEYS
    assert data["outcome"] == "parked" and data["parked"] and data["seed"] == 4
    assert len(data["final_pose"]) == 3 and len(data["garage_offset"]) == 3
    # the world has no cylinder, and nothing stood in the robot's way
    judged = {"obstacles": 0, "phantoms": 0, "drifted": 0, "hazards": 0, "halts": 0,
              "false_halts": 0}
    assert {k: data["map"][k] for k in judged} == judged
    cells = data["map"]["layer_cm"]  # the garage's walls, each within 8 cm of them
    assert len(cells) == 31 and sum(cells) > 50 and sum(cells[9:]) <= 0.05 * sum(cells)
    picture = cv2.imread(str(tmp_path / "trajectory.png"))
    assert picture is not None and picture.shape[0] > 400 and picture.shape[1] > 600
    robot_map = cv2.imread(str(tmp_path / "map.png"))
    assert robot_map is not None and (robot_map == GARAGE_BGR).all(axis=2).any()  # the garage
    assert "WaitForButton" in out and "the simulator presses the robot's button" in out
    assert all(len(line) <= 100 for line in out.splitlines() if line.startswith("["))


@pytest.mark.slow
def test_run_that_fails_exits_1_with_a_reason(tmp_path):
    done = franklin("run", "trees/park_visible.yaml", "--world", "worlds/visible_entrance.yaml",
                    "--time-limit", "3", "--out", str(tmp_path), "--quiet")
    assert done.returncode == 1
    data = json.loads((tmp_path / "result.json").read_text())
    assert data["outcome"] == "failed" and data["reason"] == "time limit"


def test_run_bad_input_exits_2_in_one_line(tmp_path):
    bad = tmp_path / "t.yaml"
    bad.write_text("version: 1\nroot:\n  SearchRotate: {step: many}\n")
    done = franklin("run", str(bad), "--world", "worlds/visible_entrance.yaml")
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and "t.yaml:3: root.SearchRotate.step: expected a " \
        "number in deg" in done.stderr
    done = franklin("run", "no_such_tree", "--world", "worlds/visible_entrance.yaml")
    assert done.returncode == 2 and "packaged trees: find_and_park" in done.stderr


@pytest.mark.slow
def test_validate_and_render(tmp_path):
    done = franklin("validate", "trees/park_with_obstacles.yaml")
    assert done.returncode == 0 and "valid" in done.stdout
    ascii_tree = franklin("render", "park_with_obstacles", "--format", "ascii").stdout
    assert "BumperGuard" in ascii_tree and "DriveAroundGarage" in ascii_tree
    dot = franklin("render", "park_with_obstacles", "--format", "dot").stdout
    assert dot.lstrip().startswith("digraph") and "VerifyEntrance" in dot
    for fmt in ("svg", "png"):
        out = tmp_path / f"tree.{fmt}"
        done = franklin("render", "park_visible", "-o", str(out))
        assert done.returncode == 0, done.stderr
        data = out.read_bytes()
        assert data.startswith(b"\x89PNG") if fmt == "png" else b"<svg" in data


def test_render_titles_the_tree_groups_its_subtrees_and_names_nodes_as_written():
    dot = franklin("render", "park_with_obstacles", "--format", "dot").stdout
    assert 'label="park_with_obstacles"' in dot
    assert dot.count("subgraph cluster_") == 4  # find_garage, reach_entrance (and within it
    assert 'label="subtrees/park.yaml"' in dot  # see_the_gate), park
    assert "*" not in dot  # a name used twice (GateKnown) is drawn as written
    ascii_tree = franklin("render", "park_with_obstacles").stdout.splitlines()
    assert ascii_tree[0] == "park_with_obstacles"
    recovery = next(i for i, line in enumerate(ascii_tree) if "Reach the entrance" in line)
    assert "{*} Reach the entrance (Recovery)" in ascii_tree[recovery]  # a composite, not a leaf
    indent = len(ascii_tree[recovery]) - len(ascii_tree[recovery].lstrip())
    child = ascii_tree[recovery + 1]
    assert len(child) - len(child.lstrip()) > indent and "One attempt" in child


@pytest.mark.parametrize(("name", "expected"), [("t.jpg", "unknown picture type '.jpg'"),
                                                ("t", "unknown picture type '(none)'")])
def test_render_refuses_a_suffix_that_names_no_format(tmp_path, name, expected):
    out = tmp_path / name
    done = franklin("render", "park_visible", "-o", str(out))
    assert done.returncode == 2 and done.stderr.count("\n") == 1 and expected in done.stderr
    assert not out.exists()
    done = franklin("render", "park_visible", "-o", str(tmp_path / "t.svg"), "--format", "png")
    assert done.returncode == 2 and "png does not fit a .svg file" in done.stderr


def test_render_takes_the_format_from_the_suffix(tmp_path):
    out = tmp_path / "tree.txt"
    assert franklin("render", "park_visible", "-o", str(out)).returncode == 0
    assert out.read_text().splitlines()[0] == "park_visible"


def test_every_mistake_is_one_line_and_exit_2(tmp_path):
    existing = tmp_path / "a_file"
    existing.write_text("")
    cases = [
        (("run", "park_visible", "--world", "visible_entrance", "--out", str(existing)),
         "--out: expected a folder, found a file"),
        (("worlds", "generate", "--variant", "1", "--count", "1", "--out", str(existing)),
         "--out: expected a folder, found a file"),
        (("run", "park_visible", "--world", "no_such_world"),
         "no such world file (packaged worlds: garage_behind"),
        (("bench", "park_visible", "--variant", "1"), "franklin bench: --count: --variant"),
    ]
    for args, expected in cases:
        done = franklin(*args)
        assert done.returncode == 2, (args, done.stderr)
        assert done.stderr.count("\n") == 1 and expected in done.stderr, done.stderr
        assert "franklin: franklin" not in done.stderr and "Traceback" not in done.stderr


def test_a_packaged_world_resolves_by_name(tmp_path):
    done = franklin("run", "park_visible", "--world", "visible_entrance", "--time-limit", "1",
                    "--out", str(tmp_path), "--quiet")
    assert done.returncode == 1, done.stderr  # ran, and stopped at the time limit
    assert json.loads((tmp_path / "result.json").read_text())["reason"] == "time limit"


def test_version_and_help_texts():
    done = franklin("--version")
    assert done.returncode == 0 and done.stdout.startswith("franklin ")
    from franklin_bt.cli.command_line import build_parser

    def options(parser):
        for action in parser._actions:
            if action.dest in ("help", "version"):
                continue
            if hasattr(action, "choices") and isinstance(action.choices, dict):
                for sub in action.choices.values():  # sub-commands
                    yield from options(sub)
            else:
                yield parser.prog, action

    missing = [f"{prog} {a.option_strings or a.dest}" for prog, a in options(build_parser())
               if not a.help]
    assert not missing


def test_the_command_line_is_built_without_the_numerical_modules():
    """`franklin --help` must answer at once: building the parser imports no numpy,
    OpenCV, numba or matplotlib (each subcommand loads them when it runs)."""
    probe = ("import sys; from franklin_bt.cli.command_line import build_parser; "
             "build_parser(); heavy = {'numpy', 'cv2', 'numba', 'matplotlib', 'py_trees'}; "
             "print(sorted(heavy & set(sys.modules)))")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True)
    assert done.returncode == 0 and done.stdout.strip() == "[]", done.stdout + done.stderr


@pytest.mark.slow
def test_show_tree_piped_is_short_plain_lines(tmp_path):
    done = franklin("run", "park_with_obstacles", "--world", "obstacle_course", "--show-tree")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert len(lines) <= 60
    assert all(len(line) <= 100 for line in lines)
    assert any("Park in time (Timeout)" in line and "[ok]" in line for line in lines)
    assert not any("\x1b[" in line for line in lines)  # no terminal codes in a file


def test_ctrl_c_on_run_exits_130_with_the_outputs_written(tmp_path):
    import signal
    import time

    run = subprocess.Popen(
        [sys.executable, "-m", "franklin_bt.cli", "run", "park_visible", "--world",
         "worlds/visible_entrance.yaml", "--realtime", "--out", str(tmp_path),
         "--record", str(tmp_path / "run.bag")],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    seen, deadline = "", time.monotonic() + 120
    while "GoToGoal" not in seen and time.monotonic() < deadline:  # moving, camera on
        seen += run.stdout.readline()
    run.send_signal(signal.SIGINT)
    out, err = run.communicate(timeout=300)  # a cold numba cache compiles on the way out
    assert run.returncode == 130, seen + out + err
    data = json.loads((tmp_path / "result.json").read_text())
    assert data["outcome"] == "failed" and data["reason"] == "interrupted"
    assert "Traceback" not in err
    replayed = franklin("replay", str(tmp_path / "run.bag"), "-o", str(tmp_path / "r.gif"),
                        "--quiet")
    assert "recorded run: failure (interrupted)" in replayed.stdout, replayed.stderr


@pytest.mark.slow
def test_show_tree_on_a_24x80_terminal_keeps_the_running_leaf_and_the_status_line(
        monkeypatch, config):
    import io

    from franklin_bt.bt import mission_view
    from franklin_bt.bt.tree_paths import resolve_tree
    from franklin_bt.missions.mission import run_simulated

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    monkeypatch.setenv("COLUMNS", "80")
    monkeypatch.setenv("LINES", "24")
    screens = []
    draw = mission_view.LiveView._picture

    def seen(self, now, root, board):
        picture = draw(self, now, root, board)
        lines = ["".join(seg.text for seg in line)
                 for line in self.console.render_lines(picture, self.console.options,
                                                       pad=False)]
        screens.append((lines, root.tip().name if root.tip() else "",
                        mission_view.status_line(now, root, board)))
        return picture

    monkeypatch.setattr(mission_view.LiveView, "_picture", seen)
    result = run_simulated(resolve_tree("park_visible"), "worlds/visible_entrance.yaml",
                           config, stream=Terminal(), show_tree=True)  # 38 rows of tree
    assert result.parked and len(screens) > 20
    for lines, leaf, status in screens:
        assert len(lines) <= 24
        assert any(leaf in line for line in lines[:-1]), lines
        assert lines[-1].rstrip() == status[:80].rstrip() or lines[-1].endswith("…"), lines


def test_groot_takes_port_or_every_interface_and_refuses_an_address_it_cannot_bind():
    from franklin_bt.cli.run import groot_port
    from franklin_bt.core.errors import InputError

    assert groot_port("1667") == 1667 and groot_port("*:1700") == 1700
    assert groot_port("0.0.0.0:1800") == 1800
    with pytest.raises(InputError, match=r"--groot.*127\.0\.0\.1 alone.*takes no address"):
        groot_port("127.0.0.1:1667")
    with pytest.raises(InputError, match="expected a port 1-65534"):
        groot_port("65535")
