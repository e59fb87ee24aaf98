"""The benchmark's pictures: success by variant, time to park, final poses in the garage
frame, and the trajectory of every failure."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from franklin_bt.core.garage_model import default_shape
from franklin_bt.core.geometry import Pose2D


def _group(runs: list[dict]) -> dict[str, list[dict]]:
    groups: dict[str, list[dict]] = {}
    for r in runs:
        key = f"variant {r['variant']}" if r.get("variant") else "files"
        groups.setdefault(key, []).append(r)
    return dict(sorted(groups.items()))


def plot_all(runs: list[dict], out_dir: Path, title: str) -> list[Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = [_success(runs, out_dir / "success.png", title),
             _times(runs, out_dir / "time_to_park.png", title),
             _final_poses(runs, out_dir / "final_poses.png", title)]
    failures = [r for r in runs if r["outcome"] != "parked"]
    if failures:
        paths.append(_failures(failures, out_dir / "failures.png", title))
    else:  # an earlier run's failures must not outlive it in the same folder
        (out_dir / "failures.png").unlink(missing_ok=True)
    return paths


def _success(runs, path, title):
    groups = _group(runs)
    fig, ax = plt.subplots(figsize=(5, 3.2))
    names = list(groups)
    rates = [100 * sum(r["outcome"] == "parked" for r in g) / len(g) for g in groups.values()]
    bars = ax.bar(names, rates, color="#3b7dd8")
    for bar, g, rate in zip(bars, groups.values(), rates, strict=True):
        ax.text(bar.get_x() + bar.get_width() / 2, rate + 1, f"{rate:.0f} % of {len(g)}",
                ha="center", fontsize=8)
    ax.set_ylim(0, 110)
    ax.set_ylabel("parked (%)")
    ax.set_title(f"{title}: success")
    return _save(fig, path, dpi=110)


def _times(runs, path, title):
    fig, ax = plt.subplots(figsize=(5, 3.2))
    drawn = False
    for name, group in _group(runs).items():
        times = [r["sim_time_s"] for r in group if r["outcome"] == "parked"]
        if times:
            ax.hist(times, bins=20, alpha=0.6, label=name)
            drawn = True
    ax.set_xlabel("simulated time to park (s)")
    ax.set_ylabel("runs")
    if drawn:
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "no run parked", ha="center", transform=ax.transAxes)
    ax.set_title(f"{title}: time to park")
    return _save(fig, path, dpi=110)


def _final_poses(runs, path, title):
    shape = default_shape()
    fig, ax = plt.subplots(figsize=(4.5, 4.5))
    w2, d = shape.interior_width / 2, shape.interior_depth
    ax.add_patch(plt.Rectangle((-w2, -d / 2), 2 * w2, d, fill=False, color="goldenrod", lw=2))
    for r in runs:
        if r["outcome"] != "parked":
            continue
        lateral, depth, yaw = r["garage_offset"]
        a = math.radians(yaw)
        ax.arrow(lateral, -depth, 0.03 * math.sin(-a), 0.03 * math.cos(a), head_width=0.006,
                 color="#2a9d55", alpha=0.5, length_includes_head=True)
    ax.set_aspect("equal")
    ax.set_xlim(-0.3, 0.3)
    ax.set_ylim(-0.3, 0.3)
    ax.set_xlabel("lateral offset (m)")
    ax.set_ylabel("depth (m, back wall up)")
    ax.set_title(f"{title}: final poses in the garage", fontsize=9)
    return _save(fig, path, dpi=110)


def _failures(failures, path, title):
    shape = default_shape()
    n = len(failures)
    cols = min(4, n)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3 * cols, 3 * rows), squeeze=False)
    for ax, r in zip(axes.flat, failures, strict=False):
        if "garage_pose" in r:  # a run whose worker died has no world to draw
            gx, gy, gyaw = r["garage_pose"]
            for name, rect in shape.parts(Pose2D(gx, gy, math.radians(gyaw))).items():
                corners = rect.corners()
                ax.fill(corners[:, 0], corners[:, 1],
                        color="purple" if name.startswith("pillar") else "gold")
        traj = r.get("trajectory") or []
        if traj:
            xs, ys = zip(*traj, strict=True)
            ax.plot(xs, ys, color="#3b7dd8", lw=1)
            ax.plot(xs[0], ys[0], "o", color="grey")
            ax.plot(xs[-1], ys[-1], "x", color="red")
        ax.set_aspect("equal")
        ax.set_title(f"{Path(str(r['case'])).name[:28]}\n{r['reason'][:34]}", fontsize=7)
        ax.tick_params(labelsize=6)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.suptitle(f"{title}: failures", fontsize=9)
    return _save(fig, path, dpi=100)


def _save(fig, path: Path, dpi: int) -> Path:
    """Lay out, write and free one figure (pyplot keeps every open figure otherwise)."""
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path
