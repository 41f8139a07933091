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

from pipeweld.geometry.construction import arm_layout, link6_body_length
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
    layout = arm_layout(paper_cfg)
    assert layout.seam_y != 0.0  # the paper's construction is stacked: the test can fail
    for frame in ("pipe", "seam"):  # centred on the weld plane, the plane of link 6
        np.testing.assert_allclose(
            data.oMf[model.getFrameId(frame)].translation,
            [paper_cfg.pipe.distance, layout.seam_y, paper_cfg.pipe.centre_height],
            rtol=0.0, atol=1e-15,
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
    # the floor reaches under the pipe and every layer, the column's too, along y
    lo, hi = floor_tf[1, 3] - box[1] / 2, floor_tf[1, 3] + box[1] / 2
    half_pipe = paper_cfg.pipe.length / 2
    assert lo < layout.seam_y - half_pipe and hi > layout.seam_y + half_pipe
    for body in layout.bodies:
        assert lo < body.y_centre - body.half_depth and hi > body.y_centre + body.half_depth


@pytest.mark.parametrize("which", ["paper", "other"])
def test_masses_and_inertias_are_uniform_boxes(which, paper_cfg, other_cfg):
    cfg = paper_cfg if which == "paper" else other_cfg
    urdf = render_robot_urdf(cfg)
    model = build_model(urdf)
    parsed = yourdfpy.URDF.load(io.StringIO(urdf), load_meshes=False,
                                build_collision_scene_graph=False, load_collision_meshes=False)
    r = cfg.robot
    column = arm_layout(cfg).body("column")
    total = 0.0
    for k, (name, length) in enumerate(link_lengths_of(cfg).items()):
        m = r.density * length * r.width * r.thickness
        total += m
        link = parsed.link_map[name]
        assert link.inertial.mass == pytest.approx(m, rel=1e-14)
        if name == "link1":  # vertical carriage: x = width, y = thickness, z = length
            sides, com = (r.width, r.thickness, length), [0, column.y_centre, -length / 2]
            drawn = (r.width, 2 * column.half_depth, length)  # the column's depth
            drawn_at = com
        else:  # along local x: x = length, y = width (arm plane), z = thickness (joint axis)
            sides, com = (length, r.width, r.thickness), [length / 2, 0, 0]
            box_length = link6_body_length(cfg) if name == "link6" else length
            drawn, drawn_at = (box_length, r.width, r.thickness), [box_length / 2, 0, 0]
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
            np.testing.assert_allclose(inertia.lever, com, rtol=0.0, atol=1e-15)
            # Pinocchio stores the inertia about the joint: cancellation costs ~1e-13 relative
            np.testing.assert_allclose(inertia.inertia, ref.inertia, rtol=1e-12, atol=1e-16)
        # visual and collision are the same box; link 6's ends at the torch, link 1's is the
        # column's depth; the inertial is the uniform bar of the paper either way
        for element in (link.visuals[0], link.collisions[0]):
            np.testing.assert_allclose(element.geometry.box.size, drawn, rtol=1e-14)
            np.testing.assert_allclose(element.origin[:3, 3], drawn_at, rtol=1e-14, atol=1e-15)
    total += r.torch_mass
    assert sum(model.inertias[j].mass for j in range(1, 7)) == pytest.approx(total, rel=1e-14)


def test_paper_total_mass_by_hand(paper_cfg):
    model = build_model(render_robot_urdf(paper_cfg))
    # 1190 kg/m^3 * 0.03 m * 0.004 m * (3.45 + 3.22 + 2.99 + 2.76 + 2.53 + 2.30) m
    assert sum(model.inertias[j].mass for j in range(1, 7)) == pytest.approx(
        1190 * 0.03 * 0.004 * 17.25, rel=1e-14
    )
    summary = model_summary(paper_cfg)
    assert "total moving mass: 2.4633 kg" in summary
    # the COM y read back from the model: link 6 in the seam plane, 4 pitches from link 2
    assert "construction: stacked, each next link 0.01 m toward +y" in summary
    assert "joint6   revolute   link6        2.300     0.3284     0.0400" in summary


#: What the construction changes: the origins of joints 3..6 (the layer offsets), and the
#: column's box (y and depth; its COM y is the same key as the last origin of link 1).
LAYER_JOINTS = {f"joint joint{k} origin xyz" for k in range(3, 7)}
COLUMN_BOX = {"link link1 origin xyz", "link link1 box size"}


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
        # the layer gap moves links 3..6 (joint origins) and the column behind link 2 (its y)
        ({"construction.gap": 0.01}, {*LAYER_JOINTS, "link link1 origin xyz"}),
        ({"construction.side": "-y"}, {*LAYER_JOINTS, "link link1 origin xyz"}),
        # coplanar: no offsets, the column (auto: in the plane) at y = 0, as deep as a link
        ({"construction.kind": "coplanar"}, {*LAYER_JOINTS, "link link1 origin xyz"}),
        # in_plane: the column spans the layers (y and depth)
        ({"construction.column": "in_plane"}, COLUMN_BOX),
        # the torch's length shortens link 6's box (not its inertial) and sizes the cylinder
        ({"torch.length": 0.3}, {"link link6 origin xyz", "link link6 box size",
                                 "link torch origin xyz", "link torch cylinder length"}),
        ({"torch.radius": 0.02}, {"link torch cylinder radius"}),
        ({"torch.stickout": 0.02}, {"link link6 origin xyz", "link link6 box size",
                                    "joint torch_joint origin xyz"}),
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


# ---------------------------------------------------------------- the construction


def paper_yaml_data() -> dict:
    import yaml

    return yaml.safe_load(paper_config_path().read_text())


@pytest.mark.parametrize(
    "edit",
    [
        # no construction or torch section and no legacy key: the defaults (column behind)
        {"construction": None, "torch": None},
        # every key given, the legacy key dropped
        {"construction": {"kind": "stacked", "gap": 0.01, "side": "-y", "column": "in_plane"},
         "torch": {"length": 0.3, "radius": 0.02, "stickout": 0.012}},
        {"construction": {"kind": "coplanar"}},
    ],
)
def test_plain_xacro_reads_the_construction_and_torch_as_pipeweld_does(edit, tmp_path):
    """xacro on the YAML (a ROS user) and pipeweld's render of the loaded config agree."""
    import yaml

    from pipeweld.config.loading import load_config

    data = paper_yaml_data()
    data["planner"].pop("plinth_obstacle", None)
    for section, value in edit.items():
        if value is None:
            data.pop(section, None)
        else:
            data[section] = value
    my = tmp_path / "my.yaml"
    my.write_text(yaml.safe_dump(data))
    cfg = load_config(my)
    plain = subprocess.run([str(BIN / "xacro"), str(urdf_dir() / WORKCELL_XACRO),
                            f"config:={my}"], capture_output=True, text=True, check=True).stdout
    assert inertial_values(plain) == inertial_values(render_workcell_urdf(cfg))
    if "construction" not in data:
        assert not cfg.construction.column_in_plane  # the default: stacked, column behind


def test_plain_xacro_maps_the_legacy_plinth_obstacle_key(tmp_path):
    """planner.plinth_obstacle: true (no construction.column) puts the column in the plane."""
    import yaml

    from pipeweld.config.loading import load_config

    data = paper_yaml_data()
    data["planner"]["plinth_obstacle"] = True
    data["construction"].pop("column", None)
    my = tmp_path / "legacy.yaml"
    my.write_text(yaml.safe_dump(data))
    cfg = load_config(my)
    assert cfg.construction.column_in_plane
    plain = subprocess.run([str(BIN / "xacro"), str(urdf_dir() / ROBOT_XACRO), f"config:={my}"],
                           capture_output=True, text=True, check=True).stdout
    assert inertial_values(plain) == inertial_values(render_robot_urdf(cfg))
    column = arm_layout(cfg).body("column")
    link1 = yourdfpy.URDF.load(io.StringIO(plain), load_meshes=False,
                               build_collision_scene_graph=False,
                               load_collision_meshes=False).link_map["link1"]
    assert link1.collisions[0].geometry.box.size[1] == pytest.approx(2 * column.half_depth)


CONSTRUCTIONS = [
    {},  # the paper's: stacked, +y, the column behind link 2
    {"construction.column": "in_plane"},
    {"construction.side": "-y", "construction.gap": 0.02, "construction.column": "behind"},
    {"construction.kind": "coplanar"},
]


def layered_cfg(paper_cfg, other_cfg, which, override):
    return (paper_cfg if which == "paper" else other_cfg).replace(**override)


@pytest.mark.parametrize("which", ["paper", "other"])
@pytest.mark.parametrize("override", CONSTRUCTIONS)
def test_every_link_lies_in_its_layer(which, override, paper_cfg, other_cfg):
    """Pinocchio FK and yourdfpy FK of the URDF put each link where arm_layout says.

    Links 2..6 (frames, COMs, boxes), the tip and the torch at their layer's y, the
    column's box and COM at the column's, at random q; the in-plane coordinates of the
    joints do not depend on the construction.
    """
    cfg = layered_cfg(paper_cfg, other_cfg, which, override)
    layout = arm_layout(cfg)
    urdf = render_robot_urdf(cfg)
    model = build_model(urdf)
    data = model.createData()
    geom = pin.buildGeomFromUrdfString(model, urdf, pin.GeometryType.COLLISION)
    gdata = pin.GeometryData(geom)
    parsed = yourdfpy.URDF.load(io.StringIO(urdf), load_meshes=False,
                                build_collision_scene_graph=False, load_collision_meshes=False)
    flat = build_model(render_robot_urdf(cfg.replace(**{"construction.kind": "coplanar"})))
    flat_data = flat.createData()
    expected_y = {f"link{k}": layout.body(f"link{k}").y_centre for k in range(2, 7)}
    expected_y |= {"electrode_tip": layout.seam_y, "torch": layout.body("torch").y_centre}
    rng = np.random.default_rng(17)
    for q in rng.uniform(-np.pi, np.pi, size=(6, 6)) + [cfg.pipe.centre_height, 0, 0, 0, 0, 0]:
        pin.framesForwardKinematics(model, data, q)
        pin.updateGeometryPlacements(model, data, geom, gdata)
        pin.framesForwardKinematics(flat, flat_data, q)
        parsed.update_cfg(q)
        for name, y in expected_y.items():
            fid = model.getFrameId(name)
            by_pin = data.oMf[fid].translation
            by_yourdfpy = parsed.get_transform(name, "world")[:3, 3]
            assert by_pin[1] == pytest.approx(y, rel=0.0, abs=1e-12), name
            np.testing.assert_allclose(by_yourdfpy, by_pin, rtol=0.0, atol=1e-12, err_msg=name)
            flat_pos = flat_data.oMf[flat.getFrameId(name)].translation
            np.testing.assert_allclose(by_pin[[0, 2]], flat_pos[[0, 2]], rtol=0.0, atol=1e-12)
            assert flat_pos[1] == pytest.approx(0.0, abs=1e-12)
        for k in range(1, 7):  # every COM in its body's layer
            com = data.oMi[k].act(model.inertias[k].lever)
            body = "column" if k == 1 else f"link{k}"
            assert com[1] == pytest.approx(layout.body(body).y_centre, rel=0.0, abs=1e-12)
        for g, obj in enumerate(geom.geometryObjects):  # every box and the torch's cylinder
            body = obj.name.rsplit("_", 1)[0]
            body = "column" if body == "link1" else body
            assert gdata.oMg[g].translation[1] == pytest.approx(
                layout.body(body).y_centre, rel=0.0, abs=1e-12), obj.name
    for obj in geom.geometryObjects:  # the extents along y are the layout's
        name = obj.name.rsplit("_", 1)[0]
        half_y = (obj.geometry.radius if name == "torch" else
                  obj.geometry.halfSide[1] if name == "link1" else obj.geometry.halfSide[2])
        body = layout.body("column" if name == "link1" else name)
        assert half_y == pytest.approx(body.half_depth, rel=1e-14), name


def test_the_torch_is_a_massless_cylinder_on_link6_from_the_nozzle_back(other_cfg):
    cfg, t = other_cfg, other_cfg.torch
    urdf = render_robot_urdf(cfg)
    root = ET.fromstring(urdf)
    joint = next(j for j in root.iter("joint") if j.get("name") == "torch_joint")
    assert joint.get("type") == "fixed" and joint.find("parent").get("link") == "link6"
    parsed = yourdfpy.URDF.load(io.StringIO(urdf), load_meshes=False,
                                build_collision_scene_graph=False, load_collision_meshes=False)
    torch = parsed.link_map["torch"]
    assert torch.inertial is not None and torch.inertial.mass == 0.0  # PyBullet: else 1 kg
    np.testing.assert_array_equal(torch.inertial.inertia, np.zeros((3, 3)))
    model = build_model(urdf)
    assert model.nq == model.nv == 6
    data = model.createData()
    rng = np.random.default_rng(3)
    q = np.concatenate([[cfg.pipe.centre_height], rng.uniform(-np.pi, np.pi, 5)])
    pin.framesForwardKinematics(model, data, q)
    tip = data.oMf[model.getFrameId("electrode_tip")]
    along = tip.rotation[:, 0]  # link 6's x, toward the tip
    for element in (torch.visuals[0], torch.collisions[0]):
        cyl = element.geometry.cylinder
        assert cyl.radius == t.radius and cyl.length == t.length
        pose = parsed.get_transform("torch", "link6") @ element.origin
        world = data.oMi[6].homogeneous @ pose
        np.testing.assert_allclose(world[:3, 2] @ along, 1.0, rtol=1e-14)  # coaxial with link 6
        # the cylinder's centre is stickout + length / 2 back from the tip, on link 6's axis
        centre = tip.translation - (t.stickout + 0.5 * t.length) * along
        np.testing.assert_allclose(world[:3, 3], centre, rtol=0.0, atol=1e-12)
    # link 6's box ends where the torch starts: at the torch's back
    box = parsed.link_map["link6"].visuals[0]
    back = box.origin[0, 3] + 0.5 * box.geometry.box.size[0]
    assert back == pytest.approx(cfg.robot.link_lengths[4] - t.stickout - t.length, rel=1e-14)
    # the tip keeps the torch payload; the torch link adds nothing
    assert sum(model.inertias[j].mass for j in range(1, 7)) == pytest.approx(
        sum(parsed.link_map[n].inertial.mass for n in parsed.link_map if n != "world"), rel=1e-14
    )


@pytest.mark.parametrize("which", ["paper", "other"])
@pytest.mark.parametrize("override", CONSTRUCTIONS[:3])
def test_joint_efforts_do_not_depend_on_the_layer_offsets(which, override, paper_cfg, other_cfg):
    """Offsets along the joint axes leave the torques about the axes unchanged.

    RNEA of the stacked model equals that of the coplanar one at random q, dq, ddq,
    while the joint frames really moved apart along y (the spatial joint forces differ).
    """
    cfg = layered_cfg(paper_cfg, other_cfg, which, override)
    stacked = build_model(render_robot_urdf(cfg))
    flat = build_model(render_robot_urdf(cfg.replace(**{"construction.kind": "coplanar"})))
    ds, df = stacked.createData(), flat.createData()
    rng = np.random.default_rng(29)
    for _ in range(10):
        q = np.concatenate([[cfg.pipe.centre_height], rng.uniform(-np.pi, np.pi, 5)])
        dq, ddq = rng.uniform(-1.0, 1.0, 6), rng.uniform(-2.0, 2.0, 6)
        tau_s = pin.rnea(stacked, ds, q, dq, ddq).copy()
        tau_f = pin.rnea(flat, df, q, dq, ddq).copy()
        scale = np.max(np.abs(tau_f))
        np.testing.assert_allclose(tau_s, tau_f, rtol=1e-9, atol=1e-9 * scale)
        moments_differ = [np.abs(ds.f[j].angular - df.f[j].angular).max() for j in range(2, 7)]
        assert max(moments_differ) > 1e-6 * scale  # the offsets are there: the test can fail
