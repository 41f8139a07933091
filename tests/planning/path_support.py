"""A hand-made smooth joint path on the small arm, for the smoothing and path-check tests."""

import numpy as np

from pipeweld.geometry.ik import arm_ik
from pipeweld.geometry.seam import seam_from_config, seam_points
from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.planning.smoothing import JointPath, fit_free_angles
from tests.planning.requirements.small_arm import small_cfg

#: Link 2 leaning back, link 3 a little down, elbow up: joint 4 within reach of the arc,
#: links 4 and 5 clear of the pipe (0.47 m), |sin theta5| >= 0.33, |dq/dphi| <= 2.0.
THETA2, THETA3, WOBBLE = 1.8, -0.6, 0.05


def free_angles(phi):
    """(N, 2) the hand-made Theta2, Theta3 [rad] at seam angles ``phi``."""
    return np.column_stack([THETA2 + WOBBLE * np.sin(phi), THETA3 + WOBBLE * np.cos(2 * phi)])


#: The seam arc of the path [rad]: over the top of the pipe, where the arm stays clear of it.
ARC = (0.6, 2.4)


def small_path(cfg=None, sigma: float = -1.0) -> JointPath:
    """A C2 joint path of the small arm over :data:`ARC` from :func:`free_angles`."""
    cfg = small_cfg() if cfg is None else cfg
    seam = seam_from_config(cfg)
    phi = np.linspace(*ARC, 361)
    spline = fit_free_angles(phi, free_angles(phi), np.radians(6.0))
    pts = seam_points(seam, phi)
    t23 = spline(phi)
    ik = arm_ik(t23[:, 0], t23[:, 1], pts.joint6_position_in_world, pts.tool_angle,
                cfg.robot.lengths, seam.joint2_in_world, sigma)
    assert ik.valid.all()
    return JointPath(
        phi_start=ARC[0], phi_end=ARC[1], q1=cfg.pipe.centre_height, sigma=sigma,
        link_lengths=cfg.robot.lengths, seam=seam, free_angles=spline, reference_phi=phi,
        reference_theta45=np.unwrap(ik.link_angles[:, 2:4], axis=0),
        obstacles=requirement_set(cfg).obstacles,
    )
