"""`franklin run --groot`: Groot2's own protocol (BT.CPP's groot2_protocol.h, spoken here
with pyzmq) gets the running tree and its statuses, and they are the tick log's; `--btlog`
writes BT.CPP's FileLogger2 file."""

from __future__ import annotations

import json
import socket
import struct
import xml.etree.ElementTree as ET

import pytest

pytest.importorskip("behaviortreepy", reason="the groot extra (BehaviorTree.CPP's bindings, "
                    "behaviortreepy) is not installed: pip install -e '.[groot]'")
zmq = pytest.importorskip("zmq", reason="pyzmq (the test extra) is not installed")

from franklin_bt.bt.groot_mirror import GrootMirror  # noqa: E402
from franklin_bt.bt.tree_paths import resolve_tree  # noqa: E402
from franklin_bt.missions.mission import run_simulated  # noqa: E402

WORLD = "worlds/visible_entrance.yaml"
PROTOCOL = 2
FULLTREE, STATUS = b"T", b"S"
# BT.CPP's NodeStatus codes; IDLE after a status is sent as 10 + that status.
CODES = {"RUNNING": 1, "SUCCESS": 2, "FAILURE": 3}


def free_port_pair() -> int:
    """A port whose next one is free too (the publisher binds both)."""
    for _ in range(50):
        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            port = probe.getsockname()[1]
        if port < 65535:
            with socket.socket() as other:
                try:
                    other.bind(("127.0.0.1", port + 1))
                    return port
                except OSError:
                    continue
    raise RuntimeError("no free pair of ports")


class GrootClient:
    """Groot2's side: a ZMQ REQ socket, a 6-byte header per request, the reply's first
    part echoing it (22 bytes with the tree's id), the payload second."""

    def __init__(self, port: int) -> None:
        self.context = zmq.Context()
        self.socket = self.context.socket(zmq.REQ)
        self.socket.RCVTIMEO = 5000
        self.socket.connect(f"tcp://127.0.0.1:{port}")
        self.request_id = 0

    def ask(self, kind: bytes) -> bytes:
        self.request_id += 1
        header = struct.pack("<BcI", PROTOCOL, kind, self.request_id)
        self.socket.send(header)
        reply_header, payload = self.socket.recv_multipart()
        assert len(reply_header) == 22 and reply_header[1:2] == kind
        assert struct.unpack("<I", reply_header[2:6])[0] == self.request_id
        return payload

    def statuses(self) -> dict[int, int]:
        payload = self.ask(STATUS)
        return {uid: code for uid, code in struct.iter_unpack("<HB", payload)}

    def close(self) -> None:
        self.socket.close(linger=0)
        self.context.term()


def paths_by_uid(tree_xml: str) -> tuple[dict[int, str], dict[int, str]]:
    """Each node's path as the tick log writes it (`Franklin/Mission/...`, a repeated path
    marked with '), and its BT.CPP ID, from Groot2's full tree."""
    root = ET.fromstring(tree_xml)
    tree = next(e for e in root if e.tag == "BehaviorTree")
    paths: dict[int, str] = {}
    ids: dict[int, str] = {}

    def walk(element: ET.Element, prefix: str) -> None:
        path = f"{prefix}/{element.get('name')}" if prefix else element.get("name")
        while path in paths.values():
            path += "'"
        uid = int(element.get("_uid"))
        paths[uid], ids[uid] = path, element.tag
        for child in element:
            walk(child, path)

    walk(tree[0], "")
    return paths, ids


@pytest.fixture(scope="module")
def watched(tmp_path_factory):
    """park_visible on the simulated robot with Groot2's protocol asked after every tick."""
    out = tmp_path_factory.mktemp("groot")
    port = free_port_pair()
    client = GrootClient(port)
    seen: dict = {"tree": None, "statuses": []}
    original = GrootMirror.after_tick

    def after_tick(self) -> None:
        original(self)
        if seen["tree"] is None:
            seen["tree"] = client.ask(FULLTREE).decode()
        seen["statuses"].append(client.statuses())

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(GrootMirror, "after_tick", after_tick)
        result = run_simulated(resolve_tree("park_visible"), WORLD, _config(), out_dir=out,
                               groot_port=port, btlog=out / "run.btlog")
    client.close()
    ticks = [json.loads(line) for line in (out / "ticks.jsonl").read_text().splitlines()]
    return result, seen, ticks, out


def _config():
    from franklin_bt.core.config import load_config

    return load_config()


def test_groot_gets_the_tree_of_the_same_shape(watched):
    result, seen, ticks, _ = watched
    assert result.parked
    paths, ids = paths_by_uid(seen["tree"])
    logged = set().union(*(t["status"] for t in ticks))
    assert set(paths.values()) == logged  # every node, by the tick log's own names
    by_path = {p: ids[u] for u, p in paths.items()}
    assert by_path["Franklin"] == "ReactiveSequence"  # Sequence, memory: false
    assert by_path["Franklin/Mission"] == "Sequence"
    assert by_path["Franklin/Mission/BumperGuard"] == "BumperGuard"
    assert by_path["Franklin/Mission/BumperGuard/EmergencyStop/Phases/Park in time"] == \
        "Timeout"


def test_every_status_groot_gets_is_the_tick_log_s(watched):
    _, seen, ticks, _ = watched
    paths, _ = paths_by_uid(seen["tree"])
    assert len(seen["statuses"]) == len(ticks)
    current: dict[str, str] = {}
    mismatches = []
    phase_changes = 0
    for tick, snapshot in zip(ticks, seen["statuses"], strict=True):
        current.update(tick["status"])
        phase_changes += sum(1 for p in tick["status"] if p.rsplit("/", 1)[0].endswith(
            "/Phases"))
        for uid, code in snapshot.items():
            twin = current.get(paths[uid], "INVALID")
            shown = code - 10 if code >= 10 else code
            # A node the twin has not run (INVALID) is idle or skipped in BT.CPP.
            ok = code in (0, 4) or code >= 10 if twin == "INVALID" else shown == CODES[twin]
            if not ok:
                mismatches.append((tick["tick"], paths[uid], twin, code))
    assert not mismatches, mismatches[:5]
    assert phase_changes >= 4  # both phases started and ended, and Groot saw each change


def test_btlog_is_bt_cpp_s_file_logger_2(watched):
    _, _, ticks, out = watched
    data = (out / "run.btlog").read_bytes()
    assert data.startswith(b"BTCPP4-FileLogger2")
    assert b'name="Reach the entrance"' in data
    assert len(data) > 9 * len(ticks)  # a transition is 9 bytes; many nodes change a tick


def test_a_port_in_use_is_refused_before_the_robot_moves(tmp_path):
    from franklin_bt.core.errors import InputError

    port = free_port_pair()
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", port))
        taken.listen()
        with pytest.raises(InputError, match="--groot"):
            run_simulated(resolve_tree("park_visible"), WORLD, _config(), groot_port=port,
                          record_dir=tmp_path / "never.bag")
    assert not (tmp_path / "never.bag").exists()
