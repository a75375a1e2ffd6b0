"""Legged backend (``backend.mode=legged``): the Go2 walks every VLN-CE action inside the embedded house.

The VLN-CE-Isaac analogue in MuJoCo. Discrete actions become velocity commands as NaVILA-Bench does
(FORWARD: vx = ``forward_speed`` for ``forward_step / forward_speed`` s; LEFT/RIGHT: wz = +-``turn_rate`` for
``turn_angle / turn_rate`` s; STOP: zero command, episode ends), executed at 50 Hz by a
:class:`~spikevla_cli.vln.embedded.locomotion.Controller` (built by the stage). Walls and furniture collide with the robot; a trunk below
``fall_height`` or tilted more than ``fall_tilt`` is a fall and ends the episode. The agent position used by
the metrics is the trunk's floor projection; the egocentric camera rides on the trunk.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from pathlib import Path

import mujoco
import numpy as np
from omegaconf import DictConfig

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.actions import FORWARD, LEFT, RIGHT, STOP
from spikevla_cli.vln.dataset import VLNEpisode
from spikevla_cli.vln.embedded.follower import ShortestPathFollower
from spikevla_cli.vln.embedded.geodesic import VisGraph
from spikevla_cli.vln.embedded.house import House
from spikevla_cli.vln.embedded.locomotion import HOME, Controller, RobotState
from spikevla_cli.vln.embedded.scene_xml import scene_geoms
from spikevla_cli.vln.embedded.sim import SimConfig, resolve_scene
from spikevla_cli.vln.frames import heading_of_yaw, quat_to_yaw, to_habitat, to_plan, wrap

JOINTS = [f"{leg}_{part}_joint" for leg in ("FL", "FR", "RL", "RR") for part in ("hip", "thigh", "calf")]


def build_legged_model(
    house: House, ctrl: Controller, cfg: SimConfig, cam_pos: Sequence[float]
) -> mujoco.MjModel:
    """Menagerie Go2 (PD servos with the controller's gains and solver settings) + the house + a trunk camera."""
    # the policy helper's public loader (offline menagerie via MENAGERIE_ROOT)
    from spikevla_cli.envs.go2_base import load_go2_spec

    spec = load_go2_spec()
    kp, kd, phys = float(ctrl.kp), float(ctrl.kd), dict(getattr(ctrl, "physics", {}) or {})
    spec.option.timestep = float(ctrl.timestep)
    cone = str(phys.get("cone", "pyramidal"))  # the policy env's default: 4x faster than elliptic here
    spec.option.cone = (
        mujoco.mjtCone.mjCONE_ELLIPTIC if cone == "elliptic" else mujoco.mjtCone.mjCONE_PYRAMIDAL
    )
    spec.option.impratio = float(phys.get("impratio", 1.0))
    if "iterations" in phys:
        spec.option.iterations, spec.option.ls_iterations = (
            int(phys["iterations"]),
            int(phys["ls_iterations"]),
        )
    spec.visual.quality.shadowsize = 0  # software rendering: see scene_xml.py
    spec.visual.quality.offsamples = 0
    spec.visual.quality.numquads, spec.visual.quality.numslices, spec.visual.quality.numstacks = (
        1,
        10,
        6,
    )  # sim.py
    for mat in spec.materials:  # the menagerie floor's reflectance is a second render pass (~2x per frame)
        mat.reflectance = 0.0
    for light in spec.lights:
        light.castshadow = False
    spec.visual.global_.offwidth, spec.visual.global_.offheight = max(cfg.width, 64), max(cfg.height, 64)
    for act in spec.actuators:  # torque motors -> joint PD servos, torque limits kept as force limits
        lo, hi = (float(x) for x in act.ctrlrange)
        act.gaintype, act.biastype = mujoco.mjtGain.mjGAIN_FIXED, mujoco.mjtBias.mjBIAS_AFFINE
        act.gainprm[0] = kp
        act.biasprm[0], act.biasprm[1], act.biasprm[2] = 0.0, -kp, -kd
        act.forcelimited, act.forcerange = mujoco.mjtLimited.mjLIMITED_TRUE, [lo, hi]
        act.ctrllimited, act.ctrlrange = mujoco.mjtLimited.mjLIMITED_TRUE, list(spec.joint(act.target).range)
    if not bool(phys.get("frictionloss", True)):
        for j in spec.joints:
            j.frictionloss = 0.0
    for g in spec.geoms:
        if g.name != "floor" and (g.contype or g.conaffinity):
            g.contype, g.conaffinity = 2, 1  # robot: hits the world (1), never itself
            if g.name in ("FL", "FR", "RL", "RR") and "foot_condim" in phys:
                g.condim = int(phys["foot_condim"])
    wb = spec.worldbody
    types = {"box": mujoco.mjtGeom.mjGEOM_BOX, "cylinder": mujoco.mjtGeom.mjGEOM_CYLINDER,
             "sphere": mujoco.mjtGeom.mjGEOM_SPHERE}  # fmt: skip
    # the same geoms as the discrete scene (scene_xml), plain colours: collision walls/furniture footprints
    # hit the robot (contype 1), visual parts do not; the ceiling is left out (a 0.4 m camera never sees it)
    for k, g in enumerate(scene_geoms(house)):
        if g.name == "ceiling":
            continue
        size = list(g.size) + [0.0] * (3 - len(g.size))
        wb.add_geom(name=f"house/{g.name or k}", type=types[g.type], size=size, pos=list(g.pos),
                    rgba=[*g.rgb, 0.0 if g.group == 3 else 1.0], group=g.group,
                    contype=int(g.collide), conaffinity=int(g.collide))  # fmt: skip
    fovy = 2 * math.degrees(math.atan(math.tan(math.radians(cfg.hfov) / 2) * cfg.height / cfg.width))
    spec.body("base").add_camera(name="ego", pos=list(cam_pos), xyaxes=[0, -1, 0, 0, 0, 1], fovy=fovy)
    return spec.compile()


class LeggedSim:
    """VLNEnv over the Go2 in MuJoCo. ``episode_over`` turns true on a fall."""

    def __init__(self, scenes_dir: str | Path, cfg: SimConfig, legged: DictConfig, controller: Controller):
        self.scenes_dir, self.cfg, self.lc = Path(scenes_dir), cfg, legged
        self.controller = controller  # built by the stage (a trained policy or the scripted trot)
        self.controller_name = getattr(self.controller, "name", type(self.controller).__name__)
        self._scene_id = None
        self.timers = {"render": 0.0, "sim": 0.0}
        self._renderer = None

    def _load(self, scene_id: str) -> None:
        if scene_id == self._scene_id:
            return
        xml, layout = resolve_scene(self.scenes_dir, scene_id)
        self.house = House.load(layout)
        c = self.controller
        self.model = build_legged_model(self.house, c, self.cfg, self.lc.camera_pos)
        self.data = mujoco.MjData(self.model)
        self.grid = VisGraph(self.house, self.cfg.radius)
        # the oracle plans for the robot's footprint (its feet sweep ~0.24 m from the trunk centre when turning),
        # the metrics keep the benchmark's agent radius
        plan = VisGraph(self.house, self.cfg.radius + float(self.lc.plan_margin))
        self.follower = ShortestPathFollower(self.grid, plan, self.cfg.turn_angle, float(self.lc.stop_radius))
        self.qadr = np.array([self.model.jnt_qposadr[self.model.joint(j).id] for j in JOINTS])
        self.vadr = np.array([self.model.jnt_dofadr[self.model.joint(j).id] for j in JOINTS])
        self.act = np.array([self.model.actuator(j.removesuffix("_joint")).id for j in JOINTS])
        self.robot_geoms = {i for i in range(self.model.ngeom) if self.model.geom_contype[i] == 2}
        self.house_geoms = {
            i for i in range(self.model.ngeom) if self.model.geom(i).name.startswith("house/")
        }
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        self._scene_id = scene_id

    # ---- state ------------------------------------------------------------------------------------------
    @property
    def uv(self) -> np.ndarray:
        return self.data.qpos[0:2].copy()

    @property
    def heading(self) -> float:
        w, x, y, z = self.data.qpos[3:7]
        return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))

    @property
    def position(self) -> np.ndarray:
        return to_habitat(self.uv)

    def geodesic_distance(self, position: np.ndarray, goals: list[list[float]]) -> float:
        return min(self.grid.geodesic(to_plan(position), to_plan(g)) for g in goals)

    def _state(self) -> RobotState:
        d = self.data
        rot = d.xmat[self.model.body("base").id].reshape(3, 3)  # world_from_base
        return RobotState(rot.T @ d.qvel[0:3], d.qvel[3:6].copy(), rot.T @ np.array([0.0, 0.0, -1.0]),
                          d.qpos[self.qadr].copy(), d.qvel[self.vadr].copy(), float(d.time))  # fmt: skip

    # ---- episode ----------------------------------------------------------------------------------------
    def reset(self, episode: VLNEpisode) -> dict:
        t = time.perf_counter()
        try:
            self._load(episode.scene_id)
        except SpikevlaError as e:
            raise SpikevlaError(f"episode {episode.episode_id}: {e}") from None
        mujoco.mj_resetData(self.model, self.data)
        uv, phi = to_plan(episode.start_position), heading_of_yaw(quat_to_yaw(episode.start_rotation))
        self.data.qpos[0:3] = [uv[0], uv[1], 0.30]
        self.data.qpos[3:7] = [math.cos(phi / 2), 0.0, 0.0, math.sin(phi / 2)]
        self.data.qpos[self.qadr] = HOME
        self.data.ctrl[self.act] = HOME
        self.goal_uv = to_plan(episode.goal_position)
        self.follower.reset()
        self.controller.reset()
        self.episode_over = False
        self.stats = {
            "fell": 0.0,
            "stuck": 0.0,
            "collisions": 0.0,
            "lin_err": 0.0,
            "ang_err": 0.0,
            "ctrl_steps": 0,
        }
        self._trail: list[np.ndarray] = []
        mujoco.mj_forward(self.model, self.data)
        self._run(np.zeros(3), int(self.lc.settle_steps), track=False)  # settle on the floor
        self.timers["sim"] += time.perf_counter() - t
        return self.observe()

    def step(self, action: int | None) -> dict:
        t = time.perf_counter()
        lc = self.lc
        if action == FORWARD:
            cmd, dur = (
                np.array([float(lc.forward_speed), 0.0, 0.0]),
                self.cfg.forward_step / float(lc.forward_speed),
            )
        elif action in (LEFT, RIGHT):
            w = float(lc.turn_rate) * (1 if action == LEFT else -1)
            cmd, dur = np.array([0.0, 0.0, w]), math.radians(self.cfg.turn_angle) / float(lc.turn_rate)
        elif action in (None, STOP):
            cmd, dur = np.zeros(3), 0.0
        else:
            raise SpikevlaError(f"action={action}: not a VLN-CE action (0 STOP, 1 FORWARD, 2 LEFT, 3 RIGHT)")
        ctrl_dt = self.controller.timestep * self.controller.substeps
        if dur > 0 and not self.episode_over:
            self._run(cmd, int(round(dur / ctrl_dt)))
            self._check_stuck()
        self.timers["sim"] += time.perf_counter() - t
        return self.observe()

    def _run(self, cmd: np.ndarray, n: int, track: bool = True) -> None:
        m, d, c = self.model, self.data, self.controller
        hit = False
        for _ in range(n):
            s = self._state()
            d.ctrl[self.act] = c(s, cmd)
            for _ in range(c.substeps):
                mujoco.mj_step(m, d)
            if track:
                s = self._state()
                self.stats["lin_err"] += float(np.linalg.norm(cmd[:2] - s.lin_vel[:2]))
                self.stats["ang_err"] += abs(float(cmd[2] - s.ang_vel[2]))
                self.stats["ctrl_steps"] += 1
                hit = hit or any((g1 in self.robot_geoms and g2 in self.house_geoms) or
                                 (g2 in self.robot_geoms and g1 in self.house_geoms)
                                 for g1, g2 in zip(d.contact.geom1, d.contact.geom2, strict=True))  # fmt: skip
            up = d.xmat[m.body("base").id].reshape(3, 3)[2, 2]
            if d.qpos[2] < float(self.lc.fall_height) or math.acos(max(-1.0, min(1.0, up))) > float(
                self.lc.fall_tilt
            ):
                self.stats["fell"], self.episode_over = 1.0, True
                break
        self.stats["collisions"] += float(hit)

    def _check_stuck(self) -> None:
        """End the episode when the trunk stayed within ``stuck_radius`` for ``stuck_actions`` moving actions.

        NaVILA-Bench's stop rule (1,000 stationary 50 Hz steps); a turn sequence of an upright robot is at most
        12 actions (180 deg), so a window of 40 actions (20 s) only catches a robot that cannot make progress.
        """
        self._trail.append(self.uv)
        n = int(self.lc.stuck_actions)
        if n > 0 and len(self._trail) >= n:
            recent = np.asarray(self._trail[-n:])
            if np.linalg.norm(recent - recent[-1], axis=1).max() < float(self.lc.stuck_radius):
                self.stats["stuck"], self.episode_over = 1.0, True

    def observe(self) -> dict:
        obs: dict = {"heading": wrap(self.heading - math.pi / 2), "position": self.position}
        if self.cfg.shortest_path_sensor:
            obs["shortest_path_sensor"] = self.follower.action(self.uv, self.heading, self.goal_uv)
        if self.cfg.render:
            t = time.perf_counter()
            if self._renderer is None:
                self._renderer = mujoco.Renderer(self.model, self.cfg.height, self.cfg.width)
                # the menagerie Go2's meshes (geom groups 2 visual, 3 collision) are hidden from its own camera:
                # in software GL they cost ~60 ms a frame, and a head camera barely sees the trunk anyway
                self._vopt = mujoco.MjvOption()
                self._vopt.geomgroup[2:] = 0
            self._renderer.update_scene(self.data, camera="ego", scene_option=self._vopt)
            obs["rgb"] = self._renderer.render()
            self.timers["render"] += time.perf_counter() - t
        return obs

    def episode_stats(self) -> dict:
        n = max(1, self.stats["ctrl_steps"])
        return {"fell": self.stats["fell"], "stuck": self.stats["stuck"], "collisions": self.stats["collisions"],
                "lin_vel_error": self.stats["lin_err"] / n, "ang_vel_error": self.stats["ang_err"] / n,
                "sim_time_s": float(self.data.time), "controller": self.controller_name}  # fmt: skip

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
