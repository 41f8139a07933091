"""Is the electrode on the seam? The weld simulated through the forward dynamics.

:func:`verify_weld` runs :func:`pipeweld.simulation.simulator.simulate` over the whole
planned weld (the desired state is the planner's joint path at the seam angle
of the time law, with analytic rates:
:func:`pipeweld.simulation.desired_trajectory.desired_from_plan`)
and measures the simulated electrode against the seam circle
(:func:`pipeweld.simulation.seam_errors.seam_errors`: standoff, tool-angle and tracking errors).

:func:`run_verification` is the weld job's stage: the closed-loop run of the
``verify`` config section and, if asked, the open-loop run of the plan's
feed-forward torques (which drifts off: the arm is unstable under gravity).
Its outputs are in :mod:`pipeweld.reports.verification_report` (summary.json key,
report.md section, verification.csv) and :mod:`pipeweld.plots.verification_plot`
(plots/verification_xy.png).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from pipeweld.config.job_config import Config
from pipeweld.geometry.seam import Seam
from pipeweld.motion.time_law import SeamTimeLaw
from pipeweld.motion.trajectory import JointPathLike
from pipeweld.robot.model import RobotModel, load_model
from pipeweld.simulation.control import ControlGains
from pipeweld.simulation.desired_trajectory import desired_from_plan
from pipeweld.simulation.seam_errors import SeamCircle, SeamErrors, seam_errors
from pipeweld.simulation.simulator import simulate

if TYPE_CHECKING:
    import pinocchio as pin


def verify_weld(
    cfg: Config,
    model: pin.Model | RobotModel,
    joint_path: JointPathLike,
    time_law: SeamTimeLaw,
    *,
    law: str | None = None,
    dt: float | None = None,
    plant_model: pin.Model | RobotModel | None = None,
    engine: str = "compiled",
    seam: Seam | None = None,
) -> SeamErrors:
    """Simulate the whole planned weld through the forward dynamics and measure the seam.

    Settings come from ``cfg.verify`` (law, step, gains, saturation, noise, payload
    error); ``law`` and ``dt`` override them (e.g. ``law="open_loop"`` for the drift
    run, which stops when a joint error exceeds 1 rad/m).

    Args:
        cfg: the configuration (seam, link lengths, ``verify`` section).
        model: ``pin.Model`` of the robot (the controller's model), or its :class:`RobotModel`.
        joint_path: the planner's joint path ``q(phi)``.
        time_law: the seam time law; the run covers ``[0, time_law.duration]``.
        law: torque law override, one of :data:`pipeweld.simulation.simulator.LAWS`.
        dt: RK4 step override [s].
        plant_model: the simulated arm, if it differs from ``model`` (what-if); by
            default ``model``, or with ``verify.payload_error`` > 0 the arm of
            :func:`plant_model_of` (a payload the controller does not know).
        engine: the RK4 loop, one of :data:`pipeweld.simulation.simulator.ENGINES`.
        seam: the arc measured against (one pass of a procedure); ``None`` is the
            configured weld's seam.

    Returns:
        The simulated weld with its standoff and tool-angle errors.
    """
    v = cfg.verify
    if plant_model is None and v.payload_error > 0.0:
        plant_model = plant_model_of(cfg)
    sim = simulate(
        model,
        desired_from_plan(joint_path, time_law),
        0.0,
        float(time_law.duration),
        dt=v.dt if dt is None else dt,
        law=v.law if law is None else law,
        gains=ControlGains(v.natural_frequency, v.damping_ratio),
        torque_limit=v.torque_limit,
        force_limit=v.force_limit,
        noise_std=v.noise_std,
        noise_rate_std=v.noise_rate_std,
        seed=v.seed,
        plant_model=plant_model,
        engine=engine,
    )
    circle = (SeamCircle.from_config(cfg) if seam is None
              else SeamCircle(centre_in_world=seam.centre_in_world, radius=seam.radius))
    return seam_errors(sim, circle, cfg.robot.lengths)


def plant_model_of(cfg: Config) -> pin.Model:
    """The simulated arm of the what-if: ``robot.torch_mass + verify.payload_error`` at the tip.

    Returns:
        A ``pin.Model`` built from the configuration's URDF with the extra payload.
    """
    mass = cfg.robot.torch_mass + cfg.verify.payload_error
    return load_model(cfg.replace(**{"robot.torch_mass": mass})).model


@dataclass(frozen=True)
class VerificationRun:
    """The weld job's verification: the closed-loop run and, optionally, the open-loop one.

    Attributes:
        closed_loop: the run with the ``verify.law`` torque law.
        open_loop: the plan's feed-forward torques without feedback, or None.
    """

    closed_loop: SeamErrors
    open_loop: SeamErrors | None = None


def run_verification(
    cfg: Config, model: pin.Model | RobotModel, joint_path: JointPathLike,
    time_law: SeamTimeLaw, seam: Seam | None = None,
) -> VerificationRun:
    """Simulate the weld closed loop (``cfg.verify``) and, if ``verify.open_loop``, open loop.

    The closed loop runs compiled; the open-loop drift runs Pinocchio's loop, the
    reference: the drift grows from rounding like an unstable pendulum's (the compiled
    kernels' last-bit differences reach 1e-4 relative by its stop on the paper's weld),
    and its few steps (1376 there, 0.06 s) have nothing to gain.

    Args:
        cfg: the configuration.
        model: ``pin.Model`` of the robot, or its :class:`RobotModel`.
        joint_path: the planner's joint path.
        time_law: the seam time law.
        seam: the arc measured against; ``None`` is the configured weld's seam.
    """
    plant = plant_model_of(cfg) if cfg.verify.payload_error > 0.0 else None
    closed = verify_weld(cfg, model, joint_path, time_law, plant_model=plant, seam=seam)
    opened = None
    if cfg.verify.open_loop and cfg.verify.law != "open_loop":
        opened = verify_weld(
            cfg, model, joint_path, time_law, law="open_loop", plant_model=plant,
            engine="pinocchio", seam=seam,
        )
    return VerificationRun(closed_loop=closed, open_loop=opened)
