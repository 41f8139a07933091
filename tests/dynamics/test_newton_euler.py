"""The hand-coded Newton-Euler recursion against Pinocchio's rnea and data.f."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from pipeweld.dynamics.chain import chain_from_model
from pipeweld.dynamics.newton_euler import newton_euler, newton_euler_from_model
from pipeweld.exceptions import ModelError
from pipeweld.robot.model import load_model
from pipeweld.robot.reference_arms import load_robot_model

N_SAMPLES = 40
REL_TOL = 1e-10  # relative to the largest |value| over the samples


def random_states(model, seed: int, n: int = N_SAMPLES):
    """Seeded (q, dq, ddq) of shape (n, nv): angles in [-pi, pi], rates O(1-5)."""
    rng = np.random.default_rng(seed)
    q = rng.uniform(-np.pi, np.pi, size=(n, model.nv))
    dq = rng.uniform(-2.0, 2.0, size=(n, model.nv))
    ddq = rng.uniform(-5.0, 5.0, size=(n, model.nv))
    return q, dq, ddq


def pinocchio_reference(model, q, dq, ddq):
    """Per-sample rnea efforts, data.f[1:] and the world-axes force/moment via oMi."""
    data = model.createData()
    n, nj = q.shape[0], model.njoints - 1
    tau = np.empty((n, model.nv))
    local = np.empty((n, nj, 6))
    fw = np.empty((n, nj, 3))
    mw = np.empty((n, nj, 3))
    for k in range(n):
        tau[k] = pin.rnea(model, data, q[k], dq[k], ddq[k])
        pin.forwardKinematics(model, data, q[k])
        for j in range(1, nj + 1):
            local[k, j - 1] = data.f[j].vector
            rot = data.oMi[j].rotation
            fw[k, j - 1] = rot @ data.f[j].linear
            mw[k, j - 1] = rot @ data.f[j].angular
    return tau, local, fw, mw


def assert_rel(actual, desired, rel=REL_TOL):
    scale = max(1.0, float(np.max(np.abs(desired))))
    np.testing.assert_allclose(actual, desired, rtol=0.0, atol=rel * scale)


def random_chain_model(seed: int, armature: bool = False):
    """A serial chain of every supported joint type, random placements and inertias."""
    rng = np.random.default_rng(seed)
    model = pin.Model()
    makers = [
        pin.JointModelRX,
        pin.JointModelRY,
        pin.JointModelRZ,
        lambda: pin.JointModelRevoluteUnaligned(*(rng.normal(size=3))),
        pin.JointModelPX,
        pin.JointModelPY,
        pin.JointModelPZ,
        lambda: pin.JointModelPrismaticUnaligned(*(rng.normal(size=3))),
    ]
    parent = 0
    for k, make in enumerate(makers):
        placement = pin.SE3(pin.exp3(rng.normal(size=3)), rng.normal(size=3))
        parent = model.addJoint(parent, make(), placement, f"j{k}")
        a = rng.normal(size=(3, 3))
        inertia = pin.Inertia(rng.uniform(0.5, 3.0), rng.normal(size=3), a @ a.T + np.eye(3) * 0.1)
        model.appendBodyToJoint(parent, inertia, pin.SE3.Identity())
    if armature:
        model.armature = rng.uniform(0.0, 0.5, size=model.nv)
    return model


@pytest.fixture(scope="module")
def models(paper_robot, other_cfg):
    return {
        "paper": paper_robot.model,
        "other": load_model(other_cfg).model,
        "ur5": load_robot_model("ur5"),
        "panda": load_robot_model("panda"),  # 7R arm plus a prismatic finger pair: a tree
        "random_chain": random_chain_model(3),
    }


@pytest.mark.parametrize("name", ["paper", "other", "ur5", "panda", "random_chain"])
def test_efforts_and_joint_wrenches_match_pinocchio(models, name):
    model = models[name]
    q, dq, ddq = random_states(model, seed=sum(map(ord, name)))  # deterministic, unlike hash()
    tau, local, fw, mw = pinocchio_reference(model, q, dq, ddq)
    res = newton_euler(chain_from_model(model), q, dq, ddq)
    assert np.max(np.abs(tau)) > 1.0  # the comparison is not of zeros
    assert_rel(res.effort, tau)
    assert_rel(res.spatial_force_local, local)
    assert_rel(res.force_in_world, fw)
    assert_rel(res.moment_in_world, mw)


def test_world_false_gives_the_same_efforts_without_world_axes(models):
    model = models["ur5"]
    q, dq, ddq = random_states(model, seed=5)
    full = newton_euler_from_model(model, q, dq, ddq)
    bare = newton_euler_from_model(model, q, dq, ddq, world=False)
    assert bare.force_in_world is None and bare.moment_in_world is None
    np.testing.assert_array_equal(bare.effort, full.effort)
    np.testing.assert_array_equal(bare.spatial_force_local, full.spatial_force_local)


def test_armature_is_added_as_pinocchio_does():
    model = random_chain_model(7, armature=True)
    q, dq, ddq = random_states(model, seed=8)
    tau, *_ = pinocchio_reference(model, q, dq, ddq)
    res = newton_euler_from_model(model, q, dq, ddq)
    without = random_chain_model(7, armature=False)
    tau0, *_ = pinocchio_reference(without, q, dq, ddq)
    assert np.max(np.abs(tau - tau0)) > 1e-3  # armature changes the efforts
    assert_rel(res.effort, tau)


def test_single_sample_is_one_row(models):
    model = models["paper"]
    q, dq, ddq = random_states(model, seed=9, n=1)
    res = newton_euler_from_model(model, q[0], dq[0], ddq[0])
    tau, *_ = pinocchio_reference(model, q, dq, ddq)
    assert res.effort.shape == (1, 6)
    assert_rel(res.effort, tau)


@pytest.mark.parametrize("name", ["paper", "ur5", "random_chain"])
def test_zero_gravity_velocity_acceleration_give_zero(models, name):
    model = pin.Model(models[name])
    model.gravity = pin.Motion.Zero()
    q, _, _ = random_states(model, seed=11)
    zero = np.zeros_like(q)
    res = newton_euler_from_model(model, q, zero, zero)
    np.testing.assert_array_equal(res.effort, 0.0)
    np.testing.assert_array_equal(res.spatial_force_local, 0.0)
    np.testing.assert_array_equal(res.force_in_world, 0.0)


def test_gravity_only_is_pinocchio_generalized_gravity(models):
    model = models["other"]
    q, _, _ = random_states(model, seed=12)
    zero = np.zeros_like(q)
    data = model.createData()
    g = np.array([pin.computeGeneralizedGravity(model, data, qk) for qk in q])
    assert_rel(newton_euler_from_model(model, q, zero, zero).effort, g)


def test_unsupported_joints_raise_model_error():
    model = pin.Model()
    j = model.addJoint(0, pin.JointModelRZ(), pin.SE3.Identity(), "hinge")
    model.addJoint(j, pin.JointModelSpherical(), pin.SE3.Identity(), "ball")
    with pytest.raises(ModelError, match="ball.*Spherical"):
        chain_from_model(model)
    translation = pin.Model()
    translation.addJoint(0, pin.JointModelTranslation(), pin.SE3.Identity(), "slider3")
    with pytest.raises(ModelError, match="slider3.*Translation"):
        chain_from_model(translation)
    continuous = pin.Model()
    continuous.addJoint(0, pin.JointModelRUBZ(), pin.SE3.Identity(), "wheel")
    with pytest.raises(ModelError, match="wheel.*RUBZ"):
        chain_from_model(continuous)


def test_bad_arrays_raise_model_error(models):
    chain = chain_from_model(models["paper"])
    q, dq, ddq = random_states(models["paper"], seed=13, n=4)
    with pytest.raises(ModelError, match=r"q has shape \(4, 5\)"):
        newton_euler(chain, q[:, :5], dq, ddq)
    with pytest.raises(ModelError, match="samples"):
        newton_euler(chain, q, dq[:3], ddq)
    ddq[2, 3] = np.nan
    with pytest.raises(ModelError, match="ddq has non-finite"):
        newton_euler(chain, q, dq, ddq)


def test_chain_constants_of_the_paper_arm(models, paper_cfg):
    chain = chain_from_model(models["paper"])
    assert [jt.revolute for jt in chain.joints] == [False] + [True] * 5
    from pipeweld.geometry.construction import arm_layout

    lengths = [0.0, 0.0, *paper_cfg.robot.lengths[:4]]
    layout = arm_layout(paper_cfg)  # joints 3..6 carry the layer offset: local z = world -y
    axial = [0.0, 0.0, *(-layout.joint_axial_offset(k) for k in range(3, 7))]
    for jt, length, z in zip(chain.joints, lengths, axial, strict=True):
        np.testing.assert_allclose(jt.origin_in_parent, [length, 0.0, z], atol=1e-15)
    for jt, length in zip(chain.joints[1:], paper_cfg.robot.lengths, strict=True):
        assert jt.mass == pytest.approx(paper_cfg.robot.link_mass(length), rel=1e-12)
        np.testing.assert_allclose(jt.com, [length / 2.0, 0.0, 0.0], atol=1e-15)
    np.testing.assert_array_equal(chain.gravity_in_world, [0.0, 0.0, -9.81])


def test_robot_locator_finds_the_arms_and_names_what_exists():
    from pipeweld.robot.reference_arms import available_robots, robot_urdf_path, robots_dir

    assert robots_dir().name == "robots" and robots_dir().parent.name == "example-robot-data"
    assert robot_urdf_path("ur5").name == "ur5_robot.urdf"
    assert {"ur_description", "panda_description"} <= set(available_robots())
    with pytest.raises(ModelError, match="no_such_arm.*known names: ur3.*ur_description"):
        robot_urdf_path("no_such_arm")
    assert load_robot_model("ur5").nv == 6


def test_a_robot_model_gives_the_numbers_of_its_pin_model(paper_robot):
    rng = np.random.default_rng(5)
    q, dq, ddq = (rng.uniform(-1.0, 1.0, (9, 6)) for _ in range(3))
    a, b = chain_from_model(paper_robot), chain_from_model(paper_robot.model)
    assert a.nv == b.nv and len(a.joints) == len(b.joints) == 6
    np.testing.assert_array_equal(a.gravity_in_world, b.gravity_in_world)
    for ja, jb in zip(a.joints, b.joints, strict=True):
        np.testing.assert_array_equal(ja.inertia, jb.inertia)
        np.testing.assert_array_equal(ja.origin_in_parent, jb.origin_in_parent)
    by_robot = newton_euler_from_model(paper_robot, q, dq, ddq)
    by_model = newton_euler_from_model(paper_robot.model, q, dq, ddq)
    np.testing.assert_array_equal(by_robot.effort, by_model.effort)
    np.testing.assert_array_equal(by_robot.force_in_world, by_model.force_in_world)
    # ... and those are pin.rnea's efforts (an independent engine).
    data = paper_robot.model.createData()
    rnea = [pin.rnea(paper_robot.model, data, *x) for x in zip(q, dq, ddq, strict=True)]
    np.testing.assert_allclose(by_robot.effort, rnea, atol=1e-9)
