"""`franklin check --robot turtlebot`: the lab robot checked before a mission, line by line.

It talks to `robolab_turtlebot` itself rather than through the mission's adapter, which
refuses to start without odometry and a camera frame: a check has to say what is missing,
not stop at the first thing. It listens for `check.listen` seconds of ROS time and, for
the colour, cloud and odometry topics, reads each new message's stamp when it arrives:
the rate comes from the stamps, the latency from arrival minus stamp (to within one poll,
`check.poll`), and a topic that stops during the window is caught by the age of its last
message. Then the frames' sizes and the intrinsics. With a person at the robot
(`ask`), the hands-on lines follow: odometry moving when the robot is pushed, the bumper
and button callbacks, the sound. Every threshold is in `robot.yaml`'s `check` section.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from types import ModuleType
from typing import Any

import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.robot.ros_messages import stamp_of

Ask = Callable[[str], str]  # shows a prompt to the person at the robot, returns the answer


@dataclass(frozen=True)
class Line:
    """One checked item: what was measured, what was expected, and the verdict."""

    item: str
    measured: str
    expected: str
    verdict: str  # "ok", "FAIL" or "skipped"

    @property
    def failed(self) -> bool:
        return self.verdict == "FAIL"


@dataclass
class _Topic:
    name: str  # the robot's topic, for the table
    attribute: str  # robolab_turtlebot's newest message of it
    rate: float  # Hz the config expects
    max_latency: float  # s
    arrivals: list[tuple[float, float]]  # (ROS time first seen, stamp)


def preflight(module: ModuleType, config: Config, ask: Ask | None = None) -> list[Line]:
    """Every line of the check, in order; the robot is left stopped."""
    bot = module.Turtlebot(rgb=True, depth=False, pc=True)
    try:
        return _check(module, bot, config, ask)
    finally:
        bot.cmd_velocity(linear=0.0, angular=0.0)


def _check(module: ModuleType, bot: Any, config: Config, ask: Ask | None) -> list[Line]:
    c, camera, topics = config.check, config.camera, config.bag
    streams = [
        _Topic(topics.colour, "rgb_msg", camera.frame_rate, c.max_colour_latency, []),
        _Topic(topics.cloud, "pc_msg", camera.cloud_rate, c.max_cloud_latency, []),
        _Topic(topics.odometry, "odom", config.robot.odometry_rate, c.max_odometry_latency,
               []),
    ]
    start = float(module.get_time())
    while (now := float(module.get_time())) - start < c.listen:
        for topic in streams:
            stamp = stamp_of(getattr(bot, topic.attribute, None))
            if stamp is not None and (not topic.arrivals or stamp.time > topic.arrivals[-1][1]):
                topic.arrivals.append((now, stamp.time))
        module.sleep(float(c.poll))
    lines = [_topic_line(topic, now, c) if hasattr(bot, topic.attribute) else
             Line(f"{topic.name}: rate, latency", "not measured: this robolab_turtlebot keeps "
                  "no message to read a stamp from", "", "skipped") for topic in streams]
    lines += _frames(bot, config)
    bumpers: list[Any] = []
    buttons: list[Any] = []
    bot.register_bumper_event_cb(bumpers.append)
    bot.register_button_event_cb(buttons.append)
    lines.append(_pushed(module, bot, config, ask))
    lines.append(_event(module, config, ask, bumpers, "bumper",
                        "press a bumper, then press Enter"))
    lines.append(_event(module, config, ask, buttons, "button",
                        "press the start button (B0), then press Enter"))
    lines.append(_sound(bot, ask))
    return lines


def _topic_line(topic: _Topic, now: float, c: Config) -> Line:
    item = f"{topic.name}: rate, latency"
    expected = (f">= {c.rate_share * topic.rate:.0f} Hz, latency <= "
                f"{topic.max_latency * 1000:.0f} ms")
    if len(topic.arrivals) < 2:
        return Line(item, f"{len(topic.arrivals)} messages in {c.listen:g} s", expected,
                    "FAIL")
    stamps = np.array([s for _, s in topic.arrivals])
    latency = np.array([arrived - s for arrived, s in topic.arrivals])
    rate = (len(stamps) - 1) / max(stamps[-1] - stamps[0], 1e-9)
    late = float(np.percentile(latency, 95))
    age = now - topic.arrivals[-1][0]
    measured = f"{rate:.1f} Hz, latency p95 {late * 1000:.0f} ms"
    problems = []
    if age > max(c.stale_periods / topic.rate, c.poll * 2):
        problems.append(f"stopped: nothing for the last {age:.1f} s")
    if rate < c.rate_share * topic.rate:
        problems.append("too slow")
    if late > topic.max_latency:
        problems.append("too late")
    if problems:
        measured += " (" + "; ".join(problems) + ")"
    return Line(item, measured, expected, "FAIL" if problems else "ok")


def _frames(bot: Any, config: Config) -> list[Line]:
    """The colour image's and the cloud's shapes, the cloud's depth, the intrinsics."""
    camera, c = config.camera, config.check
    size = (int(camera.height), int(camera.width), 3)
    image, cloud = bot.get_rgb_image(), bot.get_point_cloud()
    lines = []
    for name, array in (("colour image", image), ("point cloud", cloud)):
        shape = None if array is None else tuple(np.shape(array))
        lines.append(Line(f"{name}: size", "none" if shape is None else "x".join(map(str, shape)),
                          "x".join(map(str, size)), "ok" if shape == size else "FAIL"))
    if cloud is not None:
        depth = np.isfinite(np.asarray(cloud, dtype=np.float32)[..., 2])
        share = float(depth.mean()) if depth.size else 0.0
        lines.append(Line("point cloud: pixels with depth", f"{share:.0%}",
                          f">= {c.min_depth_share:.0%}",
                          "ok" if share >= c.min_depth_share else "FAIL"))
    K = bot.get_rgb_K()
    K = None if K is None else np.asarray(K, dtype=float).reshape(3, 3)
    expected = (f"fx, fy within {c.focal_share:.0%} of {camera.fx:g}; centre within "
                f"{c.centre_px:g} px of ({camera.cx:g}, {camera.cy:g})")
    if K is None:
        lines.append(Line("colour intrinsics", "none", expected, "FAIL"))
    else:
        fx, fy, cx, cy = K[0, 0], K[1, 1], K[0, 2], K[1, 2]
        fits = (abs(fx / camera.fx - 1) <= c.focal_share and
                abs(fy / camera.fy - 1) <= c.focal_share and
                math.hypot(cx - camera.cx, cy - camera.cy) <= c.centre_px)
        lines.append(Line("colour intrinsics", f"fx {fx:.1f}, fy {fy:.1f}, centre "
                          f"({cx:.1f}, {cy:.1f})", expected, "ok" if fits else "FAIL"))
    return lines


