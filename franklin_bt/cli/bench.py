"""`franklin bench`, `franklin sweep` and `franklin bench-table`."""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from franklin_bt.cli.worlds import count_range
from franklin_bt.core.errors import InputError

if TYPE_CHECKING:
    from franklin_bt.core.config import Config


def add_parsers(sub: argparse._SubParsersAction) -> None:
    b = sub.add_parser("bench", help="run many missions in parallel and summarise them",
                       description="Either --worlds FILES, or --variant V --count N "
                       "[--seed S]: N generated worlds of the task's variant V.")
    _suite_options(b)
    b.add_argument("--out", type=Path, default=None, help="JSON of every run and the summary")
    b.add_argument("--plots", type=Path, default=None, help="folder for the PNG plots "
                   "(default: beside --out)")
    b.add_argument("--compare", type=Path, default=None,
                   help="an earlier bench JSON: print what changed")
    b.add_argument("--title", default=None, help="the suite's name in the summary and plots")
    b.set_defaults(handler=bench)
    w = sub.add_parser("sweep", help="the same suite under several config files: one summary "
                       "row per config", description="Each --configs file is laid over the "
                       "defaults in turn (as --config is), and the suite runs under each.")
    _suite_options(w)
    w.add_argument("--configs", nargs="+", type=Path, required=True, metavar="CONFIG",
                   help="config files of parameter values, one suite run each")
    w.add_argument("--out", type=Path, default=None,
                   help="JSON of every config's summary (and runs)")
    w.set_defaults(handler=sweep)
    t = sub.add_parser("bench-table", help="a markdown table of bench results, optionally "
                       "written into a marked section of a README")
    t.add_argument("results", nargs="+", type=Path, help="bench JSON files, one column each")
    t.add_argument("--readme", type=Path, default=None,
                   help="markdown file whose marked section receives the table")
    t.add_argument("--section", default=None, help="fill <!-- bench-table SECTION --> "
                   "instead of <!-- bench-table -->")
    t.set_defaults(handler=bench_table)


def _suite_options(b: argparse.ArgumentParser) -> None:
    """Which missions, and where they run: shared by bench and sweep."""
    b.add_argument("tree", help="tree file (.yaml or .xml), or the name of a packaged tree")
    src = b.add_mutually_exclusive_group(required=True)
    src.add_argument("--worlds", nargs="+", type=Path, help="world files or folders of them")
    src.add_argument("--variant", type=int, choices=(1, 2, 3),
                     help="generated worlds of this task variant (needs --count)")
    b.add_argument("--count", type=int, default=None,
                   help="with --variant: how many worlds (required)")
    b.add_argument("--seed", type=int, default=1,
                   help="with --variant: generator seed (default 1)")
    b.add_argument("--clutter", type=count_range, default=None, metavar="N|LO-HI",
                   help="with --variant: N distractors round each arena, or LO to HI drawn "
                   "per world, and the day's light (franklin worlds generate --clutter)")
    b.add_argument("--tight-room", action="store_true",
                   help="with --variant: the room's walls close in on the arena (franklin "
                   "worlds generate --tight-room)")
    b.add_argument("--people", type=count_range, default=None, metavar="N|LO-HI",
                   help="with --variant: N walkers in each arena, or LO to HI drawn per world "
                   "(franklin worlds generate --people)")
    b.add_argument("--fault", default=None, help="with --variant: add one fault of this kind "
                   "to every world (docs/world-faults.md), `all`: each kind in turn, or "
                   "`random`: one of a kind drawn per world")
    where = b.add_mutually_exclusive_group()
    where.add_argument("--jobs", type=int, default=None,
                       help="local processes (default: all cores)")
    where.add_argument("--scheduler", default=None, metavar="ADDRESS",
                       help="run on this Dask distributed cluster instead, e.g. "
                       "tcp://lab-pc:8786 (the dask extra; results/README.md says how to "
                       "start one)")
    b.add_argument("--no-progress", action="store_true", help="no progress bar")


