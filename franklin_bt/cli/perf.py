"""`franklin perf sim|skills|lab|latency|mission|recording|depth`: speed, accuracy and
cost figures, printed."""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from franklin_bt.core.config import Config


def add_parser(sub: argparse._SubParsersAction) -> None:
    perf = sub.add_parser("perf", help="speed benchmarks, printed as figures")
    psub = perf.add_subparsers(dest="perf_command", required=True)
    sim = psub.add_parser("sim", help="frame render time and simulated-to-wall time ratio")
    sim.add_argument("--worlds", type=int, default=10, help="variant-3 worlds to measure on")
    sim.add_argument("--seconds", type=float, default=30.0,
                     help="simulated seconds of driving per world")
    sim.add_argument("--seed", type=int, default=2024, help="seed of the variant-3 worlds")
    sim.set_defaults(handler=bench_sim)
    skills = psub.add_parser("skills", help="perception time and accuracy, A* time and ratio")
    skills.add_argument("--views", type=int, default=300, help="simulated views to measure on")
    skills.add_argument("--alignment-views", type=int, default=60,
                        help="views in front of the entrance for the garage alignment")
    skills.add_argument("--maps", type=int, default=30, help="planning maps")
    skills.add_argument("--reference-maps", type=int, default=5,
                        help="maps also planned by the plain-Python A* (slow)")
    skills.add_argument("--seed", type=int, default=77, help="seed of the generated worlds")
    skills.set_defaults(handler=bench_skills)
    clutter = psub.add_parser("clutter", help="perception on simulated frames of the lab's "
                              "clutter with no cylinder in view: what it takes for one")
    clutter.add_argument("--frames", type=int, default=200, help="frames to judge")
    clutter.add_argument("--seed", type=int, default=5, help="seed of the generated worlds")
    clutter.add_argument("--pictures", type=Path, default=None, metavar="DIR",
                         help="write the first frames (bench.clutter_pictures) as PNGs, each "
                         "blob boxed with its verdict (with the cloud)")
    clutter.set_defaults(handler=bench_clutter)
    lab = psub.add_parser("lab", help="missions through the lab adapter and a robolab that "
                          "behaves like the real one: tick time, cloud conversion, watchdog")
    lab.add_argument("--tree", default="park_with_obstacles",
                     help="tree file, or the name of a packaged tree")
    lab.add_argument("--minutes", type=float, default=5.0,
                     help="simulated minutes of missions, one after another")
    lab.add_argument("--seed", type=int, default=21, help="variant-3 worlds of this seed")
    lab.add_argument("--json", action="store_true", help="the figures as one JSON object")
    _cold_option(lab)
    lab.set_defaults(handler=bench_lab)
    latency = psub.add_parser("latency", help="map error of an obstacle seen while turning, "
                              "with and without latency compensation")
    latency.add_argument("--distance", type=float, default=2.0, help="m to the obstacle")
    latency.add_argument("--turn-rate", type=float, default=1.0, help="rad/s")
    latency.add_argument("--cloud-latency", type=float, default=0.12, help="s")
    latency.add_argument("--seconds", type=float, default=14.0,
                         help="simulated seconds of turning (two turns at 1 rad/s)")
    latency.add_argument("--start", type=float, default=-40.0,
                         help="deg from facing the obstacle at the start")
    latency.add_argument("--json", action="store_true", help="the figures as one JSON object")
    latency.set_defaults(handler=bench_latency)
    mission = psub.add_parser("mission", help="whole variant-3 missions on one core: "
                              "simulated/wall time, where the time goes, start to first tick")
    _mission_options(mission, 20, "variant-3 worlds, one mission each (each runs twice: "
                     "plain, then profiled)")
    mission.add_argument("--record", action="store_true",
                         help="record every mission (to a scratch folder), and time that too")
    _cold_option(mission)
    mission.set_defaults(handler=bench_mission)
    recording = psub.add_parser("recording", help="size of a recorded variant-3 mission per "
                                "minute (bag and folder) and its wall time against unrecorded")
    _mission_options(recording, 5, "variant-3 worlds, each run three times: unrecorded, "
                     "to a bag, to a folder")
    recording.set_defaults(handler=bench_recording)
    view = psub.add_parser("view", help="what `run --view` costs a tick: the same variant-3 "
                           "missions with and without the live view")
    _mission_options(view, 5, "variant-3 worlds, each run twice: without and with the view")
    view.set_defaults(handler=bench_view)
    depth = psub.add_parser("depth", help="the simulated D435's depth on a flat board and at a "
                            "depth edge, beside the published figures")
    depth.add_argument("--frames", type=int, default=30, help="frames of each scene")
    depth.add_argument("--seed", type=int, default=1, help="the scenes' seed")
    depth.add_argument("--json", action="store_true", help="the figures as one JSON object")
    depth.set_defaults(handler=bench_depth)


