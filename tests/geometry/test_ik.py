import numpy as np
import pytest

from pipeweld.geometry.ik import (
    ELBOW_SIGN,
    arm_ik,
    relative_from_absolute,
    solve_two_link,
    unit,
    wrist_derivatives,
)
from pipeweld.geometry.kinematics import forward_kinematics, wrap_angle

L = (3.22, 2.99, 2.76, 2.53, 2.30)
J2 = np.array([0.0, 3.45])


def random_q(rng, n):
    q = np.zeros((n, 6))
    q[:, 0] = 3.45
    q[:, 1:] = rng.uniform(-np.pi, np.pi, (n, 5))
    q[:, 4] = rng.uniform(0.2, np.pi - 0.2, n) * rng.choice([-1, 1], n)  # away from singular
    return q


def test_two_link_corrected_K():
    rng = np.random.default_rng(2)
    th4 = rng.uniform(-np.pi, np.pi, 300)
    th5 = rng.uniform(-3.0, 3.0, 300)
    b = 2.76 * unit(th4) + 2.53 * unit(th4 + th5)
    # Corrected Eq. (9): K = |B|^2 = L4^2 + L5^2 + 2 L4 L5 cos(theta5) (paper: 2 L2 L5 C5).
    np.testing.assert_allclose(
        (b**2).sum(1), 2.76**2 + 2.53**2 + 2 * 2.76 * 2.53 * np.cos(th5), rtol=1e-12
    )
    sol = solve_two_link(b, 2.76, 2.53, 1.0)
    sol_m = solve_two_link(b, 2.76, 2.53, -1.0)
    truth = np.where(th5 > 0, 1, -1)
    t4 = np.where(truth > 0, sol.theta4_abs, sol_m.theta4_abs)
    t5 = np.where(truth > 0, sol.theta5_rel, sol_m.theta5_rel)
    np.testing.assert_allclose(wrap_angle(t4 - th4), 0.0, atol=1e-9)
    np.testing.assert_allclose(t5, th5, atol=1e-9)
    assert sol.valid.all() and sol_m.valid.all()
    # Both branches reach the same point.
    for s in (sol, sol_m):
        again = 2.76 * unit(s.theta4_abs) + 2.53 * unit(s.theta4_abs + s.theta5_rel)
        np.testing.assert_allclose(again, b, atol=1e-12)
    far = solve_two_link(np.array([[6.0, 0.0]]), 2.76, 2.53, 1.0)
    assert not far.valid[0]


@pytest.mark.parametrize("branch", ["up", "down"])
def test_arm_ik_recovers_random_configurations(branch):
    rng = np.random.default_rng(3)
    q = random_q(rng, 500)
    sigma = ELBOW_SIGN[branch]
    q[:, 4] = np.abs(q[:, 4]) * sigma
    pose = forward_kinematics(q, L)
    theta = pose.link_angles
    p6 = pose.joint_positions_in_world[:, 4]
    ik = arm_ik(theta[:, 0], theta[:, 1], p6, theta[:, 4], L, J2, sigma)
    assert ik.valid.all()
    np.testing.assert_allclose(wrap_angle(ik.link_angles - theta), 0.0, atol=1e-9)
    q_ik = np.column_stack([q[:, 0], relative_from_absolute(ik.link_angles)])
    back = forward_kinematics(q_ik, L)
    np.testing.assert_allclose(back.tip_position_in_world, pose.tip_position_in_world, atol=1e-10)
    np.testing.assert_allclose(back.tool_angle, theta[:, 4], atol=1e-12)
    assert np.all(np.sign(ik.elbow_sine) == sigma)


def test_wrist_derivatives_against_finite_differences():
    rng = np.random.default_rng(4)
    a = rng.normal(size=(2, 4))  # Theta2(s), Theta3(s) cubic polynomials
    centre, rho = np.array([3.0, 3.45]), 2.805

    def path(s):
        t23 = np.column_stack([np.polyval(a[0], s) * 0.3 + 0.4, np.polyval(a[1], s) * 0.3 - 0.9])
        d23 = np.column_stack(
            [np.polyval(np.polyder(a[0]), s) * 0.3, np.polyval(np.polyder(a[1]), s) * 0.3]
        )
        dd23 = np.column_stack(
            [np.polyval(np.polyder(a[0], 2), s) * 0.3, np.polyval(np.polyder(a[1], 2), s) * 0.3]
        )
        p6 = centre + rho * unit(s)
        ik = arm_ik(t23[:, 0], t23[:, 1], p6, s + np.pi, L, J2, 1.0)
        return ik, t23, d23, dd23

    s = np.linspace(-0.3, 0.3, 41)
    ik, t23, d23, dd23 = path(s)
    assert ik.valid.all() and np.abs(ik.elbow_sine).min() > 0.1
    der = wrist_derivatives(
        ik.link_angles,
        d23,
        dd23,
        rho * np.column_stack([-np.sin(s), np.cos(s)]),
        -rho * unit(s),
        1.0,
        0.0,
        L,
    )
    h = 1e-5
    plus, minus = path(s + h)[0].link_angles, path(s - h)[0].link_angles
    fd1 = wrap_angle(plus - minus) / (2 * h)
    h2 = 1e-4
    plus, minus = path(s + h2)[0].link_angles, path(s - h2)[0].link_angles
    fd2 = (wrap_angle(plus - ik.link_angles) + wrap_angle(minus - ik.link_angles)) / h2**2
    np.testing.assert_allclose(der.d1, fd1, atol=1e-6)
    np.testing.assert_allclose(der.d2, fd2, atol=1e-4)
    np.testing.assert_allclose(der.d1[:, 4], 1.0)


