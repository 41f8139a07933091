"""The smooth joint path q(phi): C2 splines of the free angles, closed form for the rest.

The free absolute angles Theta2(phi), Theta3(phi) are cubic B-splines of the
seam angle (C2). Joints 4..6 follow from the closed form of :mod:`pipeweld.geometry.ik`
for one elbow branch, so the tip is on the seam and the electrode radial by
construction, and their derivatives come from implicit differentiation of the
2R chain (no finite differences). q1 is constant.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.dynamics.planar_effort import PlanarArm, planar_efforts, weighted_peak
from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.clearance import (
    ChainClearance,
    ObstacleModel,
    chain_clearance,
    chain_winding,
)
from pipeweld.geometry.ik import arm_ik, normal, relative_from_absolute, unit, wrist_derivatives

if TYPE_CHECKING:  # scipy loads when a path is fitted, not at import
    from scipy.interpolate import BSpline
    from scipy.sparse import csr_matrix
from pipeweld.geometry.kinematics import forward_kinematics, wrap_angle
from pipeweld.geometry.seam import Seam, seam_points
from pipeweld.planning.grouped_difference import GroupedDifference
from pipeweld.planning.requirements.requirement import HingeSample
from pipeweld.planning.requirements.requirement_set import RequirementSet

Array = NDArray[np.float64]
#: Relative step of the refinement's finite-difference Jacobian.
DIFF_STEP = 1e-6


@dataclass(frozen=True)
class JointPathSample:
    """Joint path and its derivatives along the seam angle at N seam angles.

    Attributes:
        phi: (N,) seam angles [rad].
        q: (N, 6) q1 [m], q2..q6 [rad].
        dq_dphi: (N, 6) dq/dphi [m/rad, rad/rad].
        d2q_dphi2: (N, 6) d2q/dphi2 [m/rad^2, rad/rad^2].
        elbow_sine: (N,) sin(theta5), away from 0 on a planned path.
    """

    phi: Array
    q: Array
    dq_dphi: Array
    d2q_dphi2: Array
    elbow_sine: Array


@dataclass(frozen=True)
class JointPath:
    """A smooth (C2) joint path as a function of the seam angle.

    Attributes:
        phi_start: seam angle of the first weld point [rad].
        phi_end: seam angle of the last weld point [rad] (< phi_start for cw).
        q1: plinth height = pipe.centre_height [m].
        sigma: elbow sign of the 3R closed form (+1 'down', -1 'up').
        link_lengths: L2..L6 [m].
        seam: the seam geometry.
        free_angles: cubic B-spline of (Theta2, Theta3) [rad] over increasing phi.
        reference_phi: (F,) increasing seam angles of the unwrapping reference [rad].
        reference_theta45: (F, 2) continuous Theta4, Theta5 there [rad].
        obstacles: the pipe, the floor and the in-plane pairs, for the clearances.
        joint_turns: (6,) whole turns added to q1..q6 [rad] (multiples of 2 pi, 0 for q1;
            the same poses with other joint values, e.g. those nearest where the arm
            comes from); None: none.
    """

    phi_start: float
    phi_end: float
    q1: float
    sigma: float
    link_lengths: tuple[float, ...]
    seam: Seam
    free_angles: BSpline
    reference_phi: Array
    reference_theta45: Array
    obstacles: ObstacleModel
    joint_turns: tuple[float, ...] | None = None

    def evaluate(self, phi: ArrayLike) -> JointPathSample:
        """q, dq/dphi and d2q/dphi2 at seam angles ``phi`` [rad] within the path.

        Raises:
            ValueError: when an angle lies outside [phi_start, phi_end].
            InfeasiblePath: when the closed form has no solution there (never on a
                verified path).
        """
        phi = np.atleast_1d(np.asarray(phi, dtype=float))
        lo, hi = sorted((self.phi_start, self.phi_end))
        tol = 1e-9
        if phi.size and (phi.min() < lo - tol or phi.max() > hi + tol):
            raise ValueError(f"seam angles must lie in [{lo}, {hi}] rad")
        phi_c = np.clip(phi, lo, hi)
        t23 = self.free_angles(phi_c)
        d23 = self.free_angles(phi_c, 1)
        dd23 = self.free_angles(phi_c, 2)
        pts = seam_points(self.seam, phi)
        ik = arm_ik(
            t23[:, 0],
            t23[:, 1],
            pts.joint6_position_in_world,
            pts.tool_angle,
            self.link_lengths,
            self.seam.joint2_in_world,
            self.sigma,
        )
        if not ik.valid.all():
            bad = int(np.argmin(ik.valid))
            raise InfeasiblePath("joint 6 out of reach of links 4 and 5", phi=float(phi[bad]))
        angles = ik.link_angles.copy()
        for k in (0, 1):
            ref = np.interp(phi_c, self.reference_phi, self.reference_theta45[:, k])
            angles[:, 2 + k] = ref + wrap_angle(angles[:, 2 + k] - ref)
        rho = self.seam.wrist_radius
        der = wrist_derivatives(
            angles,
            d23,
            dd23,
            rho * normal(phi),
            -rho * unit(phi),
            1.0,
            0.0,
            self.link_lengths,
        )
        n = phi.shape[0]
        q = np.column_stack([np.full(n, self.q1), relative_from_absolute(angles)])
        if self.joint_turns is not None:
            q += np.asarray(self.joint_turns)
        dq = np.column_stack([np.zeros(n), relative_from_absolute(der.d1)])
        ddq = np.column_stack([np.zeros(n), relative_from_absolute(der.d2)])
        return JointPathSample(phi=phi, q=q, dq_dphi=dq, d2q_dphi2=ddq, elbow_sine=ik.elbow_sine)

    def clearances(self, phi: ArrayLike) -> ChainClearance:
        """Surface clearances from the pipe, the floor and the in-plane bodies at ``phi``."""
        pose = forward_kinematics(self.evaluate(phi).q, self.link_lengths)
        return chain_clearance(pose.joint_positions_in_world, self.obstacles, self.q1)

    def efforts(self, phi: ArrayLike, arm: PlanarArm, seam_rate: float) -> Array:
        """(N, 5) efforts of joints 2..6 [N m] at ``phi``, moving at ``seam_rate`` [rad/s]."""
        sample = self.evaluate(phi)
        theta = np.cumsum(sample.q[:, 1:], axis=1)
        rate = np.cumsum(sample.dq_dphi[:, 1:], axis=1) * seam_rate
        acc = np.cumsum(sample.d2q_dphi2[:, 1:], axis=1) * seam_rate**2
        return planar_efforts(arm, self.seam.joint2_in_world, theta, rate, acc)

    def clearance(self, phi: ArrayLike) -> Array:
        """(N,) smallest surface distance of links 2..5 to the pipe at ``phi`` [m]."""
        return self.clearances(phi).pipe_min

    def winding(self, phi: ArrayLike) -> Array:
        """Angle [rad] the chain joint 2 -> joint 6 sweeps about the pipe centre at ``phi``."""
        pose = forward_kinematics(self.evaluate(phi).q, self.link_lengths)
        return chain_winding(pose.joint_positions_in_world, self.seam.centre_in_world)


def fit_free_angles(phi: ArrayLike, theta23: ArrayLike, knot_spacing: float) -> BSpline:
    """Least-squares cubic B-spline of (Theta2, Theta3) [rad] over the seam angle.

    Args:
        phi: (S,) seam angles of the ladder path [rad] (any monotonic order).
        theta23: (S, 2) unwrapped Theta2, Theta3 there [rad].
        knot_spacing: target spacing of the interior knots [rad].

    Returns:
        A C2 spline over increasing phi, clamped at both ends.
    """
    phi = np.asarray(phi, dtype=float)
    y = np.asarray(theta23, dtype=float)
    order = np.argsort(phi)
    x, y = phi[order], y[order]
    lo, hi = float(x[0]), float(x[-1])
    pieces = max(1, int(round((hi - lo) / knot_spacing)))
    pieces = min(pieces, max(1, (len(x) - 4) // 2))
    inner = np.linspace(lo, hi, pieces + 1)[1:-1]
    knots = np.concatenate([[lo] * 4, inner, [hi] * 4])
    # Here, not at the top: scipy 0.1-0.5 s more on `pipeweld --help`.
    from scipy.interpolate import make_lsq_spline

    return make_lsq_spline(x, y, knots, k=3)


@dataclass(frozen=True)
class RefineSettings:
    """Weights and limits of :func:`refine_free_angles`.

    Attributes:
        sigma: elbow sign.
        requirements: the weld's requirements (their hinges) and the obstacles.
        column_height: top of the plinth column, q1 [m].
        clearance_target: clearance below which the soft barrier acts [m]; None: no soft
            barrier (the torque objective: the margins alone are the constraints).
        sample_spacing: seam-angle spacing of the penalty samples [rad].
        stiffness: weight of the hard hinges (margins, rate limit, singularity, effort cap).
        headroom: the hard hinges act from this fraction inside the rate limit and
            from ``margin + headroom * 0.2 m`` on the clearances.
        winding: k of the path; a chain wound otherwise (a link jumped through the
            pipe) is penalised, so that no refinement step tunnels through it.
        arm: mass properties, for the efforts.
        effort_caps: (weights (5,), cap [N m]) per level of the objective: the weighted
            peak effort max_j w_j |tau_j| must stay below the cap; () for no cap.
        seam_rate: the weld's seam-angle rate [rad/s], for the efforts.
    """

    sigma: float
    requirements: RequirementSet
    column_height: float
    clearance_target: float | None
    sample_spacing: float
    arm: PlanarArm
    effort_caps: tuple[tuple[Array, float], ...]
    seam_rate: float
    stiffness: float = 100.0
    headroom: float = 0.1
    winding: int = 0


def _spline_values(coef: Array, knots: Array, phi: Array) -> tuple[Array, Array, Array]:
    """The spline of coefficients ``coef`` (ncoef, 2, ...) and its two derivatives at ``phi``."""
    # Here, not at the top: scipy 0.1-0.5 s more on `pipeweld --help`.
    from scipy.interpolate import BSpline

    spline = BSpline(knots, coef, 3, extrapolate=False)
    return spline(phi), spline(phi, 1), spline(phi, 2)


def _residual_terms(
    coef: Array, knots: Array, phi: Array, seam: Seam, lengths: tuple, s: RefineSettings
) -> Array:
    """Residuals (N, T) of the smoothing objective at seam angles ``phi``."""
    return _pointwise_terms(phi, *_spline_values(coef, knots, phi), seam, lengths, s)


def _pointwise_terms(
    phi: Array, t23: Array, d23: Array, dd23: Array, seam: Seam, lengths: tuple,
    s: RefineSettings,
) -> Array:  # fmt: skip
    """Residuals (N, T) at ``phi`` [rad] of free angles ``t23`` (N, 2) [rad] and derivatives.

    ``d23``, ``dd23``: (N, 2) first and second derivatives along phi. Each sample's row
    depends on that sample alone (the refinement's Jacobian evaluates samples in batches).
    """
    pts = seam_points(seam, phi)
    ik = arm_ik(
        t23[:, 0], t23[:, 1], pts.joint6_position_in_world, pts.tool_angle, lengths,
        seam.joint2_in_world, s.sigma,
    )  # fmt: skip
    rho = seam.wrist_radius
    der = wrist_derivatives(
        ik.link_angles, d23, dd23, rho * normal(phi), -rho * unit(phi), 1.0, 0.0, lengths
    )
    rate = relative_from_absolute(der.d1)
    rate = np.where(np.isfinite(rate), rate, 1e3)
    q = np.column_stack(
        [np.full(len(phi), seam.joint2_in_world[1]), relative_from_absolute(ik.link_angles)]
    )
    pose = forward_kinematics(q, lengths)
    clear = chain_clearance(pose.joint_positions_in_world, s.requirements.obstacles,
                            s.column_height)
    wind = chain_winding(pose.joint_positions_in_world, seam.centre_in_world)
    j2 = seam.joint2_in_world - seam.centre_in_world
    expected = phi - np.arctan2(j2[1], j2[0]) + 2.0 * np.pi * s.winding
    sample = HingeSample(
        joint_rate=rate, elbow_sine=ik.elbow_sine, reach=ik.valid, clearance=clear,
        winding_error=wind - expected, stiffness=s.stiffness, headroom=s.headroom,
        clearance_target=s.clearance_target,
    )  # fmt: skip
    hinges = s.requirements.hinges(sample)
    w = s.stiffness
    heavy = np.zeros((len(phi), len(s.effort_caps)))
    if s.effort_caps:
        with np.errstate(invalid="ignore", over="ignore"):  # a singular elbow: inf rates
            tau = planar_efforts(
                s.arm, seam.joint2_in_world, ik.link_angles, der.d1 * s.seam_rate,
                der.d2 * s.seam_rate**2,
            )  # fmt: skip
        tau = np.where(np.isfinite(tau), tau, 1e6)
        for i, (weights, cap) in enumerate(s.effort_caps):
            heavy[:, i] = np.maximum(weighted_peak(tau, weights) - cap, 0.0) / cap * w
    return np.column_stack([0.03 * rate, *hinges, heavy])


def violated_coefficients(
    spline: BSpline, seam: Seam, lengths: tuple, s: RefineSettings, spread: int = 2
) -> NDArray[np.bool_]:
    """(ncoef,) True for the B-spline coefficients near samples where a hard hinge acts.

    A coefficient is marked when its support holds a sample whose margin, rate,
    singularity, winding or effort hinge is active, or lies within ``spread`` coefficients
    of one that does: the refinement need move only those.
    """
    knots = spline.t
    phi = _samples(knots, s.sample_spacing)
    terms = _residual_terms(spline.c, knots, phi, seam, lengths, s)
    active = np.any(terms[:, 5:] > 1e-9, axis=1)  # every term after the rates is a hinge
    ncoef = spline.c.shape[0]
    spans = np.clip(np.searchsorted(knots, phi, side="right") - 1, 3, ncoef - 1)
    free = np.zeros(ncoef, dtype=bool)
    for span in np.unique(spans[active]):
        free[max(0, span - 3 - spread) : min(ncoef, span + 1 + spread)] = True
    return free


def _samples(knots: Array, spacing: float) -> Array:
    lo, hi = knots[3], knots[-4]
    return np.linspace(lo, hi, max(8, int(np.ceil((hi - lo) / spacing)) + 1))


def refine_free_angles(
    spline: BSpline, seam: Seam, lengths: tuple, s: RefineSettings, max_nfev: int = 30,
    free: NDArray[np.bool_] | None = None,
) -> BSpline:  # fmt: skip
    """Improve the free-angle splines: low joint rates, within every margin and the effort cap.

    Minimises, by sparse least squares over the B-spline coefficients, the
    joint rates |dq/dphi| plus hinge barriers on the clearances, on rates above
    (1 - headroom) max_joint_rate, on the elbow singularity and on the weighted
    peak efforts above ``s.effort_caps``, at samples spaced ``s.sample_spacing``.

    Args:
        spline: the initial cubic spline of (Theta2, Theta3), e.g. from :func:`fit_free_angles`.
        seam: the seam.
        lengths: L2..L6 [m].
        s: the settings.
        max_nfev: largest number of objective evaluations.
        free: (ncoef,) the coefficients to move (:func:`violated_coefficients`); None: all.
            The residuals are then evaluated only where the free coefficients act.

    Returns:
        The refined spline on the same knots.
    """
    # Here, not at the top: scipy 0.1-0.5 s more on `pipeweld --help`.
    from scipy.interpolate import BSpline
    from scipy.optimize import least_squares
    from scipy.sparse import lil_matrix

    knots = spline.t
    ncoef = spline.c.shape[0]
    free = np.ones(ncoef, dtype=bool) if free is None else np.asarray(free, dtype=bool)
    if not free.any():
        return spline
    phi = _samples(knots, s.sample_spacing)
    spans = np.clip(np.searchsorted(knots, phi, side="right") - 1, 3, ncoef - 1)
    # Sample j depends on coefficients span-3..span: keep the samples a free one acts on.
    index = np.arange(ncoef)
    acts = (index[None, :] >= spans[:, None] - 3) & (index[None, :] <= spans[:, None])
    keep = (acts & free[None, :]).any(axis=1)
    phi, acts = phi[keep], acts[keep][:, free]
    terms = _residual_terms(spline.c, knots, phi[:1], seam, lengths, s).shape[1]
    # Free coefficient i's two columns (Theta2, Theta3) touch sample j's residuals if it acts.
    band = np.repeat(acts, 2, axis=1)
    sparsity = lil_matrix(np.repeat(band, terms, axis=0).astype(int))
    diff = GroupedDifference.of(sparsity, terms)
    coef = spline.c.copy()
    last: dict[str, Array] = {}

    def fun(x: Array) -> Array:
        coef[free] = x.reshape(-1, 2)
        f = _residual_terms(coef, knots, phi, seam, lengths, s).ravel()
        last["x"], last["f"] = x.copy(), f
        return f

    def batch(points: Array, samples: list[NDArray[np.int64]]) -> list[Array]:
        # Every group's coefficients at once (ncoef, 2, G), evaluated where each acts.
        groups = points.shape[0]
        coefs = np.repeat(coef[:, :, None], groups, axis=2)
        coefs[free] = points.reshape(groups, -1, 2).transpose(1, 2, 0)
        values = _spline_values(coefs, knots, phi)
        at = np.concatenate(samples)
        group = np.repeat(np.arange(groups), [len(k) for k in samples])
        t23, d23, dd23 = (v[at, :, group] for v in values)
        out = _pointwise_terms(phi[at], t23, d23, dd23, seam, lengths, s)
        return np.split(out, np.cumsum([len(k) for k in samples])[:-1])

    def jac(x: Array) -> csr_matrix:
        f0 = last["f"] if "x" in last and np.array_equal(last["x"], x) else fun(x)
        return diff.jacobian(x, f0, batch, DIFF_STEP)

    res = least_squares(
        fun, spline.c[free].ravel(), jac=jac, method="trf", max_nfev=max_nfev, x_scale=0.02,
    )  # fmt: skip
    coef[free] = res.x.reshape(-1, 2)
    return BSpline(knots, coef, 3)
