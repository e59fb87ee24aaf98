"""Many missions on a process pool: results, a summary, comparisons and plots.

Each run is one simulated mission in a worker process (the simulator, perception and
planner are single-threaded; one process per core). Worlds come from files or from the
generator by (variant, seed, index), so a suite is defined by a few numbers.
"""

from __future__ import annotations

import json
import math
import multiprocessing
import os
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from itertools import zip_longest
from pathlib import Path
from typing import Any

import numpy as np

from franklin_bt.core.config import Config, load_config
from franklin_bt.robot.sim.scoring import histogram_percentile

OBSTACLE_LIKE = ("obstacle", "side_wall", "pillar", "clutter", "person")


RANDOM_FAULT = "random"  # --fault random: one fault per world, of a kind drawn per world


@dataclass(frozen=True)
class Case:
    tree: str
    world_file: str | None = None
    variant: int | None = None
    seed: int | None = None
    index: int | None = None
    fault: str | None = None  # a fault of this kind (or RANDOM_FAULT) is added to the world
    clutter: tuple[int, int] | None = None  # distractors round a generated arena, per world
    tight_room: bool = False  # the generated arena's room walls close in
    people: tuple[int, int] | None = None  # walkers in a generated arena, per world

    @property
    def label(self) -> str:
        name = self.world_file or f"variant {self.variant} seed {self.seed} #{self.index}" + (
            " + clutter" if self.clutter else "") + (" + people" if self.people else "") + (
            " + tight room" if self.tight_room else "")
        return f"{name} + {self.fault}" if self.fault else name


def _worker_init(config_path: str | None) -> None:
    import signal

    from franklin_bt.bench.single_thread import single_threaded

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    single_threaded()  # one mission per core: no thread oversubscription
    global _CONFIG
    _CONFIG = load_config(config_path)


_CONFIG: Config | None = None


def run_case(case: Case) -> dict[str, Any]:
    from franklin_bt.missions.mission import run_simulated
    from franklin_bt.robot.sim.generator import WorldGenerator
    from franklin_bt.robot.sim.world import load_world

    config = _CONFIG or load_config()
    if case.world_file:
        world = load_world(case.world_file, config)
    else:
        world = WorldGenerator(case.variant, case.seed, config, clutter=case.clutter,
                               tight_room=case.tight_room, people=case.people
                               ).generate(case.index)
    fault = case.fault
    if fault:
        from franklin_bt.bench.fault_suite import with_fault
        from franklin_bt.robot.sim.faults import KINDS

        if fault == RANDOM_FAULT:  # its own stream: the kind does not move the others' draws
            draw = np.random.default_rng([case.seed or 0, case.index or 0, len(KINDS)])
            fault = KINDS[int(draw.integers(len(KINDS)))]
        rng = np.random.default_rng([case.seed or 0, case.index or 0, KINDS.index(fault)])
        world = with_fault(world, fault, rng, config)
    try:
        result = run_simulated(case.tree, case.label, config, world=world, stream=None)
        data = dict(result.data)
        step = config.bench.trajectory_step
        if data["outcome"] != "parked":
            last = -math.inf
            data["trajectory"] = []
            for t, x, y, _ in result.sim.trajectory:
                if t - last >= step:
                    data["trajectory"].append([round(x, 3), round(y, 3)])
                    last = t
    except Exception as exc:  # a crash is a failed run with its reason, not a lost bench
        data = _failed_run(case, f"internal error: {exc.__class__.__name__}: {exc}",
                           world.seed)
    g = world.garage_pose
    data["garage_pose"] = [g.x, g.y, math.degrees(g.yaw)]
    data["walkers"] = len(world.people)
    data["variant"] = case.variant
    data["case"] = case.label
    if fault:
        data["fault"] = fault
    return data


@dataclass
class Batch:
    """What a bench ran: every finished run in case order, the wall time, and whether
    Ctrl-C stopped it early (the runs are then the finished ones only)."""

    runs: list[dict]
    wall_time_s: float
    interrupted: bool = False


