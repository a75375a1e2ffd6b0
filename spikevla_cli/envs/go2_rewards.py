"""Named reward terms for Go2 velocity tracking (each a function of one batched step, shape (num_envs,)).

Terms and their functional forms follow mujoco_playground's Go1 joystick (``_src/locomotion/go1/joystick.py``)
and legged_gym / Isaac Lab (``velocity_env_cfg.py``); the scales live in ``conf/env/<env>.yaml`` under
``rewards.scales`` and every term with a non-zero scale is computed, multiplied by ``scale * dt`` and logged
under ``train/reward/<term>`` (episode sum divided by the episode duration, as legged_gym logs it).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

MOVING = 0.1  # |command| above which the robot should move (feet_air_time, stand_still, the gait schedule)


@dataclass
class StepContext:
    """Everything a reward term may read after one control step. All arrays have leading dim num_envs."""

    cmd: np.ndarray  # (N, 3) commanded vx, vy (m/s, base frame) and yaw rate (rad/s)
    lin_vel: np.ndarray  # (N, 3) base linear velocity in the base frame (m/s)
    ang_vel: np.ndarray  # (N, 3) base angular velocity in the base frame (rad/s)
    gravity: np.ndarray  # (N, 3) unit gravity direction in the base frame
    q: np.ndarray  # (N, 12) joint positions, policy order
    qd: np.ndarray  # (N, 12) joint velocities
    q_home: np.ndarray  # (12,) home pose
    q_lo: np.ndarray  # (12,) soft lower joint limits
    q_hi: np.ndarray  # (12,) soft upper joint limits
    torque: np.ndarray  # (N, 12) PD torque estimate after the step (N m)
    action: np.ndarray  # (N, 12) clipped action of this step
    last_action: np.ndarray  # (N, 12) clipped action of the previous step
    first_contact: np.ndarray  # (N, 4) bool, foot touched down this step
    air_time: np.ndarray  # (N, 4) seconds each foot had been airborne before touch-down
    terminated: np.ndarray  # (N,) bool, fell this step (not a time-out)
    sigma: float  # tracking kernel width (m^2/s^2), 0.25 in every anchor
    air_time_target: float  # seconds
    contact: np.ndarray | None = None  # (N, 4) bool, foot on the ground after the step
    foot_clearance: np.ndarray | None = None  # (N, 4) foot height above the ground (m)
    desired_contact: np.ndarray | None = None  # (N, 4) 0/1, the gait clock's schedule (envs/gait.py)
    swing_height: float | None = None  # target clearance of a swing foot (m), env.gait.swing_height


def tracking_lin_vel(c: StepContext) -> np.ndarray:
    """exp(-||cmd_xy - v_xy||^2 / sigma)."""
    return np.exp(-np.sum((c.cmd[:, :2] - c.lin_vel[:, :2]) ** 2, axis=1) / c.sigma)


def tracking_ang_vel(c: StepContext) -> np.ndarray:
    """exp(-(cmd_wz - w_z)^2 / sigma)."""
    return np.exp(-((c.cmd[:, 2] - c.ang_vel[:, 2]) ** 2) / c.sigma)


def lin_vel_z(c: StepContext) -> np.ndarray:
    """Vertical base velocity squared (penalised)."""
    return c.lin_vel[:, 2] ** 2


def ang_vel_xy(c: StepContext) -> np.ndarray:
    """Roll/pitch rates squared (penalised)."""
    return np.sum(c.ang_vel[:, :2] ** 2, axis=1)


def orientation(c: StepContext) -> np.ndarray:
    """Tilt: squared x/y components of gravity in the base frame (penalised)."""
    return np.sum(c.gravity[:, :2] ** 2, axis=1)


def torques(c: StepContext) -> np.ndarray:
    """Sum of squared joint torques (penalised; legged_gym form)."""
    return np.sum(c.torque**2, axis=1)


def action_rate(c: StepContext) -> np.ndarray:
    """Squared change of the action between control steps (penalised)."""
    return np.sum((c.action - c.last_action) ** 2, axis=1)


def pose(c: StepContext) -> np.ndarray:
    """exp(-sum w (q - q_home)^2), w = (1, 1, 0.1) per leg (hip, thigh, calf) as in mujoco_playground."""
    w = np.tile(np.array([1.0, 1.0, 0.1]), 4)
    return np.exp(-np.sum(w * (c.q - c.q_home) ** 2, axis=1))


def dof_pos_limits(c: StepContext) -> np.ndarray:
    """How far joints are outside the soft limits (penalised)."""
    return np.sum(np.clip(c.q_lo - c.q, 0, None) + np.clip(c.q - c.q_hi, 0, None), axis=1)


def feet_air_time(c: StepContext) -> np.ndarray:
    """Sum over touch-downs of (air_time - target), only while a non-zero command is given."""
    moving = np.linalg.norm(c.cmd, axis=1) > MOVING
    return np.sum((c.air_time - c.air_time_target) * c.first_contact, axis=1) * moving


def stand_still(c: StepContext) -> np.ndarray:
    """Joint deviation from home while the command is (near) zero (penalised)."""
    still = np.linalg.norm(c.cmd, axis=1) < MOVING
    return np.sum(np.abs(c.q - c.q_home), axis=1) * still


def gait_contact(c: StepContext) -> np.ndarray:
    """Share of the feet whose contact matches the gait clock's schedule (all feet down while standing)."""
    return np.mean(c.contact == (c.desired_contact > 0.5), axis=1)


def gait_clearance(c: StepContext) -> np.ndarray:
    """Squared miss of the swing height, summed over the feet the schedule has in swing (penalised)."""
    return np.sum((1.0 - c.desired_contact) * (c.foot_clearance - c.swing_height) ** 2, axis=1)


def termination(c: StepContext) -> np.ndarray:
    """1 on a fall (penalised)."""
    return c.terminated.astype(np.float64)


GAIT_TERMS = ("gait_contact", "gait_clearance")  # need the gait clock; dropped when env.gait.enabled is false
TERMS: dict[str, Callable[[StepContext], np.ndarray]] = {
    f.__name__: f
    for f in (
        tracking_lin_vel,
        tracking_ang_vel,
        lin_vel_z,
        ang_vel_xy,
        orientation,
        torques,
        action_rate,
        pose,
        dof_pos_limits,
        feet_air_time,
        stand_still,
        gait_contact,
        gait_clearance,
        termination,
    )
}
