"""The xacro step: URDF validity, masses and inertias, parameter effects, determinism."""

from __future__ import annotations

import io
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

from pipeweld.resources import paper_config_path, urdf_dir
from pipeweld.robot.description import (
    ROBOT_XACRO,
    WORKCELL_XACRO,
    render_robot_urdf,
    render_workcell_urdf,
)
from pipeweld.robot.model import build_model, model_summary

BIN = Path(sys.executable).parent
LINKS = ("link1", "link2", "link3", "link4", "link5", "link6")


def check_urdf_tool() -> str:
    found = shutil.which("check_urdf", path=str(BIN)) or shutil.which("check_urdf")
    if found is None:  # cmeel installs it under its prefix
        import cmeel  # type: ignore[import-not-found]

        candidate = Path(cmeel.__file__).parent.parent / "cmeel.prefix" / "bin" / "check_urdf"
        found = str(candidate) if candidate.exists() else None
    if found is None:
        pytest.fail("check_urdf (urdfdom, installed with pin) not found")
    return found


def link_lengths_of(cfg):
    return dict(zip(LINKS, (cfg.pipe.centre_height, *cfg.robot.link_lengths), strict=True))


def box_inertia(m, a, b, c):
    """Principal inertia about the COM of a box with sides a, b, c along x, y, z [kg m^2]."""
    return np.diag([m * (b**2 + c**2), m * (a**2 + c**2), m * (a**2 + b**2)]) / 12.0


