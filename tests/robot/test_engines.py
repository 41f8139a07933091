"""The robot URDF loads the same in Pinocchio, MuJoCo, PyBullet and yourdfpy.

Each engine parses the rendered URDF with its own parser. For the paper's configuration
and another one (other lengths, section, density and a 1.5 kg torch) the test checks:

- every link's mass, and the total, against the hand value rho L w t (+ the torch);
- the gravity efforts g(q) at seeded random poses against Pinocchio's
  ``computeGeneralizedGravity`` and against a hand sum for the planar arm;
- the ``electrode_tip`` frame: present in every engine (in MuJoCo as a body, which the
  URDF's ``<mujoco><compiler fusestatic="false"/>`` keeps) at Pinocchio's world position,
  which is the hand position in the plane and the seam's y (the plane of link 6 in the
  construction, :func:`pipeweld.geometry.construction.arm_layout`) across it;
- every link frame at the y of its layer in every engine, and the massless torch body.

Tolerances: masses rtol 1e-9; efforts rtol 1e-9 plus atol 1e-9 * G * M * reach (the largest
effort the arm can need, [N m]), for the components that are near zero at a pose; positions
atol 1e-9 m, except PyBullet's: ``getLinkState`` hands link frames back rounded to float32
(its inverse dynamics is double), so there atol is float32 eps * reach (1.6e-6 m, paper).
Pinocchio is built through ``pipeweld.robot.model.build_model``, which checks nq == nv == 6
(the joints are ``revolute``, not ``continuous``).

MuJoCo and PyBullet are optional: their tests skip, naming the missing package.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

from pipeweld.config.job_config import Config
from pipeweld.geometry.construction import arm_layout
from pipeweld.robot.description import (
    JOINT_NAMES,
    LINK_NAMES,
    TIP_FRAME,
    TORCH_LINK,
    render_robot_urdf,
    render_workcell_urdf,
)
from pipeweld.robot.model import STANDARD_GRAVITY as G
from pipeweld.robot.model import build_model

#: Every URDF link but the fixed root ``world``.
URDF_LINKS = ("base_link", *LINK_NAMES, TIP_FRAME, TORCH_LINK)
RTOL = 1e-9
POSITION_ATOL = 1e-9  # [m]
N_POSES = 8
WHICH = ("paper", "other")


def seeded_poses(cfg: Config, seed: int) -> np.ndarray:
    """(N_POSES, 6): plinth within 0.5 m of the pipe-centre height [m], angles in [-pi, pi]."""
    rng = np.random.default_rng(seed)
    q = rng.uniform(-np.pi, np.pi, size=(N_POSES, 6))
    q[:, 0] = cfg.pipe.centre_height + rng.uniform(-0.5, 0.5, size=N_POSES)
    return q


# ---------------------------------------------------------------- the hand values


def hand_link_masses(cfg: Config) -> dict[str, float]:
    """rho L w t for links 1..6, the torch at the tip, nothing for the foot or torch body [kg]."""
    r = cfg.robot
    lengths = (cfg.pipe.centre_height, *r.link_lengths)
    masses = {name: r.density * length * r.width * r.thickness
              for name, length in zip(LINK_NAMES, lengths, strict=True)}
    return {"base_link": 0.0, **masses, TIP_FRAME: r.torch_mass, TORCH_LINK: 0.0}


def hand_planar_arm(cfg: Config, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Gravity efforts [N, N m x5] and tip position in world [m] of the planar arm, by hand.

    Joint 2 sits at (0, q1) in the world x-z plane; link k (2..6) points at the angle
    q2 + ... + qk from world +x toward +z. The links' offsets along the joint axes (the
    construction) move the tip to the seam's y and change no torque about an axis.
    Holding the arm still needs
    tau_k = G sum_i m_i (x_com_i - x_joint_k) over the masses beyond joint k, and the
    plinth force G times the whole moving mass (the carriage hangs on the plinth axis).
    """
    r = cfg.robot
    lengths = np.array(r.link_lengths)
    masses = r.density * lengths * r.width * r.thickness
    angles = np.cumsum(q[1:])
    joint_x = np.concatenate([[0.0], np.cumsum(lengths * np.cos(angles))])  # joints 2..6, tip
    com_x = joint_x[:-1] + 0.5 * lengths * np.cos(angles)
    tau = np.empty(6)
    tau[0] = G * (sum(hand_link_masses(cfg).values()))
    for k in range(5):
        tau[k + 1] = G * (masses[k:] @ (com_x[k:] - joint_x[k])
                          + r.torch_mass * (joint_x[5] - joint_x[k]))
    tip_z = q[0] + np.sum(lengths * np.sin(angles))
    return tau, np.array([joint_x[5], arm_layout(cfg).seam_y, tip_z])


