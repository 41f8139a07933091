"""The mass model: the actuators in the URDF and the Pinocchio model equal the catalogue,
and the statics by hand (sum of m g dx over the bars and the housings) equal RNEA."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from pipeweld.dynamics.rigid_body import rnea_effort
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.parts.gearboxes import gearboxes_by_name
from pipeweld.parts.motors import motors_by_name
from pipeweld.resources import paper_config_path, urdf_dir
from pipeweld.robot.description import ROBOT_XACRO, render_robot_urdf
from pipeweld.robot.mass_properties import link_bar, mass_properties
from pipeweld.robot.model import STANDARD_GRAVITY, build_model, urdf_armature
from tests.conftest import random_q

ACTUATORS = [
    "NEMA23-3.0Nm",
    "NEMA34-9.0Nm-CL+CSG-32-100",
    "NEMA23-3.0Nm+CSG-25-100",
    "NEMA23-1.9Nm+PLE60-100",
    "",
    "NEMA17-0.59Nm+CSG-14-50",
]


@pytest.fixture(scope="module")
def mounted(paper_cfg):
    return paper_cfg.replace(**{"robot.actuators": ACTUATORS, "robot.torch_mass": 1.2})


def _catalogue_mass(name: str) -> float:
    motor, _, gear = name.partition("+")
    return motors_by_name()[motor].mass + (gearboxes_by_name()[gear].mass if gear else 0.0)


def _catalogue_armature(cfg, joint: int, name: str) -> float:
    motor, _, gear = name.partition("+")
    j = motors_by_name()[motor].rotor_inertia
    g = cfg.motors.gear_ratios[joint - 1]
    if gear:
        j += gearboxes_by_name()[gear].input_inertia
        g = gearboxes_by_name()[gear].ratio
    if joint == 1:
        g = 2 * np.pi * g / cfg.motors.screw_lead
    return j * g * g


def test_actuator_masses_in_the_urdf_equal_the_catalogue(mounted, tmp_path):
    import yourdfpy

    path = tmp_path / "robot.urdf"
    path.write_text(render_robot_urdf(mounted))
    robot = yourdfpy.URDF.load(str(path), build_scene_graph=False, load_meshes=False)
    for k, name in enumerate(ACTUATORS, start=1):
        link = robot.link_map.get(f"housing_q{k}")
        if not name:
            assert link is None
            continue
        assert link.inertial.mass == pytest.approx(_catalogue_mass(name), rel=1e-12)
        parent = next(j.parent for j in robot.robot.joints if j.child == f"housing_q{k}")
        assert parent == ("base_link" if k == 1 else f"link{k - 1}")


def test_pinocchio_carries_the_housings_and_the_armature(mounted):
    model = build_model(render_robot_urdf(mounted))
    # link k-1 carries joint k's housing (joint 2's: the carriage link1; q1's: the base)
    for k in range(1, 7):
        own = (mounted.robot.density * mounted.pipe.centre_height * mounted.robot.width
               * mounted.robot.thickness) if k == 1 else link_bar(mounted, k).mass
        carried = ACTUATORS[k] if k < 6 else ""
        extra = _catalogue_mass(carried) if carried else 0.0
        if k == 6:
            extra = mounted.robot.torch_mass
        assert model.inertias[k].mass == pytest.approx(own + extra, rel=1e-12)
    expected = [_catalogue_armature(mounted, k, n) if n else 0.0
                for k, n in enumerate(ACTUATORS, start=1)]
    np.testing.assert_allclose(model.armature, expected, rtol=1e-12)
    np.testing.assert_allclose(mass_properties(mounted).armature, expected, rtol=1e-12)


def test_statics_by_hand_equal_rnea_at_rest(mounted):
    """tau_j = g sum (m dx) over the bars, the housings of joints > j and the tip."""
    model = build_model(render_robot_urdf(mounted))
    rng = np.random.default_rng(11)
    q = random_q(rng, 25, mounted.pipe.centre_height)
    x = forward_kinematics(q, mounted.robot.lengths).joint_positions_in_world[..., 0]  # J2..tip
    bars = [link_bar(mounted, k).mass for k in range(2, 7)]
    housings = [_catalogue_mass(n) if n else 0.0 for n in ACTUATORS]
    expected = np.zeros((len(q), 5))
    for j in range(5):  # joint j+2
        for k in range(j, 5):  # bar of link k+2, mid-way between its joints
            expected[:, j] += bars[k] * (0.5 * (x[:, k] + x[:, k + 1]) - x[:, j])
        for h in range(j + 3, 7):  # housing of joint h at J_h
            expected[:, j] += housings[h - 1] * (x[:, h - 2] - x[:, j])
        expected[:, j] += mounted.robot.torch_mass * (x[:, 5] - x[:, j])
    expected *= STANDARD_GRAVITY
    zero = np.zeros_like(q)
    tau = rnea_effort(model, q, zero, zero)
    np.testing.assert_allclose(tau[:, 1:], expected, rtol=1e-10, atol=1e-9)
    moving = sum(bars) + sum(housings[1:]) + mounted.robot.torch_mass + (
        mounted.robot.density * mounted.pipe.centre_height * mounted.robot.width
        * mounted.robot.thickness)
    np.testing.assert_allclose(tau[:, 0], moving * STANDARD_GRAVITY, rtol=1e-12)


def test_no_actuators_write_nothing(paper_cfg):
    urdf = render_robot_urdf(paper_cfg)
    assert "housing_q" not in urdf and "<transmission" not in urdf
    assert urdf_armature(urdf) == {}


def test_plain_xacro_refuses_a_yaml_naming_actuators(tmp_path):
    data = yaml.safe_load(paper_config_path().read_text())
    data["robot"]["actuators"] = ACTUATORS
    my = tmp_path / "my.yaml"
    my.write_text(yaml.safe_dump(data))
    out = subprocess.run([str(Path(sys.executable).parent / "xacro"), str(urdf_dir() / ROBOT_XACRO),
                          f"config:={my}"], capture_output=True, text=True, check=False)
    assert out.returncode != 0
    assert "robot.actuators names NEMA23-3.0Nm for q1: render with pipeweld" in out.stderr



@pytest.mark.parametrize("engine", ["mujoco", "pybullet", "yourdfpy"])
def test_other_engines_read_the_housings_as_pinocchio_does(engine, mounted, tmp_path_factory):
    """Each engine's own URDF parser: the housing links' masses, and g(q) (MuJoCo, PyBullet)."""
    from tests.robot.test_engines import PinocchioArm, loaded

    urdf = render_robot_urdf(mounted)
    ref = PinocchioArm(urdf)
    gen = loaded(engine, urdf, tmp_path_factory)
    arm = next(gen)
    try:
        masses = arm.link_masses()
        for k, name in enumerate(ACTUATORS, start=1):
            if name:
                assert masses[f"housing_q{k}"] == pytest.approx(_catalogue_mass(name), rel=1e-9)
        if hasattr(arm, "gravity"):
            rng = np.random.default_rng(4)
            for q in random_q(rng, 5, mounted.pipe.centre_height):
                np.testing.assert_allclose(arm.gravity(q), ref.gravity(q), rtol=1e-9, atol=1e-6)
    finally:
        gen.close()
