#!/usr/bin/env python3
"""Regenerate the robot and workcell URDFs for a list of pipe sizes.

Example::

    .venv/bin/python scripts/regenerate_urdf.py --diameters 0.3 0.6 1.0 1.5 -o out/urdf

For each diameter D it writes ``robot_D<D>.urdf`` and ``workcell_D<D>.urdf``
(D in metres, 3 decimals) and prints where the pipe sits. A new pipe size
changes the pipe body and, with the default ``--placement keep-surface``, its
placement and the plinth height (see :func:`pipeweld.config.job_config.resize_pipe`); the
link lengths stay as configured. The output folder is checked before any URDF is
rendered and written atomically (built in a hidden sibling, then swapped in).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from pipeweld.config.job_config import PIPE_PLACEMENTS, resize_pipe
from pipeweld.config.loading import load_config, parse_override
from pipeweld.exceptions import PipeweldError
from pipeweld.outputs.atomic import atomic_output_dir, atomic_write_text
from pipeweld.outputs.location import check_output_dir
from pipeweld.robot.description import render_robot_urdf, render_workcell_urdf

DEFAULT_OUTPUT = "out/urdf"


def main(argv: Sequence[str] | None = None) -> int:
    """Parse arguments, render every size, write the folder; return the exit status."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", type=Path, default=None, help="base YAML configuration")
    parser.add_argument("--set", dest="overrides", action="append", default=[],
                        metavar="KEY=VALUE", help="override a config value (repeatable)")
    parser.add_argument("--diameters", type=float, nargs="+", required=True, metavar="D",
                        help="pipe outer diameters [m]")
    parser.add_argument("--placement", choices=PIPE_PLACEMENTS, default="keep-surface",
                        help="how the pipe is placed when its size changes")
    parser.add_argument("-o", "--output", default=DEFAULT_OUTPUT,
                        help="output folder (its parent must exist, except for the default)")
    args = parser.parse_args(argv)
    try:
        base = load_config(args.config, dict(parse_override(t) for t in args.overrides))
        configs = [resize_pipe(base, d, args.placement) for d in args.diameters]
        default = args.output == DEFAULT_OUTPUT
        out = check_output_dir(args.output, "-o", parents=default)
        rendered = [(c, render_robot_urdf(c), render_workcell_urdf(c)) for c in configs]
        if default:
            out.parent.mkdir(exist_ok=True)
        with atomic_output_dir(out, "-o") as tmp:
            for cfg, robot, workcell in rendered:
                tag = f"D{cfg.pipe.diameter:.3f}"
                atomic_write_text(tmp / f"robot_{tag}.urdf", robot)
                atomic_write_text(tmp / f"workcell_{tag}.urdf", workcell)
    except PipeweldError as exc:
        print(f"regenerate_urdf: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("regenerate_urdf: interrupted", file=sys.stderr)
        return 130
    print(f"{'D [m]':>7s} {'centre x [m]':>13s} {'centre z = q1 [m]':>18s} {'column gap ok':>14s}")
    for cfg, _, _ in rendered:
        need = cfg.pipe.radius + cfg.weld.standoff + cfg.robot.link_lengths[-1]
        ok = "yes" if cfg.pipe.distance > need else f"no (< {need:.3f})"
        if not cfg.construction.column_in_plane:  # links pass beside the column
            ok = "n/a (behind)"
        print(f"{cfg.pipe.diameter:7.3f} {cfg.pipe.distance:13.3f} "
              f"{cfg.pipe.centre_height:18.3f} {ok:>14s}")
    print(f"wrote {2 * len(rendered)} URDFs to {out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
