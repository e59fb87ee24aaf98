"""`franklin calibrate FRAME... --labels LABELS.yaml -o colours.yaml`: the perception's HSV
bands fitted to a few labelled frames of the day's light, written as a `--config` file;
it prints, per label column, the agreement before and after."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from franklin_bt.core.errors import InputError

if TYPE_CHECKING:
    from franklin_bt.core.config import Config


def add_parser(sub: argparse._SubParsersAction) -> None:
    calibrate = sub.add_parser("calibrate", help="fit the colour bands to labelled frames of "
                               "the day's light; writes a --config file")
    calibrate.add_argument("frames", type=Path, nargs="+", metavar="FRAME",
                           help="colour frames (640x480 PNG or JPEG) from the robot's camera")
    calibrate.add_argument("--labels", type=Path, required=True, metavar="LABELS.yaml",
                           help="per frame file name: {garage: true|false, pillars: 0-2 or "
                           "null, obstacles: [red, green, blue]} (cylinders on the floor)")
    calibrate.add_argument("-o", "--output", type=Path, required=True, metavar="colours.yaml",
                           help="the fitted bands, for `franklin --config colours.yaml ...`")
    calibrate.set_defaults(handler=run_calibrate)


def run_calibrate(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.cli.detect import load_image
    from franklin_bt.skills.colour_fit import (
        COLUMNS,
        REFUSED,
        agreement,
        fit,
        override_text,
        read_labels,
    )

    if args.output.suffix.lower() not in (".yaml", ".yml"):
        raise InputError(str(args.output), "-o", "expected a .yaml file name")
    labels = read_labels(args.labels, args.frames, config)
    cam, limits = config.camera, config.input
    images = {p.name: load_image(p, int(cam.width), int(cam.height), int(limits.image_bytes))
              for p in args.frames}
    before = agreement(config, images, labels)
    fitted, fits = fit(config, images, labels)
    after = agreement(fitted, images, labels)
    print(f"{'label column':14s}{'today':>10s}{'fitted':>10s}")
    for column in COLUMNS:
        (a0, n), (a1, _) = before[column], after[column]
        if n:
            print(f"{column:14s}{a0:>5d} / {n:<3d}{a1:>5d} / {n:<3d}")
    for f in fits:
        change = "kept" if f.fitted == f.today else f"{f.today} -> {f.fitted}"
        refused = f"; {f.refused} moves refused ({REFUSED})" if f.refused else ""
        print(f"{f.colour}: {change}{refused}")
    args.output.write_text(override_text(fitted, fits, len(images)))
    print(f"wrote {args.output}: use it with franklin --config {args.output} ...")
    return 0
