"""Locomotion controllers for the legged backend: velocity command -> 12 joint position targets at 50 Hz.

The interface is deliberately small (:class:`Controller`): ``reset()``, ``__call__(state, cmd) -> targets`` and
the PD gains / timing the controller was designed or trained for, which the legged simulator applies to the Go2's
joint servos. Two implementations:

* :class:`SpikeAController`: a ``train-policy`` actor (Spike-A or ANN) built by the ``eval_vln`` stage from its
  checkpoint, fed the observation its env used (48-d, :mod:`spikevla_cli.envs.go2_constants`, plus the gait
  clock's phase when it was trained with one), noise-free.
* :class:`TrotController`: a scripted trot (open-loop foot trajectories + leg inverse kinematics), the fallback
  while no trained checkpoint is available. Yaw comes from rotating the stance feet about the body centre.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from spikevla_cli.envs.gait import GaitClock

if TYPE_CHECKING:
    from torch import nn

HOME = np.array([0.0, 0.9, -1.8] * 4)  # menagerie go2.xml keyframe "home", policy order FL, FR, RL, RR
HIPS = np.array(
    [[0.1934, 0.142], [0.1934, -0.142], [-0.1934, 0.142], [-0.1934, -0.142]]
)  # foot (x, y) at home
THIGH_OFFSET = 0.0955  # go2.xml thigh body y offset from the hip (m), +left for left legs
LINK = 0.213  # thigh and calf length (m), go2.xml


@dataclass
class RobotState:
    """Proprioception in the base frame. ``q``/``qd``: (12,) policy joint order."""

    lin_vel: np.ndarray  # (3,) m/s
    ang_vel: np.ndarray  # (3,) rad/s
    gravity: np.ndarray  # (3,) unit gravity direction
    q: np.ndarray
    qd: np.ndarray
    t: float  # s since reset


class Controller(Protocol):
    kp: float
    kd: float
    timestep: float  # physics step (s)
    substeps: int  # physics steps per control step
    physics: dict  # extra solver settings it was trained with (conf/env physics keys), may be empty

    def reset(self) -> None: ...

    def __call__(self, state: RobotState, cmd: np.ndarray) -> np.ndarray: ...


class SpikeAController:
    """A trained Go2 velocity policy; ``name`` is "spike_a" or "ann" from the checkpoint's metadata.

    The stage loads the checkpoint and builds the actor (``models.policy_io``); this class only feeds it the
    observation of its training env (48-d, + the gait phase) and applies its action scale, so ``vln/`` never
    imports a model.

    Args:
        actor: ``actor(TensorDict{"actor": (1, 48), "critic": (1, C)}) -> (1, 12)`` joint-offset actions.
        meta: the checkpoint's ``infos.spikevla`` dict (env physics, action scale/clip, policy name).
    """

    def __init__(self, actor: nn.Module, meta: dict):
        import torch
        from tensordict import TensorDict

        from spikevla_cli.envs import go2_constants as C

        env = meta["env"]
        phys = env["physics"]
        self.kp, self.kd = float(phys["kp"]), float(phys["kd"])
        self.timestep, self.substeps = float(phys["timestep"]), int(phys["substeps"])
        self.physics = dict(phys)  # same solver as in training: cone, iterations, foot condim, frictionloss
        self.scale, self.clip = float(env["action_scale"]), float(env["action_clip"])
        self.name = str(meta["policy"]["name"])
        self._td, self._torch, self.actor = TensorDict, torch, actor
        # a policy trained with the gait clock sees its phase too, starting at 0 with every reset
        self.gait = GaitClock(env.get("gait") or {}, 1, self.timestep * self.substeps)
        self._critic_pad = torch.zeros(1, C.CRITIC_OBS_DIM + self.gait.features().shape[1])
        self.reset()

    def reset(self) -> None:
        self.last = np.zeros(12)
        self.gait.reset(np.arange(1))

    def __call__(self, state: RobotState, cmd: np.ndarray) -> np.ndarray:
        obs = np.concatenate(
            [state.lin_vel, state.ang_vel, state.gravity, state.q - HOME, state.qd, self.last, cmd,
             self.gait.features()[0]]
        )  # fmt: skip
        td = self._td({"actor": self._torch.as_tensor(obs[None], dtype=self._torch.float32),
                       "critic": self._critic_pad}, batch_size=[1])  # fmt: skip
        with self._torch.no_grad():
            a = self.actor(td)[0].numpy().astype(np.float64)
        a = np.clip(np.nan_to_num(a), -self.clip, self.clip)
        self.last = a
        self.gait.advance()  # one call = one control step
        return HOME + self.scale * a


class TrotController:
    """Scripted trot: diagonal pairs (FL+RR, FR+RL) alternate at ``freq`` Hz with duty 0.5.

    Each stance foot moves opposite to the commanded body twist (``-(v + w x p)``), each swing foot returns
    along a raised arc, and a two-link IK turns foot positions into hip/thigh/calf targets.
    """

    name = "scripted_trot"

    # Defaults from a sweep in the open 12 x 12 m test house (kp 50..150, 2..3 Hz): kp 150 / kd 3 at 2 Hz, 8 cm lift,
    # 25 cm trunk height walked 1.53 m of a commanded 2 m and turned 80 of 90 deg without falling.
    def __init__(self, freq: float = 2.0, lift: float = 0.08, height: float = 0.25, kp: float = 150.0,
                 kd: float = 3.0, timestep: float = 0.005, substeps: int = 4):  # fmt: skip
        self.freq, self.lift, self.height = freq, lift, height
        self.kp, self.kd, self.timestep, self.substeps = kp, kd, timestep, substeps
        self.physics: dict = {}
        self.reset()

    def reset(self) -> None:
        self.t0 = None

    def _ik(self, x: float, y: float, z: float) -> tuple[float, float, float]:
        """Foot offset (x fwd, y left, z up) from the home foot point -> (hip, thigh, calf) targets in rad.

        Hip roll tilts the leg plane towards ``y``; in that plane the equal-length thigh/calf pair reaches
        distance d with knee angle ``-acos((d^2 - 2l^2) / 2l^2)`` and thigh ``atan2(-x, d_plane) - calf/2``
        (positive thigh swings the foot backwards; height 0.265 m at x = y = z = 0 gives home 0 / 0.9 / -1.8).
        """
        zz = z - self.height
        hip = math.atan2(y, -zz)
        d_plane = math.hypot(zz, y)
        d = min(math.hypot(x, d_plane), 2 * LINK * 0.999)
        calf = -math.acos(max(-1.0, min(1.0, (d * d - 2 * LINK * LINK) / (2 * LINK * LINK))))
        thigh = math.atan2(-x, d_plane) - calf / 2
        return hip, thigh, calf

    def __call__(self, state: RobotState, cmd: np.ndarray) -> np.ndarray:
        vx, vy, wz = (float(c) for c in cmd)
        if abs(vx) + abs(vy) + abs(wz) < 1e-6:
            self.t0 = None
            return HOME.copy()
        if self.t0 is None:
            self.t0 = state.t
        phase = 2 * math.pi * self.freq * (state.t - self.t0)
        half = 0.5 / self.freq  # stance duration (s)
        out = np.empty(12)
        for leg in range(4):
            p = phase + (0.0 if leg in (0, 3) else math.pi)
            s = math.sin(p)
            u = (math.cos(p) + 1) / 2  # 1 -> 0 over stance/swing halves
            px, py = HIPS[leg]
            # stride vector of this foot over one stance: body twist seen from the foot
            sx, sy = (vx - wz * py) * half, (vy + wz * px) * half
            # stance (s < 0): foot from +stride/2 to -stride/2 under the hip; swing: back to the front, raised
            k = 0.5 - u
            z = self.lift * s if s > 0 else 0.0
            out[3 * leg : 3 * leg + 3] = self._ik(k * sx, k * sy, z)
        return out