def reach(cfg: Config) -> float:
    """Plinth height plus the arm's length, a bound of any point's distance to the origin [m]."""
    return cfg.pipe.centre_height + sum(cfg.robot.link_lengths)


def effort_atol(cfg: Config) -> float:
    """1e-9 of G * moving mass * reach, a bound of every effort the arm can need [N m]."""
    return 1e-9 * G * sum(hand_link_masses(cfg).values()) * reach(cfg)


# ---------------------------------------------------------------- the engines


class PinocchioArm:
    position_rtol = 0.0

    def __init__(self, urdf: str) -> None:
        self.model = build_model(urdf, (0.0, 0.0, -G))
        self.data = self.model.createData()

    def link_masses(self) -> dict[str, float]:
        """Masses per URDF link: the fixed-joint frame's inertia, else the joint's minus those."""
        model, frames = self.model, self.model.frames
        fixed = [f for f in frames if f.type == pin.FrameType.FIXED_JOINT]
        masses = {}
        for f in frames:
            if f.type != pin.FrameType.BODY or f.name == "world":
                continue
            parent = frames[f.parentFrame]
            if parent.type == pin.FrameType.FIXED_JOINT:
                masses[f.name] = parent.inertia.mass
            else:
                welded = sum(g.inertia.mass for g in fixed if g.parentJoint == f.parentJoint)
                masses[f.name] = model.inertias[f.parentJoint].mass - welded
        return masses

    def gravity(self, q: np.ndarray) -> np.ndarray:
        return pin.computeGeneralizedGravity(self.model, self.data, q).copy()

    def tip_position(self, q: np.ndarray) -> np.ndarray:
        return self.link_position(q, TIP_FRAME)

    def link_position(self, q: np.ndarray, name: str) -> np.ndarray:
        pin.framesForwardKinematics(self.model, self.data, q)  # rnea would leave oMf stale
        return self.data.oMf[self.model.getFrameId(name)].translation.copy()


class MujocoArm:
    """MuJoCo from the URDF, contacts off, no damping, armature or friction loss."""

    position_rtol = 0.0

    def __init__(self, urdf: str) -> None:
        mujoco = pytest.importorskip("mujoco", reason="mujoco is not installed (pip install "
                                     "mujoco)")
        self.mj = mujoco
        self.model = mujoco.MjModel.from_xml_string(urdf)
        self.model.opt.gravity[:] = (0.0, 0.0, -G)
        self.model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
        self.model.dof_damping[:] = 0.0
        self.model.dof_armature[:] = 0.0
        self.model.dof_frictionloss[:] = 0.0
        self.data = mujoco.MjData(self.model)
        joints = [self.model.joint(name) for name in JOINT_NAMES]
        self.qpos = [int(j.qposadr[0]) for j in joints]
        self.dof = [int(j.dofadr[0]) for j in joints]

    def body_names(self) -> list[str]:
        return [self.model.body(i).name for i in range(self.model.nbody)]

    def link_masses(self) -> dict[str, float]:
        return {name: float(self.model.body(name).mass[0]) for name in self.body_names()[1:]}

    def gravity(self, q: np.ndarray) -> np.ndarray:
        self.data.qpos[self.qpos] = q
        self.data.qvel[:] = 0.0
        self.data.qacc[:] = 0.0
        self.mj.mj_inverse(self.model, self.data)
        assert self.data.nefc == 0  # no joint limit or contact force in the efforts
        return self.data.qfrc_inverse[self.dof].copy()

    def tip_position(self, q: np.ndarray) -> np.ndarray:
        return self.link_position(q, TIP_FRAME)

    def link_position(self, q: np.ndarray, name: str) -> np.ndarray:
        self.data.qpos[self.qpos] = q
        self.mj.mj_kinematics(self.model, self.data)
        return self.data.body(name).xpos.copy()


