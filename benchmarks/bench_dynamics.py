"""Benchmark of the trajectory dynamics (issue 3): µs per sample over N random states.

Rows, for the paper's arm and the UR5, all measured in the same run:

* ``pin.rnea loop``: the baseline, a Python loop of ``pin.rnea`` storing tau;
* ``trajectory_dynamics``: the project's call, efforts from that loop plus the
  joint wrenches (joint frame and world axes) and its self-check;
* ``trajectory_dynamics(wrenches='rnea')``: the same from ``data.f`` and
  ``data.oMi`` read per sample (shown to say why it is not the default);
* ``newton_euler, efforts + data.f``: the vectorised hand recursion alone;
* ``newton_euler, + world axes``: the same with the world-axes wrenches.

Target (issue 3): ``trajectory_dynamics`` <= 1.5 x the rnea loop. Issue 3 also
asked for the hand recursion <= 0.5 µs per sample, met with constant-skipping vectors
and a tape replay; issue 24 measured those at 0.1 % of the weld job
(benchmarks/bench_speed_code.py) and put back the plain recursion, which misses both
targets: a few µs per sample, some 20 ms of a 6-9 s weld job.

The machine may be shared: the cases are timed in interleaved rounds; the table gives
the median and best µs per sample and the median over rounds of the ratio to the same
round's rnea loop.

Run: ``.venv/bin/python benchmarks/bench_dynamics.py [--samples N] [--repeats R]``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

TARGET_RATIO = 1.5  # trajectory_dynamics / rnea loop


def _rounds(cases, repeats: int) -> list[list[float]]:
    """Per case, the µs per sample of each round; every round times each case once.

    Interleaving the cases round by round, rather than timing each case
    ``repeats`` times in a row, keeps a shared machine's load changes out of the
    ratios: each round's ratio compares runs made seconds apart.
    """
    for _, func, _ in cases:
        func()  # warm-up (imports, caches)
    out: list[list[float]] = [[] for _ in cases]
    for _ in range(repeats):
        for k, (_, func, count) in enumerate(cases):
            start = time.perf_counter()
            func()
            out[k].append((time.perf_counter() - start) / count * 1e6)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=10_000, help="random states N")
    parser.add_argument("--repeats", type=int, default=7, help="timed repeats (median, best)")
    args = parser.parse_args(argv)

    import numpy as np
    import pinocchio as pin

    from pipeweld.config.loading import load_config
    from pipeweld.dynamics.chain import chain_from_model
    from pipeweld.dynamics.newton_euler import newton_euler
    from pipeweld.dynamics.rigid_body import trajectory_dynamics
    from pipeweld.robot.model import load_model
    from pipeweld.robot.reference_arms import load_robot_model

    n = args.samples
    robots = {"paper arm": load_model(load_config()).model, "UR5": load_robot_model("ur5")}
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(
        f"N = {n} random states, {args.repeats} repeats; µs per sample (median / best); "
        f"ratio = median over rounds of (case / rnea loop); load average {load:.2f} on "
        f"{os.cpu_count()} CPUs"
    )
    header = f"{'robot':10s} {'method':42s} {'median':>8s} {'best':>8s} {'ratio':>7s}"
    print(header)
    print("-" * len(header))
    verdicts = []
    for name, model in robots.items():
        rng = np.random.default_rng(2026)
        q = rng.uniform(-np.pi, np.pi, size=(n, model.nv))
        dq = rng.uniform(-1.0, 1.0, size=(n, model.nv))
        ddq = rng.uniform(-3.0, 3.0, size=(n, model.nv))
        data = model.createData()
        chain = chain_from_model(model)

        def rnea_loop(model=model, data=data, q=q, dq=dq, ddq=ddq):
            tau = np.empty((n, model.nv))
            for k in range(n):
                tau[k] = pin.rnea(model, data, q[k], dq[k], ddq[k])
            return tau

        n_slow = max(n // 10, 1)  # the per-sample data.f path is slow: time a tenth
        cases = [
            ("pin.rnea loop (baseline)", rnea_loop, n),
            (
                "trajectory_dynamics",
                lambda m=model, a=q, b=dq, c=ddq: trajectory_dynamics(m, a, b, c),
                n,
            ),
            (
                "trajectory_dynamics(wrenches='rnea')",
                lambda m=model, a=q, b=dq, c=ddq, ns=n_slow: trajectory_dynamics(
                    m, a[:ns], b[:ns], c[:ns], wrenches="rnea"
                ),
                n_slow,
            ),
            (
                "newton_euler, efforts + data.f",
                lambda ch=chain, a=q, b=dq, c=ddq: newton_euler(ch, a, b, c, world=False),
                n,
            ),
            (
                "newton_euler, + world axes",
                lambda ch=chain, a=q, b=dq, c=ddq: newton_euler(ch, a, b, c, world=True),
                n,
            ),
        ]
        rounds = _rounds(cases, args.repeats)
        results = {}
        for (label, _, _), us in zip(cases, rounds, strict=True):
            ratio = statistics.median(u / b for u, b in zip(us, rounds[0], strict=True))
            results[label] = (statistics.median(us), ratio)
            print(
                f"{name:10s} {label:42s} {statistics.median(us):8.3f} {min(us):8.3f} {ratio:6.2f}x"
            )
        ratio = results["trajectory_dynamics"][1]
        recursion = results["newton_euler, efforts + data.f"][0]
        verdicts.append(
            f"{name}: recursion {recursion:.3f} µs/sample; "
            f"trajectory_dynamics {ratio:.2f}x rnea loop (target <= {TARGET_RATIO}) "
            f"{'met' if ratio <= TARGET_RATIO else 'NOT met'}"
        )
    print()
    for v in verdicts:
        print(v)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
