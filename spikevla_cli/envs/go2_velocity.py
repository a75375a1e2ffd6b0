"""Go2 velocity-command tracking as an rsl-rl-lib 5.x ``VecEnv`` (50 Hz PD joint targets, MuJoCo physics).

Task as in mujoco_playground's Go1 joystick and legged_gym / Isaac Lab Go2: commands (vx, vy, wz) sampled
uniformly and resampled during 20 s episodes, named reward terms (:mod:`go2_rewards`), falls terminate,
uniform observation noise and light domain randomisation. All numbers come from ``conf/env/<name>.yaml``.
Finished envs are reset inside :meth:`step`; NaN/inf physics resets the env and is counted in ``nan_resets``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import torch
from rsl_rl.env import VecEnv
from tensordict import TensorDict

from spikevla_cli.envs import go2_constants as C
from spikevla_cli.envs import go2_rewards as R
from spikevla_cli.envs.gait import GaitClock
from spikevla_cli.envs.go2_base import (
    BatchedPhysics,
    actuator_index,
    build_go2_model,
    joint_qpos_qvel_index,
    randomized_models,
)
from spikevla_cli.errors import SpikevlaError


def quat_to_rot(q: np.ndarray) -> np.ndarray:
    """(N, 4) wxyz unit quaternions -> (N, 3, 3) rotation matrices (world_from_body)."""
    w, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    r = np.empty((q.shape[0], 3, 3))
    r[:, 0, 0] = 1 - 2 * (y * y + z * z)
    r[:, 0, 1] = 2 * (x * y - w * z)
    r[:, 0, 2] = 2 * (x * z + w * y)
    r[:, 1, 0] = 2 * (x * y + w * z)
    r[:, 1, 1] = 1 - 2 * (x * x + z * z)
    r[:, 1, 2] = 2 * (y * z - w * x)
    r[:, 2, 0] = 2 * (x * z - w * y)
    r[:, 2, 1] = 2 * (y * z + w * x)
    r[:, 2, 2] = 1 - 2 * (x * x + y * y)
    return r


class Go2VelocityEnv(VecEnv):
    """Batched Go2 joystick task. Observation groups: ``actor`` (N, 48) noisy, ``critic`` (N, 57) clean; with the
    gait clock (``env.gait.enabled``) both get the phase's (sin, cos) after the first 48: (N, 50) and (N, 59)."""

    def __init__(
        self, cfg: Mapping[str, Any], num_envs: int | None = None, seed: int = 0, device: str = "cpu"
    ):
        self.cfg = dict(cfg)  # rsl_rl's Logger reads env.cfg
        self.num_envs = int(num_envs if num_envs is not None else cfg["num_envs"])
        if self.num_envs < 1:
            raise SpikevlaError(f"env.num_envs={self.num_envs}: must be >= 1")
        self.device = torch.device(device)
        self.num_actions = C.NUM_JOINTS
        self.rng = np.random.default_rng(seed)
        phys = cfg["physics"]
        self.substeps = int(phys["substeps"])
        base = build_go2_model(phys, cfg.get("menagerie_root"))
        self.dt = base.opt.timestep * self.substeps  # control period (s), 0.02 = 50 Hz
        self.max_episode_length = int(round(float(cfg["episode_length_s"]) / self.dt))
        self.physics = BatchedPhysics(
            randomized_models(base, cfg["domain_rand"], self.rng),
            self.num_envs,
            int(cfg["nthread"]),
            cfg["stepping"],
        )
        self.model = base
        self.act_idx = actuator_index(base)
        self.qadr, self.vadr = joint_qpos_qvel_index(base)
        self.q_home = np.asarray(C.HOME_JOINTS)
        rng_lo, rng_hi = base.jnt_range[[self._jid(n) for n in C.JOINT_NAMES]].T
        mid, half = (rng_lo + rng_hi) / 2, (rng_hi - rng_lo) / 2
        soft = float(cfg["rewards"]["soft_joint_limit"])
        self.q_lo, self.q_hi = mid - soft * half, mid + soft * half
        self.tau_lim = base.actuator_forcerange[self.act_idx, 1]
        self.kp, self.kd = float(phys["kp"]), float(phys["kd"])
        self.scales = {k: float(v) for k, v in cfg["rewards"]["scales"].items() if float(v) != 0.0}
        unknown = set(self.scales) - set(R.TERMS)
        if unknown:
            raise SpikevlaError(
                f"env.rewards.scales: unknown terms {sorted(unknown)}; known {sorted(R.TERMS)}"
            )
        n = self.num_envs
        self.gait = GaitClock(cfg.get("gait") or {}, n, self.dt)
        if (
            not self.gait.enabled
        ):  # the schedule's terms need the clock: env.gait.enabled=false alone = the paper
            self.scales = {k: v for k, v in self.scales.items() if k not in R.GAIT_TERMS}
        self.episode_length_buf = torch.zeros(n, dtype=torch.long)
        self.cmd = np.zeros((n, 3))
        self.cmd_timer = np.zeros(n)
        self.action = np.zeros((n, 12))
        self.last_action = np.zeros((n, 12))
        self.air_time = np.zeros((n, 4))
        self.last_contact = np.zeros((n, 4), dtype=bool)
        self.ep_sums = {k: np.zeros(n) for k in self.scales}
        self.ep_lin_err = np.zeros(n)
        self.ep_ang_err = np.zeros(n)
        self.nan_resets = 0
        self.lin_vel_error = np.zeros(n)  # per-step tracking errors of the last step (eval reads them)
        self.ang_vel_error = np.zeros(n)
        self._reset_envs(np.arange(n))
        self._obs = self._compute_obs()

    def _jid(self, name: str) -> int:
        import mujoco

        return mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_JOINT, name)

    # ----------------------------------------------------------------------------------------- commands/reset
    def _sample_commands(self, ids: np.ndarray) -> None:
        c = self.cfg["commands"]
        k = len(ids)
        self.cmd[ids, 0] = self.rng.uniform(*c["lin_vel_x"], size=k)
        self.cmd[ids, 1] = self.rng.uniform(*c["lin_vel_y"], size=k)
        self.cmd[ids, 2] = self.rng.uniform(*c["ang_vel_z"], size=k)
        standing = self.rng.random(k) < float(c["standing_prob"])
        self.cmd[ids[standing]] = 0.0
        self.cmd_timer[ids] = self.rng.uniform(*c["resample_s"], size=k)

    def set_commands(self, cmd: np.ndarray, hold_s: float = 1e9) -> None:
        """Override every env's command (N, 3) and hold it for ``hold_s`` seconds (eval schedules)."""
        self.cmd[:] = cmd
        self.cmd_timer[:] = hold_s

    def _reset_envs(self, ids: np.ndarray) -> None:
        if len(ids) == 0:
            return
        r = self.cfg["reset"]
        k = len(ids)
        qpos = np.tile(self.model.qpos0, (k, 1))
        qpos[:, 2] = C.HOME_BASE_HEIGHT
        yaw = self.rng.uniform(-r["yaw"], r["yaw"], size=k)
        qpos[:, 3:7] = np.stack([np.cos(yaw / 2), 0 * yaw, 0 * yaw, np.sin(yaw / 2)], axis=1)
        qpos[:, self.qadr] = self.q_home + self.rng.uniform(-r["joint_pos"], r["joint_pos"], size=(k, 12))
        qvel = np.zeros((k, self.model.nv))
        qvel[:, :6] = self.rng.uniform(-r["base_vel"], r["base_vel"], size=(k, 6))
        self.physics.model_of_env[ids] = self.rng.integers(0, len(self.physics.models), size=k)
        self.physics.set_state(ids, qpos, qvel)
        self._sample_commands(ids)
        self.action[ids] = 0.0
        self.last_action[ids] = 0.0
        self.air_time[ids] = 0.0
        self.last_contact[ids] = False
        self.gait.reset(ids, self.rng)
        self.episode_length_buf[torch.as_tensor(ids)] = 0
        for v in self.ep_sums.values():
            v[ids] = 0.0
        self.ep_lin_err[ids] = 0.0
        self.ep_ang_err[ids] = 0.0

    # --------------------------------------------------------------------------------------------- kinematics
    def _kinematics(self) -> dict[str, np.ndarray]:
        qpos, qvel = self.physics.qpos, self.physics.qvel
        rot = quat_to_rot(qpos[:, 3:7])
        lin = np.einsum("nji,nj->ni", rot, qvel[:, 0:3])  # world -> base frame (free-joint linvel is world)
        grav = -rot[:, 2, :]  # R^T (0, 0, -1)
        foot_z = self.physics.sensordata.reshape(self.num_envs, 4, 3)[:, :, 2]
        return {
            "lin_vel": lin,
            "ang_vel": qvel[:, 3:6].copy(),  # free-joint angular velocity is already in the base frame
            "gravity": grav,
            "q": qpos[:, self.qadr].copy(),
            "qd": qvel[:, self.vadr].copy(),
            "height": qpos[:, 2].copy(),
            "foot_z": foot_z,
            "contact": foot_z < C.FOOT_RADIUS + float(self.cfg["contact_margin"]),
        }

    def _compute_obs(self) -> TensorDict:
        k = self._kinematics()
        clean = np.concatenate(
            [k["lin_vel"], k["ang_vel"], k["gravity"], k["q"] - self.q_home, k["qd"], self.action, self.cmd],
            axis=1,
        )
        noisy = clean.copy()
        nz = self.cfg["noise"]
        if bool(nz["enabled"]):
            for key in ("linvel", "gyro", "gravity", "joint_pos", "joint_vel"):
                sl = C.OBS_SLICES[key]
                noisy[:, sl] += self.rng.uniform(-1, 1, size=noisy[:, sl].shape) * float(nz[key])
        clock = self.gait.features()
        noisy = np.concatenate([noisy, clock], axis=1)
        critic = np.concatenate([clean, clock, k["contact"], k["height"][:, None], k["foot_z"]], axis=1)
        return TensorDict(
            {
                "actor": torch.as_tensor(noisy, dtype=torch.float32),
                "critic": torch.as_tensor(critic, dtype=torch.float32),
            },
            batch_size=[self.num_envs],
        )

    # ---------------------------------------------------------------------------------------------- VecEnv
    def get_observations(self) -> TensorDict:
        """Current observations (TensorDict with ``actor`` (N, 48) and ``critic`` (N, 57))."""
        return self._obs

    def step(self, actions: torch.Tensor) -> tuple[TensorDict, torch.Tensor, torch.Tensor, dict]:
        """Apply ``actions`` (N, 12) in [-clip, clip] as PD targets ``home + scale * a`` for one control step."""
        clip = float(self.cfg["action_clip"])
        a = np.clip(np.nan_to_num(actions.detach().cpu().numpy().astype(np.float64)), -clip, clip)
        self.last_action[:] = self.action
        self.action[:] = a
        target = self.q_home + float(self.cfg["action_scale"]) * a
        ctrl = np.empty((self.num_envs, self.model.nu))
        ctrl[:, self.act_idx] = target
        t_expected = self.physics.state[:, 0] + self.substeps * self.model.opt.timestep
        self.physics.step(ctrl, self.substeps)

        # MuJoCo itself resets a diverged mjData (qpos0, time 0) with a warning, so a clock that did not advance
        # by the substeps also marks a NaN/inf step, as do non-finite or exploding states.
        bad = ~np.isfinite(self.physics.state).all(axis=1) | (np.abs(self.physics.qvel) > 1e3).any(axis=1)
        bad |= np.abs(self.physics.state[:, 0] - t_expected) > 1e-6
        if bad.any():  # unstable physics: reset those envs, count, never crash the run
            self.nan_resets += int(bad.sum())
            self.physics.state[bad] = 0.0
            self._reset_envs(np.flatnonzero(bad))
        k = self._kinematics()
        self.gait.advance()  # the phase of the state just reached (rewards and the next observation)
        self.episode_length_buf += 1
        t = self.cfg["termination"]
        fell = (k["gravity"][:, 2] > -float(t["min_up_z"])) | (k["height"] < float(t["min_base_height"]))
        fell |= bad
        time_out = (self.episode_length_buf.numpy() >= self.max_episode_length) & ~fell

        contact = k["contact"]
        contact_filt = contact | self.last_contact
        first_contact = (self.air_time > 0) & contact_filt
        self.air_time += self.dt
        air_at_touch = self.air_time.copy()
        self.air_time *= ~contact_filt
        self.last_contact = contact
        torque = np.clip(
            self.kp * (target - k["q"]) - self.kd * k["qd"], -self.tau_lim, self.tau_lim
        )  # PD law of the servos, evaluated at the end of the step
        rc = self.cfg["rewards"]
        ctx = R.StepContext(
            cmd=self.cmd, lin_vel=k["lin_vel"], ang_vel=k["ang_vel"], gravity=k["gravity"], q=k["q"], qd=k["qd"],
            q_home=self.q_home, q_lo=self.q_lo, q_hi=self.q_hi, torque=torque, action=self.action,
            last_action=self.last_action, first_contact=first_contact, air_time=air_at_touch, terminated=fell,
            sigma=float(rc["tracking_sigma"]), air_time_target=float(rc["air_time_target"]),
        )  # fmt: skip
        if self.gait.enabled:  # the schedule's terms (dropped from self.scales without the clock)
            ctx.contact, ctx.foot_clearance = contact, k["foot_z"] - C.FOOT_RADIUS
            ctx.swing_height = self.gait.swing_height
            ctx.desired_contact = self.gait.desired_contact(np.linalg.norm(self.cmd, axis=1) > R.MOVING)
        reward = np.zeros(self.num_envs)
        for name, scale in self.scales.items():
            term = R.TERMS[name](ctx) * scale * self.dt
            self.ep_sums[name] += term
            reward += term
        if bool(rc["clip_negative"]):  # mujoco_playground / legged_gym only_positive_rewards
            reward = np.clip(reward, 0.0, None)
        reward[bad] = 0.0
        self.lin_vel_error = np.linalg.norm(self.cmd[:, :2] - k["lin_vel"][:, :2], axis=1)
        self.ang_vel_error = np.abs(self.cmd[:, 2] - k["ang_vel"][:, 2])
        self.ep_lin_err += self.lin_vel_error
        self.ep_ang_err += self.ang_vel_error

        done = fell | time_out
        extras: dict[str, Any] = {"time_outs": torch.as_tensor(time_out, dtype=torch.float32)}
        ids = np.flatnonzero(done)
        if len(ids):
            steps = np.maximum(self.episode_length_buf.numpy()[ids], 1)
            log = {
                f"reward/{n}": torch.as_tensor(v[ids] / (steps * self.dt)) for n, v in self.ep_sums.items()
            }
            log["metrics/lin_vel_error"] = torch.as_tensor(self.ep_lin_err[ids] / steps)
            log["metrics/ang_vel_error"] = torch.as_tensor(self.ep_ang_err[ids] / steps)
            log["metrics/fall_rate"] = torch.as_tensor(fell[ids].astype(np.float64))
            log["metrics/nan_resets"] = torch.tensor(float(self.nan_resets))
            extras["log"] = log
            extras["episode_steps"] = self.episode_length_buf.numpy()[ids].copy()
            extras["done_ids"] = ids
            extras["fell"] = fell[ids]
            self._reset_envs(ids)

        self.cmd_timer -= self.dt
        expired = np.flatnonzero(self.cmd_timer <= 0)
        if len(expired):
            self._sample_commands(expired)
        self._obs = self._compute_obs()
        rew = torch.as_tensor(reward, dtype=torch.float32)
        return self._obs, rew, torch.as_tensor(done, dtype=torch.long), extras

    def close(self) -> None:
        """Release the physics thread pool."""
        self.physics.close()