def run_cases(cases: list[Case], jobs: int, config_path: str | None = None,
              progress: bool = True, elsewhere: Callable | None = None) -> Batch:
    """Every case on a pool of `jobs` worker processes. A worker that dies (killed, out of
    memory, a crash in compiled code) takes down the pool: the runs it held are tried
    again one at a time, each in a pool of its own, and the one that dies again is a
    failed run saying so; the rest go on. Ctrl-C stops the workers at once and returns
    what had finished. `elsewhere(cases, config_path, finished)` runs them instead, on a
    Dask cluster (bench/cluster.py's `on_cluster`)."""
    start = time.perf_counter()
    results: list[dict | None] = [None] * len(cases)
    counts = {"done": 0, "parked": 0}

    def finished(i: int, result: dict) -> None:
        results[i] = result
        counts["done"] += 1
        counts["parked"] += result["outcome"] == "parked"
        if progress:
            _progress(counts["done"], len(cases), counts["parked"], time.perf_counter() - start)

    interrupted = False
    try:
        if elsewhere is not None:
            elsewhere(cases, config_path, finished)
            lost = []
        else:
            lost = _run_on_pool(cases, list(range(len(cases))), jobs, config_path, finished)
        while lost:
            i, *rest = lost
            if _run_on_pool(cases, [i], 1, config_path, finished):
                finished(i, died_run(cases[i]))
            lost = _run_on_pool(cases, rest, jobs, config_path, finished) if rest else []
    except KeyboardInterrupt:
        interrupted = True
    if progress:
        print(file=sys.stderr)
    return Batch([r for r in results if r is not None], time.perf_counter() - start,
                 interrupted)


def _run_on_pool(cases: list[Case], indices: list[int], jobs: int, config_path: str | None,
                 finished) -> list[int]:
    """The cases at `indices` on a fresh pool; the indices still unfinished when a worker
    died, which broke the pool."""
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool

    import cv2

    ctx = multiprocessing.get_context("fork" if sys.platform.startswith("linux") else "spawn")
    # OpenCV's worker threads do not survive a fork, and a forked child waits for them
    # forever: while the pool forks, this process keeps OpenCV to its own thread.
    threads = cv2.getNumThreads()
    cv2.setNumThreads(1)
    pool = ProcessPoolExecutor(min(jobs, len(indices)), mp_context=ctx,
                               initializer=_worker_init, initargs=(config_path,))
    futures = {pool.submit(run_case, cases[i]): i for i in indices}
    lost: list[int] = []
    try:
        for future in as_completed(futures):
            try:
                finished(futures[future], future.result())
            except BrokenProcessPool:
                lost.append(futures[future])
    except KeyboardInterrupt:
        _stop_workers(pool)
        raise
    finally:
        cv2.setNumThreads(threads)
    pool.shutdown(wait=True)
    return sorted(lost)


def _stop_workers(pool) -> None:
    """Ctrl-C: no run is waited for. The workers ignore SIGINT (`_worker_init`), so that
    the terminal's Ctrl-C reaches only this process; they are ended here."""
    processes = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        process.terminate()


def use_config(config: Config) -> None:
    """The config this worker's missions run with."""
    global _CONFIG
    _CONFIG = config


def died_run(case: Case) -> dict[str, Any]:
    return _failed_run(case, "internal error: the worker process running it died")


def _failed_run(case: Case, reason: str, seed: int | None = None) -> dict[str, Any]:
    return {"outcome": "failed", "reason": reason, "parked": False, "contacts": [],
            "faults": [], "sim_time_s": 0.0, "wall_time_s": 0.0, "distance_m": 0.0,
            "ticks": 0, "final_pose": [0, 0, 0], "garage_offset": [0, 0, 0],
            "world": case.label, "tree": case.tree, "seed": seed, "case": case.label,
            "variant": case.variant, **({"fault": case.fault} if case.fault else {})}