class PybulletArm:
    """PyBullet in DIRECT mode, fixed base, inertias from the file; lists, never numpy."""

    #: getLinkState rounds the link frame to float32: half an ulp at 1 m is 6e-8 m
    position_rtol = float(np.finfo(np.float32).eps)

    def __init__(self, urdf: str, tmp_path: Path) -> None:
        pb = pytest.importorskip("pybullet", reason="pybullet is not installed (pip install "
                                 "pybullet)")
        self.pb = pb
        self.client = pb.connect(pb.DIRECT)
        path = tmp_path / "robot.urdf"
        path.write_text(urdf)
        pb.setGravity(0.0, 0.0, -G, physicsClientId=self.client)
        self.body = pb.loadURDF(str(path), useFixedBase=True, flags=pb.URDF_USE_INERTIA_FROM_FILE,
                                physicsClientId=self.client)
        infos = [pb.getJointInfo(self.body, i, physicsClientId=self.client)
                 for i in range(pb.getNumJoints(self.body, physicsClientId=self.client))]
        self.link_index = {info[12].decode(): info[0] for info in infos}
        movable = [info for info in infos if info[2] != pb.JOINT_FIXED]
        assert tuple(info[1].decode() for info in movable) == JOINT_NAMES
        self.movable = [info[0] for info in movable]

    def close(self) -> None:
        self.pb.disconnect(physicsClientId=self.client)

    def link_masses(self) -> dict[str, float]:
        return {name: self.pb.getDynamicsInfo(self.body, i, physicsClientId=self.client)[0]
                for name, i in self.link_index.items()}

    def gravity(self, q: np.ndarray) -> np.ndarray:
        zeros = [0.0] * 6
        tau = self.pb.calculateInverseDynamics(self.body, [float(x) for x in q], zeros, zeros,
                                               physicsClientId=self.client)
        return np.array(tau)

    def tip_position(self, q: np.ndarray) -> np.ndarray:
        return self.link_position(q, TIP_FRAME)

    def link_position(self, q: np.ndarray, name: str) -> np.ndarray:
        for i, value in zip(self.movable, q, strict=True):
            self.pb.resetJointState(self.body, i, float(value), physicsClientId=self.client)
        state = self.pb.getLinkState(self.body, self.link_index[name],
                                     computeForwardKinematics=True, physicsClientId=self.client)
        return np.array(state[4])  # the URDF link frame, not the COM frame


class YourdfpyArm:
    position_rtol = 0.0

    def __init__(self, urdf: str) -> None:
        self.urdf = yourdfpy.URDF.load(io.StringIO(urdf), load_meshes=False,
                                       build_collision_scene_graph=False,
                                       load_collision_meshes=False)

    def link_masses(self) -> dict[str, float]:
        return {name: link.inertial.mass for name, link in self.urdf.link_map.items()
                if name != "world"}

    def tip_position(self, q: np.ndarray) -> np.ndarray:
        return self.link_position(q, TIP_FRAME)

    def link_position(self, q: np.ndarray, name: str) -> np.ndarray:
        self.urdf.update_cfg(dict(zip(JOINT_NAMES, q, strict=True)))
        return self.urdf.get_transform(name, "world")[:3, 3].copy()


@pytest.fixture(scope="module", params=WHICH)
def which(request) -> str:
    return request.param


@pytest.fixture(scope="module")
def cfg(request, which) -> Config:
    """The paper's configuration, or conftest's other one (other lengths, 1.5 kg torch)."""
    return request.getfixturevalue("paper_cfg" if which == "paper" else "other_cfg")


@pytest.fixture(scope="module")
def urdf(cfg) -> str:
    return render_robot_urdf(cfg)


@pytest.fixture(scope="module")
def pinocchio_arm(urdf) -> PinocchioArm:
    return PinocchioArm(urdf)


def loaded(name: str, urdf: str, tmp_path_factory: pytest.TempPathFactory):
    """Yield the arm of engine ``name`` built from ``urdf``; PyBullet disconnects after."""
    if name == "pinocchio":
        yield PinocchioArm(urdf)
    elif name == "mujoco":
        yield MujocoArm(urdf)
    elif name == "pybullet":
        arm = PybulletArm(urdf, tmp_path_factory.mktemp("pybullet"))
        yield arm
        arm.close()
    else:
        yield YourdfpyArm(urdf)


@pytest.fixture(scope="module", params=["pinocchio", "mujoco", "pybullet", "yourdfpy"])
def arm(request, urdf, tmp_path_factory):
    """Every engine."""
    yield from loaded(request.param, urdf, tmp_path_factory)


@pytest.fixture(scope="module", params=["mujoco", "pybullet", "yourdfpy"])
def other_arm(request, urdf, tmp_path_factory):
    """Every engine but Pinocchio, the reference."""
    yield from loaded(request.param, urdf, tmp_path_factory)


@pytest.fixture(scope="module", params=["mujoco", "pybullet"])
def dynamic_arm(request, urdf, tmp_path_factory):
    """The engines with inverse dynamics, but Pinocchio."""
    yield from loaded(request.param, urdf, tmp_path_factory)


# ---------------------------------------------------------------- the checks


def test_every_link_mass_and_the_total_equal_the_hand_values(arm, cfg):
    expected = hand_link_masses(cfg)
    masses = arm.link_masses()
    assert set(masses) == set(URDF_LINKS)  # MuJoCo fused none away, PyBullet added none
    for name in URDF_LINKS:
        assert masses[name] == pytest.approx(expected[name], rel=RTOL, abs=0.0), name
    assert sum(masses.values()) == pytest.approx(sum(expected.values()), rel=RTOL)