L4, L5 = 2.76, 2.53


def _two_link_point(sol, l4=L4, l5=L5):
    return l4 * unit(sol.theta4_abs) + l5 * unit(sol.theta4_abs + sol.theta5_rel)


@pytest.mark.parametrize("sigma", [1.0, -1.0])
@pytest.mark.parametrize(("l4", "l5"), [(L4, L5), (L5, L4)])
def test_two_link_out_of_reach_is_clamped_to_the_nearest_reachable_point(sigma, l4, l5):
    # Beyond L4 + L5 the chain is stretched along b; inside |L4 - L5| it is folded
    # (theta5 = +-pi) with its end on b's ray at |L4 - L5|: finite angles, flagged invalid.
    rng = np.random.default_rng(21)
    direction = rng.uniform(-np.pi, np.pi, 40)
    far = (l4 + l5) * rng.uniform(1.001, 50.0, 40)
    near = abs(l4 - l5) * rng.uniform(0.0, 0.999, 40)
    for radius, reach, theta5 in ((far, l4 + l5, 0.0), (near, abs(l4 - l5), np.pi)):
        b = radius[:, None] * unit(direction)
        sol = solve_two_link(b, l4, l5, sigma)
        assert not sol.valid.any()
        assert np.isfinite(sol.theta4_abs).all() and np.isfinite(sol.theta5_rel).all()
        np.testing.assert_allclose(np.abs(sol.theta5_rel), theta5, atol=1e-12)
        np.testing.assert_allclose(sol.elbow_sine, 0.0, atol=1e-12)
        np.testing.assert_allclose(_two_link_point(sol, l4, l5), reach * unit(direction),
                                   atol=1e-9)


def test_two_link_boundary_is_valid_and_non_finite_input_is_invalid_but_finite():
    # Exactly at full stretch the point is reachable (valid) and the elbow straight.
    sol = solve_two_link(np.array([[L4 + L5, 0.0]]), L4, L5, 1.0)
    assert sol.valid[0]
    np.testing.assert_allclose([sol.theta4_abs[0], sol.theta5_rel[0]], 0.0, atol=1e-7)
    bad = np.array([[np.nan, 1.0], [np.inf, 0.0], [-np.inf, np.inf], [1e200, -1e200]])
    sol = solve_two_link(bad, L4, L5, -1.0)
    assert not sol.valid.any()
    assert np.isfinite(sol.theta4_abs).all() and np.isfinite(sol.theta5_rel).all()
    # A huge finite b is clamped stretched along b (direction -45 deg).
    np.testing.assert_allclose(sol.theta4_abs[3], -np.pi / 4, atol=1e-12)
    np.testing.assert_allclose(sol.theta5_rel[3], 0.0, atol=1e-12)
    with pytest.raises(ValueError, match="L4, L5"):
        solve_two_link(np.array([[1.0, 0.0]]), 0.0, L5, 1.0)


def test_elbow_up_is_sigma_minus_one_joint5_left_of_the_line_joint4_to_joint6():
    # The convention the planner and the configuration's planner.elbow rely on.
    assert ELBOW_SIGN == {"up": -1.0, "down": 1.0}
    rng = np.random.default_rng(22)
    direction = rng.uniform(-np.pi, np.pi, 100)
    b = rng.uniform(0.5, 5.0, 100)[:, None] * unit(direction)
    for branch, side in (("up", 1.0), ("down", -1.0)):
        sol = solve_two_link(b, L4, L5, ELBOW_SIGN[branch])
        assert sol.valid.all()
        joint5 = L4 * unit(sol.theta4_abs)  # relative to joint 4
        left = b[:, 0] * joint5[:, 1] - b[:, 1] * joint5[:, 0]  # cross(b, joint5) > 0: left
        assert np.all(np.sign(left) == side)
        assert np.all(np.sign(sol.theta5_rel) == -side)  # 'up': theta5 in (-pi, 0)
    # Along +x, 'up' puts joint 5 above the line by the triangle's height.
    sol = solve_two_link(np.array([[4.0, 0.0]]), 3.0, 3.0, ELBOW_SIGN["up"])
    np.testing.assert_allclose(3.0 * unit(sol.theta4_abs)[0], [2.0, np.sqrt(5.0)],
                               atol=1e-12)