def _progress(done: int, total: int, parked: int, elapsed: float) -> None:
    width = 30
    filled = int(width * done / total)
    eta = elapsed / done * (total - done) if done else 0.0
    sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} "
                     f"parked {parked}  {elapsed:5.0f} s elapsed, ~{eta:4.0f} s left ")
    sys.stderr.flush()


def percentile(values: list[float], q: float) -> float | None:
    """Nearest-rank percentile: the smallest value at or above a share q of the values."""
    if not values:
        return None
    ordered = sorted(values)
    k = min(len(ordered) - 1, max(0, math.ceil(q * len(ordered)) - 1))
    return ordered[k]


def summarise(runs: list[dict], wall_time_s: float, config: Config) -> dict[str, Any]:
    parked = [r for r in runs if r["outcome"] == "parked"]
    b = config.bench
    placed = [r for r in parked if abs(r["garage_offset"][0]) <= b.lateral_tolerance
              and abs(r["garage_offset"][2]) <= b.yaw_tolerance]
    failures = [r for r in runs if r["outcome"] != "parked"]
    summary = {
        "count": len(runs), "parked": len(parked),
        "success_rate": round(len(parked) / len(runs), 4) if runs else 0.0,
        "contacts": sum(len(r["contacts"]) for r in runs),
        "obstacle_contacts": sum(1 for r in runs for c in r["contacts"]
                                 if c["object"] == "obstacle"),
        "forbidden_contact_runs": sum(1 for r in runs if any(
            c["object"] in OBSTACLE_LIKE for c in r["contacts"])),
        "median_sim_time_s": rounded(statistics.median([r["sim_time_s"] for r in parked])
                                    if parked else None),
        "p90_abs_lateral_m": rounded(percentile([abs(r["garage_offset"][0]) for r in parked],
                                                0.9)),
        "p90_abs_yaw_deg": rounded(percentile([abs(r["garage_offset"][2]) for r in parked],
                                              0.9)),
        "well_placed_rate": round(len(placed) / len(parked), 4) if parked else 0.0,
        "faults_fired": sum(1 for r in runs if r.get("faults")),
        "frozen_frame_runs": sum(1 for r in runs if r.get("frames", {}).get("frozen", 0)),
        "phantom_obstacle_runs": sum(1 for r in runs if r.get("map", {}).get("phantoms", 0)),
        "walkers": sum(r.get("walkers", 0) for r in runs),
        "walker_trail_runs": sum(1 for r in runs if r.get("map", {}).get("trail", 0)),
        **_depth_figures(runs),
        "failures_stopped_with_reason": all(r["reason"] for r in failures),
        "failure_reasons": _count(r["reason"] for r in failures),
        "wall_time_s": round(wall_time_s, 1),
    }
    return summary


def _depth_figures(runs: list[dict]) -> dict[str, Any]:
    """The emergency stop's halts with nothing real in the way, per 10 simulated minutes,
    and the depth layers' final cells pooled: the 95th percentile of their distance to a
    real surface."""
    maps = [r.get("map", {}) for r in runs]
    minutes = sum(r["sim_time_s"] for r in runs) / 60.0
    false_halts = sum(m.get("false_halts", 0) for m in maps)
    pooled: list[int] = []
    for m in maps:
        counts = m.get("layer_cm", [])
        pooled = [a + b for a, b in zip_longest(pooled, counts, fillvalue=0)]
    return {"halts": sum(m.get("halts", 0) for m in maps), "false_halts": false_halts,
            "false_halts_per_10_min": round(10.0 * false_halts / minutes, 3) if minutes else 0.0,
            "layer_cells": sum(pooled),
            "layer_p95_m": rounded(histogram_percentile(pooled, 0.95))}


def rounded(value: float | None) -> float | None:
    """A figure to 4 decimals for the JSON; None stays None."""
    return None if value is None else round(value, 4)


