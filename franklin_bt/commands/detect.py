"""`franklin detect IMAGE [--cloud CLOUD.npy] [--json]`."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import cv2
import numpy as np

from franklin_bt.config import Config
from franklin_bt.errors import InputError
from franklin_bt.perception import Perception


def add_parser(sub: argparse._SubParsersAction) -> None:
    detect = sub.add_parser("detect", help="run perception on one colour frame (and cloud)")
    detect.add_argument("image", type=Path)
    detect.add_argument("--cloud", type=Path, default=None,
                        help="organised 480x640x3 cloud, optical frame, metres (.npy)")
    detect.add_argument("--json", action="store_true", help="print JSON (shared/spec/cli.md)")
    detect.set_defaults(handler=run_detect)


def load_cloud(path: Path, shape: tuple[int, int]) -> np.ndarray:
    try:
        cloud = np.load(path, allow_pickle=False)
    except FileNotFoundError:
        raise InputError(str(path), "--cloud", "no such file") from None
    except (OSError, ValueError) as exc:
        raise InputError(str(path), "--cloud", f"not a numpy .npy array ({exc})") from None
    if cloud.shape != (*shape, 3) or not np.issubdtype(cloud.dtype, np.floating):
        raise InputError(str(path), "--cloud", f"expected a float array of shape "
                         f"{(*shape, 3)}, got {cloud.dtype} {cloud.shape}")
    return cloud


def run_detect(args: argparse.Namespace, config: Config) -> int:
    if not args.image.is_file():
        raise InputError(str(args.image), "IMAGE", "no such file")
    image = cv2.imread(str(args.image), cv2.IMREAD_COLOR)
    if image is None:
        raise InputError(str(args.image), "IMAGE", "not a readable image file")
    cam = config.camera
    if image.shape[:2] != (cam.height, cam.width):
        raise InputError(str(args.image), "IMAGE", f"expected {cam.width}x{cam.height}, "
                         f"got {image.shape[1]}x{image.shape[0]}")
    cloud = load_cloud(args.cloud, image.shape[:2]) if args.cloud else None
    result = Perception(config).detect(image, cloud).to_json()
    if args.json:
        print(json.dumps(result))
        return 0
    print(f"garage: {'seen' if result['garage'] else 'not seen'} "
          f"({result['garage_points']} floor points)")
    for kind in ("pillars", "obstacles"):
        for item in result[kind]:
            where = f" at x={item['x']:.3f} m, y={item['y']:.3f} m" if "x" in item else ""
            name = item.get("colour", "pillar")
            print(f"{name}: pixel ({item['u']:.0f}, {item['v']:.0f}), {item['area']:.0f} px{where}")
    return 0
