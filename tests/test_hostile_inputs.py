"""Files built to be expensive, through every command that reads them: each is refused in
one line with exit code 2, within 5 s and 200 MB, before anything is walked or run.

The in-process cases bound time with an alarm and memory with tracemalloc (numpy's
allocations included); a few run as real processes, measured by the kernel.
"""

from __future__ import annotations

import contextlib
import importlib
import io
import json
import os
import signal
import subprocess
import sys
import time
import tracemalloc
import zipfile
from pathlib import Path

import numpy as np
import pytest

from franklin_bt import cli

SECONDS, MEGABYTES = 5.0, 200.0
WORLD_HEAD = "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [2, 0, 180]}\n"
TREE_HEAD = "version: 1\nroot:\n"


def alias_bomb() -> str:
    lines = ["b0: &b0 [x, x, x, x, x, x, x, x, x]"]
    lines += [f"b{i}: &b{i} [" + ", ".join([f"*b{i - 1}"] * 9) + "]" for i in range(1, 9)]
    return "\n".join(lines) + "\n"


def obstacles(count: int, x0: float) -> str:
    return "obstacles:\n" + "".join(f"  - {{position: [{x0 + 0.2 * i:.1f}, 30.0], "
                                    "colour: red}\n" for i in range(count))


# name -> (file contents as bytes, what the one line must say)
YAML_CASES = {
    "alias bomb": (WORLD_HEAD + alias_bomb(), "anchors and aliases"),
    "deep nesting": (WORLD_HEAD.replace("[0, 0, 0]", "[" * 500 + "]" * 500),
                     "nested deeper than"),
    "deeper than libyaml nests": (WORLD_HEAD.replace("[0, 0, 0]", "[" * 3000 + "]" * 3000),
                                  "nesting depth"),
    "huge list": (WORLD_HEAD.replace("[0, 0, 0]", "[" + ", ".join(["0"] * 20000) + "]"),
                  "more than 10000 items"),
    "huge integer": (WORLD_HEAD.replace("[0, 0, 0]", "[" + "9" * 5000 + ", 0, 0]"),
                     "input.text_chars"),
    "huge float": (WORLD_HEAD.replace("[2, 0, 180]", "[1.0e+308, 0, 180]"),
                   "input.world_extent"),
    "NaN as text": (WORLD_HEAD.replace("[0, 0, 0]", "[.nan, -0.0, 0]"), "expected a number"),
    "long string": (WORLD_HEAD + "name: " + "x" * 500_000 + "\n", "input.text_chars"),
    "non-UTF-8 bytes": (WORLD_HEAD + "name: caf\xe9\n", "not UTF-8"),
    "NUL byte": (WORLD_HEAD + "name: a\0b\n", "NUL byte"),
    "many obstacles": (WORLD_HEAD + obstacles(600, 0.0), "input.obstacles"),
    "far obstacles": (WORLD_HEAD + obstacles(400, 10_000.0), "input.world_extent"),
    "empty file": ("", "expected"),
}


@pytest.fixture(autouse=True, scope="module")
def imported():
    """What the commands import on first use (the simulator, its compiled renderer): the
    bounds are on reading the file, not on Python's start."""
    from franklin_bt.bt.registry import nodes

    for module in ("franklin_bt.missions.mission", "franklin_bt.missions.replay_video"):
        importlib.import_module(module)
    nodes()  # the behaviours, registered on first lookup


def write_case(folder: Path, name: str) -> Path:
    text, _ = YAML_CASES[name]
    path = folder / (name.replace(" ", "_") + ".yaml")
    encoding = "latin-1" if "UTF" in name else "utf-8"
    path.write_bytes(text.encode(encoding))
    return path


@pytest.fixture
def special_files(tmp_path):
    """A directory, a FIFO and a 100 MB file (sparse: it takes no disk) named .yaml."""
    directory = tmp_path / "a_folder.yaml"
    directory.mkdir()
    fifo = tmp_path / "a_fifo.yaml"
    os.mkfifo(fifo)
    big = tmp_path / "big.yaml"
    with open(big, "wb") as handle:
        handle.truncate(100 * 1024 * 1024)
    return {"directory": (directory, "a directory"), "FIFO": (fifo, "a FIFO"),
            "100 MB": (big, "input.file_bytes")}


