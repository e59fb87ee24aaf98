"""Test doubles for what a behaviour's `setup` hands in: a clock the test moves, and a
robot that only records what the behaviour asks of it."""

from __future__ import annotations


class ScriptedClock:
    """The mission's clock, at `t` seconds; the harness moves it one tick per tick."""

    def __init__(self, start: float = 0.0) -> None:
        self.t = start

    def now(self) -> float:
        return self.t

    def sleep(self, seconds: float) -> None:
        raise AssertionError("a behaviour must never sleep: return RUNNING and be ticked "
                             "again")


class ScriptedRobot:
    """Only what behaviours call on the robot directly: sounds, a velocity sent at once
    (the bumper guard's stop), and the camera's intrinsics (none: the config's)."""

    def __init__(self) -> None:
        self.sounds: list[int] = []
        self.commands: list[tuple[float, float]] = []

    def play_sound(self, sound_id: int = 0) -> None:
        self.sounds.append(sound_id)

    def cmd_velocity(self, linear: float = 0.0, angular: float = 0.0) -> None:
        self.commands.append((linear, angular))

    def get_rgb_K(self):
        return None
