"""Link sections from robot.profiles: config checks, the URDF's inertials, the dynamics' masses."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pipeweld.config.loading import load_config
from pipeweld.dynamics.planar_effort import planar_arm
from pipeweld.exceptions import ConfigError
from pipeweld.resources import paper_config_path, urdf_dir
from pipeweld.robot.description import ROBOT_XACRO, render_robot_urdf
from pipeweld.robot.link_sections import link_sections
from pipeweld.robot.model import build_model

PROFILES = ["al6061_t6_sq_100x100x6", "al6063_t6_rect_100x50x4", "al6063_t6_rect_60x30x2",
            "al6063_t6_sq_20x20x2", "pmma_bar_30x4"]
ENVELOPE = {"robot.width": 0.1, "robot.thickness": 0.1}


def _cfg():
    return load_config(overrides={"robot.profiles": PROFILES, **ENVELOPE})


def test_profiles_are_checked_by_name_and_envelope():
    with pytest.raises(ConfigError, match=r"robot.profiles\[1\].*'bogus'"):
        load_config(overrides={"robot.profiles": [PROFILES[0], "bogus", *PROFILES[2:]],
                               **ENVELOPE})
    with pytest.raises(ConfigError, match=r"robot.profiles"):
        load_config(overrides={"robot.profiles": PROFILES[:3]})
    with pytest.raises(ConfigError, match=r"robot.profiles\[0\].*envelope"):
        load_config(overrides={"robot.profiles": PROFILES})  # 100 mm in a 30 x 4 mm envelope
    with pytest.raises(ConfigError, match=r"structure.buckling_factor"):
        load_config(overrides={"structure.buckling_factor": 1.5})


def test_urdf_inertials_and_planar_arm_come_from_the_profiles():
    cfg = _cfg()
    sec = link_sections(cfg)
    model = build_model(render_robot_urdf(cfg))
    L = np.asarray(cfg.robot.lengths)
    arm = planar_arm(cfg)
    for j in range(5):
        p = sec.profiles[j]
        rho = p.density
        inertia = model.inertias[j + 2]
        m = rho * p.area * L[j]
        assert inertia.mass == pytest.approx(m, rel=1e-12)
        assert arm.masses[j] == pytest.approx(m, rel=1e-12)
        # about the COM, joint axis (local z): m L^2 / 12 + rho L I_strong
        izz = m * L[j] ** 2 / 12 + rho * L[j] * p.i_strong
        assert inertia.inertia[2, 2] == pytest.approx(izz, rel=1e-12)
        assert arm.inertias[j] == pytest.approx(izz, rel=1e-12)
        assert inertia.inertia[1, 1] == pytest.approx(m * L[j] ** 2 / 12 + rho * L[j] * p.i_weak,
                                                      rel=1e-12)
        assert inertia.inertia[0, 0] == pytest.approx(rho * L[j] * (p.i_strong + p.i_weak),
                                                      rel=1e-12)
    # the solid default is the paper's, and a bar profile of the same size gives the same link
    paper = load_config()
    bar = load_config(overrides={"robot.profiles": ["pmma_bar_30x4"] * 5})
    np.testing.assert_allclose(planar_arm(bar).masses, planar_arm(paper).masses, rtol=1e-12)
    np.testing.assert_allclose(planar_arm(bar).inertias, planar_arm(paper).inertias, rtol=1e-12)


def test_plain_xacro_with_profiles_in_the_yaml_equals_the_python_render(tmp_path):
    """xacro looks the YAML's profile names up in the catalogue itself (no pipeweld code)."""
    cfg = _cfg()
    text = paper_config_path().read_text()
    text = text.replace("  profiles: []", "  profiles: [" + ", ".join(PROFILES) + "]")
    text = text.replace("width: 0.030 ", "width: 0.1 ").replace("thickness: 0.004 ",
                                                               "thickness: 0.1 ")
    my = tmp_path / "my.yaml"
    my.write_text(text)
    assert load_config(my).robot == cfg.robot
    env = dict(os.environ, PWD=str(tmp_path))
    out = subprocess.run([str(Path(sys.executable).parent / "xacro"), str(urdf_dir() / ROBOT_XACRO),
                          "config:=my.yaml"], capture_output=True, text=True, cwd=tmp_path,
                         env=env, check=True).stdout
    a, b = build_model(out), build_model(render_robot_urdf(cfg))
    for k in range(1, 7):
        assert a.inertias[k].mass == pytest.approx(b.inertias[k].mass, rel=1e-15)
        np.testing.assert_allclose(a.inertias[k].inertia, b.inertias[k].inertia, rtol=1e-15)
    assert b.inertias[2].mass > 10  # the 100 x 100 x 6 tube, not the 30 x 4 mm bar


def test_section_loads_and_planar_efforts_with_profiles_match_pinocchio_rnea():
    """The recursion's and the closed form's joint efforts equal RNEA on the profile URDF."""
    import pinocchio as pin

    from pipeweld.dynamics.planar_effort import planar_efforts
    from pipeweld.geometry.kinematics import absolute_angles
    from pipeweld.robot.model import load_model
    from pipeweld.sizing.link_loads import link_loads

    cfg = _cfg()
    robot = load_model(cfg)
    rng = np.random.default_rng(21)
    q = rng.uniform(-np.pi, np.pi, size=(6, 6))
    q[:, 0] = cfg.pipe.centre_height
    dq, ddq = rng.normal(size=(6, 6)), rng.normal(size=(6, 6))
    dq[:, 0] = ddq[:, 0] = 0.0  # the closed form holds joint 2 fixed
    data = robot.model.createData()
    tau = np.array([pin.rnea(robot.model, data, q[i], dq[i], ddq[i]) for i in range(6)])
    loads = link_loads(q, dq, ddq, cfg)
    scale = np.abs(tau).max()
    np.testing.assert_allclose(loads.joint_effort, tau, rtol=1e-10, atol=1e-10 * scale)
    closed = planar_efforts(planar_arm(cfg), [0.0, cfg.pipe.centre_height], absolute_angles(q),
                            absolute_angles(dq), absolute_angles(ddq))
    np.testing.assert_allclose(closed, tau[:, 1:], rtol=1e-10, atol=1e-10 * scale)


def test_the_sections_pipeweld_passes_give_the_urdf_xacro_makes_from_the_catalogue():
    """pipeweld passes each profile's section (profile_sections) so that xacro does not parse
    profiles.yaml on every render; xacro's own reading of the catalogue is the reference."""
    from pipeweld.robot.description import render_xacro, xacro_args

    args = xacro_args(_cfg())
    assert args["profile_sections"].count(";") == 4  # five links
    passed = render_xacro(urdf_dir() / ROBOT_XACRO, args)
    from_catalogue = render_xacro(urdf_dir() / ROBOT_XACRO, {**args, "profile_sections": ""})
    assert passed == from_catalogue
    assert "<mass" in passed