def bounded_main(argv: list[str], traced: bool = False,
                 limit: float = SECONDS) -> tuple[int, list[str], float, float]:
    """cli.main in this process: exit code, stderr lines, seconds, and with `traced` the
    peak MB allocated (tracemalloc slows Python down several times, so time is measured
    on an untraced run)."""
    def too_slow(signum, frame):
        raise TimeoutError(f"still running after {limit} s: {argv}")

    old = signal.signal(signal.SIGALRM, too_slow)
    signal.setitimer(signal.ITIMER_REAL, limit)
    err = io.StringIO()
    if traced:
        tracemalloc.start()
    start = time.perf_counter()
    try:
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            code = cli.main(argv)
    finally:
        seconds = time.perf_counter() - start
        peak = tracemalloc.get_traced_memory()[1] / 2**20 if traced else 0.0
        tracemalloc.stop()
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    return code, err.getvalue().splitlines(), seconds, peak


def assert_refused(argv: list[str], says: str) -> None:
    code, lines, seconds, _ = bounded_main(argv)
    assert code == 2, (argv, lines)
    assert len(lines) == 1 and says in lines[0], lines
    assert seconds < SECONDS, (argv, seconds)
    peak = bounded_main(argv, traced=True, limit=10 * SECONDS)[3]
    assert peak < MEGABYTES, (argv, peak)


def world_commands(path: Path, tmp: Path) -> list[list[str]]:
    return [["worlds", "show", str(path), "-o", str(tmp / "w.png")],
            ["run", "park_visible", "--world", str(path), "--out", str(tmp / "out")],
            ["bench", "park_visible", "--worlds", str(path), "--out", str(tmp / "b.json")]]


@pytest.mark.parametrize("name", sorted(YAML_CASES))
def test_a_hostile_world_file_is_refused_by_every_command(name, tmp_path):
    path = write_case(tmp_path, name)
    for argv in world_commands(path, tmp_path):
        assert_refused(argv, YAML_CASES[name][1])
    assert not (tmp_path / "out").exists()  # nothing was half-run


@pytest.mark.parametrize("kind", ["directory", "FIFO", "100 MB"])
def test_a_folder_a_fifo_or_a_huge_file_is_refused_unread(kind, special_files, tmp_path):
    path, says = special_files[kind]
    for argv in [*world_commands(path, tmp_path)[:2], ["validate", str(path)],
                 ["--config", str(path), "config"]]:
        assert_refused(argv, says)


@pytest.mark.parametrize("name", ["alias bomb", "deep nesting", "huge list", "long string",
                                  "NUL byte", "non-UTF-8 bytes"])
def test_hostile_tree_and_config_files_are_refused(name, tmp_path):
    text, says = YAML_CASES[name]
    tree = tmp_path / "tree.yaml"
    tree.write_bytes((TREE_HEAD + "  Sequence: {children: [Stop]}\n" + text.replace(
        WORLD_HEAD, "")).encode("latin-1" if "UTF" in name else "utf-8"))
    config = tmp_path / "config.yaml"
    config.write_bytes(("robot: {}\n" + text.replace(WORLD_HEAD, "")).encode(
        "latin-1" if "UTF" in name else "utf-8"))
    if name == "deep nesting":  # the nesting lives in the world's robot pose
        tree.write_text(TREE_HEAD + "  Sequence: {children: " + "[" * 500 + "]" * 500 + "}\n")
        config.write_text("robot: " + "{a: " * 500 + "1" + "}" * 500 + "\n")
    if name == "huge list":
        tree.write_text(TREE_HEAD + "  Sequence: {children: [" + ", ".join(["Stop"] * 20000)
                        + "]}\n")
        config.write_text("robot: {radius: [" + ", ".join(["0"] * 20000) + "]}\n")
    assert_refused(["validate", str(tree)], says)
    assert_refused(["render", str(tree), "-o", str(tmp_path / "t.svg")], says)
    assert_refused(["--config", str(config), "config"], says)


@pytest.mark.slow
def test_a_tree_of_too_many_nodes_is_refused(tmp_path):
    tree = tmp_path / "wide.yaml"
    tree.write_text(TREE_HEAD + "  Sequence:\n    children:\n" + "".join(
        "      - Sequence: {children: [Stop, Stop, Stop, Stop, Stop, Stop, Stop, Stop, Stop]}\n"
        for _ in range(600)))
    assert_refused(["validate", str(tree)], "input.tree_nodes")


