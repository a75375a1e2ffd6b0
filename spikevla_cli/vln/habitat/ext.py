"""habitat-lab 0.3 extensions: VLN-CE's extra measures, the oracle-action sensor and ``EmbeddedSim-v0``.

Importing this module imports habitat (through :mod:`spikevla_cli.vln.habitat.shim`) and registers:
- measures ``oracle_success``, ``path_length``, ``steps_taken``, ``ndtw``, ``sdtw`` (habitat-lab 0.3 ships only
  distance_to_goal / success / spl), with VLN-CE's semantics (see :mod:`spikevla_cli.vln.metrics`);
- lab sensor ``shortest_path_sensor`` (VLN-CE's oracle action: habitat's ShortestPathFollower on habitat-sim,
  the embedded follower on ``EmbeddedSim-v0``);
- simulator ``EmbeddedSim-v0``: the discrete embedded simulator behind habitat's Simulator API, so habitat-lab's
  Env, VLN-v0 task, R2R dataset loader and measures run here without habitat-sim.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from spikevla_cli.vln.habitat.shim import import_habitat

habitat = import_habitat()

import quaternion  # noqa: E402 - numpy-quaternion, a habitat-lab dependency
from gym import spaces  # noqa: E402
from habitat.config.default_structured_configs import LabSensorConfig, MeasurementConfig  # noqa: E402
from habitat.core.embodied_task import Measure  # noqa: E402
from habitat.core.registry import registry  # noqa: E402
from habitat.core.simulator import AgentState, RGBSensor, Sensor, SensorSuite, SensorTypes, Simulator  # noqa: E402

from spikevla_cli.vln import metrics as M  # noqa: E402
from spikevla_cli.vln.embedded.sim import DiscreteSim, SimConfig  # noqa: E402
from spikevla_cli.vln.frames import quat_to_yaw, to_plan  # noqa: E402

if TYPE_CHECKING:
    from habitat.core.dataset import Episode
    from habitat.core.embodied_task import EmbodiedTask
    from habitat.core.simulator import Observations
    from habitat.tasks.nav.nav import NavigationEpisode


# ---- configs -----------------------------------------------------------------------------------------------
@dataclass
class OracleSuccessConfig(MeasurementConfig):
    type: str = "SpikevlaOracleSuccess"
    success_distance: float = 3.0


@dataclass
class PathLengthConfig(MeasurementConfig):
    type: str = "SpikevlaPathLength"


@dataclass
class StepsTakenConfig(MeasurementConfig):
    type: str = "SpikevlaStepsTaken"


@dataclass
class NDTWConfig(MeasurementConfig):
    type: str = "SpikevlaNDTW"
    gt_path: str = ""  # {split}_gt.json.gz (R2R) or a list joined by "," (RxR roles)
    threshold: float = 3.0
    fdtw: bool = False  # VLN-CE default True (fastdtw); ours exact


@dataclass
class SDTWConfig(MeasurementConfig):
    type: str = "SpikevlaSDTW"


@dataclass
class ShortestPathSensorConfig(LabSensorConfig):
    type: str = "SpikevlaShortestPathSensor"
    goal_radius: float = 0.5  # m, VLN-CE SHORTEST_PATH_SENSOR.GOAL_RADIUS


# ---- measures ----------------------------------------------------------------------------------------------
class _Base(Measure):
    cls_uuid = ""

    def __init__(self, *args: Any, sim: Any, config: Any, **kwargs: Any):
        self._sim, self._config = sim, config
        super().__init__()

    def _get_uuid(self, *args: Any, **kwargs: Any) -> str:
        return self.cls_uuid

    def _pos(self) -> list[float]:
        return [float(x) for x in self._sim.get_agent_state().position]


@registry.register_measure
class SpikevlaOracleSuccess(_Base):
    cls_uuid = "oracle_success"

    def reset_metric(self, *args: Any, episode: Episode, task: EmbodiedTask, **kwargs: Any) -> None:
        task.measurements.check_measure_dependencies(self.uuid, ["distance_to_goal"])
        self._metric = 0.0
        self.update_metric(episode=episode, task=task)

    def update_metric(self, *args: Any, episode: Episode, task: EmbodiedTask, **kwargs: Any) -> None:
        d = task.measurements.measures["distance_to_goal"].get_metric()
        self._metric = float(self._metric or d < self._config.success_distance)


@registry.register_measure
class SpikevlaPathLength(_Base):
    cls_uuid = "path_length"

    def reset_metric(self, *args: Any, episode: Episode, task: EmbodiedTask, **kwargs: Any) -> None:
        self._prev, self._metric = self._pos(), 0.0

    def update_metric(self, *args: Any, episode: Episode, task: EmbodiedTask, **kwargs: Any) -> None:
        p = self._pos()
        self._metric += float(np.linalg.norm(np.subtract(p, self._prev)))
        self._prev = p


@registry.register_measure
class SpikevlaStepsTaken(_Base):
    cls_uuid = "steps_taken"

    def reset_metric(self, *args: Any, episode: Episode, task: EmbodiedTask, **kwargs: Any) -> None:
        self._metric = 0

    def update_metric(self, *args: Any, episode: Episode, task: EmbodiedTask, **kwargs: Any) -> None:
        self._metric += 1


@registry.register_measure
class SpikevlaNDTW(_Base):
    cls_uuid = "ndtw"

    def __init__(self, *args: Any, sim: Any, config: Any, **kwargs: Any):
        super().__init__(*args, sim=sim, config=config, **kwargs)
        from spikevla_cli.vln.dataset import _read_gz_json

        self._gt: dict = {}
        for p in filter(None, str(config.gt_path).split(",")):
            self._gt.update(_read_gz_json(Path(p)))

    def reset_metric(self, *args: Any, episode: Episode, task: EmbodiedTask, **kwargs: Any) -> None:
        self._locations: list[list[float]] = []
        self._ref = self._gt.get(str(episode.episode_id), {}).get("locations", [])
        self.update_metric(episode=episode, task=task)

    def update_metric(self, *args: Any, episode: Episode, task: EmbodiedTask, **kwargs: Any) -> None:
        p = self._pos()
        if not self._locations or p != self._locations[-1]:  # VLN-CE: exact-equality dedup
            self._locations.append(p)
        method = "fastdtw" if self._config.fdtw else "exact"
        self._metric = M.ndtw(
            np.asarray(self._locations), np.asarray(self._ref), self._config.threshold, method
        )


@registry.register_measure
class SpikevlaSDTW(_Base):
    cls_uuid = "sdtw"

    def reset_metric(self, *args: Any, episode: Episode, task: EmbodiedTask, **kwargs: Any) -> None:
        task.measurements.check_measure_dependencies(self.uuid, ["ndtw", "success"])
        self.update_metric(episode=episode, task=task)

    def update_metric(self, *args: Any, episode: Episode, task: EmbodiedTask, **kwargs: Any) -> None:
        ms = task.measurements.measures
        self._metric = float(ms["success"].get_metric()) * float(ms["ndtw"].get_metric())


@registry.register_sensor
class SpikevlaShortestPathSensor(Sensor):
    """Next oracle action as ``[a]`` (VLN-CE ``VLNOracleActionSensor``), uuid ``shortest_path_sensor``."""

    def __init__(self, *args: Any, sim: Any, config: Any, **kwargs: Any):
        self._sim, self._follower = sim, None
        super().__init__(config=config)

    def _get_uuid(self, *args: Any, **kwargs: Any) -> str:
        return "shortest_path_sensor"

    def _get_sensor_type(self, *args: Any, **kwargs: Any):
        return SensorTypes.TACTILE

    def _get_observation_space(self, *args: Any, **kwargs: Any):
        return spaces.Box(low=0, high=3, shape=(1,), dtype=np.int64)

    def get_observation(self, *args: Any, episode: NavigationEpisode, **kwargs: Any) -> np.ndarray:
        goal = episode.goals[0].position
        if hasattr(self._sim, "oracle_action"):
            return np.array([self._sim.oracle_action(goal)])
        if self._follower is None:  # real habitat-sim
            from habitat.tasks.nav.shortest_path_follower import ShortestPathFollower

            self._follower = ShortestPathFollower(self._sim, self.config.goal_radius, return_one_hot=False)
        a = self._follower.get_next_action(goal)
        return np.array([0 if a is None else int(a)])


# ---- the embedded simulator under habitat's API --------------------------------------------------------------
class EmbeddedRGBSensor(RGBSensor):
    def __init__(self, config: Any):
        self._cfg = config
        super().__init__(config=config)

    def _get_uuid(self, *args: Any, **kwargs: Any) -> str:
        return str(getattr(self._cfg, "uuid", "rgb") or "rgb")

    def _get_observation_space(self, *args: Any, **kwargs: Any):
        return spaces.Box(low=0, high=255, shape=(self._cfg.height, self._cfg.width, 3), dtype=np.uint8)

    def get_observation(self, sim_obs: dict, *args: Any, **kwargs: Any) -> np.ndarray:
        return sim_obs["rgb"]


@registry.register_simulator(name="EmbeddedSim-v0")
class EmbeddedSim(Simulator):
    """Habitat Simulator over :class:`~spikevla_cli.vln.embedded.sim.DiscreteSim` (RGB only; depth sensors ignored)."""

    def __init__(self, config: Any) -> None:
        self.habitat_config = config
        agent = config.agents.main_agent
        rgb = agent.sim_sensors.rgb_sensor
        self._dsim = DiscreteSim(
            None,  # habitat's dataset loaders join scenes_dir onto every scene_id already (the adapter checks them)
            SimConfig(
                forward_step=float(config.forward_step_size), turn_angle=float(config.turn_angle),
                radius=float(agent.radius), sensor_height=float(rgb.position[1]), width=int(rgb.width),
                height=int(rgb.height), hfov=float(rgb.hfov), allow_sliding=bool(config.habitat_sim_v0.allow_sliding),
                render=True, shortest_path_sensor=False,
            ),
        )  # fmt: skip
        self._sensor_suite = SensorSuite([EmbeddedRGBSensor(rgb)])
        self._raw: dict = {}

    @property
    def sensor_suite(self) -> SensorSuite:
        return self._sensor_suite

    @property
    def action_space(self) -> spaces.Discrete:
        return spaces.Discrete(4)

    def seed(self, seed: int) -> None:
        pass  # deterministic

    def reconfigure(self, config: Any, episode: Any = None, **kwargs: Any) -> None:
        self.habitat_config = config
        self._dsim.load_scene(str(config.scene))
        self._dsim.goal_uv = to_plan(episode.goals[0].position) if episode is not None else np.zeros(2)

    def reset(self) -> Observations:
        agent = (
            self.habitat_config.agents.main_agent
        )  # NavigationTask.overwrite_sim_config wrote the start pose
        self._dsim.set_pose(list(agent.start_position), quat_to_yaw(list(agent.start_rotation)))
        self._dsim.follower.reset()  # the oracle plans afresh from the start pose, as DiscreteSim.reset does
        self._dsim.collided = False
        return self._observe()

    def step(self, action: int | None, *args: Any, **kwargs: Any) -> Observations:
        self._dsim.step(action)
        return self._observe()

    def _observe(self):
        self._raw = self._dsim.observe()
        return self._sensor_suite.get_observations(self._raw)

    def step_physics(self, dt: float) -> None:
        pass  # discrete teleport actions: nothing to integrate

    def geodesic_distance(self, position_a: Any, position_b: Any, episode: Any = None) -> float:
        b = np.asarray(position_b, dtype=np.float64)
        goals = [b] if b.ndim == 1 else list(b)
        return self._dsim.geodesic_distance(np.asarray(position_a, dtype=np.float64), goals)

    def get_agent_state(self, agent_id: int = 0) -> AgentState:
        yaw = self._dsim.yaw
        rot = quaternion.quaternion(np.cos(yaw / 2), 0.0, np.sin(yaw / 2), 0.0)
        return AgentState(np.asarray(self._dsim.position, dtype=np.float32), rot)

    def oracle_action(self, goal: Any) -> int:
        return self._dsim.follower.action(self._dsim.uv, self._dsim.heading, to_plan(goal))

    def previous_step_collided(self) -> bool:
        return bool(self._dsim.collided)

    def is_navigable(self, point: list[float]) -> bool:
        return bool(self._dsim.scene.graph.navigable(to_plan(point)[None]).all())

    @property
    def up_vector(self) -> np.ndarray:
        return np.array([0.0, 1.0, 0.0])

    @property
    def forward_vector(self) -> np.ndarray:
        return np.array([0.0, 0.0, -1.0])

    def render(self, mode: str = "rgb") -> Any:
        return self._raw.get("rgb")

    def close(self) -> None:
        self._dsim.close()
