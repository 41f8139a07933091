"""Property-based tests of the weld job over the configuration space (issue 12).

Hypothesis draws configurations around the paper's (pipe, link lengths and section,
density, torch mass, travel speed, ramps, sample period, start angle, direction,
overlap, planner options), mostly in the meaningful range and some with one field
outside it (NaN, +-inf, 0, negatives, 1e+-300, wrong types, lists of the wrong
length). Each draw runs the weld job without plots, animation or verification and
must end either

* in a result whose every sample satisfies the invariants, checked by computations
  independent of the job's own: the tip on the seam (closed-form FK against the seam
  circle, within ``TIP_TOL``), the tool radial to the pipe (within ``TOOL_TOL``, and
  the unwrapped tool angle continuous), clearances from the pipe, the floor and the
  plinth column at least the margins (a point-to-segment distance written here, within
  ``CLEARANCE_TOL``), every number finite, joint limits respected when the job calls
  the weld feasible, and the efforts equal to ``pinocchio.rnea`` of a model built here
  from the job's URDF on a few samples;
* or in a :class:`~pipeweld.exceptions.PipeweldError` (which the CLI maps to exit 2).

Any other exception fails. Derandomised (the project's profile in tests/conftest.py),
no shrinking (a failure is reported as drawn, to keep the time bounded), a fixed number
of examples. Values that would allocate without bound on a build without the work
estimate (travel speed 1e-7, dt 1e-7, planner spacing 1e-9) are left to the CLI fuzz
test, which runs them under a memory limit.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, event, given, settings
from hypothesis import strategies as st

from pipeweld.config.job_config import Config
from pipeweld.config.loading import load_config
from pipeweld.exceptions import PipeweldError
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.motion.trajectory import trajectory_table
from pipeweld.outputs.text_formats import json_text
from pipeweld.weld.weld_job import run_weld

TIP_TOL = 1e-6  # [m] tip off the seam circle
TOOL_TOL = 1e-6  # [rad] tool off the radial direction
CLEARANCE_TOL = 1e-3  # [m] below a margin, between the planner's check points
EFFORT_RTOL = 1e-9  # relative, against pin.rnea
EXAMPLES = 20

PAPER = load_config()
L = PAPER.robot.link_lengths

#: Meaningful ranges: (field, strategy).
INSIDE = {
    "pipe.diameter": st.floats(0.8, 1.2),
    "pipe.distance": st.floats(2.9, 3.4),
    "pipe.centre_height": st.floats(3.2, 3.8),
    "robot.link_lengths": st.tuples(*(st.floats(0.95 * v, 1.05 * v) for v in L)).map(list),
    "robot.width": st.floats(0.02, 0.05),
    "robot.thickness": st.floats(0.003, 0.01),
    "robot.density": st.floats(500.0, 3000.0),
    "robot.torch_mass": st.floats(0.0, 20.0),
    "weld.travel_speed": st.floats(0.003, 0.02),
    "weld.dt": st.floats(0.05, 0.5),
    "weld.ramp_time": st.floats(0.0, 5.0),
    "weld.start_angle": st.floats(-4.0, 4.0),
    "weld.direction": st.sampled_from(["ccw", "cw"]),
    "weld.overlap": st.floats(0.0, 0.5),
    "planner.elbow": st.sampled_from(["auto", "up", "down"]),
    "planner.plinth_obstacle": st.booleans(),
    "planner.sample_spacing": st.floats(0.0087, 0.0175),
}

NON_FINITE = [math.nan, math.inf, -math.inf]
#: Values outside the meaningful range, per field (one of them per "outside" draw).
OUTSIDE = {
    "pipe.diameter": [*NON_FINITE, 0.0, -1.0, 1e-300, 1e300, "abc"],
    "pipe.distance": [*NON_FINITE, -3.0, 0.0, 1e300],
    "pipe.centre_height": [*NON_FINITE, -1.0, 1e300],
    "robot.link_lengths": [[1.0, 2.0], [1e300, *L[1:]], [math.nan, *L[1:]], [-1.0, *L[1:]],
                           [1e-300, *L[1:]], "abc", [*L, 1.0]],
    "robot.width": [*NON_FINITE, 0.0, 1e-300, 1e300, -0.03],
    "robot.thickness": [*NON_FINITE, 0.0, 1e300],
    "robot.density": [*NON_FINITE, 0.0, -1.0, 1e-300, 1e300, [1190.0]],
    "robot.torch_mass": [*NON_FINITE, -1.0, 1e6, 1e300],
    "weld.travel_speed": [*NON_FINITE, 0.0, -0.005, 1e-300, 1e300, "fast"],
    "weld.dt": [*NON_FINITE, 0.0, -0.1, 1e6, 1e300],
    "weld.ramp_time": [*NON_FINITE, -1.0, 1e300],
    "weld.start_angle": [*NON_FINITE, 1e300, -100.0, 1e-300],
    "weld.direction": ["up", 1, None],
    "weld.overlap": [*NON_FINITE, -7.0, 1e300, -6.283185307179586],
    "planner.elbow": ["sideways", 0, None],
    "planner.plinth_obstacle": ["maybe", 2],
    "planner.sample_spacing": [*NON_FINITE, 0.0, -0.01, 10.0, 1e300],
}


@st.composite
def configs(draw) -> dict:
    """Dotted-key overrides: every field in range, and with probability ~1/3 one outside."""
    overrides = {k: draw(v) for k, v in INSIDE.items() if draw(st.integers(0, 2)) == 0}
    if draw(st.integers(0, 2)) == 0:
        field = draw(st.sampled_from(sorted(OUTSIDE)))
        overrides[field] = draw(st.sampled_from(OUTSIDE[field]))
    return overrides


def _segment_distance(p, a, b):
    """Distance of point(s) p to segments a-b, by projection (written independently)."""
    ab, ap = b - a, p - a
    t = np.clip(np.sum(ap * ab, -1) / np.maximum(np.sum(ab * ab, -1), 1e-300), 0.0, 1.0)
    return np.linalg.norm(ap - t[..., None] * ab, axis=-1)


def _column_distance(a, b, height, n=64):
    """Distance of segments a-b to the column x = 0, z in [0, height], on n column points."""
    z = np.linspace(0.0, 1.0, n)[None, :] * height[:, None]
    pts = np.stack([np.zeros_like(z), z], axis=-1)  # (N, n, 2)
    d = _segment_distance(pts, a[:, None, :], b[:, None, :]).min(axis=1)
    # The column points are height / (n - 1) apart: a sampled distance over-estimates by
    # at most half that spacing; a crossing of the column gives ~0.
    return d - 0.5 * height / (n - 1)


def _check_invariants(cfg: Config, result) -> None:
    traj = result.trajectory
    q = traj.q
    assert np.isfinite(q).all() and np.isfinite(traj.dq).all() and np.isfinite(traj.ddq).all()
    effort = traj.dynamics.effort
    assert np.isfinite(effort).all()
    json.loads(json_text(result.summary), parse_constant=lambda c: pytest.fail(f"summary {c}"))
    # Tip on the seam, tool radial: the closed-form FK of q against the seam circle.
    pose = forward_kinematics(q, cfg.robot.link_lengths)
    centre = np.array([cfg.pipe.distance, cfg.pipe.centre_height])
    rho = cfg.pipe.diameter / 2.0 + cfg.weld.standoff
    target = centre + rho * np.column_stack([np.cos(traj.phi), np.sin(traj.phi)])
    np.testing.assert_allclose(pose.tip_position_in_world, target, rtol=0, atol=TIP_TOL)
    tool = np.sum(q[:, 1:], axis=1)
    off = (tool - traj.phi - math.pi + math.pi) % (2 * math.pi) - math.pi
    np.testing.assert_allclose(off, 0.0, rtol=0, atol=TOOL_TOL)
    header, columns = trajectory_table(traj)
    # The tool_angle column is unwrapped: phi + pi less one whole number of turns over the
    # whole weld, the one that puts the start in (-pi, pi] (pipeweld.geometry.seam).
    col = np.asarray(columns[header.index("tool_angle")], dtype=float)
    turns = (col - traj.phi - math.pi) / (2 * math.pi)
    np.testing.assert_allclose(turns, np.round(turns[0]), rtol=0, atol=TOOL_TOL)
    assert -math.pi - TOOL_TOL < col[0] <= math.pi + TOOL_TOL, col[0]
    # Clearances, recomputed on the joints of the FK.
    j = pose.joint_positions_in_world  # (N, 6, 2): joints 2..6 and the tip
    pl = cfg.planner
    pipe = _segment_distance(centre, j[:, 0:4], j[:, 1:5]) - cfg.pipe.diameter / 2.0
    assert pipe.min() >= pl.clearance_margin - CLEARANCE_TOL, pipe.min()
    assert j[..., 1].min() >= pl.floor_margin - CLEARANCE_TOL, j[..., 1].min()
    if cfg.construction.column_in_plane:
        for k in range(1, 5):
            d = _column_distance(j[:, k], j[:, k + 1], q[:, 0])
            assert d.min() >= pl.plinth_margin - CLEARANCE_TOL, (k, d.min())
    # Limits, when the job says the weld is feasible.
    s = result.summary
    if s["feasible"]:
        r = cfg.robot
        if s["within_limits"] is not True:
            pytest.fail("summary: feasible but not within the URDF limits")
        assert np.all(np.abs(q[:, 1:]) <= r.joint_limit + 1e-9)
        assert r.plinth_travel[0] - 1e-9 <= q[:, 0].min() <= q[:, 0].max() <= \
            r.plinth_travel[1] + 1e-9
        assert np.all(np.abs(traj.dq[:, 1:]) <= r.velocity_limit * (1 + 1e-9))
        assert np.all(np.abs(effort[:, 1:]) <= r.effort_limit * (1 + 1e-9))
        assert np.all(np.abs(effort[:, 0]) <= r.plinth_effort_limit * (1 + 1e-9))
    _check_efforts_against_rnea(result)


def _check_efforts_against_rnea(result) -> None:
    import pinocchio as pin

    model = pin.buildModelFromXML(result.robot_urdf)  # gravity (0, 0, -9.81): world z up
    data = model.createData()
    traj = result.trajectory
    n = len(traj.t)
    for i in sorted({0, n // 3, (2 * n) // 3, n - 1}):
        ref = pin.rnea(model, data, traj.q[i], traj.dq[i], traj.ddq[i])
        scale = max(1.0, float(np.max(np.abs(ref))))
        np.testing.assert_allclose(traj.dynamics.effort[i], ref, rtol=EFFORT_RTOL,
                                   atol=EFFORT_RTOL * scale)


@pytest.mark.slow
@settings(max_examples=EXAMPLES, deadline=None, phases=[Phase.explicit, Phase.generate],
          suppress_health_check=[HealthCheck.too_slow])
@given(overrides=configs())
def test_every_configuration_ends_in_a_valid_weld_or_a_typed_error(overrides):
    event(_weld_or_typed_error(overrides))


def _weld_or_typed_error(overrides: dict) -> str:
    try:
        cfg = PAPER.replace(**{**overrides, "verify.enabled": False})
        result = run_weld(cfg, plot_format=None, animation=False)
    except PipeweldError as exc:
        assert str(exc).strip() and "\n" not in str(exc).strip(), str(exc)
        return f"refused: {type(exc).__name__}"
    _check_invariants(cfg, result)
    return "weld: feasible" if result.summary["feasible"] else "weld: infeasible"


#: Draws the issue's fuzz run found failing, kept as explicit cases (each a class of it).
KNOWN = [
    {"robot.torch_mass": 1e6},  # 5: feasible while the efforts break the URDF limits
    {"robot.density": 1e300},  # 2: inf efforts and summary
    {"robot.width": 1e-300},  # 3: degenerate section, LinAlgError
    {"weld.start_angle": -100.0},  # 6: tool angle whole turns off
    {"weld.start_angle": 1e300},  # 6: blames weld.overlap
]


@pytest.mark.slow
@pytest.mark.parametrize("overrides", KNOWN, ids=[next(iter(k.items())).__str__() for k in KNOWN])
def test_known_failure_classes_end_in_a_valid_weld_or_a_typed_error(overrides):
    _weld_or_typed_error(overrides)


@pytest.mark.slow
def test_the_invariant_checks_reject_a_corrupted_weld():
    # The checks above can fail: the paper's weld passes them, and each corruption fails one.
    import dataclasses

    cfg = PAPER.replace(**{"verify.enabled": False})
    result = run_weld(cfg, plot_format=None, animation=False)
    _check_invariants(cfg, result)
    traj = result.trajectory

    def corrupted(**fields):
        return dataclasses.replace(result, trajectory=dataclasses.replace(traj, **fields))

    q = traj.q.copy()
    q[len(q) // 2, 3] += 1e-5  # one joint, one sample, 10 micro-radians
    effort = traj.dynamics.effort.copy()
    effort[-1, 2] *= 1 + 1e-7
    dyn = dataclasses.replace(traj.dynamics, effort=effort)
    turned = traj.q.copy()
    turned[len(q) // 2:, 5] += 2 * math.pi  # the same poses, the tool column jumps a turn
    tool = np.sum(turned[:, 1:], axis=1)
    for bad in (corrupted(q=q), corrupted(dynamics=dyn),
                corrupted(q=turned, tool_angle=tool)):
        with pytest.raises(AssertionError):
            _check_invariants(cfg, bad)