@pytest.mark.parametrize(("target", "says"), [
    ("/etc/passwd", "absolute path"),
    ("../outside.yaml", "outside the tree's folder"),
    ("escape/outside.yaml", "outside the tree's folder"),  # a symlink out of the folder
])
def test_includes_stay_where_trees_live(target, says, tmp_path):
    inside = tmp_path / "trees"
    inside.mkdir()
    (tmp_path / "outside.yaml").write_text(TREE_HEAD + "  WaitForButton\n")
    (inside / "escape").symlink_to(tmp_path)
    tree = inside / "main.yaml"
    tree.write_text(TREE_HEAD + f"  include: {target}\n")
    assert_refused(["validate", str(tree)], says)
    (inside / "sub.yaml").write_text(TREE_HEAD + "  WaitForButton\n")  # under its folder: fine
    tree.write_text(TREE_HEAD + "  include: sub.yaml\n")
    assert bounded_main(["validate", str(tree)])[0] == 0


def test_includes_nest_no_deeper_than_the_limit(tmp_path):
    for k in range(20):
        (tmp_path / f"t{k}.yaml").write_text(TREE_HEAD + f"  include: t{k + 1}.yaml\n")
    (tmp_path / "t20.yaml").write_text(TREE_HEAD + "  WaitForButton\n")
    assert_refused(["validate", str(tmp_path / "t0.yaml")], "input.include_depth")


def huge_png_header(path: Path) -> None:
    """A valid PNG that claims 30000 x 30000 pixels: decoding it would take 2.7 GB."""
    import struct
    import zlib

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + \
            struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(
        ">IIBBBBB", 30000, 30000, 8, 2, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(b"\0" * 99))
        + chunk(b"IEND", b""))


def npy_header(shape: tuple[int, ...], dtype: str = "<f8") -> bytes:
    out = io.BytesIO()
    np.lib.format.write_array_header_1_0(out, {"descr": dtype, "fortran_order": False,
                                               "shape": shape})
    return out.getvalue()


def test_detect_checks_image_and_cloud_headers_before_decoding(tmp_path, special_files):
    import cv2

    huge_png_header(tmp_path / "huge.png")
    assert_refused(["detect", str(tmp_path / "huge.png")],
                   "expected 640x480, the header claims 900000000 pixels")
    cv2.imwrite(str(tmp_path / "small.png"), np.zeros((48, 64, 3), np.uint8))
    assert_refused(["detect", str(tmp_path / "small.png")], "expected 640x480, got 64x48")
    (tmp_path / "text.png").write_text("not an image")
    assert_refused(["detect", str(tmp_path / "text.png")], "not a readable image")
    for kind in ("directory", "FIFO"):
        assert_refused(["detect", str(special_files[kind][0])], special_files[kind][1])
    frame = tmp_path / "frame.png"
    cv2.imwrite(str(frame), np.zeros((480, 640, 3), np.uint8))
    (tmp_path / "bomb.npy").write_bytes(npy_header((100_000, 100_000, 3)))
    assert_refused(["detect", str(frame), "--cloud", str(tmp_path / "bomb.npy")],
                   "expected a float array of shape (480, 640, 3)")
    (tmp_path / "cut.npy").write_bytes(npy_header((480, 640, 3)) + b"\0" * 1000)
    assert_refused(["detect", str(frame), "--cloud", str(tmp_path / "cut.npy")], "damaged")


# -- recordings ------------------------------------------------------------------------

def recording(folder: Path, events: list[dict], frames: dict[str, bytes] | None = None,
              tail: bytes = b"") -> Path:
    folder.mkdir()
    (folder / "manifest.json").write_text(json.dumps({
        "format": "franklin-recording", "version": 1, "cloud_unit": 0.001,
        "tree": "park_visible", "start_time": 0.0}))
    (folder / "events.jsonl").write_bytes(
        b"".join(json.dumps(e).encode() + b"\n" for e in events) + tail)
    (folder / "images").mkdir()
    for name, data in (frames or {}).items():
        (folder / name).write_bytes(data)
    return folder


def npz(**members: bytes) -> bytes:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as archive:
        for name, data in members.items():
            archive.writestr(f"{name}.npy", data)
    return out.getvalue()


