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