def _cold_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--cold", action="store_true",
                        help="start with an empty numba cache (NUMBA_CACHE_DIR in a new "
                        "temporary folder), as on a fresh install")


def cold_start(cold: bool) -> None:
    """With --cold, numba caches in a new empty folder: every kernel compiles anew, as on
    a fresh install. Set before numba is imported, which reads it once."""
    if not cold:
        return
    import tempfile

    if "numba" in sys.modules:
        raise RuntimeError("--cold needs a process that has not imported numba yet")
    os.environ["NUMBA_CACHE_DIR"] = tempfile.mkdtemp(prefix="franklin-cold-numba-")


def _mission_options(parser: argparse.ArgumentParser, count: int, count_help: str) -> None:
    """--tree, --count, --seed and --json of a benchmark of whole variant-3 missions."""
    parser.add_argument("--tree", default="park_with_obstacles",
                        help="tree file, or the name of a packaged tree")
    parser.add_argument("--count", type=int, default=count, help=count_help)
    parser.add_argument("--seed", type=int, default=3, help="seed of the variant-3 worlds")
    parser.add_argument("--json", action="store_true", help="the figures as one JSON object")


def one_core() -> None:
    """Measure on one core, as the targets are stated."""
    from franklin_bt.bench.single_thread import single_threaded

    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    single_threaded()


