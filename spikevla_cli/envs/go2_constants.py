"""Fixed facts about the Unitree Go2 model from mujoco_menagerie (``unitree_go2/go2.xml``).

Everything tunable lives in ``conf/env/*.yaml``; this module only holds names and the robot's own numbers.
Policy-side joint order is the menagerie *body* order (FL, FR, RL, RR; hip, thigh, calf each), which is also
the qpos/qvel order. The menagerie actuator order is different (FR, FL, RR, RL) and is mapped by name in
:mod:`spikevla_cli.envs.go2_base`, never by index.
"""

from __future__ import annotations

LEGS: tuple[str, ...] = ("FL", "FR", "RL", "RR")
PARTS: tuple[str, ...] = ("hip", "thigh", "calf")

#: Policy joint order (12,): FL_hip, FL_thigh, FL_calf, FR_hip, ... (menagerie body / qpos order).
JOINT_NAMES: tuple[str, ...] = tuple(f"{leg}_{part}_joint" for leg in LEGS for part in PARTS)
#: Actuator name for each policy joint (menagerie actuator names drop the ``_joint`` suffix).
ACTUATOR_NAMES: tuple[str, ...] = tuple(f"{leg}_{part}" for leg in LEGS for part in PARTS)
#: Foot collision geoms (spheres, radius 0.022) in go2.xml.
FOOT_GEOMS: tuple[str, ...] = LEGS
FOOT_RADIUS = 0.022  # go2.xml default class "foot": size 0.022

BASE_BODY = "base"
IMU_SITE = "imu"  # go2.xml: site imu at (-0.02557, 0, 0.04232) on the base
ROBOT_NAME = "unitree_go2"
SCENE_ENTRY = "scene"

#: go2.xml keyframe "home": base height 0.27 m, each leg (hip, thigh, calf) = (0, 0.9, -1.8) rad.
HOME_BASE_HEIGHT = 0.27
HOME_JOINTS: tuple[float, ...] = (0.0, 0.9, -1.8) * 4

NUM_JOINTS = 12
#: Actor observation layout (48,), as mujoco_playground Go1 joystick ``state``:
#: local linvel 3 | gyro 3 | gravity in base frame 3 | joint pos - home 12 | joint vel 12 | last action 12 | cmd 3
OBS_SLICES: dict[str, slice] = {
    "linvel": slice(0, 3),
    "gyro": slice(3, 6),
    "gravity": slice(6, 9),
    "joint_pos": slice(9, 21),
    "joint_vel": slice(21, 33),
    "last_action": slice(33, 45),
    "command": slice(45, 48),
}
ACTOR_OBS_DIM = 48
#: Critic observation (privileged, noise-free): actor obs 48 | foot contact 4 | base height 1 | foot heights 4.
CRITIC_OBS_DIM = ACTOR_OBS_DIM + 4 + 1 + 4
