"""Section loads along links 2..6 from a planar Newton-Euler recursion, vectorised.

Each link k = 2..6 is a uniform beam of length L_k and section
(:mod:`pipeweld.robot.link_sections`: the paper's solid width w (in the arm plane,
the bending direction) x thickness t (along the joint axes), or the catalogue
profile of ``robot.profiles``), clamped at joint k (the joints are taken as rigid)
and loaded by

* its own distributed d'Alembert load per metre ``mu (g - a(s))`` with
  ``mu = rho A`` (``rho w t`` for the solid) and ``a(s)`` the acceleration of the
  section at distance s from joint k (gravity, and the inertial loads of the motion),
* the distributed rotary inertia ``-rho I alpha`` per metre (``-mu w^2/12 alpha``),
* the wrench passed on at joint k+1 by the links outboard of it (and the
  torch point mass at the tip),
* the actuator housing of joint k+1 mounted on link k at its end
  (:mod:`pipeweld.robot.mass_properties`): its d'Alembert force and the moment of its
  axial inertia, at the end of link k, in link k's plane.

The joint efforts add each joint's armature (reflected rotor inertia) times its
acceleration; joint 2's housing rides on the carriage and loads q1.

The loads are computed here by a planar recursion on (q, dq, ddq) with the
section as parameters, rather than read from ``TrajectoryDynamics``, so that a
width search can rebuild them for another width (mass and loads grow with w).
The joint efforts of this recursion are the same quantity as
``TrajectoryDynamics.effort`` (the tests hold them to Pinocchio's RNEA).

Out of the plane. With the links stacked along the joint axes (world y,
:mod:`pipeweld.geometry.construction`), link k lies in its own layer, at
world y ``layer_y[k]``. Every load of the motion is in the arm plane (x-z: gravity,
and the inertia of a planar motion; a box aligned with its layer has no product
of inertia that would tilt its angular momentum), so a load acting in another
layer, at ``d`` along y from link k's mid-plane, adds only a moment about the
in-plane axes, ``(d F_z, -d F_x)`` (world x, z components), and that moment is
the same at every section of link k. It is recorded per link as
``out_of_plane_moment`` (about a point in link k's mid-plane), with its
components along the link axis e (torsion) and the in-plane normal n
(out-of-plane bending, bending the link along y).

Sign convention: a scalar planar moment or angle is positive about the
world -y axis (turning +x toward +z). ``M(s)`` is the moment, about the section
at s, of every load outboard of that section; with v the deflection along
the link's normal n = (-sin Theta, cos Theta), ``EI v'' = M(s)``.
Small-deflection (linear) beam theory is used for the deflections.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config.job_config import Config
from pipeweld.geometry.construction import arm_layout
from pipeweld.geometry.kinematics import absolute_angles
from pipeweld.robot.link_sections import LinkSections, link_sections
from pipeweld.robot.mass_properties import housing
from pipeweld.robot.model import STANDARD_GRAVITY
from pipeweld.sizing.beams import cantilever_end_deflection

Array = NDArray[np.float64]
LOADED_LINK_NAMES = ("link2", "link3", "link4", "link5", "link6")  # axis 1 of the (N, 5, ...) loads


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
        width: link width used [m] (the solid's, or the envelope's with profiles).
        link_angle: (N, 5) absolute angle Theta_k of links 2..6, about world -y [rad].
        joint_force: (N, 5, 2) world x, z force of every load outboard of joint k
            (d'Alembert: gravity minus inertia), k = 2..6 [N]; the joint carries its opposite.
        out_of_plane_moment: (N, 5, 2) world x, z moment of every load outboard of any
            section of link k, about a point of link k's mid-plane [N m] (constant along it).
        layer_y: (5,) world y of the mid-planes of links 2..6 (joint 2's plane at 0) [m].
        sections: the sections of links 2..6 the loads were computed for.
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
    link_angle: Array
    joint_force: Array
    out_of_plane_moment: Array
    layer_y: Array
    sections: LinkSections

    @property
    def torsion(self) -> Array:
        """(N, 5) twisting moment of link k, about its axis e_k [N m] (same at every section)."""
        e = np.stack([np.cos(self.link_angle), np.sin(self.link_angle)], axis=-1)
        return np.einsum("nji,nji->nj", self.out_of_plane_moment, e)

    @property
    def out_of_plane_bending(self) -> Array:
        """(N, 5) bending moment of link k about its in-plane normal n_k [N m] (bends it along y).

        The same at every section; it bends the link about its weak axis (``I = w t^3/12``).
        """
        n = np.stack([-np.sin(self.link_angle), np.cos(self.link_angle)], axis=-1)
        return np.einsum("nji,nji->nj", self.out_of_plane_moment, n)


def _cross(a: Array, b: Array) -> Array:
    """Planar cross product a x b (the moment about world -y), shape (...)."""
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


@dataclass(frozen=True)
class ArmMotion:
    """What the loads take of a motion and need not rebuild for another section.

    The kinematics of links 2..6 (they depend on the link lengths only) and the
    actuator housings (on ``robot.actuators``): a width search
    (:mod:`pipeweld.sizing.section_sizing`) builds it once and passes it to
    :func:`link_loads` at every trial width.

    Attributes:
        q: (N, 6) joint positions; ``ddq`` their accelerations (the rates are in ``omega``).
        lengths: (5,) L_2..L_6 [m].
        theta: (N, 5) absolute link angles [rad]; ``omega``, ``alpha`` their rates.
        e: (N, 5, 2) link axes; ``n`` their in-plane normals.
        rel: (N, 5, 2) acceleration per metre along each link [1/s^2].
        a_joint: (N, 6, 2) accelerations of joints 2..6 and the tip [m/s^2].
        p_joint: (N, 6, 2) their positions [m].
        housing_masses: (6,) housing masses of q1..q6 [kg].
        housing_axial_inertias: (6,) their inertias about the joint axes [kg m^2].
        armature: (6,) armature of q1..q6 [kg, kg m^2].
        layer_y: (5,) the construction's world y of links 2..6 [m].
    """

    q: Array
    ddq: Array
    lengths: Array
    theta: Array
    omega: Array
    alpha: Array
    e: Array
    n: Array
    rel: Array
    a_joint: Array
    p_joint: Array
    housing_masses: Array
    housing_axial_inertias: Array
    armature: Array
    layer_y: Array


def arm_motion(q: ArrayLike, dq: ArrayLike, ddq: ArrayLike, cfg: Config) -> ArmMotion:
    """The section-independent part of :func:`link_loads` (same arguments)."""
    q, dq, ddq = (np.atleast_2d(np.asarray(v, dtype=float)) for v in (q, dq, ddq))
    if q.shape[-1] != 6 or q.shape != dq.shape or q.shape != ddq.shape:
        raise ValueError(f"q, dq, ddq must be (N, 6), got {q.shape}, {dq.shape}, {ddq.shape}")
    L = np.asarray(cfg.robot.lengths, dtype=float)  # (5,)
    layout = arm_layout(cfg)
    housings = [housing(cfg, j) for j in range(1, 7)]
    # absolute link angles Theta_k; their rates are the same cumulative sums of dq, ddq
    theta, omega, alpha = (absolute_angles(v) for v in (q, dq, ddq))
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
    return ArmMotion(
        q=q, ddq=ddq, lengths=L, theta=theta, omega=omega, alpha=alpha, e=e, n=n,
        rel=rel, a_joint=a_joint, p_joint=p_joint,
        housing_masses=np.array([0.0 if h is None else h.mass for h in housings]),
        housing_axial_inertias=np.array([0.0 if h is None else h.axial_inertia
                                         for h in housings]),
        armature=np.array([0.0 if h is None else h.armature for h in housings]),
        layer_y=np.array([layout.body(name).y_centre for name in LOADED_LINK_NAMES]),
    )


def link_loads(
    q: ArrayLike,
    dq: ArrayLike,
    ddq: ArrayLike,
    cfg: Config,
    width: float | None = None,
    youngs_modulus: float | None = None,
    stations: int | None = None,
    thickness: float | None = None,
    layer_y: ArrayLike | None = None,
    sections: LinkSections | None = None,
    motion: ArmMotion | None = None,
) -> LinkLoads:
    """Planar Newton-Euler loads, section moments and deflections of links 2..6.

    Args:
        q: (N, 6) or (6,) joint positions (q1 [m], q2..q6 [rad]).
        dq: same shape, joint speeds [m/s, rad/s].
        ddq: same shape, joint accelerations [m/s², rad/s²].
        cfg: configuration (link lengths, section, density, torch mass, L1).
        width: link width w [m]; default ``cfg.robot.width``.
        youngs_modulus: E [Pa] of every link; default the sections' (the profiles', or
            that of ``cfg.structure.material``).
        stations: stations per link; default ``cfg.structure.stations``.
        thickness: link thickness t [m]; default ``cfg.robot.thickness``.
        layer_y: (5,) world y of the mid-planes of links 2..6 [m]; default the
            construction's (:func:`pipeweld.geometry.construction.arm_layout`, at the
            configured thickness: it does not follow ``thickness``). The torch payload
            is in link 6's plane.
        sections: the sections of links 2..6 (mass per metre, rotary inertia, E I);
            default :func:`pipeweld.robot.link_sections.link_sections` of ``cfg`` at
            ``width`` x ``thickness``.
        motion: :func:`arm_motion` of ``q, dq, ddq, cfg``, when the caller has it (a
            search over sections); default built here.

    Returns:
        The section loads and deflections.
    """
    mo = arm_motion(q, dq, ddq, cfg) if motion is None else motion
    r = cfg.robot
    w = float(r.width if width is None else width)
    t = float(r.thickness if thickness is None else thickness)
    if sections is None:
        sections = link_sections(cfg, width, thickness)
    E = sections.youngs_modulus if youngs_modulus is None else float(youngs_modulus)
    ns = int(cfg.structure.stations if stations is None else stations)
    L = mo.lengths
    y = mo.layer_y if layer_y is None else np.asarray(layer_y, dtype=float).reshape(5)
    mu = sections.mass_per_length  # (5,) mass per metre [kg/m]
    rot = sections.rotary_inertia_per_length  # (5,) rho I per metre [kg m]
    g = np.array([0.0, -STANDARD_GRAVITY])
    end_mass = np.append(mo.housing_masses[2:], 0.0)  # on links 2..6 at their far ends
    end_inertia = np.append(mo.housing_axial_inertias[2:], 0.0)
    f_end, m_end, f_root, m_root, m_oop = _recursion(mo, mu * L, rot * L, r.torch_mass, y,
                                                     end_mass, end_inertia)
    ddq = mo.ddq
    effort = np.zeros_like(mo.q)
    effort[:, 1:] = -m_root  # the motor torque balances the outboard loads: tau_k = -M_k(0)
    # link1 as in the URDF, with joint 2's housing on it
    carriage_mass = r.density * cfg.pipe.centre_height * w * t + float(mo.housing_masses[1])
    effort[:, 0] = -f_root[:, 0, 1] + carriage_mass * (STANDARD_GRAVITY + ddq[:, 0])
    effort += mo.armature * ddq  # the rotors', through the gearboxes

    alpha, n, e = mo.alpha, mo.n, mo.e
    gn = np.einsum("nji,nji->nj", g - mo.a_joint[:, :5], n)  # (g - a_j).n
    ge = np.einsum("nji,nji->nj", g - mo.a_joint[:, :5], e)
    P = np.einsum("nji,nji->nj", f_end, n)[..., None]
    Q = np.einsum("nji,nji->nj", f_end, e)[..., None]
    s, moment, axial, shear = _section_loads(L, ns, mu, rot, gn, ge, mo.omega, alpha, P, Q,
                                             m_end[..., None])

    tip = cantilever_end_deflection(L, E * sections.i_strong, mu * gn, -mu * alpha,
                                    -rot * alpha, P[..., 0], m_end)
    lever = mo.p_joint[:, 5:6] - mo.p_joint[:, 1:6]  # tip minus the outer end of link j
    perp = np.stack([-lever[..., 1], lever[..., 0]], axis=-1)
    tip_disp = np.sum(tip.deflection[..., None] * n + tip.slope[..., None] * perp, axis=1)
    return LinkLoads(stations=s, bending_moment=moment, axial_force=axial, shear_force=shear,
                     end_deflection=tip.deflection, end_slope=tip.slope,
                     tip_deflection_in_world=tip_disp, joint_effort=effort, width=w,
                     link_angle=mo.theta, joint_force=f_root, out_of_plane_moment=m_oop,
                     layer_y=y, sections=sections)


def _recursion(mo: ArmMotion, m: Array, rot_l: Array, torch_mass: float, y: Array,
               end_mass: Array, end_inertia: Array) -> tuple[Array, ...]:
    """Backward recursion: d'Alembert wrench of everything outboard of joint j+1, about it.

    Args:
        mo: the motion.
        m: (5,) link masses [kg].
        rot_l: (5,) their rotary inertias rho I L [kg m^2].
        torch_mass: the tip payload [kg].
        y: (5,) world y of the links' mid-planes [m].
        end_mass: (5,) housing mass at the end of each link [kg].
        end_inertia: (5,) its axial inertia [kg m^2].

    Returns:
        f_end (N, 5, 2), m_end (N, 5), f_root (N, 5, 2), m_root (N, 5), m_oop (N, 5, 2).
    """
    L, e, rel, a_joint, alpha = mo.lengths, mo.e, mo.rel, mo.a_joint, mo.alpha
    i_com = m * L**2 / 12.0 + rot_l  # about the COM, about the joint axis [kg m^2]
    g = np.array([0.0, -STANDARD_GRAVITY])
    N = mo.q.shape[0]
    f_end = np.zeros((N, 5, 2))
    m_end = np.zeros((N, 5))
    m_root = np.zeros((N, 5))
    f_root = np.zeros((N, 5, 2))
    m_oop = np.zeros((N, 5, 2))
    f_out = torch_mass * (g - a_joint[:, 5])
    m_out = np.zeros(N)
    oop = np.zeros((N, 2))  # the torch is in link 6's plane: no moment about it
    for j in range(4, -1, -1):
        if j < 4:  # the wrench of joint j+3, passed on from link j+3's plane to link j+2's
            d = y[j + 1] - y[j]
            oop = oop + d * np.stack([f_out[:, 1], -f_out[:, 0]], axis=-1)
        m_oop[:, j] = oop
        # the housing of joint j+3 sits on link j+2 at its end, in its plane
        f_out = f_out + end_mass[j] * (g - a_joint[:, j + 1])
        m_out = m_out - end_inertia[j] * alpha[:, j]
        f_end[:, j], m_end[:, j] = f_out, m_out
        f_link = m[j] * (g - a_joint[:, j] - 0.5 * L[j] * rel[:, j])
        m_out = (_cross(0.5 * L[j] * e[:, j], f_link) - i_com[j] * alpha[:, j]
                 + _cross(L[j] * e[:, j], f_out) + m_out)
        f_out = f_out + f_link
        m_root[:, j] = m_out
        f_root[:, j] = f_out
    return f_end, m_end, f_root, m_root, m_oop


def _section_loads(L: Array, ns: int, mu: Array, rot: Array, gn: Array, ge: Array,
                   omega: Array, alpha: Array, P: Array, Q: Array,
                   m_end: Array) -> tuple[Array, Array, Array, Array]:
    """Stations (5, S) and the (N, 5, S) moment, axial and shear force at them.

    ``M = A u^2/2 - B (u^3/3 + s u^2/2) - C u + P u + M_end``,
    ``N = mu (g-a).e u + mu omega^2 (L^2 - s^2)/2 + Q``, ``V = A u - B (L^2 - s^2)/2 + P``
    with u = L - s, A = mu (g-a).n, B = mu alpha, C = rho I alpha. Built in place (the
    largest arrays of the structural check), each operation as the formulas read.
    """
    s = np.linspace(0.0, 1.0, ns)[None, :] * L[:, None]  # (5,S)
    u = L[:, None] - s
    d2 = L[:, None] ** 2 - s**2
    A = (mu * gn)[..., None]
    B = (mu * alpha)[..., None]
    C = (rot * alpha)[..., None]
    mu_s = mu[:, None]  # (5, 1), along the stations
    tmp = np.empty(np.broadcast_shapes(A.shape, u.shape))
    moment = A * u**2
    moment /= 2
    moment -= np.multiply(B, u**3 / 3 + s * u**2 / 2, out=tmp)
    moment -= np.multiply(C, u, out=tmp)
    moment += np.multiply(P, u, out=tmp)
    moment += m_end
    axial = mu_s * ge[..., None] * u
    np.multiply(mu_s * (omega**2)[..., None], d2, out=tmp)
    tmp /= 2
    axial += tmp
    axial += Q
    shear = A * u
    np.multiply(B, d2, out=tmp)
    tmp /= 2
    shear -= tmp
    shear += P
    return s, moment, axial, shear


def section_stress(loads: LinkLoads) -> Array:
    """(N, 5, S) peak normal stress |M| / Z + |N| / A at each station [Pa].

    Z = I / (h/2), in-plane bending about the joint axis, of ``loads.sections``.
    """
    sec = loads.sections
    return (np.abs(loads.bending_moment) / sec.z_strong[:, None]
            + np.abs(loads.axial_force) / sec.area[:, None])


def outstretched_q(cfg: Config) -> Array:
    """The arm held straight out horizontally toward the pipe, plinth at L1, shape (6,)."""
    q = np.zeros(6)
    q[0] = cfg.pipe.centre_height
    return q