BASE_EVENTS = [{"t": 0.0, "kind": "odometry", "value": [0, 0, 0]},
               {"t": 0.05, "kind": "image", "file": "images/000000.npz"},
               {"t": 0.4, "kind": "odometry", "value": [0, 0, 0]}]


@pytest.mark.parametrize(("name", "events", "says"), [
    ("a frame file outside the folder", [{"t": 0.0, "kind": "image",
                                          "file": "../../etc/passwd"}], "events.jsonl:1"),
    ("a time that is not a number", [{"t": "soon", "kind": "cmd"}], "events.jsonl:1"),
    ("a broken line in the middle", "broken", "events.jsonl:2"),
])
def test_a_damaged_recording_is_refused_in_one_line(name, events, says, tmp_path):
    folder = tmp_path / "rec"
    if events == "broken":
        recording(folder, [BASE_EVENTS[0]])
        with open(folder / "events.jsonl", "ab") as handle:
            handle.write(b"{\"t\": 0.1, \"ki\n" + json.dumps(BASE_EVENTS[2]).encode() + b"\n")
    else:
        recording(folder, events)
    assert_refused(["replay", str(folder), "-o", str(tmp_path / "r.gif")], says)


def test_a_recording_whose_manifest_is_hostile_is_refused(tmp_path):
    folder = recording(tmp_path / "rec", BASE_EVENTS)
    (folder / "manifest.json").write_text("[" * 100_000 + "]" * 100_000)
    assert_refused(["replay", str(folder), "-o", str(tmp_path / "r.gif")], "not valid JSON")
    (folder / "manifest.json").write_text(json.dumps({"format": "franklin-recording",
                                                      "version": 1, "cloud_unit": "1e9"}))
    assert_refused(["replay", str(folder), "-o", str(tmp_path / "r.gif")], "cloud_unit")


@pytest.mark.parametrize(("name", "frame"), [
    ("truncated", npz(bgr=npy_header((480, 640, 3), "|u1") + b"\0" * 1000)[:-40]),
    ("claims a huge array", npz(bgr=npy_header((100_000, 100_000, 3), "|u1"))),
    ("not a zip", b"PK\x03\x04 garbage"),
])
def test_a_damaged_frame_is_replayed_as_a_dropped_one_with_a_warning(name, frame, tmp_path):
    """The replay runs up to and past the damage (the tree sees no new frame then) and
    says so on stderr; and a last event line cut short ends the replay before it."""
    folder = recording(tmp_path / "rec", BASE_EVENTS, {"images/000000.npz": frame},
                       tail=b'{"t": 0.5, "kind": "odom')
    argv = ["replay", str(folder), "-o", str(tmp_path / "r.gif")]
    code, lines, seconds, _ = bounded_main(argv)
    assert code == 0, lines
    assert any("000000.npz: damaged" in line and "dropped frame" in line for line in lines)
    assert any("events.jsonl:4: the last event is cut short" in line for line in lines)
    assert seconds < SECONDS
    assert bounded_main(argv, traced=True, limit=10 * SECONDS)[3] < MEGABYTES


# Runs a command and prints its peak resident memory: started from this small process, the
# child's figure is its own (a child forked from pytest would count pytest's pages too).
MEASURE = f"""
import resource, subprocess, sys
code = subprocess.run(sys.argv[1:], capture_output=True, timeout={SECONDS!r})
peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
sys.stdout.write(f"{{code.returncode}} {{peak}}\\n" + code.stderr.decode())
"""


@pytest.mark.parametrize("case", ["alias bomb", "far obstacles", "long string"])
def test_as_a_real_process_too(case, tmp_path):
    """Real processes, measured by the kernel: the interpreter and its libraries take
    about 120 MB before the file is opened."""
    path = write_case(tmp_path, case)
    start = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", MEASURE, sys.executable, "-m",
                          "franklin_bt.cli", "worlds", "show", str(path), "-o",
                          str(tmp_path / "w.png")], capture_output=True, text=True,
                         timeout=2 * SECONDS, check=True).stdout.splitlines()
    seconds = time.perf_counter() - start
    code, peak_kb = map(int, out[0].split())
    assert code == 2 and len(out) == 2 and YAML_CASES[case][1] in out[1], out
    assert seconds < SECONDS and peak_kb / 1024 < MEGABYTES, (seconds, peak_kb)
