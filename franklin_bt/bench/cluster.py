"""The bench's missions on a Dask distributed cluster (`franklin bench --scheduler ADDRESS`).

The workers run the same `run_case` as the local process pool, so a case gives the same
result on either. They need franklin installed, not this machine's files: the tree (with
its subtrees), the world files and the config overrides travel with the tasks as text,
and each worker writes them to a folder of its own once. A worker that dies has its
missions re-run on the others by the scheduler (`distributed.scheduler.allowed-failures`
times); one the scheduler gives up on is tried once more under a key of its own (it may
only have been queued beside the one that kills), and a mission that kills every worker
it runs on then is a failed run saying so. Each case gives one result.
"""

from __future__ import annotations

import hashlib
import tempfile
import uuid
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from franklin_bt.bench.runs import Case, died_run, run_case
from franklin_bt.core.errors import InputError


@dataclass(frozen=True)
class Shipment:
    """What a worker needs besides franklin: files by name, as text."""

    tree_files: tuple[tuple[str, str], ...]  # (file name, text), the main tree first
    worlds: tuple[tuple[str, str], ...]  # (the client's path, text)
    config_text: str | None

    @property
    def digest(self) -> str:
        return hashlib.sha256(repr(self).encode()).hexdigest()[:16]


def pack(cases: list[Case], config_path: str | None, config) -> Shipment:
    """`config`: the one `config_path` gives (read once by the caller)."""
    from franklin_bt.bt.tree_file import read_definitions
    from franklin_bt.bt.tree_sources import yaml_texts

    trees = {case.tree for case in cases}
    if len(trees) != 1:
        raise ValueError("a bench runs one tree")
    texts = yaml_texts(read_definitions(trees.pop(), config))
    worlds = sorted({case.world_file for case in cases if case.world_file})
    return Shipment(tuple(texts.items()),
                    tuple((w, Path(w).read_text(encoding="utf-8")) for w in worlds),
                    Path(config_path).read_text(encoding="utf-8") if config_path else None)


_UNPACKED: dict[str, tuple[Path, dict[str, Path], Any]] = {}


def _unpack(shipment: Shipment):
    """The shipment's files in this worker's scratch folder (once per shipment)."""
    from franklin_bt.core.config import load_config

    if shipment.digest not in _UNPACKED:
        from franklin_bt.bench.single_thread import single_threaded

        single_threaded()  # one mission per worker thread, as in the local pool
        folder = Path(tempfile.mkdtemp(prefix=f"franklin-{shipment.digest}-"))
        for name, text in shipment.tree_files:
            (folder / name).write_text(text, encoding="utf-8")
        worlds = {}
        for k, (original, text) in enumerate(shipment.worlds):
            worlds[original] = folder / f"world-{k}{Path(original).suffix}"
            worlds[original].write_text(text, encoding="utf-8")
        config_path = None
        if shipment.config_text is not None:
            config_path = folder / "config.yaml"
            config_path.write_text(shipment.config_text, encoding="utf-8")
        _UNPACKED[shipment.digest] = (folder / shipment.tree_files[0][0], worlds,
                                      load_config(config_path))
    return _UNPACKED[shipment.digest]


def run_shipped(case: Case, shipment: Shipment) -> dict[str, Any]:
    """One case on a worker, named in its result as the client named it."""
    from franklin_bt.bench import runs

    tree, worlds, config = _unpack(shipment)
    local = replace(case, tree=str(tree),
                    world_file=str(worlds[case.world_file]) if case.world_file else None)
    runs.use_config(config)
    data = run_case(local)
    data.update(case=case.label, world=case.label, tree=case.tree)
    return data


def run_on_cluster(cases: list[Case], address: str, config_path: str | None,
                   finished: Callable[[int, dict], None], *,
                   task: Callable[[Case, Shipment], dict] = run_shipped) -> None:
    """Every case on the cluster at `address`, each result to `finished` as it comes."""
    from distributed import Client, as_completed
    from distributed.scheduler import KilledWorker

    from franklin_bt.core.config import load_config

    config = load_config(config_path)
    shipment = pack(cases, config_path, config)
    limits = config.bench
    try:
        client = Client(address, timeout=f"{float(limits.scheduler_timeout)}s")
    except (OSError, TimeoutError) as exc:
        raise InputError(address, "--scheduler", f"no Dask scheduler answers there "
                         f"({exc.__class__.__name__}); start one with `dask scheduler`") \
            from None
    try:
        if not client.scheduler_info().get("workers"):
            try:
                client.wait_for_workers(1, timeout=float(limits.worker_wait))
            except TimeoutError:
                raise InputError(address, "--scheduler", "the scheduler has no worker after "
                                 f"{float(limits.worker_wait):g} s (bench.worker_wait); start "
                                 "some with `dask worker ADDRESS`") from None
        # The shipment goes with each task (a few kB), not scattered: scattered data is lost
        # with the workers that hold it, and then every task waiting on it with it.
        run = uuid.uuid4().hex[:12]  # a bench's own keys: one task, one result, per case
        futures = {client.submit(task, case, shipment, pure=False, key=f"franklin-{run}-{i}"): i
                   for i, case in enumerate(cases)}
        tried_again: set[int] = set()
        try:
            pending = as_completed(futures)
            for future in pending:
                i = futures[future]
                try:
                    result = future.result()
                except KilledWorker:
                    # A mission queued on the same worker as one that kills it dies with
                    # it: each is tried once more on its own key before it counts as one.
                    if i not in tried_again:
                        tried_again.add(i)
                        again = client.submit(task, cases[i], shipment, pure=False,
                                              key=f"franklin-{run}-{i}-again")
                        futures[again] = i
                        pending.add(again)
                        continue
                    result = died_run(cases[i])
                finished(i, result)
        except KeyboardInterrupt:
            client.cancel(list(futures))
            raise
    finally:
        client.close()


def on_cluster(address: str) -> Callable:
    """`run_cases`'s `elsewhere`: the cases on the Dask cluster at `address`."""
    def run(cases: list[Case], config_path: str | None, finished) -> None:
        run_on_cluster(cases, address, config_path, finished)

    return run
