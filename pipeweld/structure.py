"""Structural check of links 2..6: in-plane bending along each link, stress and deflection.

Each link k = 2..6 is a uniform beam of length L_k, width w (in the arm plane,
the bending direction) and thickness t (along the joint axes), clamped at
joint k (the joints are taken as rigid) and loaded by

* its own distributed d'Alembert load per metre ``mu (g - a(s))`` with
  ``mu = rho w t`` and ``a(s)`` the acceleration of the section at distance s
  from joint k (gravity, and the inertial loads of the motion),
* the distributed rotary inertia ``-mu w^2/12 alpha`` per metre,
* the wrench passed on at joint k+1 by the links outboard of it (and the
  torch point mass at the tip).

The loads are recomputed here by a planar Newton-Euler recursion on the
trajectory's (q, dq, ddq), rather than read from ``TrajectoryDynamics``, so that
the width search can rebuild them for another width (mass and loads grow
with w). The joint efforts of this recursion are the same quantity as
``TrajectoryDynamics.effort``; :func:`check_structure` reports the largest
difference as a self-check.

Sign convention: a scalar planar moment or angle is positive about the
world -y axis (turning +x toward +z). ``M(s)`` is the moment, about the section
at s, of every load outboard of that section; with v the deflection along
the link's normal n = (-sin Theta, cos Theta), ``EI v'' = M(s)``.

Small-deflection (linear) beam theory is used; when a link's deflection
exceeds 10 % of its length the result says that the theory is outside its range.

Out of the arm plane each link is also checked for stability as a cantilever
clamped at its inner joint (the bearing holds every motion but the joint
rotation) and free at the outer end: lateral-torsional buckling under the
in-plane bending moment, and Euler buckling under axial compression, both
about the weak axis ``I_y = w t^3 / 12`` (t is along the joint axes).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config import Config
from pipeweld.exceptions import ConfigError

Array = NDArray[np.float64]
STANDARD_GRAVITY = 9.81  # [m/s^2], as pipeweld.model
SMALL_DEFLECTION_RATIO = 0.1  # link deflection / length beyond which linear theory is invalid
LINK_NAMES = ("link2", "link3", "link4", "link5", "link6")


# --------------------------------------------------------------------------- materials
@dataclass(frozen=True)
class Material:
    """A link material (SI units).

    Attributes:
        name: key in ``pipeweld/data/materials.yaml``.
        label: human-readable name.
        density: [kg/m^3].
        youngs_modulus: E [Pa].
        strength: the stress the safety factor is measured against [Pa].
        strength_kind: which strength that is (tensile strength, yield strength).
        poisson_ratio: nu [-].
        source: where the values come from.
    """

    name: str
    label: str
    density: float
    youngs_modulus: float
    strength: float
    strength_kind: str
    poisson_ratio: float
    source: str


@cache
def _materials_text() -> str:
    from importlib.resources import files

    return files("pipeweld").joinpath("data/materials.yaml").read_text(encoding="utf-8")


def load_materials() -> dict[str, Material]:
    """Return the packaged material table ``pipeweld/data/materials.yaml`` by name."""
    import yaml

    data = yaml.safe_load(_materials_text())
    numeric = ("density", "youngs_modulus", "strength", "poisson_ratio")
    return {
        k: Material(name=k, **{f: float(v) if f in numeric else str(v) for f, v in d.items()})
        for k, d in data.items()
    }


def get_material(name: str) -> Material:
    """Return the material ``name``.

    Raises:
        ConfigError: naming ``structure.material`` when the name is unknown.
    """
    table = load_materials()
    if name not in table:
        raise ConfigError("structure.material", name, "one of " + ", ".join(table))
    return table[name]


# --------------------------------------------------------------------------- cantilever
@dataclass(frozen=True)
class CantileverDeflection:
    """Deflection and slope at the free end of a clamped beam (arrays broadcast).

    Attributes:
        deflection: end deflection along the beam normal [m].
        slope: end rotation [rad], positive about world -y.
    """

    deflection: Array
    slope: Array


def cantilever_end_deflection(
    length: ArrayLike,
    flexural_rigidity: ArrayLike,
    uniform_load: ArrayLike = 0.0,
    load_slope: ArrayLike = 0.0,
    distributed_moment: ArrayLike = 0.0,
    end_force: ArrayLike = 0.0,
    end_moment: ArrayLike = 0.0,
) -> CantileverDeflection:
    """Closed-form superposition for a cantilever clamped at s = 0, free at s = L.

    Normal load per metre ``q(s) = uniform_load + load_slope * s`` [N/m], a
    distributed moment [N m/m], an end force normal to the beam [N] and an end
    moment [N m]; each classic case: ``q L^4/8``, ``11 k L^5/120`` (k s load),
    ``m L^3/3``, ``P L^3/3``, ``M L^2/2`` over EI (and slopes ``q L^3/6``,
    ``k L^4/8``, ``m L^2/2``, ``P L^2/2``, ``M L``).

    Args:
        length: L [m].
        flexural_rigidity: E I [N m^2].
        uniform_load: q0 [N/m], toward the beam normal.
        load_slope: k [N/m^2], the load grows as k s.
        distributed_moment: m [N m/m].
        end_force: P [N], toward the beam normal.
        end_moment: M0 [N m].

    Returns:
        The end deflection [m] and slope [rad].
    """
    L = np.asarray(length, dtype=float)
    ei = np.asarray(flexural_rigidity, dtype=float)
    q0, k, m, p, m0 = (np.asarray(v, dtype=float) for v in (
        uniform_load, load_slope, distributed_moment, end_force, end_moment))
    defl = (q0 * L**4 / 8 + 11 * k * L**5 / 120 + m * L**3 / 3 + p * L**3 / 3 + m0 * L**2 / 2)
    slope = q0 * L**3 / 6 + k * L**4 / 8 + m * L**2 / 2 + p * L**2 / 2 + m0 * L
    return CantileverDeflection(deflection=defl / ei, slope=slope / ei)


# --------------------------------------------------------------------------- stability
#: Timoshenko & Gere, lateral-torsional buckling of a narrow rectangular cantilever under
#: an end load at the centroid: P_cr = 4.013 sqrt(E I_y G J) / L^2 (12.85 / L^3 for the
#: total of a uniform load, which is less critical at the root): M_cr = P_cr L.
LATERAL_BUCKLING_COEFFICIENT = 4.013


def torsion_constant(width: float, thickness: float) -> float:
    """Saint-Venant torsion constant J of a w x t rectangle, t <= w [m^4] (Roark, thin-wall)."""
    a, b = max(width, thickness), min(width, thickness)
    return a * b**3 / 3.0 * (1.0 - 0.63 * b / a + 0.052 * (b / a) ** 5)


def lateral_buckling_moment(length: ArrayLike, width: float, thickness: float,
                            material: Material) -> Array:
    """Root bending moment [N m] at which a link buckles sideways (lateral-torsional).

    The link is a cantilever clamped at its inner joint against every motion but
    the joint rotation, free at the outer end, bent in the arm plane about its
    strong axis; it buckles out of the plane, bending about the weak axis
    (``I_y = w t^3 / 12``) and twisting (``G J``).
    """
    L = np.asarray(length, dtype=float)
    e = material.youngs_modulus
    g = e / (2.0 * (1.0 + material.poisson_ratio))
    iy = width * thickness**3 / 12.0
    gj = g * torsion_constant(width, thickness)
    return LATERAL_BUCKLING_COEFFICIENT * np.sqrt(e * iy * gj) / L


def euler_buckling_load(length: ArrayLike, width: float, thickness: float,
                        material: Material) -> Array:
    """Axial compression [N] at which a fixed-free link buckles, pi^2 E I_min / (2 L)^2."""
    L = np.asarray(length, dtype=float)
    i_min = min(width * thickness**3, thickness * width**3) / 12.0
    return math.pi**2 * material.youngs_modulus * i_min / (2.0 * L) ** 2


# --------------------------------------------------------------------------- link loads
@dataclass(frozen=True)
class LinkLoads:
    """Section loads of links 2..6 along a trajectory (N samples, S stations per link).

    Attributes:
        stations: (5, S) distance of each station from joint k along link k [m].
        bending_moment: (N, 5, S) M(s) of the loads outboard of the section [N m].
        axial_force: (N, 5, S) tension (positive) at the section [N].
        shear_force: (N, 5, S) normal force of the outboard loads [N].
        end_deflection: (N, 5) deflection of each link's end as a cantilever [m].
        end_slope: (N, 5) rotation of each link's end [rad].
        tip_deflection_in_world: (N, 2) x, z displacement of the electrode tip [m].
        joint_effort: (N, 6) q1 force [N], q2..q6 torques [N m] of this recursion.
        width: link width used [m].
    """

    stations: Array
    bending_moment: Array
    axial_force: Array
    shear_force: Array
    end_deflection: Array
    end_slope: Array
    tip_deflection_in_world: Array
    joint_effort: Array
    width: float


def _cross(a: Array, b: Array) -> Array:
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def link_loads(
    q: ArrayLike,
    dq: ArrayLike,
    ddq: ArrayLike,
    cfg: Config,
    width: float | None = None,
    youngs_modulus: float | None = None,
    stations: int | None = None,
    thickness: float | None = None,
) -> LinkLoads:
    """Planar Newton-Euler loads, section moments and deflections of links 2..6.

    Args:
        q: (N, 6) or (6,) joint positions (q1 [m], q2..q6 [rad]).
        dq: same shape, joint speeds.
        ddq: same shape, joint accelerations.
        cfg: configuration (link lengths, section, density, torch mass, L1).
        width: link width w [m]; default ``cfg.robot.width``.
        youngs_modulus: E [Pa]; default that of ``cfg.structure.material``.
        stations: stations per link; default ``cfg.structure.stations``.
        thickness: link thickness t [m]; default ``cfg.robot.thickness``.

    Returns:
        The section loads and deflections.
    """
    q, dq, ddq = (np.atleast_2d(np.asarray(v, dtype=float)) for v in (q, dq, ddq))
    if q.shape[-1] != 6 or q.shape != dq.shape or q.shape != ddq.shape:
        raise ValueError(f"q, dq, ddq must be (N, 6), got {q.shape}, {dq.shape}, {ddq.shape}")
    r = cfg.robot
    w = float(r.width if width is None else width)
    t = float(r.thickness if thickness is None else thickness)
    if youngs_modulus is None:
        youngs_modulus = get_material(cfg.structure.material).youngs_modulus
    E = float(youngs_modulus)
    ns = int(cfg.structure.stations if stations is None else stations)
    L = np.asarray(r.lengths, dtype=float)  # (5,)
    mu = r.density * w * t  # mass per metre [kg/m]
    m = mu * L
    i_com = m * (L**2 + w**2) / 12.0  # about the COM, about the joint axis [kg m^2]
    g = np.array([0.0, -STANDARD_GRAVITY])

    theta = np.cumsum(q[:, 1:], axis=1)
    omega = np.cumsum(dq[:, 1:], axis=1)
    alpha = np.cumsum(ddq[:, 1:], axis=1)
    e = np.stack([np.cos(theta), np.sin(theta)], axis=-1)  # (N,5,2)
    n = np.stack([-np.sin(theta), np.cos(theta)], axis=-1)
    rel = alpha[..., None] * n - (omega**2)[..., None] * e  # accel per metre along the link
    a_joint = np.zeros((q.shape[0], 6, 2))
    a_joint[:, 0, 1] = ddq[:, 0]
    p_joint = np.zeros((q.shape[0], 6, 2))
    p_joint[:, 0, 1] = q[:, 0]
    for j in range(5):
        a_joint[:, j + 1] = a_joint[:, j] + L[j] * rel[:, j]
        p_joint[:, j + 1] = p_joint[:, j] + L[j] * e[:, j]

    # Backward recursion: d'Alembert wrench of everything outboard of joint j+1, about it.
    f_end = np.zeros((q.shape[0], 5, 2))
    m_end = np.zeros((q.shape[0], 5))
    m_root = np.zeros((q.shape[0], 5))
    f_out = r.torch_mass * (g - a_joint[:, 5])
    m_out = np.zeros(q.shape[0])
    for j in range(4, -1, -1):
        f_end[:, j], m_end[:, j] = f_out, m_out
        f_link = m[j] * (g - a_joint[:, j] - 0.5 * L[j] * rel[:, j])
        m_out = (_cross(0.5 * L[j] * e[:, j], f_link) - i_com[j] * alpha[:, j]
                 + _cross(L[j] * e[:, j], f_out) + m_out)
        f_out = f_out + f_link
        m_root[:, j] = m_out
    effort = np.zeros_like(q)
    effort[:, 1:] = -m_root  # the motor torque balances the outboard loads: tau_k = -M_k(0)
    carriage_mass = r.density * cfg.pipe.centre_height * w * t  # link1, as in the URDF
    effort[:, 0] = -f_out[:, 1] + carriage_mass * (STANDARD_GRAVITY + ddq[:, 0])

    s = np.linspace(0.0, 1.0, ns)[None, :] * L[:, None]  # (5,S)
    u = L[:, None] - s
    gn = np.einsum("nji,nji->nj", g - a_joint[:, :5], n)  # (g - a_j).n
    ge = np.einsum("nji,nji->nj", g - a_joint[:, :5], e)
    A = (mu * gn)[..., None]
    B = (mu * alpha)[..., None]
    C = (mu * w**2 / 12.0 * alpha)[..., None]
    P = np.einsum("nji,nji->nj", f_end, n)[..., None]
    Q = np.einsum("nji,nji->nj", f_end, e)[..., None]
    moment = A * u**2 / 2 - B * (u**3 / 3 + s * u**2 / 2) - C * u + P * u + m_end[..., None]
    axial = mu * ge[..., None] * u + mu * (omega**2)[..., None] * (L[:, None] ** 2 - s**2) / 2 + Q
    shear = A * u - B * (L[:, None] ** 2 - s**2) / 2 + P

    inertia = t * w**3 / 12.0
    tip = cantilever_end_deflection(L, E * inertia, mu * gn, -mu * alpha,
                                    -mu * w**2 / 12.0 * alpha, P[..., 0], m_end)
    lever = p_joint[:, 5:6] - p_joint[:, 1:6]  # tip minus the outer end of link j
    perp = np.stack([-lever[..., 1], lever[..., 0]], axis=-1)
    tip_disp = np.sum(tip.deflection[..., None] * n + tip.slope[..., None] * perp, axis=1)
    return LinkLoads(stations=s, bending_moment=moment, axial_force=axial, shear_force=shear,
                     end_deflection=tip.deflection, end_slope=tip.slope,
                     tip_deflection_in_world=tip_disp, joint_effort=effort, width=w)


def section_stress(loads: LinkLoads, thickness: float) -> Array:
    """(N, 5, S) peak normal stress |M| c / I + |N| / A at each station [Pa].

    c = w/2 and I = t w^3 / 12 (bending in the arm plane, about the joint axis).
    """
    w = loads.width
    inertia = thickness * w**3 / 12.0
    return (np.abs(loads.bending_moment) * (0.5 * w) / inertia
            + np.abs(loads.axial_force) / (w * thickness))


def outstretched_q(cfg: Config) -> Array:
    """The arm held straight out horizontally toward the pipe, plinth at L1, shape (6,)."""
    q = np.zeros(6)
    q[0] = cfg.pipe.centre_height
    return q




# --------------------------------------------------------------------------- the check
def _peak_stress(q: Array, dq: Array, ddq: Array, cfg: Config, width: float, E: float) -> float:
    return float(section_stress(link_loads(q, dq, ddq, cfg, width, E), cfg.robot.thickness).max())


def _peak_tip_deflection(q: Array, dq: Array, ddq: Array, cfg: Config, width: float,
                         E: float) -> float:
    tip = link_loads(q, dq, ddq, cfg, width, E, stations=3).tip_deflection_in_world
    return float(np.linalg.norm(tip, axis=-1).max())


def solve_width(metric: Any, limit: float, width: float, rel_tol: float = 1e-6) -> float:
    """Smallest width w with ``metric(w) <= limit``, for a metric that decreases with w.

    Log-bisection in [width/1000, width*1000], the loads recomputed at every
    width by ``metric``.

    Args:
        metric: function of the width [m] (e.g. peak stress [Pa]).
        limit: the value to reach.
        width: the current width [m], the centre of the bracket.
        rel_tol: relative tolerance on w.

    Returns:
        The width [m], or ``inf`` when even 1000 times the width does not reach the limit.
    """
    lo, hi = width / 1000.0, width * 1000.0
    if metric(hi) > limit:
        return math.inf
    if metric(lo) <= limit:
        return lo
    while hi / lo > 1.0 + rel_tol:
        mid = math.sqrt(lo * hi)
        lo, hi = (lo, mid) if metric(mid) <= limit else (mid, hi)
    return hi


@dataclass(frozen=True)
class StructureCheck:
    """Result of the structural check of links 2..6 over a trajectory.

    Attributes:
        material: the link material.
        width: link width w, in the arm plane [m].
        thickness: link thickness t [m].
        peak_moment: (5,) max |M| over time and length [N m].
        peak_moment_station: (5,) where along the link (from joint k) it sits [m].
        peak_moment_time: (5,) when [s].
        peak_stress: (5,) max |M| c/I + |N|/A [Pa].
        peak_bending_stress: (5,) max |M| c/I [Pa].
        safety_factor: (5,) strength / peak stress [-].
        peak_link_deflection: (5,) max |end deflection| of each link as a cantilever [m].
        peak_tip_deflection: max |tip displacement| of the whole arm [m].
        peak_tip_deflection_time: when [s].
        tip_deflection_range: max distance between two tip displacements of the
            trajectory, the part a static calibration cannot remove [m].
        peak_tool_angle_error: max |sum of link end slopes| [rad].
        deflection_limit: allowed tip deflection [m].
        target_factor: the safety factor the width search aims at [-].
        width_for_target_factor: smallest w reaching ``target_factor`` [m] (inf: none).
        width_for_deflection_limit: smallest w with the tip deflection within the limit [m].
        outstretched_root_stress: link 2 root stress, arm straight out, static [Pa].
        outstretched_tip_deflection: tip deflection, arm straight out, static [m].
        self_weight_deflection: (5,) each link alone, horizontal, under its own weight,
            q L^4 / (8 E I) [m].
        lateral_buckling_factor: (5,) lateral-torsional buckling moment / peak |M| [-].
        euler_buckling_factor: (5,) Euler load / peak axial compression [-] (inf: none).
        section_scale_for_stability: smallest factor k on both w and t (aspect kept,
            loads recomputed) with both buckling factors at ``target_factor`` [-] (inf: none).
        effort_mismatch: max |joint effort of this recursion - trajectory dynamics|
            [N or N m], None when the trajectory carries no dynamics.
        stress_history: (N, 5) peak stress along each link at each sample [Pa].
        tip_deflection_history: (N, 2) tip displacement x, z at each sample [m].
        t: (N,) sample times [s].
        link_lengths: L2..L6 [m].
    """

    material: Material
    width: float
    thickness: float
    peak_moment: Array
    peak_moment_station: Array
    peak_moment_time: Array
    peak_stress: Array
    peak_bending_stress: Array
    safety_factor: Array
    peak_link_deflection: Array
    peak_tip_deflection: float
    peak_tip_deflection_time: float
    tip_deflection_range: float
    peak_tool_angle_error: float
    deflection_limit: float
    target_factor: float
    width_for_target_factor: float
    width_for_deflection_limit: float
    outstretched_root_stress: float
    outstretched_tip_deflection: float
    self_weight_deflection: Array
    lateral_buckling_factor: Array
    euler_buckling_factor: Array
    section_scale_for_stability: float
    effort_mismatch: float | None
    stress_history: Array
    tip_deflection_history: Array
    t: Array
    link_lengths: tuple[float, ...]

    @property
    def fails_strength(self) -> bool:
        """True when a link's safety factor is below 1 (it breaks)."""
        return bool(np.min(self.safety_factor) < 1.0)

    @property
    def fails_stability(self) -> bool:
        """True when a link buckles (lateral-torsional or Euler factor below 1)."""
        return bool(min(np.min(self.lateral_buckling_factor),
                        np.min(self.euler_buckling_factor)) < 1.0)

    @property
    def fails_deflection(self) -> bool:
        """True when the tip deflection exceeds the limit (the standoff by default)."""
        return self.peak_tip_deflection > self.deflection_limit

    @property
    def linear_theory_valid(self) -> bool:
        """False when a link deflects more than 10 % of its length (linear theory invalid)."""
        lengths = np.asarray(self.link_lengths)
        return bool(np.all(self.peak_link_deflection <= SMALL_DEFLECTION_RATIO * lengths))

    def to_dict(self) -> dict[str, Any]:
        """JSON-able summary (SI units), the ``structure`` key of summary.json."""
        links = []
        for j, name in enumerate(LINK_NAMES):
            links.append({
                "link": name,
                "peak_moment_N_m": float(self.peak_moment[j]),
                "peak_moment_station_m": float(self.peak_moment_station[j]),
                "peak_moment_time_s": float(self.peak_moment_time[j]),
                "peak_stress_Pa": float(self.peak_stress[j]),
                "peak_bending_stress_Pa": float(self.peak_bending_stress[j]),
                "safety_factor": float(self.safety_factor[j]),
                "peak_end_deflection_m": float(self.peak_link_deflection[j]),
                "lateral_buckling_factor": _finite_or_none(self.lateral_buckling_factor[j]),
                "euler_buckling_factor": _finite_or_none(self.euler_buckling_factor[j]),
            })
        return {
            "material": self.material.name,
            "strength_Pa": self.material.strength,
            "strength_kind": self.material.strength_kind,
            "youngs_modulus_Pa": self.material.youngs_modulus,
            "width_m": self.width,
            "thickness_m": self.thickness,
            "links": links,
            "min_safety_factor": float(np.min(self.safety_factor)),
            "peak_tip_deflection_m": self.peak_tip_deflection,
            "peak_tip_deflection_time_s": self.peak_tip_deflection_time,
            "tip_deflection_range_m": self.tip_deflection_range,
            "peak_tool_angle_error_rad": self.peak_tool_angle_error,
            "deflection_limit_m": self.deflection_limit,
            "fails_strength": self.fails_strength,
            "fails_deflection": self.fails_deflection,
            "fails_stability": self.fails_stability,
            "section_scale_for_stability": _finite_or_none(self.section_scale_for_stability),
            "linear_theory_valid": self.linear_theory_valid,
            "target_factor": self.target_factor,
            "width_for_target_factor_m": _finite_or_none(self.width_for_target_factor),
            "width_for_deflection_limit_m": _finite_or_none(self.width_for_deflection_limit),
            "outstretched_root_stress_Pa": self.outstretched_root_stress,
            "outstretched_tip_deflection_m": self.outstretched_tip_deflection,
            "self_weight_deflection_m": [float(v) for v in self.self_weight_deflection],
            "effort_mismatch": self.effort_mismatch,
        }

    def report_section(self) -> tuple[str, str]:
        """(heading, markdown body) of the report.md section, as pipeweld.weld assembles them."""
        text = self.report_markdown()
        head, _, body = text.partition("\n\n")
        return head.removeprefix("## "), body.strip()

    def report_markdown(self) -> str:
        """The "Structural check" section of report.md."""
        m = self.material
        lines = [
            "## Structural check of the links",
            "",
            f"Links 2..6: {m.label}, {self.width * 1e3:.1f} x {self.thickness * 1e3:.1f} mm "
            f"(w in the arm plane x t); E = {m.youngs_modulus / 1e9:.3g} GPa, "
            f"{m.strength_kind} {m.strength / 1e6:.4g} MPa. Each link is a beam clamped at "
            "its inner joint, loaded by its own weight and inertia and by the wrench of the "
            "outer links; bending in the arm plane, sigma = |M| c/I + |N|/A, "
            "c = w/2, I = t w^3/12.",
            "",
            "| link | peak M [N m] | at s [m] | at t [s] | peak stress [MPa] "
            "| safety factor | end deflection [mm] | lateral buckling factor "
            "| Euler buckling factor |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for j, name in enumerate(LINK_NAMES):
            lines.append(
                f"| {name} | {self.peak_moment[j]:.4g} | {self.peak_moment_station[j]:.3f} "
                f"| {self.peak_moment_time[j]:.1f} | {self.peak_stress[j] / 1e6:.4g} "
                f"| {self.safety_factor[j]:.3g} | {self.peak_link_deflection[j] * 1e3:.4g} "
                f"| {self.lateral_buckling_factor[j]:.3g} | {self.euler_buckling_factor[j]:.3g} |"
            )
        lines += [
            "",
            f"Whole arm: peak tip deflection {self.peak_tip_deflection * 1e3:.4g} mm "
            f"(at t = {self.peak_tip_deflection_time:.1f} s); it varies by up to "
            f"{self.tip_deflection_range * 1e3:.4g} mm between two moments of the weld (the "
            "part a static calibration cannot remove); "
            f"tool-angle error up to {math.degrees(self.peak_tool_angle_error):.3g} deg. "
            f"Limit: {self.deflection_limit * 1e3:.4g} mm.",
            f"Arm straight out (static, the paper's prototype case): link 2 root stress "
            f"{self.outstretched_root_stress / 1e6:.4g} MPa, tip deflection "
            f"{self.outstretched_tip_deflection * 1e3:.4g} mm. Each link alone, horizontal, "
            "under its own weight (q L^4 / 8EI): "
            + ", ".join(f"{v * 1e3:.0f}" for v in self.self_weight_deflection) + " mm.",
            "",
        ]
        worst = int(np.argmin(self.safety_factor))
        if self.fails_strength:
            broken = [n for n, f in zip(LINK_NAMES, self.safety_factor, strict=True) if f < 1.0]
            lines.append(
                f"**FAILS: {', '.join(broken)} would break** (lowest safety factor "
                f"{self.safety_factor[worst]:.3g} on {LINK_NAMES[worst]})."
            )
        else:
            lines.append(f"Strength OK: lowest safety factor {self.safety_factor[worst]:.3g} "
                         f"on {LINK_NAMES[worst]}.")
        if self.fails_deflection:
            lines.append(
                f"**FAILS: the tip deflection {self.peak_tip_deflection * 1e3:.4g} mm exceeds "
                f"the limit {self.deflection_limit * 1e3:.4g} mm** (the electrode would touch "
                "the pipe or lose the standoff)."
            )
        else:
            lines.append("Deflection OK: within the limit.")
        if self.fails_stability:
            lb = float(np.min(self.lateral_buckling_factor))
            eb = float(np.min(self.euler_buckling_factor))
            lines.append(
                f"**FAILS: the links buckle sideways** (out of the arm plane; lowest "
                f"lateral-torsional factor {lb:.3g}, lowest Euler factor {eb:.3g}): the "
                f"{self.thickness * 1e3:.1f} mm thickness along the joint axes is the weak "
                f"direction. Smallest section of the same aspect for a buckling factor of "
                f"{self.target_factor:g}: {_section(self.section_scale_for_stability, self)}."
            )
        else:
            lines.append("Stability OK: no lateral-torsional or Euler buckling.")
        if not self.linear_theory_valid:
            lines.append(
                "Small-deflection beam theory is outside its range here (a link deflects more "
                "than 10 % of its length): read these deflections as 'cannot be built like "
                "this', not as a prediction of the sagged shape."
            )
        lines.append(
            f"Smallest width (same thickness, loads recomputed with the heavier links) for a "
            f"safety factor of {self.target_factor:g}: "
            f"{_mm(self.width_for_target_factor)}; for the deflection limit: "
            f"{_mm(self.width_for_deflection_limit)}."
        )
        if self.effort_mismatch is not None:
            lines.append(
                f"Self-check: the joint efforts of this beam model differ from the trajectory "
                f"dynamics by at most {self.effort_mismatch:.3g} (N or N m)."
            )
        lines += ["", f"Material data: {m.source}", ""]
        return "\n".join(lines)


def _finite_or_none(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


def _section(k: float, check: StructureCheck) -> str:
    if not math.isfinite(k):
        return "none up to 1000 times the section"
    return f"{k * check.width * 1e3:.4g} x {k * check.thickness * 1e3:.4g} mm (x {k:.3g})"


def _mm(w: float) -> str:
    return f"{w * 1e3:.4g} mm" if math.isfinite(w) else "none up to 1000 times the width"


def check_structure(traj: Any, cfg: Config) -> StructureCheck:
    """Check links 2..6 along a trajectory: stress, safety factor, deflection, width needed.

    Args:
        traj: a ``WeldTrajectory`` (or any object with ``t`` (N,), ``q``, ``dq``,
            ``ddq`` (N, 6), and optionally ``dynamics.effort`` (N, 6)).
        cfg: the configuration (robot section, ``structure`` and ``weld.standoff``).

    Returns:
        The structural check.

    Raises:
        ConfigError: when ``structure.material`` is unknown.
    """
    mat = get_material(cfg.structure.material)
    q, dq, ddq = (np.atleast_2d(np.asarray(v, dtype=float)) for v in (traj.q, traj.dq, traj.ddq))
    t = np.asarray(traj.t, dtype=float).reshape(-1)
    r = cfg.robot
    loads = link_loads(q, dq, ddq, cfg, youngs_modulus=mat.youngs_modulus)
    stress = section_stress(loads, r.thickness)
    bending = np.abs(loads.bending_moment) * (0.5 * r.width) / (r.thickness * r.width**3 / 12)
    absm = np.abs(loads.bending_moment)
    flat = absm.transpose(1, 0, 2).reshape(5, -1).argmax(axis=1)
    i_t, i_s = np.unravel_index(flat, (q.shape[0], absm.shape[2]))
    tip = loads.tip_deflection_in_world
    tip_norm = np.linalg.norm(tip, axis=-1)
    tip_range = _diameter(tip)
    limit = cfg.structure.deflection_limit or cfg.weld.standoff
    peak = stress.max(axis=(0, 2))
    sel = _worst_samples(stress, tip_norm)

    def stress_of(w: float) -> float:
        return _peak_stress(q[sel], dq[sel], ddq[sel], cfg, w, mat.youngs_modulus)

    def deflection_of(w: float) -> float:
        return _peak_tip_deflection(q[sel], dq[sel], ddq[sel], cfg, w, mat.youngs_modulus)

    target = cfg.structure.target_factor
    w_strength = solve_width(stress_of, mat.strength / target, r.width)
    w_deflection = solve_width(deflection_of, limit, r.width) if limit > 0 else math.inf
    L = np.asarray(r.lengths)
    lateral = lateral_buckling_moment(L, r.width, r.thickness, mat) / absm.max(axis=(0, 2))
    compression = np.maximum(0.0, -loads.axial_force.min(axis=(0, 2)))
    with np.errstate(divide="ignore"):
        euler = euler_buckling_load(L, r.width, r.thickness, mat) / compression

    def instability_of(k: float) -> float:  # -(lowest buckling factor), decreases with k
        w_, t_ = k * r.width, k * r.thickness
        ld = link_loads(q[sel], dq[sel], ddq[sel], cfg, w_, mat.youngs_modulus, None, t_)
        lat = lateral_buckling_moment(L, w_, t_, mat) / np.abs(ld.bending_moment).max(axis=(0, 2))
        comp = np.maximum(0.0, -ld.axial_force.min(axis=(0, 2)))
        with np.errstate(divide="ignore"):
            eul = euler_buckling_load(L, w_, t_, mat) / comp
        return -float(min(lat.min(), eul.min()))

    k_stable = solve_width(instability_of, -target, 1.0)
    q0 = outstretched_q(cfg)[None]
    straight = link_loads(q0, 0 * q0, 0 * q0, cfg, youngs_modulus=mat.youngs_modulus)
    mismatch = None
    dyn = getattr(traj, "dynamics", None)
    if dyn is not None and getattr(dyn, "effort", None) is not None:
        mismatch = float(np.abs(np.asarray(dyn.effort) - loads.joint_effort).max())
    return StructureCheck(
        material=mat, width=r.width, thickness=r.thickness,
        peak_moment=absm[i_t, np.arange(5), i_s], peak_moment_station=loads.stations[
            np.arange(5), i_s], peak_moment_time=t[i_t] if len(t) == len(q) else i_t * 0.0,
        peak_stress=peak, peak_bending_stress=bending.max(axis=(0, 2)),
        safety_factor=mat.strength / peak,
        peak_link_deflection=np.abs(loads.end_deflection).max(axis=0),
        peak_tip_deflection=float(tip_norm.max()),
        peak_tip_deflection_time=float(t[int(tip_norm.argmax())]) if len(t) == len(q) else 0.0,
        tip_deflection_range=tip_range,
        peak_tool_angle_error=float(np.abs(loads.end_slope.sum(axis=1)).max()),
        deflection_limit=float(limit), target_factor=target,
        width_for_target_factor=w_strength, width_for_deflection_limit=w_deflection,
        outstretched_root_stress=float(section_stress(straight, r.thickness)[0, 0, 0]),
        outstretched_tip_deflection=float(np.linalg.norm(straight.tip_deflection_in_world)),
        self_weight_deflection=(r.density * r.width * r.thickness * STANDARD_GRAVITY * L**4
                                / (8.0 * mat.youngs_modulus * r.thickness * r.width**3 / 12.0)),
        lateral_buckling_factor=lateral, euler_buckling_factor=euler,
        section_scale_for_stability=k_stable,
        effort_mismatch=mismatch, stress_history=stress.max(axis=2),
        tip_deflection_history=tip, t=t, link_lengths=tuple(r.lengths),
    )


def _diameter(points: Array) -> float:
    """Largest distance between two of the (N, 2) points [m], over their convex hull.

    Exact for up to 400 hull vertices; above, the largest extent over 1440 directions
    (relative error below 3e-6).
    """
    pts = np.asarray(points, dtype=float)
    if len(pts) > 16:
        from scipy.spatial import ConvexHull, QhullError

        try:
            pts = pts[ConvexHull(pts).vertices]
        except (QhullError, ValueError):  # collinear or repeated: extent along the line
            d = pts - pts.mean(axis=0)
            proj = d @ np.linalg.svd(d, full_matrices=False)[2][0]
            return float(proj.max() - proj.min())
    if len(pts) < 2:
        return 0.0
    if len(pts) <= 400:
        return float(np.linalg.norm(pts[:, None, :] - pts[None, :, :], axis=-1).max())
    ang = np.linspace(0.0, np.pi, 1440, endpoint=False)
    proj = pts @ np.stack([np.cos(ang), np.sin(ang)])
    return float(np.max(proj.max(axis=0) - proj.min(axis=0)))


def _worst_samples(stress: Array, tip_norm: Array, keep: int = 64) -> Array:
    """Indices of the samples that bound the width search: worst per link and for the tip.

    The loads scale with w the same way at every sample (up to the torch mass and
    the small w^2 rotary-inertia term), so the worst samples at the current
    width stay the worst; a margin of ``keep`` samples per criterion guards that.
    """
    per_link = stress.max(axis=2)  # (N, 5)
    idx = [np.argsort(per_link[:, j])[-keep:] for j in range(5)]
    idx.append(np.argsort(tip_norm)[-keep:])
    return np.unique(np.concatenate(idx))
