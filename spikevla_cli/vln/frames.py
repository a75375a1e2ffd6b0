"""Habitat frame <-> plan frame, and yaw quaternions in Habitat's ``[x, y, z, w]`` coefficient order.

Habitat (and every R2R-CE / RxR-CE file): y up, floor at y = 0, an agent with identity rotation looks along -Z,
TURN_LEFT is a positive yaw about +Y. Plan / MuJoCo frame: z up, ``u = x_h``, ``v = -z_h``. A Habitat yaw
``theta`` is the plan heading ``phi = theta + pi/2`` (the agent's forward vector is ``(cos phi, sin phi)``).
"""

from __future__ import annotations

import math

import numpy as np


def to_plan(p: np.ndarray | list[float]) -> np.ndarray:
    """Habitat position(s) ``(..., 3)`` -> plan ``(..., 2)`` = ``(x, -z)``."""
    p = np.asarray(p, dtype=np.float64)
    return np.stack([p[..., 0], -p[..., 2]], axis=-1)


def to_habitat(uv: np.ndarray | list[float], y: float = 0.0) -> np.ndarray:
    """Plan position(s) ``(..., 2)`` -> Habitat ``(..., 3)`` = ``(u, y, -v)``."""
    uv = np.asarray(uv, dtype=np.float64)
    return np.stack([uv[..., 0], np.full(uv.shape[:-1], y), -uv[..., 1]], axis=-1)


def yaw_to_quat(theta: float) -> list[float]:
    """Rotation by ``theta`` (rad) about +Y as ``[x, y, z, w]``."""
    return [0.0, math.sin(theta / 2), 0.0, math.cos(theta / 2)]


def quat_to_yaw(q: list[float] | np.ndarray) -> float:
    """Yaw about +Y of a ``[x, y, z, w]`` quaternion (the tilt part, absent in VLN-CE data, is ignored)."""
    x, y, z, w = (float(c) for c in q)
    # forward vector R @ (0, 0, -1); yaw = atan2(-f_x, -f_z)
    fx = -(2 * (x * z + w * y))
    fz = -(1 - 2 * (x * x + y * y))
    return math.atan2(-fx, -fz)


def heading_of_yaw(theta: float) -> float:
    """Plan heading phi (rad) of a Habitat yaw theta."""
    return theta + math.pi / 2


def yaw_of_heading(phi: float) -> float:
    return wrap(phi - math.pi / 2)


def wrap(a: float) -> float:
    """Angle wrapped to [-pi, pi)."""
    return (a + math.pi) % (2 * math.pi) - math.pi
