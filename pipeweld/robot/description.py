"""Render the robot and workcell URDF from a configuration through xacro.

The xacro files in ``robot_description/urdf/`` read a YAML configuration and
take every value as an overridable xacro arg. From Python, every value of the
:class:`~pipeweld.config.job_config.Config` is passed as an arg, so the rendered URDF
depends on the configuration only (not on the YAML file it came from).

xacro's Python module keeps global state between calls (its file stack,
include list and substitution args); :func:`render_xacro` resets it, and the
tests check that repeated renders in one process are byte-identical.
"""

from __future__ import annotations

import xml.dom.minidom
from pathlib import Path

from pipeweld.config.job_config import Config
from pipeweld.exceptions import ModelError
from pipeweld.parts.profiles import get_profile
from pipeweld.resources import urdf_dir
from pipeweld.robot.mass_properties import housing

#: The xacro files, in ``robot_description/urdf`` (:func:`pipeweld.resources.urdf_dir`).
ROBOT_XACRO = "pipeweld.urdf.xacro"
WORKCELL_XACRO = "workcell.urdf.xacro"

#: Names of the six joints, q1..q6, in the order of the configuration vector.
JOINT_NAMES = ("joint1", "joint2", "joint3", "joint4", "joint5", "joint6")
#: Names of the moving links 1..6 (link 1 is the plinth carriage).
LINK_NAMES = ("link1", "link2", "link3", "link4", "link5", "link6")
#: The tool frame at the electrode tip.
TIP_FRAME = "electrode_tip"
#: The torch body's link (a massless cylinder on link 6, its frame at the nozzle).
TORCH_LINK = "torch"


def xacro_args(cfg: Config) -> dict[str, str]:
    """Return the xacro args that encode ``cfg`` (floats in full precision).

    The construction's keys go as given (kind, side, column after the legacy
    mapping); the xacro lays the layers out from them as
    :func:`pipeweld.geometry.construction.arm_layout` does (the tests compare the two).
    """
    r, p, c, t = cfg.robot, cfg.pipe, cfg.construction, cfg.torch
    values = {
        "L1": p.centre_height,
        **{f"L{k + 2}": length for k, length in enumerate(r.link_lengths)},
        "width": r.width,
        "thickness": r.thickness,
        "density": r.density,
        "torch_mass": r.torch_mass,
        "joint_limit": r.joint_limit,
        "velocity_limit": r.velocity_limit,
        "effort_limit": r.effort_limit,
        "plinth_min": r.plinth_travel[0],
        "plinth_max": r.plinth_travel[1],
        "plinth_velocity_limit": r.plinth_velocity_limit,
        "plinth_effort_limit": r.plinth_effort_limit,
        "pipe_diameter": p.diameter,
        "pipe_distance": p.distance,
        "pipe_length": p.length,
        "construction_gap": c.gap,
        "torch_length": t.length,
        "torch_radius": t.radius,
        "torch_stickout": t.stickout,
    }
    words = {
        "profiles": ",".join(r.profiles) if r.profiles else "[]",
        "profile_sections": profile_sections_arg(r.profiles),
        "construction_kind": c.kind,
        "construction_side": c.side,
        "construction_column": c.column,
    }
    return {**{k: repr(float(v)) for k, v in values.items()}, **words, **actuator_args(cfg)}


def profile_sections_arg(names: tuple[str, ...] | list[str]) -> str:
    """The arg ``profile_sections``: each profile's "kind h b t r_o r_i density" [m, kg/m^3].

    The values the catalogue holds (:mod:`pipeweld.parts.profiles`, parsed once), so that
    xacro does not parse profiles.yaml again on every render; "" without profiles.
    """
    sections = []
    for k, name in enumerate(names):
        p = get_profile(name, f"robot.profiles[{k}]")
        values = (p.depth, p.breadth, p.wall, p.outer_radius, p.inner_radius, p.density)
        sections.append(" ".join([p.kind, *(repr(float(v)) for v in values)]))
    return ";".join(sections)


def actuator_args(cfg: Config) -> dict[str, str]:
    """The args ``actuator_q1..q6``: "name mass transverse axial rotor_inertia joint_ratio".

    From :func:`pipeweld.robot.mass_properties.housing`; "none" where no actuator is
    mounted (not "", which would make the xacro read the YAML's robot.actuators).
    """
    out = {}
    for j in range(1, 7):
        h = housing(cfg, j)
        out[f"actuator_q{j}"] = "none" if h is None else " ".join(
            [h.actuator] + [repr(float(v)) for v in (
                h.mass, h.transverse_inertia, h.axial_inertia, h.rotor_inertia, h.joint_ratio)])
    return out


def render_xacro(path: Path, args: dict[str, str]) -> str:
    """Run xacro on ``path`` with ``args`` and return the URDF text.

    xacro's global state is reset before each call. The banner xacro adds
    (which names the absolute input path) is replaced by a path-free one, so
    the output does not depend on where the repository lives.

    Raises:
        ModelError: when xacro fails (the message names the file and xacro's reason).
    """
    import xacro  # here: tests/test_package.py keeps it out of `import pipeweld.cli`

    xacro.all_includes = []
    xacro.init_stacks(None)
    xacro.substitution_args_context = {}
    try:
        doc = xacro.process_file(str(path), mappings=dict(args))
    except Exception as exc:  # xacro raises many kinds; report them as one
        reason = " ".join(str(exc).split())  # xacro's messages span lines; the CLI prints one
        raise ModelError(f"xacro failed on {path.name}: {reason}") from None
    finally:
        xacro.all_includes = []
        xacro.init_stacks(None)
    for node in list(doc.childNodes):
        if node.nodeType == xml.dom.minidom.Node.COMMENT_NODE:
            doc.removeChild(node)
    banner = doc.createComment(
        f" Generated by pipeweld from robot_description/urdf/{path.name}; do not edit. "
    )
    doc.insertBefore(banner, doc.firstChild)
    return doc.toprettyxml(indent="  ")


def render_robot_urdf(cfg: Config) -> str:
    """Render the robot URDF (plinth, links 2..6 in their layers, electrode tip, torch)."""
    return render_xacro(urdf_dir() / ROBOT_XACRO, xacro_args(cfg))


def render_workcell_urdf(cfg: Config) -> str:
    """Render the workcell URDF: the robot, the pipe, the ``seam`` frame and the floor."""
    return render_xacro(urdf_dir() / WORKCELL_XACRO, xacro_args(cfg))