def _count(items) -> dict[str, int]:
    out: dict[str, int] = {}
    for item in items:
        out[item] = out.get(item, 0) + 1
    return dict(sorted(out.items(), key=lambda kv: -kv[1]))


def table(summary: dict[str, Any], title: str = "") -> str:
    rows = [("runs", summary["count"]),
            ("parked", f"{summary['parked']} ({100 * summary['success_rate']:.1f} %)"),
            ("runs touching an obstacle, side wall, pillar, clutter or person",
             summary["forbidden_contact_runs"]),
            ("contacts (any)", summary["contacts"]),
            ("runs in which a fault fired", summary.get("faults_fired", 0)),
            ("runs with frames judged frozen", summary.get("frozen_frame_runs", 0)),
            ("runs whose map has a phantom obstacle", summary.get("phantom_obstacle_runs", 0)),
            ("emergency-stop halts with nothing real in the way",
             f"{summary.get('false_halts', 0)} of {summary.get('halts', 0)} "
             f"({summary.get('false_halts_per_10_min', 0.0):.2f} per 10 simulated minutes)"),
            ("depth-layer cells: 95th pct distance to a real surface",
             _fmt(summary.get("layer_p95_m"), " m") + f" ({summary.get('layer_cells', 0)} cells)"),
            ("median simulated time to park", _fmt(summary["median_sim_time_s"], " s")),
            ("90th pct |lateral offset|", _fmt(summary["p90_abs_lateral_m"], " m")),
            ("90th pct |heading offset|", _fmt(summary["p90_abs_yaw_deg"], " deg")),
            ("parked within 3 cm and 5 deg", f"{100 * summary['well_placed_rate']:.1f} %"),
            ("wall time", f"{summary['wall_time_s']:.0f} s" + stolen_note(summary))]
    if summary.get("walkers"):
        rows.insert(7, (f"runs whose map keeps a walker's trail ({summary['walkers']} walkers)",
                        summary.get("walker_trail_runs", 0)))
    width = max(len(r[0]) for r in rows)
    lines = [title] if title else []
    lines += [f"  {name:<{width}}  {value}" for name, value in rows]
    if summary["failure_reasons"]:
        lines.append("  failures: " + ", ".join(f"{k} x{v}" for k, v in
                                                summary["failure_reasons"].items()))
    return "\n".join(lines)


def stolen_note(summary: dict[str, Any]) -> str:
    """The host's share of the CPU, beside a wall time it slowed (host_cpu.py)."""
    stolen = summary.get("cpu_stolen_share")
    return f" (other virtual machines on the host took {100 * stolen:.0f} % of the CPU)" \
        if stolen and round(100 * stolen) >= 1 else ""


def _fmt(value: float | None, unit: str) -> str:
    return "-" if value is None else f"{value:.3g}{unit}"


def compare(old: dict[str, Any], new: dict[str, Any]) -> str:
    """What changed between two bench files, summary first, then runs by world."""
    lines = ["what changed (old -> new):"]
    for key in ("success_rate", "parked", "forbidden_contact_runs", "median_sim_time_s",
                "p90_abs_lateral_m", "p90_abs_yaw_deg", "well_placed_rate", "wall_time_s"):
        a, b = old["summary"].get(key), new["summary"].get(key)
        if a != b:
            lines.append(f"  {key}: {a} -> {b}")
    before = {r["case"]: r for r in old["runs"]}
    for r in new["runs"]:
        o = before.get(r["case"])
        if o is not None and o["outcome"] != r["outcome"]:
            lines.append(f"  {r['case']}: {o['outcome']} ({o['reason']}) -> "
                         f"{r['outcome']} ({r['reason']})")
    if len(lines) == 1:
        lines.append("  nothing")
    return "\n".join(lines)


def write(path: Path, runs: list[dict], summary: dict[str, Any]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"runs": runs, "summary": summary}, indent=1) + "\n")


def default_jobs() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else \
        (os.cpu_count() or 1)
