"""One simulated mission end to end: world, robot, tree, runner, and the scored result
(result.json, with the course's keys). Used by `franklin run` and by the benchmark."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

from franklin_bt.bt.groot_mirror import open_mirror
from franklin_bt.bt.runner import MissionRunner, RunOutcome
from franklin_bt.bt.tree_file import Tree, load_tree
from franklin_bt.core.config import Config, robot_only
from franklin_bt.robot.interface import Turtlebot
from franklin_bt.robot.recording import RecordingTurtlebot, RecordingWriter, intrinsics
from franklin_bt.robot.sim.scoring import DepthTruth, off_every_cylinder
from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
from franklin_bt.robot.sim.world import World, load_world
from franklin_bt.skills.frozen_camera import FrameCounts
from franklin_bt.viz.live_view import open_live_view
from franklin_bt.viz.run_figures import Title, map_figure, trajectory_figure


@dataclass
class MissionResult:
    data: dict[str, Any]
    sim: SimulatedTurtlebot
    outcome: RunOutcome

    @property
    def parked(self) -> bool:
        return self.data["outcome"] == "parked"


def run_simulated(tree_path: str | Path, world_path: str | Path, config: Config, *,
                  seed: int | None = None, time_limit: float | None = None,
                  realtime: bool = False, out_dir: Path | None = None,
                  record_dir: Path | None = None,
                  show_tree: bool = False, stream: IO[str] | None = None,
                  world: World | None = None, groot_port: int | None = None,
                  btlog: Path | None = None, tree: Tree | None = None,
                  view: str | None = None) -> MissionResult:
    """Load (and so validate) tree and world first, unless given loaded; only then start
    the robot."""
    tree = tree or load_tree(tree_path, config)
    world = world or load_world(world_path, config)
    mirror = open_mirror(tree, groot_port, btlog)
    sim = SimulatedTurtlebot(world, config, seed=seed)
    press_at = config.simulator.button_delay
    pressed = []

    def press_button(now: float) -> None:
        if not pressed and now >= press_at:
            pressed.append(now)
            sim.press_button(0)
            runner.say("the simulator presses the robot's button")

    if out_dir:
        out_dir.mkdir(parents=True, exist_ok=True)
    with Recorder(sim, record_dir, config, tree_path, "sim", world=str(world_path),
                  seed=sim.seed) as recorder:
        live = open_live_view(view, recorder.robot, config, Path(str(tree_path)).stem,
                              truth=lambda: sim.pose, out=stream)
        runner = MissionRunner(tree, recorder.robot, config, time_limit=time_limit,
                               realtime=realtime, log_paths=_logs(out_dir, record_dir),
                               log_sinks=recorder.tick_sinks, show_tree=show_tree,
                               out=stream, before_tick=press_button, mirror=mirror,
                               live=live)
        outcome = recorder.outcome = runner.run()
    sim.advance(0.5)  # let the base come to rest before judging "stopped"
    data = result_json(sim, outcome, str(tree_path), str(world_path))
    result = MissionResult(data, sim, outcome)
    if out_dir:
        import json
        (out_dir / "result.json").write_text(json.dumps(data, indent=2) + "\n")
        trajectory_picture(result, config, out_dir / "trajectory.png")
        map_picture(result, config, out_dir / "map.png")
    return result


def is_bag(path: Path) -> bool:
    return path.suffix.lower() == ".bag"


def _logs(*folders: Path | None) -> tuple[Path, ...]:
    """The tick logs: one in the output folder, one in a record folder (a bag has its
    own topic for them)."""
    return tuple(folder / "ticks.jsonl" for folder in folders if folder and not is_bag(folder))


class Recorder:
    """The robot a mission drives (`.robot`): the robot itself, or, with a record folder,
    the robot wrapped so that everything it reads and does is written there. Set
    `.outcome` before leaving; the manifest gets it."""

    def __init__(self, robot: Turtlebot, record_dir: Path | None, config: Config,
                 tree_path: str | Path, kind: str, **meta: Any) -> None:
        self.robot = robot
        self.outcome: RunOutcome | None = None
        self.writer = None
        self.tick_sinks: tuple = ()  # where the tick log goes besides files: a bag's topic
        if record_dir is not None:
            meta = {"robot": kind, "tree": str(tree_path), "start_time": robot.clock.now(),
                    "tick_rate": config.runner.tick_rate, **intrinsics(robot), **meta}
            if is_bag(record_dir):
                from franklin_bt.robot.bag_recording import BagWriter
                self.writer = BagWriter(record_dir, config, meta,
                                        drop_when_behind=kind != "sim")
                self.tick_sinks = (self.writer.tick_sink(),)
            else:
                self.writer = RecordingWriter(record_dir, config, meta,
                                              drop_when_behind=kind != "sim")
            self.robot = RecordingTurtlebot(robot, self.writer)

    def __enter__(self) -> Recorder:
        return self

    def __exit__(self, *exc: object) -> None:
        if self.writer is not None:
            o = self.outcome
            self.robot.close(outcome=o.status if o else "interrupted",
                             reason=o.reason if o else "", ticks=o.ticks if o else 0,
                             end_time=self.robot.clock.now())


def run_on_lab_robot(tree_path: str | Path, config: Config, *,
                     time_limit: float | None = None, out_dir: Path | None = None,
                     record_dir: Path | None = None, show_tree: bool = False,
                     stream: IO[str] | None = None, groot_port: int | None = None,
                     btlog: Path | None = None, view: str | None = None) -> RunOutcome:
    """The tree on the real TurtleBot: the adapter is built only after the tree loaded,
    and closed (watchdog off, base stopped) whatever happens."""
    from franklin_bt.robot.lab import LabTurtlebot

    config = robot_only(config)  # nothing of the simulator on the robot
    tree = load_tree(tree_path, config)
    mirror = open_mirror(tree, groot_port, btlog)
    lab = LabTurtlebot(config)
    try:
        if out_dir:
            out_dir.mkdir(parents=True, exist_ok=True)
        with Recorder(lab, record_dir, config, tree_path, "turtlebot") as recorder:
            live = open_live_view(view, recorder.robot, config, Path(str(tree_path)).stem,
                                  out=stream)
            runner = MissionRunner(tree, recorder.robot, config, time_limit=time_limit,
                                   log_paths=_logs(out_dir, record_dir),
                                   log_sinks=recorder.tick_sinks, show_tree=show_tree,
                                   out=stream, mirror=mirror, warm_up_first=True,
                                   live=live)
            outcome = recorder.outcome = runner.run()
            robot_summary = {"outcome": "parked" if outcome.status == "success" else "failed",
                             "reason": outcome.reason, "ticks": outcome.ticks,
                             "time_s": round(outcome.sim_time_s, 3),
                             "wall_time_s": round(outcome.wall_time_s, 3),
                             "watchdog_stops": lab.watchdog.trips,
                             "frames": frame_counts(outcome),
                             "tree": str(tree_path), "robot": "turtlebot"}
            if out_dir:
                import json
                (out_dir / "result.json").write_text(json.dumps(robot_summary, indent=2)
                                                     + "\n")
    finally:
        lab.close()
    return outcome


def _title(result: MissionResult, what: str) -> Title:
    d = result.data
    lateral, _, heading = d["garage_offset"]
    name = result.sim.world.name or Path(d["world"]).stem
    return Title(f"{name} ({what})", d["outcome"], d["reason"],
                 f"{d['sim_time_s']:.1f} s simulated, {d['distance_m']:.2f} m driven, "
                 f"final offset {lateral * 100:+.1f} cm, {heading:+.1f} deg, "
                 f"{len(d['contacts'])} contacts")


def map_picture(result: MissionResult, config: Config, path: Path) -> bool:
    """The robot's own map at the end (odometry frame): what it believed, not the truth.
    False when the run ended before there was a map."""
    board = result.outcome.board
    world_map, pose = board.get("map"), board.get("pose")
    if world_map is None or pose is None:
        return False
    garage, goal = board.get("garage"), board.get("goal")
    garage_pose = garage.pose if garage else None
    grid = world_map.grid(pose, garage_pose, extra_points=(goal,) if goal else ())
    map_figure(path, _title(result, "the robot's map, odometry frame"),
               garage_shape=world_map.garage_shape, free=grid.free,
               viewed=world_map.viewed_cells(grid),
               origin=(grid.x0, grid.y0), resolution=grid.resolution,
               obstacles=[(lm.x, lm.y, world_map.obstacle_radius, lm.colour)
                          for lm in world_map.obstacles],
               garage_pose=garage_pose, robot=pose,
               robot_radius=config.robot.radius, goal=goal, planned=board.get("path"),
               layer=world_map.layer_points(garage_pose),
               layer_cell=world_map.layer.res)
    return True


def frame_counts(outcome: RunOutcome) -> dict[str, int]:
    """The colour frames the tree judged fresh, repeated and frozen (none for a tree
    without Perceive)."""
    counts = outcome.board.get("frames")
    return counts.to_json() if counts is not None else FrameCounts().to_json()


def map_check(sim: SimulatedTurtlebot, outcome: RunOutcome) -> dict[str, int]:
    """The coloured obstacles in the robot's final map; how many are phantoms, placed
    farther than `bench.phantom_distance` from every real cylinder (a chair, a tape or a
    person's legs taken for one); how many more are that far off at the end only, carried
    off by odometry drift since they were last seen; the emergency stop's hazards (what
    the cloud found in the way, of no colour), its halts and how many of them had nothing
    real in the way; the depth layer's cells counted by their distance to the nearest
    real surface, per centimetre (`DepthTruth`); and the cells and obstacles left where
    only a walker stood (`trail`)."""
    world_map, pose = outcome.board.get("map"), outcome.board.get("pose")
    if world_map is None or pose is None:
        return {"obstacles": 0, "phantoms": 0, "drifted": 0, "hazards": 0, "halts": 0,
                "false_halts": 0, "layer_cm": [], "trail": 0}
    coloured = world_map.obstacles
    distance = sim.config.bench.phantom_distance
    phantoms = drifted = 0
    for lm in coloured:
        true_then = sim.pose_in_trajectory(sim.time if lm.seen_at is None else lm.seen_at)
        if off_every_cylinder(sim.world, true_then, lm.seen_from or pose, (lm.x, lm.y),
                              distance):
            phantoms += 1
        elif off_every_cylinder(sim.world, sim.pose, pose, (lm.x, lm.y), distance):
            drifted += 1
    truth = DepthTruth(sim.world, sim.config, sim.pose_in_trajectory, world_map.layer_views,
                       (sim.pose, pose), sim.walkers_in_history)
    halts, false_halts = truth.halts(world_map.layer.hazard_views)
    cells, views = world_map.layer.occupied_points(), world_map.layer.occupied_views()
    trail = truth.trail(cells, views) + sum(
        truth.on_trail(*sim.pose_in_trajectory(lm.seen_at).transform(
            *(lm.seen_from or pose).inverse_transform(lm.x, lm.y)))
        for lm in coloured if lm.seen_at is not None)
    return {"obstacles": len(coloured), "phantoms": phantoms, "drifted": drifted,
            "hazards": world_map.layer.hazards, "halts": halts, "false_halts": false_halts,
            "layer_cm": truth.layer(cells, views), "trail": trail}


def result_json(sim: SimulatedTurtlebot, outcome: RunOutcome, tree: str, world: str) -> dict:
    parked = sim.is_parked()
    offset = sim.garage_offset()
    if outcome.status == "success" and parked:
        verdict, reason = "parked", "parked"
    elif outcome.status == "success":
        verdict, reason = "failed", "stopped but not parked"
    else:
        verdict, reason = "failed", outcome.reason
    p = sim.pose
    return {
        "outcome": verdict, "reason": reason, "parked": parked,
        "contacts": [{"t": round(c.t, 3), "object": c.object} for c in sim.contacts],
        "faults": [{"t": round(t, 3), "fault": what} for t, what in sim.faults.log],
        "sim_time_s": round(outcome.sim_time_s, 3), "wall_time_s": round(outcome.wall_time_s, 3),
        "distance_m": round(sim.distance, 3), "ticks": outcome.ticks,
        "frames": frame_counts(outcome),
        "map": map_check(sim, outcome),
        "final_pose": [round(p.x, 4), round(p.y, 4), round(math.degrees(p.yaw), 2)],
        "garage_offset": [round(offset.lateral, 4), round(offset.depth, 4),
                          round(math.degrees(offset.yaw), 2)],
        "world": world, "tree": tree, "seed": sim.seed,
    }


def trajectory_picture(result: MissionResult, config: Config, path: Path) -> None:
    """The arena from above with the planned paths, the driven trajectory and the end pose.
    Planned paths are in the odometry frame; they are drawn from the start pose."""
    sim = result.sim
    world = sim.world
    start = world.robot_pose
    driven = [(x, y) for _, x, y, _ in sim.trajectory]
    times = [t for t, _, _, _ in sim.trajectory]
    contacts = []
    for c in sim.contacts:  # where the robot was when it touched
        k = min(range(len(times)), key=lambda i: abs(times[i] - c.t))
        contacts.append((*driven[k], c.object.replace("_", " ")))
    trajectory_figure(path, world, _title(result, "the arena"), start=start, final=sim.pose,
                      parked=result.parked, robot_radius=config.robot.radius, driven=driven,
                      planned=[[start.transform(x, y) for x, y in p]
                               for p in result.outcome.paths],
                      contacts=contacts)
