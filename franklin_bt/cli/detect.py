"""`franklin detect IMAGE [--cloud CLOUD.npy] [--json]`."""

from __future__ import annotations

import argparse
import io
import json
import re
from pathlib import Path
from typing import TYPE_CHECKING

from franklin_bt.core.errors import InputError

if TYPE_CHECKING:
    import numpy as np

    from franklin_bt.core.config import Config


def add_parser(sub: argparse._SubParsersAction) -> None:
    detect = sub.add_parser("detect", help="run perception on one colour frame (and cloud)")
    detect.add_argument("image", type=Path, help="the colour frame: a 640x480 image file "
                        "(PNG, JPEG)")
    detect.add_argument("--cloud", type=Path, default=None,
                        help="organised 480x640x3 cloud, optical frame, metres (.npy)")
    detect.add_argument("--json", action="store_true", help="print JSON")
    detect.add_argument("-o", "--overlay", type=Path, default=None, metavar="FILE.png",
                        help="also draw the detections, the rejected blobs with their reasons "
                        "and each colour band's mask, beside each other")
    detect.set_defaults(handler=run_detect)


def load_cloud(path: Path, shape: tuple[int, int], max_bytes: int) -> np.ndarray:
    """The cloud, its shape and type checked from the .npy header before the data is
    read: a header may claim any size."""
    import numpy as np

    from franklin_bt.core.input_files import read_bounded, read_npy

    data = read_bounded(path, max_bytes, "--cloud", "input.cloud_bytes")

    def check(array_shape: tuple[int, ...], fortran: bool, dtype: np.dtype) -> None:
        if array_shape != (*shape, 3) or not np.issubdtype(dtype, np.floating):
            raise InputError(str(path), "--cloud", f"expected a float array of shape "
                             f"{(*shape, 3)}, got {dtype} {array_shape}")

    try:
        return read_npy(io.BytesIO(data), check)
    except InputError:
        raise
    except EOFError as exc:  # a header that promised more data
        raise InputError(str(path), "--cloud", f"a damaged .npy array ({exc})") from None
    except (ValueError, OSError, SyntaxError) as exc:
        raise InputError(str(path), "--cloud", f"not a numpy .npy array ({exc})") from None


def load_image(path: Path, width: int, height: int, max_bytes: int) -> np.ndarray:
    """The colour frame, its size read from the file's header before it is decoded: a
    small file may claim 30000x30000 pixels."""
    import cv2
    import numpy as np
    import PIL.Image

    from franklin_bt.core.input_files import read_bounded

    data = read_bounded(path, max_bytes, "IMAGE", "input.image_bytes")
    try:
        with PIL.Image.open(io.BytesIO(data)) as header:
            size = header.size
    except PIL.Image.DecompressionBombError as exc:  # its header claims a huge image
        claimed = re.search(r"\((\d+) pixels\)", str(exc))
        raise InputError(str(path), "IMAGE", f"expected {width}x{height}, the header claims "
                         f"{claimed.group(1) if claimed else 'far more'} pixels") from None
    except (PIL.UnidentifiedImageError, OSError, ValueError) as exc:
        raise InputError(str(path), "IMAGE", f"not a readable image file "
                         f"({exc.__class__.__name__})") from None
    if size != (width, height):
        raise InputError(str(path), "IMAGE", f"expected {width}x{height}, "
                         f"got {size[0]}x{size[1]}")
    image = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)
    if image is None or image.shape[:2] != (height, width):
        raise InputError(str(path), "IMAGE", "not a readable image file")
    return image


def run_detect(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.skills.perception import Perception

    cam, limits = config.camera, config.input
    image = load_image(args.image, int(cam.width), int(cam.height), int(limits.image_bytes))
    cloud = load_cloud(args.cloud, image.shape[:2], int(limits.cloud_bytes)) \
        if args.cloud else None
    if args.overlay is not None and args.overlay.suffix.lower() not in (".png", ".jpg"):
        raise InputError(str(args.overlay), "-o", "expected a .png or .jpg file name")
    perception = Perception(config)
    detections = perception.detect(image, cloud)
    if args.overlay is not None:
        import cv2

        from franklin_bt.viz.detection_drawing import overlay

        if not cv2.imwrite(str(args.overlay), overlay(image, perception, detections)):
            raise InputError(str(args.overlay), "-o", "could not write the picture there")
    result = detections.to_json()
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