def _fault_kinds(name: str | None) -> list[str | None]:
    from franklin_bt.bench.runs import RANDOM_FAULT
    from franklin_bt.robot.sim.faults import KINDS

    if name is None:
        return [None]
    if name == "all":
        return list(KINDS)
    if name not in (*KINDS, RANDOM_FAULT):
        raise InputError("franklin bench", "--fault", f"expected all, {RANDOM_FAULT} or one "
                         f"of {', '.join(KINDS)}, got {name!r}")
    return [name]


def _world_files(paths: list[Path]) -> list[str]:
    files: list[str] = []
    for p in paths:
        if p.is_dir():
            files += sorted(str(f) for f in p.glob("*.yaml"))
        elif p.is_file():
            files.append(str(p))
        else:
            raise InputError(str(p), "--worlds", "no such file or folder")
    if not files:
        raise InputError(" ".join(map(str, paths)), "--worlds", "no world files found")
    return files


def bench(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bench.host_cpu import cpu_ticks, stolen_share
    from franklin_bt.bench.runs import compare, default_jobs, run_cases, summarise, table, write

    if args.out is not None and args.out.is_dir():
        raise InputError(str(args.out), "--out", "expected a JSON file name, found a folder")
    tree, cases, title = _suite(args, config)
    old = None
    if args.compare is not None:
        try:
            old = json.loads(args.compare.read_text())
        except (OSError, ValueError) as exc:
            raise InputError(str(args.compare), "--compare", f"not a bench JSON ({exc})") \
                from None
    jobs = args.jobs or default_jobs()
    ticks_before = cpu_ticks()
    batch = run_cases(cases, jobs, str(args.config) if args.config else None,
                      progress=not args.no_progress, elsewhere=_elsewhere(args))
    runs = batch.runs
    for run in runs:  # results name files as the user did, not by this machine's paths
        run["tree"] = args.tree
    summary = summarise(runs, batch.wall_time_s, config)
    if batch.interrupted:
        summary["incomplete"] = {"finished": len(runs), "planned": len(cases)}
        title = f"{title} (interrupted: {len(runs)} of {len(cases)} runs)"
    stolen = stolen_share(ticks_before, cpu_ticks())
    summary["cpu_stolen_share"] = None if stolen is None else round(stolen, 3)
    summary["title"] = title
    summary["tree"] = args.tree
    where = args.scheduler if args.scheduler else f"{jobs} jobs"
    print(table(summary, f"{title} ({tree}, {where})"))
    kinds = sorted({r["fault"] for r in runs if r.get("fault")})
    if len(kinds) > 1:
        summary["by_fault"] = {}
        for kind in kinds:
            part = summarise([r for r in runs if r.get("fault") == kind], 0.0, config)
            summary["by_fault"][kind] = part
            print(table(part, f"fault: {kind}"))
    if args.out:
        write(args.out, runs, summary)
        print(f"wrote {args.out}")
    plots_dir = args.plots or (args.out.with_suffix("") if args.out else None)
    if plots_dir:
        from franklin_bt.bench.plots import plot_all
        for p in plot_all(runs, plots_dir, title):
            print(f"wrote {p}")
    if old is not None:
        print(compare(old, {"runs": runs, "summary": summary}))
    if batch.interrupted:
        print(f"franklin: interrupted after {len(runs)} of {len(cases)} runs; the finished "
              "ones are written above", file=sys.stderr)
        return 130
    return 0


def _suite(args: argparse.Namespace, config: Config):
    """The tree, the cases and the suite's title; everything checked before anything runs."""
    from franklin_bt.bench.runs import Case
    from franklin_bt.bt.tree_file import load_tree
    from franklin_bt.bt.tree_paths import resolve_tree
    from franklin_bt.robot.sim.world import load_world

    if args.scheduler is not None:
        try:
            import distributed  # noqa: F401
        except ImportError:
            raise InputError("franklin bench", "--scheduler", "needs Dask: pip install "
                             "'franklin_bt[dask]'") from None
    tree = str(resolve_tree(args.tree))
    load_tree(tree, config)  # validate before starting any worker
    if args.variant is not None:
        if args.count is None or args.count < 1:
            raise InputError("franklin bench", "--count", "--variant needs --count N, "
                             "1 or more")
        faults = _fault_kinds(args.fault)
        cases = [Case(tree, variant=args.variant, seed=args.seed, index=i, fault=kind,
                      clutter=args.clutter, tight_room=args.tight_room, people=args.people)
                 for kind in faults for i in range(args.count)]
        title = getattr(args, "title", None) or f"variant {args.variant}" + (
            f" + {args.fault}" if args.fault else "") + (
            f" + clutter {args.clutter[0]}-{args.clutter[1]}" if args.clutter else "") + (
            f" + people {args.people[0]}-{args.people[1]}" if args.people else "") + (
            " + tight room" if args.tight_room else "")
    else:
        for flag, value in (("--fault", args.fault), ("--clutter", args.clutter),
                            ("--people", args.people),
                            ("--tight-room", args.tight_room or None)):
            if value is not None:
                raise InputError("franklin bench", flag, "only with --variant: a world file "
                                 "says its own")
        files = _world_files(args.worlds)
        for f in files:
            load_world(f, config)  # every world checked before anything runs
        cases = [Case(tree, world_file=f) for f in files]
        title = getattr(args, "title", None) or "worlds"
    return tree, cases, title


def _elsewhere(args: argparse.Namespace):
    """The Dask cluster the missions run on, if --scheduler names one."""
    if args.scheduler is None:
        return None
    from franklin_bt.bench.cluster import on_cluster

    return on_cluster(args.scheduler)


def sweep(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bench.runs import default_jobs, run_cases, summarise
    from franklin_bt.bt.tree_file import load_tree
    from franklin_bt.core.config import load_config

    if args.out is not None and args.out.is_dir():
        raise InputError(str(args.out), "--out", "expected a JSON file name, found a folder")
    configs = {path: load_config(path) for path in args.configs}  # all checked first
    tree, cases, title = _suite(args, next(iter(configs.values())))
    for swept in configs.values():
        load_tree(tree, swept)
    jobs = args.jobs or default_jobs()
    rows, interrupted = [], False
    for path, swept in configs.items():
        batch = run_cases(cases, jobs, str(path), progress=not args.no_progress,
                          elsewhere=_elsewhere(args))
        summary = summarise(batch.runs, batch.wall_time_s, swept)
        summary["config"] = str(path)
        rows.append({"summary": summary, "runs": batch.runs})
        if batch.interrupted:
            interrupted = True
            break
    print(sweep_table(rows, f"{title} ({tree}, {len(cases)} runs a config)"))
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps({"title": title, "tree": args.tree, "configs": rows},
                                       indent=1) + "\n")
        print(f"wrote {args.out}")
    return 130 if interrupted else 0


def sweep_table(rows: list[dict], title: str) -> str:
    """One markdown row per config."""
    lines = [f"{title}", "", "| config | parked | median time | within 3 cm, 5 deg | "
             "touching | failures |", "|---|---|---|---|---|---|"]
    for row in rows:
        s = row["summary"]
        median = "-" if s["median_sim_time_s"] is None else f"{s['median_sim_time_s']:.1f} s"
        reasons = ", ".join(f"{k} {v}" for k, v in s["failure_reasons"].items()) or "-"
        lines.append(f"| {s['config']} | {s['parked']}/{s['count']} | {median} | "
                     f"{100 * s['well_placed_rate']:.0f} % | {s['forbidden_contact_runs']} | "
                     f"{reasons} |")
    return "\n".join(lines)


def _marks(section: str | None) -> re.Pattern:
    name = f"bench-table {section}" if section else "bench-table"
    return re.compile(rf"(<!-- {re.escape(name)} -->\n).*?(<!-- /{re.escape(name)} -->)", re.S)


def _columns(results: list[dict]) -> list[dict]:
    """One column per result; a fault suite's result gives one per fault kind."""
    out = []
    for r in results:
        by_fault = r["summary"].get("by_fault")
        if by_fault:
            out += [{"summary": {**part, "title": kind}} for kind, part in by_fault.items()]
        else:
            out.append(r)
    return out


def markdown_table(results: list[dict]) -> str:
    def pct(x):
        return f"{100 * x:.1f} %"

    results = _columns(results)
    head = "| | " + " | ".join(r["summary"].get("title", "?") for r in results) + " |"
    rule = "|---|" + "---|" * len(results)
    rows = [
        ("runs", lambda s: str(s["count"])),
        ("parked", lambda s: pct(s["success_rate"])),
        ("runs touching obstacle, side wall, pillar, clutter or person",
         lambda s: str(s["forbidden_contact_runs"])),
        ("contacts of any kind", lambda s: str(s["contacts"])),
        ("median time to park (simulated)", lambda s: f"{s['median_sim_time_s']:.1f} s"
         if s["median_sim_time_s"] is not None else "-"),
        ("runs with camera frames judged frozen",
         lambda s: str(s["frozen_frame_runs"]) if "frozen_frame_runs" in s else "-"),
        ("runs whose map has a phantom obstacle (bench.phantom_distance)",
         lambda s: str(s["phantom_obstacle_runs"]) if "phantom_obstacle_runs" in s else "-"),
        ("runs whose map keeps a walker's trail (bench.trail_reach)",
         lambda s: str(s["walker_trail_runs"]) if s.get("walkers") else "-"),
        ("emergency-stop halts with nothing real in the way (per 10 simulated minutes)",
         lambda s: f"{s['false_halts']} of {s['halts']} ({s['false_halts_per_10_min']:.2f})"
         if "false_halts" in s else "-"),
        ("depth-layer cells: 95th pct distance to a real surface",
         lambda s: f"{100 * s['layer_p95_m']:.0f} cm" if s.get("layer_p95_m") is not None
         else "-"),
        ("parked within 3 cm and 5 deg", lambda s: pct(s["well_placed_rate"])),
        ("90th pct lateral / heading offset", lambda s: "-" if s["p90_abs_lateral_m"] is None
         else f"{100 * s['p90_abs_lateral_m']:.1f} cm / {s['p90_abs_yaw_deg']:.1f} deg"),
        ("wall time (2 cores)", lambda s: f"{s['wall_time_s']:.0f} s" if s["wall_time_s"]
         else "-"),
        ("CPU time lost to the host's other virtual machines", _stolen),
    ]
    if any(r["summary"].get("faults_fired") for r in results):  # a fault suite
        rows.insert(1, ("runs in which the fault fired", lambda s: str(s.get("faults_fired", 0))))
    lines = [head, rule]
    for name, cell in rows:
        cells = [cell(r["summary"]) for r in results]
        if any(c != "-" for c in cells):  # a row none of the suites measures is left out
            lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _stolen(summary: dict) -> str:
    stolen = summary.get("cpu_stolen_share")
    return "-" if stolen is None or not summary["wall_time_s"] else f"{100 * stolen:.0f} %"


def bench_table(args: argparse.Namespace, config: Config) -> int:
    results = []
    for path in args.results:
        try:
            results.append(json.loads(path.read_text()))
        except (OSError, ValueError) as exc:
            raise InputError(str(path), "RESULTS", f"not a bench JSON ({exc})") from None
    text = markdown_table(results)
    if args.readme is None:
        print(text, end="")
        return 0
    readme = args.readme.read_text()
    marks = _marks(args.section)
    if not marks.search(readme):
        name = f"bench-table {args.section}" if args.section else "bench-table"
        raise InputError(str(args.readme), "--readme", f"no <!-- {name} --> ... "
                         f"<!-- /{name} --> section to fill")
    args.readme.write_text(marks.sub(lambda m: m.group(1) + text + m.group(2), readme))
    print(f"updated {args.readme}")
    return 0