def test_every_link_mass_equals_pinocchios(other_arm, pinocchio_arm):
    ref = pinocchio_arm.link_masses()
    masses = other_arm.link_masses()
    for name in URDF_LINKS:
        assert masses[name] == pytest.approx(ref[name], rel=RTOL, abs=0.0), name


def test_pinocchio_gravity_efforts_equal_the_hand_sum(pinocchio_arm, cfg, which):
    for q in seeded_poses(cfg, seed=11):
        expected, _ = hand_planar_arm(cfg, q)
        np.testing.assert_allclose(pinocchio_arm.gravity(q), expected, rtol=RTOL,
                                   atol=effort_atol(cfg), err_msg=f"{which} q = {q}")


def test_gravity_efforts_equal_pinocchios(dynamic_arm, pinocchio_arm, cfg, which):
    for q in seeded_poses(cfg, seed=12):
        np.testing.assert_allclose(dynamic_arm.gravity(q), pinocchio_arm.gravity(q), rtol=RTOL,
                                   atol=effort_atol(cfg), err_msg=f"{which} q = {q}")


def test_pinocchio_tip_frame_is_at_the_hand_position(pinocchio_arm, cfg, which):
    for q in seeded_poses(cfg, seed=13):
        _, by_hand = hand_planar_arm(cfg, q)
        np.testing.assert_allclose(pinocchio_arm.tip_position(q), by_hand, rtol=0.0,
                                   atol=POSITION_ATOL, err_msg=f"{which} q = {q}")


def test_tip_frame_is_at_pinocchios_position(other_arm, pinocchio_arm, cfg, which):
    for q in seeded_poses(cfg, seed=13):
        ref = pinocchio_arm.tip_position(q)
        atol = max(POSITION_ATOL, other_arm.position_rtol * reach(cfg))
        np.testing.assert_allclose(other_arm.tip_position(q), ref, rtol=0.0, atol=atol,
                                   err_msg=f"{which} q = {q}")


def test_every_link_frame_is_in_its_layer(arm, cfg, which):
    """Links 2..6 at their layer's y, the tip and torch at the seam's; link 1 on the axis."""
    layout = arm_layout(cfg)
    expected = {f"link{k}": layout.body(f"link{k}").y_centre for k in range(2, 7)}
    expected |= {"link1": 0.0, TIP_FRAME: layout.seam_y, TORCH_LINK: layout.seam_y}
    assert layout.seam_y != 0.0  # stacked: the test can fail
    atol = max(POSITION_ATOL, arm.position_rtol * reach(cfg))
    for q in seeded_poses(cfg, seed=14)[:3]:
        for name, y in expected.items():
            assert arm.link_position(q, name)[1] == pytest.approx(y, rel=0.0, abs=atol), (
                f"{which} {name} q = {q}")


@pytest.mark.parametrize("engine", ["pinocchio", "mujoco", "pybullet", "yourdfpy"])
def test_workcell_links_have_the_robots_masses_and_the_fixed_ones_none(engine, paper_cfg,
                                                                        tmp_path_factory):
    """The pipe, seam and floor weigh 0 kg everywhere (PyBullet would say 1, MuJoCo tonnes)."""
    arms = loaded(engine, render_workcell_urdf(paper_cfg), tmp_path_factory)
    masses = next(arms).link_masses()
    expected = {**hand_link_masses(paper_cfg), "pipe": 0.0, "seam": 0.0, "floor": 0.0}
    assert masses.keys() == expected.keys()
    for name, mass in expected.items():
        assert masses[name] == pytest.approx(mass, rel=RTOL, abs=0.0), name
    next(arms, None)  # PyBullet disconnects


def test_mujoco_keeps_every_urdf_link_as_a_body(urdf):
    """fusestatic="false" in the URDF: the fixed-joint links stay MuJoCo bodies."""
    arm = MujocoArm(urdf)
    assert arm.body_names() == ["world", *URDF_LINKS]
    assert arm.model.body(arm.model.body(TIP_FRAME).parentid[0]).name == "link6"
    # without the element MuJoCo fuses base_link and the tool frame into their parents
    fused = MujocoArm(urdf.replace('fusestatic="false"', 'fusestatic="true"'))
    assert "base_link" not in fused.body_names() and TIP_FRAME not in fused.body_names()


def test_pybullet_would_give_a_link_without_inertial_one_kilogram(urdf, tmp_path):
    """Why every link has an <inertial>: the check above can fail without them."""
    start = urdf.index(f'<link name="{TIP_FRAME}">')
    end = urdf.index("</link>", start) + len("</link>")
    bare = urdf[:start] + f'<link name="{TIP_FRAME}"/>' + urdf[end:]
    arm = PybulletArm(bare, tmp_path)
    try:
        assert arm.link_masses()[TIP_FRAME] == 1.0
        assert PinocchioArm(bare).link_masses()[TIP_FRAME] == 0.0
    finally:
        arm.close()
