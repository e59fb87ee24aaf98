"""`franklin bench --scheduler`: the same missions on a Dask cluster (a LocalCluster of 2
worker processes that the tests start and stop) give the process pool's results; a task
that kills its worker is a failed run, once; `franklin sweep` gives a row per config."""

from __future__ import annotations

import json

import pytest

distributed = pytest.importorskip("distributed", reason="the dask extra (dask[distributed]) "
                                  "is not installed: pip install -e '.[dask]'")

from franklin_bt.bench import runs  # noqa: E402
from franklin_bt.bench.cluster import on_cluster, run_on_cluster  # noqa: E402
from franklin_bt.bt.tree_paths import resolve_tree  # noqa: E402

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as local:
        yield local.scheduler_address


def cases(generated: int = 2) -> list[runs.Case]:
    """`generated` worlds of variant 1, then a world file (shipped to the workers by path)."""
    tree = str(resolve_tree("park_visible"))
    return [runs.Case(tree, variant=1, seed=4, index=i) for i in range(generated)] + \
        [runs.Case(tree, world_file="worlds/visible_entrance.yaml")]


def without_wall_time(run: dict) -> dict:
    return {k: v for k, v in run.items() if k != "wall_time_s"}


def test_the_cluster_gives_the_process_pool_s_results(cluster):
    local = runs.run_cases(cases(generated=1), jobs=2, progress=False)
    remote = runs.run_cases(cases(generated=1), jobs=2, progress=False,
                            elsewhere=on_cluster(cluster))
    assert [without_wall_time(r) for r in remote.runs] == \
        [without_wall_time(r) for r in local.runs]
    assert [r["outcome"] for r in remote.runs] == ["parked", "parked"]


def _dies_on_the_second(case, shipment):
    """A task that kills the worker process running it, as the kernel would."""
    import os

    if case.index == 1:
        os._exit(9)
    return {"outcome": "parked", "reason": "parked", "case": case.label}


def test_a_mission_that_kills_its_workers_is_one_failed_run(cluster):
    results: dict[int, list[dict]] = {}
    run_on_cluster(cases(), cluster, None, lambda i, r: results.setdefault(i, []).append(r),
                   task=_dies_on_the_second)
    assert sorted(results) == [0, 1, 2] and all(len(v) == 1 for v in results.values())
    assert results[1][0]["outcome"] == "failed"
    assert "worker process running it died" in results[1][0]["reason"]
    assert results[0][0]["outcome"] == results[2][0]["outcome"] == "parked"


def test_sweep_runs_the_suite_under_each_config(cluster, tmp_path, capsys):
    from franklin_bt.cli import main

    slow = tmp_path / "slow.yaml"
    slow.write_text("behaviours: {park_time_limit: 1.0}\n")  # too short to park
    out = tmp_path / "sweep.json"
    code = main(["sweep", "park_visible", "--variant", "1", "--count", "2", "--seed", "4",
                 "--configs", str(tmp_path / "none.yaml"), "--scheduler", cluster])
    assert code == 2 and "none.yaml" in capsys.readouterr().err  # checked before running
    (tmp_path / "none.yaml").write_text("{}\n")
    assert main(["sweep", "park_visible", "--variant", "1", "--count", "1", "--seed", "4",
                 "--configs", str(tmp_path / "none.yaml"), str(slow), "--scheduler", cluster,
                 "--no-progress", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "| none.yaml" in printed.replace(str(tmp_path) + "/", "| ").replace("| | ", "| ")
    rows = json.loads(out.read_text())["configs"]
    assert [r["summary"]["parked"] for r in rows] == [1, 0]
    assert all("Park in time" in r["reason"] for r in rows[1]["runs"])
