"""Benchmark of the 3-D collision check (issue 17 item 4) on the paper's weld: ms per weld.

The trajectory is the weld job's (the real planner, the paper's time law, every sample of
trajectory.csv), the geometry the workcell URDF of the paper's config. Rows, all measured
in the same run, in interleaved rounds:

* ``computeDistances, every sample`` (baseline): ``forwardKinematics``,
  ``updateGeometryPlacements`` and ``pin.computeDistances`` over the checked pairs at every
  sample (:func:`pipeweld.robot.collision.distance_table`), then the minimum per pair;
* ``check_trajectory``: the job's check (bounds, then coal where they do not decide), with
  the exact minimum, where, the witness points and the counts;
* ``  of which: batch placements + bounds``: its vectorised part alone.

The check's minima are compared with the baseline's (they must agree to 1e-8 m). The table
gives the median and best ms over the rounds and the median over rounds of the ratio to the
same round's baseline.

Run: ``.venv/bin/python benchmarks/bench_collision.py [--repeats R]``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time


def _rounds(cases, repeats: int) -> list[list[float]]:
    """Per case, the ms of each round; every round times each case once (after a warm-up)."""
    for _, func in cases:
        func()
    out: list[list[float]] = [[] for _ in cases]
    for _ in range(repeats):
        for k, (_, func) in enumerate(cases):
            start = time.perf_counter()
            func()
            out[k].append((time.perf_counter() - start) * 1e3)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7, help="timed rounds (median, best)")
    args = parser.parse_args(argv)

    import numpy as np

    from pipeweld.config.loading import load_config
    from pipeweld.motion.time_law import time_law_from_config
    from pipeweld.motion.trajectory import joint_trajectory
    from pipeweld.planning.planner import plan_weld_path
    from pipeweld.planning.requirements.requirement_set import workcell_pairs
    from pipeweld.robot.batch_placements import batch_geometry_placements
    from pipeweld.robot.collision import (
        _lower_bounds,
        check_trajectory,
        collision_scene,
        distance_table,
    )
    from pipeweld.robot.description import render_workcell_urdf

    cfg = load_config()
    law = time_law_from_config(cfg)
    t = law.sample_times(cfg.weld.dt)
    traj = joint_trajectory(plan_weld_path(cfg).joint_path, law, t)
    q, phi = traj.q, traj.phi
    scene = collision_scene(render_workcell_urdf(cfg), workcell_pairs(cfg))

    def baseline():
        return distance_table(scene, q).min(axis=0)

    def bounds():
        placements = batch_geometry_placements(scene.model, scene.geometry, q)
        assert placements is not None
        return _lower_bounds(scene, placements)

    cases = [
        ("computeDistances, every sample (baseline)", baseline),
        ("check_trajectory", lambda: check_trajectory(scene, q, t, phi)),
        ("  of which: batch placements + bounds", bounds),
    ]
    rounds = _rounds(cases, args.repeats)
    check = check_trajectory(scene, q, t, phi)
    worst = float(np.max(np.abs(baseline() - [p.min_distance for p in check.pairs])))
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(
        f"paper weld: {len(q)} samples, {len(scene.pairs)} pairs "
        f"(not in the URDF: {', '.join(scene.missing) or 'none'}), {args.repeats} rounds; "
        f"ms per weld (median / best); ratio = median over rounds of (case / baseline); "
        f"load average {load:.2f} on {os.cpu_count()} CPUs"
    )
    header = f"{'method':44s} {'median':>8s} {'best':>8s} {'ratio':>7s}"
    print(header)
    print("-" * len(header))
    for (label, _), ms in zip(cases, rounds, strict=True):
        ratio = statistics.median(m / b for m, b in zip(ms, rounds[0], strict=True))
        print(f"{label:44s} {statistics.median(ms):8.1f} {min(ms):8.1f} {ratio:6.2f}x")
    print()
    print(
        f"check_trajectory: {check.evaluations} exact distances of "
        f"{len(q) * len(scene.pairs)} pair-samples; largest |min distance - baseline's| "
        f"{worst:.2g} m ({'agree' if worst <= 1e-8 else 'DISAGREE'}); "
        f"{'0 contacts, every margin kept' if check.ok else 'NOT clear'}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