def bench_sim(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bench.runs import percentile
    from franklin_bt.robot.sim.generator import WorldGenerator
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot

    one_core()
    generator = WorldGenerator(3, args.seed, config)
    render_ms: list[float] = []
    sim_s = wall_s = 0.0
    for i in range(args.worlds):
        sim = SimulatedTurtlebot(generator.generate(i), config)
        for k in range(20):  # frames from poses around the start
            pose = sim.pose.compose(type(sim.pose)(0.0, 0.0, k * 0.314))
            t0 = time.perf_counter()
            sim.renderer.render(pose, k + 1).cloud()
            render_ms.append(1000.0 * (time.perf_counter() - t0))
        # Drive in a wide arc, reading colour and cloud every 0.1 s, as a mission does.
        t0 = time.perf_counter()
        while sim.time < args.seconds:
            sim.cmd_velocity(0.2, 0.25)
            sim.get_rgb_image()
            sim.get_point_cloud()
            sim.get_odometry()
            sim.clock.sleep(0.1)
        wall_s += time.perf_counter() - t0
        sim_s += sim.time
    print(f"frames rendered:            {len(render_ms)} (colour + cloud, 640x480, one core)")
    print(f"render time median:         {statistics.median(render_ms):.2f} ms  (target <= 10)")
    print(f"render time 90th pct:       {percentile(render_ms, 0.9):.2f} ms")
    print(f"simulated / wall time:      {sim_s / wall_s:.1f}x  (target >= 20x; "
          f"{sim_s:.0f} s simulated in {wall_s:.1f} s, frame every 0.1 s)")
    return 0


def bench_skills(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bench.runs import percentile
    from franklin_bt.bench.skills import (
        alignment_figures,
        perception_accuracy,
        planning_figures,
    )

    one_core()
    acc = perception_accuracy(config, args.views, args.seed)
    print(f"perception views:           {acc.views} (generated variant-3 worlds)")
    print(f"perception time median:     {statistics.median(acc.times_ms):.2f} ms per frame "
          "with its cloud  (target <= 10)")
    stop = acc.stop_check_ms
    print(f"emergency stop check:       median {statistics.median(stop):.2f} ms, 90th pct "
          f"{percentile(stop, 0.9):.2f} ms per frame at top speed  (target <= 2)")
    print(f"unseen-motion check:        {statistics.median(acc.motion_check_ms):.2f} ms per "
          "frame, median, from the colour bands perception made")
    print(f"viewed area:                {statistics.median(acc.view_mark_ms):.2f} ms per frame "
          f"to mark, {statistics.median(acc.view_check_ms):.2f} ms per tick to check 1.5 m "
          "of path")
    layer = acc.layer_update_ms
    print(f"obstacle layer update:      median {statistics.median(layer):.2f} ms, 90th pct "
          f"{percentile(layer, 0.9):.2f} ms per frame's cloud  (target <= 3)")
    for band, target in (("<= 2 m", 0.03), ("2-3.5 m", 0.06)):
        errs = acc.errors[band]
        med = statistics.median(errs) * 100 if errs else float("nan")
        print(f"floor position error {band:8s} median {med:.1f} cm over {len(errs)} objects  "
              f"(target <= {target * 100:.0f} cm)")
    al = alignment_figures(config, args.alignment_views, args.seed)
    print(f"garage alignment:           {al.views} of {len(al.times_ms)} views in front of the "
          "entrance aligned; error from "
          f"{statistics.median(al.before_cm):.1f} cm to {statistics.median(al.after_cm):.1f} cm "
          f"(median), 90th pct {percentile(al.after_cm, 0.9):.1f} cm / "
          f"{percentile(al.after_deg, 0.9):.1f} "
          f"deg; {statistics.median(al.times_ms):.2f} ms per frame")
    fast, slow, penalties, found, ratio, shape = planning_figures(
        config, args.maps, args.reference_maps, args.seed)
    print(f"planning maps:              {len(fast)} of {shape[1]}x{shape[0]} cells (1 cm), "
          f"{found} with a path")
    print(f"A* time median:             {statistics.median(fast):.2f} ms, and "
          f"{statistics.median(penalties):.2f} ms for its proximity penalty  (target <= 20)")
    print(f"plain-Python A* median:     {statistics.median(slow):.0f} ms on "
          f"{len(slow)} maps; speed-up {ratio:.0f}x  (target >= 20x)")
    return 0



def bench_clutter(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bench.clutter_frames import clutter_figures

    one_core()
    f = clutter_figures(config, args.frames, args.seed, args.pictures)

    def share(n: int) -> str:
        return f"{n} of {f.frames} ({100.0 * (f.frames - n) / f.frames:.1f} % clean)"

    print(f"cluttered frames:           {f.frames} (variant-2 arenas, no cylinders, seed "
          f"{args.seed})")
    print(f"obstacle reported, picture only: {share(f.with_obstacle_picture_only)}  "
          "(target >= 95 % clean)")
    print(f"obstacle reported, with cloud:   {share(f.with_obstacle_with_cloud)}")
    print(f"obstacle mapped, with cloud:     {share(f.with_placed_obstacle)}")
    print(f"perception time median:     {statistics.median(f.times_ms):.2f} ms per frame "
          "with its cloud  (target <= 10)")
    for label, counts in (("rejected, picture only", f.rejected_picture_only),
                          ("rejected, with cloud", f.rejected)):
        print(f"{label}: " + ", ".join(f"{rule}: {n}" for rule, n in counts.most_common()))
    return 0


def bench_lab(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bench.lab import LabFigures, conversion_times, lab_missions

    cold_start(args.cold)
    figures = LabFigures(cold=args.cold)
    conversion_times(config, figures, repeats=30, robolab_repeats=3)
    lab_missions(config, args.tree, 60.0 * args.minutes, args.seed, figures)
    out = figures.as_json()
    if args.json:
        print(json.dumps(out))
        return 0
    ratio = out["robolab_cloud_convert_ms"] / out["cloud_convert_ms"]
    print(f"cloud conversion, 480x640:  {out['cloud_convert_ms']:.2f} ms in the adapter "
          f"(target <= 10); robolab's own {out['robolab_cloud_convert_ms']:.0f} ms "
          f"({ratio:.0f}x)")
    print(f"missions:                   {sum(figures.outcomes.values())} in "
          f"{out['sim_time_s']:.0f} s of ROS time ({_outcomes(figures.outcomes)})")
    print(f"tick time:                  median {1000 * out['tick_median_s']:.1f} ms, 99th pct "
          f"{1000 * out['tick_p99_s']:.1f} ms over {out['ticks']} ticks (target <= 60)")
    slowest = ", ".join(f"{1000 * s:.0f} ms ({leaf.rsplit('/', 1)[-1]})"
                        for s, leaf in out["slowest_ticks"][:3])
    print(f"slowest ticks:              {slowest}{' (cold numba cache)' if args.cold else ''}")
    print(f"watchdog trips:             {out['watchdog_trips']}  (target 0)")
    print(f"kernels compiled in ticks:  {len(out['kernels_compiled_in_ticks'])}  (target 0)")
    print(f"frames processed twice:     {out['frames_processed_twice']} of "
          f"{out['frames_processed']}  (target 0)")
    return 0


def _outcomes(outcomes) -> str:
    return ", ".join(f"{reason} {count}" for reason, count in sorted(outcomes.items()))


def bench_latency(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bench.lab import map_error_turning

    cases = {"compensated": (True, False), "uncompensated": (False, False),
             "uncompensated_paired": (False, True)}
    results = {name: map_error_turning(config, compensated, distance=args.distance,
                                       turn_rate=args.turn_rate,
                                       cloud_latency=args.cloud_latency, seconds=args.seconds,
                                       start_deg=args.start, paired=paired)
               for name, (compensated, paired) in cases.items()}
    if args.json:
        print(json.dumps({name: {"views": r.views, "placed": r.placed,
                                 "landmarks": r.landmarks,
                                 "error_m": None if r.error_m is None else round(r.error_m, 4)}
                          for name, r in results.items()}))
        return 0
    print(f"obstacle {args.distance:g} m away, turning at {args.turn_rate:g} rad/s, cloud "
          f"{args.cloud_latency:g} s late (target <= 3 cm with compensation):")
    labels = {"compensated": "with compensation",
              "uncompensated": "without",
              "uncompensated_paired": "without, colour as late as the cloud"}
    for name, r in results.items():
        error = "not in the map" if r.error_m is None else f"{100 * r.error_m:.1f} cm"
        print(f"  {labels[name]:38s} map error {error}; placed in {r.placed} of {r.views} "
              f"views, {r.landmarks} red landmark(s)")
    return 0


def bench_mission(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bench.mission_speed import measure
    from franklin_bt.core.errors import InputError

    if args.count < 1:
        raise InputError("franklin perf mission", "--count", f"expected 1 or more, got "
                         f"{args.count}")
    cold_start(args.cold)
    one_core()
    figures = measure(config, args.tree, args.count, args.seed, args.record)
    figures.cold = args.cold
    figures.start_to_first_tick_s = start_to_first_tick(
        args.tree, int(config.bench.start_launches))
    out = figures.to_json()
    if args.json:
        print(json.dumps(out))
        return 0
    ratios = figures.sim_per_wall
    print(f"missions:                   {out['missions']} ({_outcomes(figures.outcomes)}), "
          "one at a time on one core")
    print(f"simulated / wall time:      median {out['median_sim_per_wall']:.1f}x (from "
          f"{min(ratios):.1f}x to {max(ratios):.1f}x)  (target >= 20x)")
    print(f"start to first tick:        {out['start_to_first_tick_s']:.2f} s  "
          "(target <= 0.5 s)")
    print("where the wall time goes (under cProfile):")
    for name, share in sorted(figures.shares.items(), key=lambda kv: -kv[1]):
        print(f"  {name:<26}{100 * share:5.1f} %")
    return 0


def start_to_first_tick(tree: str, launches: int) -> float:
    """Median seconds from launching a fresh interpreter to the first tick of `tree`
    (`franklin_bt/cli/first_tick.py`, started by module name), over `launches` launches
    after one that fills the bytecode cache. The launches write and read that cache as a
    user's Python does, whatever PYTHONDONTWRITEBYTECODE says here."""
    import os
    import statistics
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}

    def launch() -> float:
        launched = time.time()
        done = subprocess.run([sys.executable, "-m", "franklin_bt.cli.first_tick", tree],
                              capture_output=True, text=True, timeout=120, check=True,
                              env=env)
        return float(done.stdout.strip().splitlines()[-1]) - launched

    launch()
    return statistics.median(launch() for _ in range(launches))


def bench_recording(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bench.recording_cost import measure

    figures = measure(config, args.tree, args.count, args.seed).to_json()
    if args.json:
        print(json.dumps(figures))
        return 0
    print(f"missions:                   {figures['missions']} ({figures['outcomes']})")
    for form in ("bag", "folder"):
        size, ratio = figures[f"{form}_mb_per_minute"], figures[f"{form}_wall_ratio"]
        print(f"{form + ' size:':28s}{size['median']:.0f} MB per minute of mission (median; "
              f"max {size['max']:.0f})")
        print(f"{form + ' wall time:':28s}{ratio['median']:.2f}x unrecorded (median; max "
              f"{ratio['max']:.2f})")
    print(f"{'bag colour (JPEG):':28s}detections differ from the exact frame's on "
          f"{figures['jpeg_frames_differing']} of {figures['jpeg_frames']} frames; placed "
          f"objects move {figures['jpeg_moved_p95_mm']} mm (95th percentile)")
    return 0


def bench_view(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bench.view_cost import measure
    from franklin_bt.viz.live_view import require_rerun

    require_rerun()
    figures = measure(config, args.tree, args.count, args.seed).to_json()
    if args.json:
        print(json.dumps(figures))
        return 0
    print(f"missions:                   {figures['missions']} ({figures['same_runs']} ended the "
          "same with and without the view)")
    for name, key in (("tick, wall", "wall_ratio"), ("tick, main thread CPU", "cpu_ratio")):
        print(f"{name + ':':28s}{figures[key]['median']:.2f}x without the view (median; max "
              f"{figures[key]['max']:.2f})")
    print(f"{'tick without / with:':28s}{figures['plain_tick_ms']['median']:.1f} / "
          f"{figures['viewed_tick_ms']['median']:.1f} ms wall (median)")
    return 0


def bench_depth(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bench.depth_probe import measure

    figures = measure(config, args.seed, args.frames).to_json()
    if args.json:
        print(json.dumps(figures))
        return 0
    print(f"{'board':>8s}  {'spatial RMS':>12s}  {'published':>10s}  ratio")
    for wall in figures["walls"]:
        print(f"{wall['distance_m']:7.1f}m  {wall['spatial_rms_mm']:10.1f}mm  "
              f"{wall['published_rms_mm']:8.1f}mm  {wall['ratio']:.2f}")
    print(f"60x100 px patch at 2 m:     mean moves {figures['patch_mean_jitter_mm']:.1f} mm "
          f"frame to frame (std), {figures['patch_distinct_depths']} distinct depths")
    print(f"cylinder 1 m before 3 m:    {figures['points_between_per_row']:.2f} points between "
          f"per row; shadow {figures['shadow_px']:.0f} px (published "
          f"{figures['published_shadow_px']:.1f})")
    return 0