@pytest.mark.parametrize("render", [render_robot_urdf, render_workcell_urdf])
def test_check_urdf_accepts_generated(render, paper_cfg, tmp_path):
    path = tmp_path / "x.urdf"
    path.write_text(render(paper_cfg))
    out = subprocess.run([check_urdf_tool(), str(path)], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "Successfully Parsed XML" in out.stdout


def test_workcell_loads_and_places_pipe_seam_floor(paper_cfg):
    urdf = render_workcell_urdf(paper_cfg)
    model = pin.buildModelFromXML(urdf)
    data = model.createData()
    q = np.zeros(model.nq)
    pin.framesForwardKinematics(model, data, q)
    for frame in ("pipe", "seam"):
        np.testing.assert_allclose(
            data.oMf[model.getFrameId(frame)].translation,
            [paper_cfg.pipe.distance, 0.0, paper_cfg.pipe.centre_height],
        )
    # the pipe cylinder's axis is normal to the arm plane (world y)
    np.testing.assert_allclose(
        data.oMf[model.getFrameId("pipe")].rotation[:, 2], [0, -1, 0], atol=1e-15
    )
    geom = pin.buildGeomFromUrdfString(model, urdf, pin.GeometryType.COLLISION)
    names = [g.name for g in geom.geometryObjects]
    assert any(n.startswith("pipe") for n in names) and any(n.startswith("floor") for n in names)
    pipe = next(g for g in geom.geometryObjects if g.name.startswith("pipe"))
    assert pipe.geometry.radius == pytest.approx(0.5 * paper_cfg.pipe.diameter)
    wc = yourdfpy.URDF.load(io.StringIO(urdf), load_meshes=False, build_collision_scene_graph=False,
                            load_collision_meshes=False)
    floor_tf = wc.get_transform("floor", "world")
    box = wc.link_map["floor"].visuals[0].geometry.box.size
    assert floor_tf[2, 3] + box[2] / 2 == pytest.approx(0.0)  # floor top at z = 0


@pytest.mark.parametrize("which", ["paper", "other"])
def test_masses_and_inertias_are_uniform_boxes(which, paper_cfg, other_cfg):
    cfg = paper_cfg if which == "paper" else other_cfg
    urdf = render_robot_urdf(cfg)
    model = build_model(urdf)
    parsed = yourdfpy.URDF.load(io.StringIO(urdf), load_meshes=False,
                                build_collision_scene_graph=False, load_collision_meshes=False)
    r = cfg.robot
    total = 0.0
    for k, (name, length) in enumerate(link_lengths_of(cfg).items()):
        m = r.density * length * r.width * r.thickness
        total += m
        link = parsed.link_map[name]
        assert link.inertial.mass == pytest.approx(m, rel=1e-14)
        if name == "link1":  # vertical carriage: x = width, y = thickness, z = length
            sides, com = (r.width, r.thickness, length), [0, 0, -length / 2]
        else:  # along local x: x = length, y = width (arm plane), z = thickness (joint axis)
            sides, com = (length, r.width, r.thickness), [length / 2, 0, 0]
        np.testing.assert_allclose(link.inertial.inertia, box_inertia(m, *sides), rtol=1e-13)
        np.testing.assert_allclose(link.inertial.origin[:3, 3], com, rtol=1e-14, atol=1e-15)
        # Pinocchio's own box inertia, at the COM
        ref = pin.Inertia.FromBox(m, *sides)
        inertia = model.inertias[k + 1]
        if name == "link6" and r.torch_mass > 0:
            ref = ref.se3Action(pin.SE3(np.eye(3), np.array(com))) + pin.Inertia(
                r.torch_mass, np.array([length, 0, 0]), np.zeros((3, 3))
            )
            np.testing.assert_allclose(inertia.mass, m + r.torch_mass, rtol=1e-14)
            np.testing.assert_allclose(inertia.matrix(), ref.matrix(), rtol=1e-12, atol=1e-15)
        else:
            np.testing.assert_allclose(inertia.mass, m, rtol=1e-14)
            np.testing.assert_allclose(inertia.lever, com, atol=1e-15)
            # Pinocchio stores the inertia about the joint: cancellation costs ~1e-13 relative
            np.testing.assert_allclose(inertia.inertia, ref.inertia, rtol=1e-12, atol=1e-16)
        # visual and collision are the same box
        assert link.visuals[0].geometry.box.size == pytest.approx(sides)
        assert link.collisions[0].geometry.box.size == pytest.approx(sides)
    total += r.torch_mass
    assert sum(model.inertias[j].mass for j in range(1, 7)) == pytest.approx(total, rel=1e-14)


def test_paper_total_mass_by_hand(paper_cfg):
    model = build_model(render_robot_urdf(paper_cfg))
    # 1190 kg/m^3 * 0.03 m * 0.004 m * (3.45 + 3.22 + 2.99 + 2.76 + 2.53 + 2.30) m
    assert sum(model.inertias[j].mass for j in range(1, 7)) == pytest.approx(
        1190 * 0.03 * 0.004 * 17.25, rel=1e-14
    )
    assert "total moving mass: 2.4633 kg" in model_summary(paper_cfg)


def inertial_values(urdf: str) -> dict[str, str]:
    """Every attribute inside every link and joint, keyed by where it sits: to diff URDFs."""
    root = ET.fromstring(urdf)
    values = {}
    for link in root.iter("link"):
        for node in link.iter():
            for key, val in node.attrib.items():
                values[f"link {link.get('name')} {node.tag} {key}"] = val
    for joint in root.iter("joint"):
        for node in joint.iter():
            for key, val in node.attrib.items():
                values[f"joint {joint.get('name')} {node.tag} {key}"] = val
    return values


@pytest.mark.parametrize(
    ("override", "expected_changed"),
    [
        # L4 changes link 4's box and inertia, and where joint 5 sits on it
        ({"robot.link_lengths": [3.22, 2.99, 2.5, 2.53, 2.30]},
         {"link link4 origin xyz", "link link4 mass value", "link link4 inertia ixx",
          "link link4 inertia iyy", "link link4 inertia izz", "link link4 box size",
          "joint joint5 origin xyz"}),
        # density scales every mass and inertia, nothing else
        ({"robot.density": 1180.0},
         {f"link {n} {t} {a}" for n in LINKS for t, a in
          [("mass", "value"), ("inertia", "ixx"), ("inertia", "iyy"), ("inertia", "izz")]}),
        # the section changes masses, inertias and boxes of every link
        ({"robot.width": 0.04},
         {f"link {n} {t} {a}" for n in LINKS for t, a in
          [("mass", "value"), ("inertia", "ixx"), ("inertia", "iyy"), ("inertia", "izz"),
           ("box", "size")]}),
        # the torch is electrode_tip's point mass, whose <inertial> is there also at 0 kg
        ({"robot.torch_mass": 0.5}, {"link electrode_tip mass value"}),
        # the pipe does not change the robot except through the plinth height (carriage)
        ({"pipe.diameter": 1.4}, set()),
    ],
)
def test_a_parameter_changes_exactly_the_affected_values(override, expected_changed, paper_cfg):
    base = inertial_values(render_robot_urdf(paper_cfg))
    changed = inertial_values(render_robot_urdf(paper_cfg.replace(**override)))
    assert base.keys() == changed.keys()
    diff = {k for k in base if base[k] != changed[k]}
    assert diff == expected_changed


def test_repeated_renders_are_byte_identical(paper_cfg, other_cfg):
    first = render_robot_urdf(paper_cfg)
    # interleave other renders: xacro's global state must not leak between calls
    render_workcell_urdf(other_cfg)
    render_robot_urdf(other_cfg)
    assert render_robot_urdf(paper_cfg) == first
    assert render_workcell_urdf(paper_cfg) == render_workcell_urdf(paper_cfg)
    assert os.fspath(urdf_dir()) not in first  # no machine-specific path inside


def test_plain_xacro_cli_with_yaml_and_arg_override(paper_cfg, tmp_path):
    """The template works with no pipeweld code: xacro FILE config:=my.yaml L2:=..."""
    xacro_bin = BIN / "xacro"
    my = tmp_path / "my.yaml"
    my.write_text(paper_config_path().read_text().replace("density: 1190.0", "density: 1000.0"))
    env = dict(os.environ, PWD=str(tmp_path))
    xacro_file = str(urdf_dir() / ROBOT_XACRO)
    out = subprocess.run([str(xacro_bin), xacro_file, "config:=my.yaml", "L2:=3.0"],
                         capture_output=True, text=True, cwd=tmp_path, env=env, check=True)
    model = build_model(out.stdout)
    assert model.inertias[2].mass == pytest.approx(1000.0 * 3.0 * 0.03 * 0.004)
    assert model.inertias[3].mass == pytest.approx(1000.0 * 2.99 * 0.03 * 0.004)
    # without config:= the paper's YAML is used, and equals the Python render's model
    plain = subprocess.run([str(xacro_bin), str(urdf_dir() / WORKCELL_XACRO)], capture_output=True,
                           text=True, check=True).stdout
    ours = render_workcell_urdf(paper_cfg)
    assert inertial_values(plain) == inertial_values(ours)


def test_joint_types_axes_and_limits(paper_cfg):
    root = ET.fromstring(render_robot_urdf(paper_cfg))
    joints = {j.get("name"): j for j in root.iter("joint")}
    assert joints["joint1"].get("type") == "prismatic"
    for k in range(2, 7):
        j = joints[f"joint{k}"]
        assert j.get("type") == "revolute"  # never continuous: Pinocchio would use (cos, sin)
        assert j.find("axis").get("xyz") == "0 0 1"
        lim = j.find("limit")
        assert float(lim.get("upper")) == pytest.approx(paper_cfg.robot.joint_limit)
        assert float(lim.get("lower")) == pytest.approx(-paper_cfg.robot.joint_limit)
        assert float(lim.get("velocity")) > 0 and float(lim.get("effort")) > 0
    model = build_model(render_robot_urdf(paper_cfg))
    assert model.nq == model.nv == 6
    np.testing.assert_allclose(model.upperPositionLimit[1:], paper_cfg.robot.joint_limit)


def test_a_xacro_failure_is_one_line_naming_the_file(paper_cfg):
    import dataclasses

    from pipeweld.exceptions import ModelError

    # The config refuses robot.thickness 1e300 (its range); built past validation, the
    # inertia overflows in xacro, and render_robot_urdf still fails in one line.
    robot = dataclasses.replace(paper_cfg.robot, thickness=1e300)
    huge = dataclasses.replace(paper_cfg, robot=robot)
    with pytest.raises(ModelError, match=r"xacro failed on pipeweld\.urdf\.xacro: .*range") as exc:
        render_robot_urdf(huge)
    assert len(str(exc.value).splitlines()) == 1