def _wait(module: ModuleType, seconds: float, done: Callable[[], bool], poll: float) -> bool:
    """Polls on ROS time until `done()` or `seconds` have passed."""
    start = float(module.get_time())
    while not done():
        if float(module.get_time()) - start > seconds:
            return False
        module.sleep(poll)
    return True


def _pushed(module: ModuleType, bot: Any, config: Config, ask: Ask | None) -> Line:
    c = config.check
    item, expected = "odometry follows a push", f">= {c.push_distance * 100:.0f} cm"
    if ask is None:
        return Line(item, "not tried", expected + " (--interactive)", "skipped")
    first = bot.get_odometry()
    ask(f"push the robot by hand at least {c.push_distance * 100:.0f} cm, then press Enter")
    if first is None:
        return Line(item, "no odometry", expected, "FAIL")
    moved = [0.0]

    def far_enough() -> bool:
        now = bot.get_odometry()
        if now is not None:
            moved[0] = math.hypot(now[0] - first[0], now[1] - first[1])
        return moved[0] >= c.push_distance

    ok = _wait(module, c.prompt_timeout, far_enough, c.poll)
    return Line(item, f"moved {moved[0] * 100:.1f} cm", expected, "ok" if ok else "FAIL")


def _event(module: ModuleType, config: Config, ask: Ask | None, events: list[Any], name: str,
           prompt: str) -> Line:
    c = config.check
    item, expected = f"{name} callback", "a press and a release"
    if ask is None:
        return Line(item, "not tried", expected + " (--interactive)", "skipped")
    ask(prompt)
    ok = _wait(module, c.prompt_timeout,
               lambda: {int(e.state) for e in events} >= {0, 1}, c.poll)
    states = ", ".join("press" if int(e.state) else "release" for e in events[:4]) or "none"
    return Line(item, states, expected, "ok" if ok else "FAIL")


def _sound(bot: Any, ask: Ask | None) -> Line:
    item, expected = "sound", "heard at the robot"
    if ask is None:
        return Line(item, "not tried", expected + " (--interactive)", "skipped")
    bot.play_sound(0)
    heard = ask("a sound played: did you hear it? [Y/n]").strip().lower() in ("", "y", "yes")
    return Line(item, "heard" if heard else "not heard", expected, "ok" if heard else "FAIL")
