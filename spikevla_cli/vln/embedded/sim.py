"""Discrete VLN-CE simulator over the embedded MuJoCo houses, with off-screen egocentric RGB.

Actions as VLN-CE's R2R task: 0 STOP, 1 MOVE_FORWARD (``forward_step`` m, sliding along obstacles), 2 TURN_LEFT,
3 TURN_RIGHT (``turn_angle`` deg). Positions are Habitat frame (``[x, 0, z]``); see :mod:`spikevla_cli.vln.frames`.
Rendering uses MuJoCo's OpenGL renderer (``MUJOCO_GL=osmesa`` or ``egl``); the camera is posed directly in
``MjData`` (no physics step is needed in discrete mode).
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.actions import FORWARD, LEFT, RIGHT, STOP
from spikevla_cli.vln.dataset import VLNEpisode, inside_root
from spikevla_cli.vln.embedded.follower import ShortestPathFollower
from spikevla_cli.vln.embedded.geodesic import VisGraph
from spikevla_cli.vln.embedded.house import House
from spikevla_cli.vln.frames import heading_of_yaw, quat_to_yaw, to_habitat, to_plan, yaw_of_heading


@dataclass
class SimConfig:
    forward_step: float = 0.25  # m, VLN-CE FORWARD_STEP_SIZE
    turn_angle: float = 15.0  # deg, VLN-CE TURN_ANGLE (R2R)
    radius: float = 0.1  # m, habitat default agent radius
    sensor_height: float = 1.25  # m, habitat default RGB sensor position y
    width: int = 224
    height: int = 224
    hfov: float = 90.0  # deg
    allow_sliding: bool = True
    render: bool = True
    shortest_path_sensor: bool = True  # privileged oracle action in observations (VLN-CE ShortestPathSensor)
    stop_radius: float = 0.5  # m, the oracle sensor's STOP distance (VLN-CE SHORTEST_PATH_SENSOR.GOAL_RADIUS)
    plan_margin: float = 0.1  # m, the oracle plans for radius + margin so 15-degree headings clear corners


def resolve_scene(scenes_dir: str | Path | None, scene_id: str) -> tuple[Path, Path]:
    """``scene_id`` (``embedded/house_000/house_000.xml``) -> (MJCF path, layout JSON path); missing -> error.

    The path must stay inside ``scenes_dir`` (no absolute or ``..`` ids); ``scenes_dir=None`` takes the id as
    a path already resolved by the caller (habitat-lab joins its own scenes_dir, checked by the adapter).
    """
    rel = scene_id.removeprefix("data/scene_datasets/")
    if not rel.endswith(".xml"):
        raise SpikevlaError(
            f"scene_id={scene_id}: the embedded backend loads MuJoCo house scenes (.xml); "
            "MP3D/HM3D scenes need backend=habitat"
        )
    xml = Path(rel) if scenes_dir is None else inside_root(scenes_dir, rel, f"scene_id={scene_id}")
    layout = xml.with_suffix(".json")
    for p in (xml, layout):
        if not p.is_file():
            raise SpikevlaError(
                f"scene_id={scene_id}: scene file {p} not found (benchmark.scenes_dir={scenes_dir})"
            )
    return xml, layout


class EmbeddedScene:
    """A loaded house: geometry, grid, MuJoCo model and (lazily) a renderer."""

    def __init__(self, xml: Path, layout: Path, cfg: SimConfig):
        import mujoco

        self.house = House.load(layout)
        self.graph = VisGraph(self.house, cfg.radius)
        self._plan: VisGraph | None = None
        try:
            self.model = mujoco.MjModel.from_xml_path(str(xml))
        except ValueError as e:
            raise SpikevlaError(f"{xml}: invalid MJCF scene ({str(e).splitlines()[0]})") from e
        # coarser tessellation: MuJoCo splits every box face into numquads^2 quads and round geoms into
        # slices x stacks for per-vertex lighting; with directional lights a flat face looks the same either way,
        # and software (OSMesa) rendering is vertex-bound here: 6.6 -> 2.9 ms CPU per 224x224 frame (measured)
        self.model.vis.quality.numquads, self.model.vis.quality.numslices = 1, 10
        self.model.vis.quality.numstacks = 6
        self.data = mujoco.MjData(self.model)
        # lights and geom poses once: the house is static, only the camera moves
        mujoco.mj_forward(self.model, self.data)
        self.cam = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_CAMERA, "ego")
        # MuJoCo's fovy is vertical: keep the horizontal FOV exact for non-square images
        fovy = 2 * math.degrees(math.atan(math.tan(math.radians(cfg.hfov) / 2) * cfg.height / cfg.width))
        self.model.cam_fovy[self.cam] = fovy
        self.model.vis.global_.offwidth = max(self.model.vis.global_.offwidth, cfg.width)
        self.model.vis.global_.offheight = max(self.model.vis.global_.offheight, cfg.height)
        self._renderer = None
        self._seg: dict[tuple[int, int], object] = {}
        self.cfg = cfg

    @property
    def plan(self) -> VisGraph:
        """The oracle's planning graph (radius + plan_margin), built on first use (habitat's sensor too)."""
        if self._plan is None:
            self._plan = VisGraph(self.house, self.cfg.radius + self.cfg.plan_margin)
        return self._plan

    def _make_renderer(self, height: int, width: int):
        import mujoco

        os.environ.setdefault("MUJOCO_GL", "osmesa")
        try:
            return mujoco.Renderer(self.model, height, width)
        except Exception as e:  # noqa: BLE001 - any GL failure is an environment problem
            raise SpikevlaError(
                f"MUJOCO_GL={os.environ.get('MUJOCO_GL')}: off-screen rendering unavailable ({e}); "
                "install libosmesa6 or set backend.render=false"
            ) from e

    def _pose(self, uv: np.ndarray, heading: float, z: float) -> None:
        f = np.array([math.cos(heading), math.sin(heading), 0.0])
        right = np.array([math.sin(heading), -math.cos(heading), 0.0])
        self.data.cam_xpos[self.cam] = [uv[0], uv[1], z]
        # camera frame columns: x right, y up, z backward (MuJoCo cameras look along -z)
        self.data.cam_xmat[self.cam] = np.stack([right, [0.0, 0.0, 1.0], -f], axis=1).ravel()

    def render(self, uv: np.ndarray, heading: float, z: float) -> np.ndarray:
        """RGB ``(H, W, 3)`` uint8 seen from plan point ``uv`` at height ``z`` looking along ``heading``."""
        if self._renderer is None:
            self._renderer = self._make_renderer(self.cfg.height, self.cfg.width)
        self._pose(uv, heading, z)
        self._renderer.update_scene(self.data, camera=self.cam)
        return self._renderer.render()

    def segment(self, uv: np.ndarray, heading: float, z: float, size: tuple[int, int] = (96, 96),
                floors: bool = False) -> np.ndarray:  # fmt: skip
        """Body index ``(H, W)`` int of every pixel (-1: nothing), same camera as :meth:`render`.

        Bodies are ``walls``, ``room_XX`` and one ``lm_XXX`` per piece of furniture (see scene_xml). Floors,
        ceiling and lamps (geom group 2) are drawn only with ``floors``: they occlude nothing a camera at
        1.25 m sees, and skipping them makes the render cheaper.
        """
        import mujoco

        r = self._seg.get(size)
        if r is None:
            r = self._seg[size] = self._make_renderer(*size)
            r.enable_segmentation_rendering()
        opt = mujoco.MjvOption()
        opt.geomgroup[2] = int(floors)
        self._pose(uv, heading, z)
        r.update_scene(self.data, camera=self.cam, scene_option=opt)
        seg = r.render()
        geom = seg[..., 0]
        ok = (seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM)) & (geom >= 0)
        out = np.full(geom.shape, -1, dtype=np.int32)
        out[ok] = self.model.geom_bodyid[geom[ok]]
        return out

    def body_names(self) -> list[str]:
        return [self.model.body(i).name for i in range(self.model.nbody)]

    def close(self) -> None:
        for r in [self._renderer, *self._seg.values()]:
            if r is not None:
                r.close()
        self._renderer, self._seg = None, {}


class DiscreteSim:
    """VLN-CE discrete-action simulator. ``timers`` accumulates seconds spent in ``render`` and ``sim``."""

    def __init__(self, scenes_dir: str | Path | None, cfg: SimConfig | None = None):
        self.scenes_dir, self.cfg = (None if scenes_dir is None else Path(scenes_dir)), cfg or SimConfig()
        self._scenes: dict[str, EmbeddedScene] = {}
        self.scene: EmbeddedScene | None = None
        self.uv, self.heading, self.collided = np.zeros(2), 0.0, False
        self.goal_uv = np.zeros(2)
        self.timers = {"render": 0.0, "sim": 0.0}
        self.follower: ShortestPathFollower | None = None

    # ---- scenes and poses -------------------------------------------------------------------------------
    def load_scene(self, scene_id: str) -> EmbeddedScene:
        if scene_id not in self._scenes:
            if len(self._scenes) >= 4:  # bounded cache: val_unseen walks scenes in order
                old = next(iter(self._scenes))
                self._scenes.pop(old).close()
            self._scenes[scene_id] = EmbeddedScene(*resolve_scene(self.scenes_dir, scene_id), self.cfg)
        self.scene = self._scenes[scene_id]
        self.follower = ShortestPathFollower(
            self.scene.graph, self.scene.plan, self.cfg.turn_angle, stop_radius=self.cfg.stop_radius
        )
        return self.scene

    def set_pose(self, position: list[float] | np.ndarray, yaw: float) -> None:
        self.uv, self.heading = to_plan(position), heading_of_yaw(yaw)

    @property
    def position(self) -> np.ndarray:
        """Habitat-frame position ``(3,)`` float64."""
        return to_habitat(self.uv)

    @property
    def yaw(self) -> float:
        return yaw_of_heading(self.heading)

    def geodesic_distance(self, position: np.ndarray, goals: list[list[float]]) -> float:
        """Min geodesic distance (m) from a Habitat position to any goal position; ``inf`` when unreachable."""
        g = self.scene.graph
        return min(g.geodesic(to_plan(position), to_plan(p)) for p in goals)

    # ---- episode loop ---------------------------------------------------------------------------------
    def reset(self, episode: VLNEpisode) -> dict:
        t = time.perf_counter()
        try:
            self.load_scene(episode.scene_id)
        except SpikevlaError as e:  # name the episode too: the scene id alone may be shared by many
            raise SpikevlaError(f"episode {episode.episode_id}: {e}") from None
        self.set_pose(episode.start_position, quat_to_yaw(episode.start_rotation))
        self.goal_uv = to_plan(episode.goal_position)
        self.follower.reset()
        self.collided = False
        self.timers["sim"] += time.perf_counter() - t
        return self.observe()

    def step(self, action: int | None) -> dict:
        """Apply an action (None or STOP: no motion, like habitat's ``step(None)``) and observe."""
        t = time.perf_counter()
        self.collided = False
        if action == FORWARD:
            self._forward(self.cfg.forward_step)
        elif action == LEFT:
            self.heading += math.radians(self.cfg.turn_angle)
        elif action == RIGHT:
            self.heading -= math.radians(self.cfg.turn_angle)
        elif action not in (None, STOP):
            raise SpikevlaError(f"action={action}: not a VLN-CE action (0 STOP, 1 FORWARD, 2 LEFT, 3 RIGHT)")
        self.timers["sim"] += time.perf_counter() - t
        return self.observe()

    def _forward(self, dist: float, substeps: int = 5) -> None:
        """Move ``dist`` along the heading in sub-steps; blocked sub-steps slide along the free axis.

        Walls are axis-aligned, so projecting a blocked move on u or v is exactly sliding along the wall
        (habitat-sim's ALLOW_SLIDING); without sliding the agent stops at the last free sub-step.
        """
        grid = self.scene.graph
        d = dist / substeps * np.array([math.cos(self.heading), math.sin(self.heading)])
        for _ in range(substeps):
            cand = self.uv + d
            if grid.navigable(cand).all():
                self.uv = cand
                continue
            self.collided = True
            if not self.cfg.allow_sliding:
                return
            options = [self.uv + np.array([d[0], 0.0]), self.uv + np.array([0.0, d[1]])]
            ok = [o for o, m in zip(options, np.abs(d), strict=True) if m > 1e-9 and grid.navigable(o).all()]
            if not ok:
                return
            self.uv = max(ok, key=lambda o: float(np.linalg.norm(o - self.uv)))

    def observe(self) -> dict:
        obs: dict = {}
        if self.cfg.shortest_path_sensor:
            t = time.perf_counter()
            obs["shortest_path_sensor"] = self.follower.action(self.uv, self.heading, self.goal_uv)
            self.timers["sim"] += time.perf_counter() - t
        if self.cfg.render:
            t = time.perf_counter()
            obs["rgb"] = self.scene.render(self.uv, self.heading, self.cfg.sensor_height)
            self.timers["render"] += time.perf_counter() - t
        obs["heading"] = self.yaw
        obs["position"] = (
            self.position
        )  # habitat-frame pose (a GPS sensor); agents that must not use it don't
        return obs

    def close(self) -> None:
        for s in self._scenes.values():
            s.close()
        self._scenes.clear()
