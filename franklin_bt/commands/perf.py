"""`franklin perf sim`: the simulator's speed figures, measured on one core."""

from __future__ import annotations

import argparse
import os
import statistics
import time

import cv2

from franklin_bt.bench import percentile
from franklin_bt.config import Config
from franklin_bt.robot.generator import WorldGenerator
from franklin_bt.robot.simulated import SimulatedTurtlebot


def add_parser(sub: argparse._SubParsersAction) -> None:
    perf = sub.add_parser("perf", help="speed benchmarks, printed as figures")
    psub = perf.add_subparsers(dest="perf_command", required=True)
    sim = psub.add_parser("sim", help="frame render time and simulated-to-wall time ratio")
    sim.add_argument("--worlds", type=int, default=10, help="variant-3 worlds to measure on")
    sim.add_argument("--seconds", type=float, default=30.0,
                     help="simulated seconds of driving per world")
    sim.add_argument("--seed", type=int, default=2024)
    sim.set_defaults(handler=bench_sim)
    skills = psub.add_parser("skills", help="perception time and accuracy, A* time and ratio")
    skills.add_argument("--views", type=int, default=300, help="simulated views to measure on")
    skills.add_argument("--alignment-views", type=int, default=60,
                        help="views in front of the entrance for the garage alignment")
    skills.add_argument("--maps", type=int, default=30, help="planning maps")
    skills.add_argument("--reference-maps", type=int, default=5,
                        help="maps also planned by the plain-Python A* (slow)")
    skills.add_argument("--seed", type=int, default=77)
    skills.set_defaults(handler=bench_skills)


def one_core() -> None:
    """Measure on one core, as the targets are stated."""
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    cv2.setNumThreads(1)


def bench_sim(args: argparse.Namespace, config: Config) -> int:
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
    from franklin_bt.skill_benchmark import (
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
    print(f"viewed area:                {statistics.median(acc.view_mark_ms):.2f} ms per frame "
          f"to mark, {statistics.median(acc.view_check_ms):.2f} ms per tick to check 1.5 m "
          "of path")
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

