"""``backend=habitat``: a habitat-lab 0.3 ``Env`` with the VLN-v0 task behind the evaluator's VLNEnv protocol.

The config starts from habitat-lab's ``benchmark/nav/vln_r2r.yaml`` and is overridden with the benchmark's task
(step, turn, sensor, 500 steps, 3 m success, deterministic episode order) and VLN-CE's measures. R2R-format data is
read by habitat-lab's own ``R2RVLN-v1`` loader; RxR-format data (which habitat-lab's InstructionData cannot hold)
is read by our loader and handed over as a habitat Dataset. ``backend.simulator=Sim-v0`` needs habitat-sim;
``EmbeddedSim-v0`` runs the same stack on the embedded simulator (what the tests do here).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from omegaconf import DictConfig

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.dataset import VLNEpisode, inside_root
from spikevla_cli.vln.habitat.shim import HABITAT_SIM_HINT, has_habitat_sim, import_habitat

HABITAT_METRICS = (
    "distance_to_goal",
    "success",
    "spl",
    "oracle_success",
    "path_length",
    "steps_taken",
    "ndtw",
    "sdtw",
)


def habitat_config(cfg: DictConfig, data_dir: Path, scenes_dir: Path) -> Any:
    """The habitat-lab config for ``cfg.benchmark`` / ``cfg.backend`` (``data_dir`` holds the split folders)."""
    import_habitat()
    from habitat.config import read_write
    from habitat.config.default import get_config

    from spikevla_cli.vln.habitat import ext

    bench, be, task = cfg.benchmark, cfg.backend, cfg.benchmark.task
    split, sens = str(bench.split), "habitat.simulator.agents.main_agent.sim_sensors.rgb_sensor"
    overrides = [
        f"habitat.simulator.type={be.simulator}",
        f"habitat.dataset.split={split}",
        f"habitat.dataset.data_path='{data_dir}/{{split}}/{{split}}.json.gz'",
        f"habitat.dataset.scenes_dir={scenes_dir}",
        f"habitat.environment.max_episode_steps={int(task.max_steps)}",
        "habitat.environment.iterator_options.shuffle=False",  # VLN-CE eval: fixed order, no scene cap
        "habitat.environment.iterator_options.max_scene_repeat_steps=-1",
        f"habitat.task.measurements.success.success_distance={float(cfg.metrics.success_distance)}",
        f"habitat.simulator.forward_step_size={float(task.forward_step)}",
        f"habitat.simulator.turn_angle={int(task.turn_angle)}",
        f"habitat.simulator.habitat_sim_v0.allow_sliding={bool(task.allow_sliding)}",
        f"habitat.simulator.agents.main_agent.radius={float(task.agent_radius)}",
        f"{sens}.width={int(task.rgb.width)}",
        f"{sens}.height={int(task.rgb.height)}",
        f"{sens}.hfov={int(task.rgb.hfov)}",
        f"{sens}.position=[0.0,{float(task.rgb.position_y)},0.0]",
        *[str(o) for o in be.get("overrides", [])],
    ]
    from hydra.core.global_hydra import GlobalHydra

    # habitat-lab composes its config with its own Hydra; inside `spikevla` (a Hydra app) the global instance is
    # taken, so it is set aside for the call and put back afterwards
    outer = GlobalHydra.instance().hydra
    GlobalHydra.instance().clear()
    try:
        hcfg = get_config(str(be.config), overrides)
    except Exception as e:  # noqa: BLE001 - hydra/omegaconf raise many types for a bad override
        raise SpikevlaError(f"backend.config={be.config}: habitat-lab rejected the config ({e})") from e
    finally:
        GlobalHydra.instance().clear()
        if outer is not None:
            GlobalHydra.instance().initialize(outer)
    if bench.format == "rxr":
        gts = [str(data_dir / split / f"{split}_{r}_gt.json.gz") for r in bench.roles]
    else:
        gts = [str(data_dir / split / f"{split}_gt.json.gz")]
    with read_write(hcfg):
        hcfg.habitat.simulator.agents.main_agent.sim_sensors.pop(
            "depth_sensor", None
        )  # RGB-only, as the paper
        ms = hcfg.habitat.task.measurements
        sd = float(cfg.metrics.success_distance)
        ms["oracle_success"] = ext.OracleSuccessConfig(success_distance=sd)
        ms["path_length"] = ext.PathLengthConfig()
        ms["steps_taken"] = ext.StepsTakenConfig()
        ms["ndtw"] = ext.NDTWConfig(
            gt_path=",".join(g for g in gts if Path(g).is_file()),
            threshold=float(cfg.metrics.dtw_threshold),
            fdtw=cfg.metrics.dtw == "fastdtw",
        )
        ms["sdtw"] = ext.SDTWConfig()
        if be.get("shortest_path_sensor", True):
            hcfg.habitat.task.lab_sensors["shortest_path_sensor"] = ext.ShortestPathSensorConfig()
    return hcfg


def _to_habitat_episodes(episodes: list[VLNEpisode], scenes_dir: Path):
    from habitat.core.dataset import Dataset
    from habitat.tasks.nav.nav import NavigationGoal
    from habitat.tasks.vln.vln import InstructionData
    from habitat.tasks.vln.vln import VLNEpisode as HEpisode

    ds = Dataset()
    ds.episodes = [
        HEpisode(
            episode_id=e.episode_id, scene_id=str(scenes_dir / e.scene_id.removeprefix("data/scene_datasets/")),
            start_position=e.start_position, start_rotation=e.start_rotation, info=e.info,
            goals=[NavigationGoal(position=g["position"], radius=g["radius"]) for g in e.goals],
            instruction=InstructionData(e.instruction_text, e.instruction.get("instruction_tokens")),
            reference_path=e.reference_path, trajectory_id=0,
        )
        for e in episodes
    ]  # fmt: skip
    return ds


class HabitatEnv:
    """VLNEnv over ``habitat.Env``; ``episode_stats()`` adds habitat's own measures as ``habitat_metrics``."""

    def __init__(self, cfg: DictConfig, scenes_dir: Path, episodes: list[VLNEpisode], data_dir: Path):
        habitat = import_habitat()  # first: without habitat-lab nothing below applies
        if str(cfg.backend.simulator) == "Sim-v0" and not has_habitat_sim():
            raise SpikevlaError(
                f"backend=habitat: habitat-sim is not installed ({HABITAT_SIM_HINT}); "
                "backend.simulator=EmbeddedSim-v0 runs habitat-lab on the embedded simulator"
            )
        for e in episodes:  # habitat joins scenes_dir and scene_id itself: refuse ids that would escape it
            inside_root(scenes_dir, e.scene_id.removeprefix("data/scene_datasets/"), f"scene_id={e.scene_id}")
        hcfg = habitat_config(cfg, data_dir, scenes_dir)
        dataset = _to_habitat_episodes(episodes, scenes_dir) if cfg.benchmark.format == "rxr" else None
        try:
            self.env = habitat.Env(config=hcfg, dataset=dataset)
        except FileNotFoundError as e:
            raise SpikevlaError(f"backend=habitat: {e}") from e
        self._by_id = {str(e.episode_id): e for e in self.env.episodes}

    def reset(self, episode: VLNEpisode) -> dict:
        ep = self._by_id.get(episode.episode_id)
        if ep is None:
            raise SpikevlaError(
                f"episode {episode.episode_id}: not in habitat's dataset (content_scenes filter?)"
            )
        self.env.current_episode = ep
        return self._obs(self.env.reset())

    def step(self, action: int) -> dict:
        if self.env.episode_over:  # habitat's own step limit ended it: stay put, like a STOP
            return self._obs_last
        return self._obs(self.env.step(int(action)))

    def _obs(self, obs: Mapping[str, Any]) -> dict:
        out = dict(obs)
        out["position"] = self.position
        if "shortest_path_sensor" in out:
            out["shortest_path_sensor"] = int(np.asarray(out["shortest_path_sensor"]).ravel()[0])
        self._obs_last = out
        return out

    @property
    def position(self) -> np.ndarray:
        return np.asarray(self.env.sim.get_agent_state().position, dtype=np.float64)

    def geodesic_distance(self, position: np.ndarray, goals: list[list[float]]) -> float:
        return float(self.env.sim.geodesic_distance(position, goals, self.env.current_episode))

    def episode_stats(self) -> dict:
        m = self.env.get_metrics()
        return {"habitat_metrics": {k: float(m[k]) for k in HABITAT_METRICS if k in m}}

    def close(self) -> None:
        self.env.close()
