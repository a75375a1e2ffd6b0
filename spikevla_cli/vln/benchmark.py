"""Benchmark loading (``benchmark`` group) and backend construction (``backend`` group) for ``eval_vln``.

Relative paths in the config resolve against the working directory first, then the project root (so
``spikevla eval embedded`` finds the committed ``data/vln/embedded`` from anywhere inside a clone). If the embedded
benchmark is missing altogether (an installed package without the repo) it is generated into
``~/.cache/spikevla/vln/<version>`` on first use (deterministic, ~10 s).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.dataset import SPLITS, VLNEpisode, load_r2r, load_rxr

log = logging.getLogger(__name__)
PROJECT_ROOT = Path(__file__).resolve().parents[2]


def resolve_path(p: str | Path) -> Path:
    p = Path(str(p)).expanduser()
    if p.is_absolute() or p.exists():
        return p
    return PROJECT_ROOT / p if (PROJECT_ROOT / p).exists() else p


def embedded_data_dir(bench: DictConfig) -> Path:
    """The embedded benchmark directory, generated into the user cache when absent."""
    from spikevla_cli.vln.embedded import VERSION, EmbeddedSpec, generate

    d = resolve_path(bench.data_dir)
    if (d / "VERSION").is_file():
        return d
    cache = Path("~/.cache/spikevla/vln").expanduser() / VERSION
    if not (cache / "VERSION").is_file():
        log.info("embedded benchmark not found at %s: generating it into %s", d, cache)
        generate(cache, EmbeddedSpec(**OmegaConf.to_container(bench.generate, resolve=True)))
    return cache


@dataclass
class Benchmark:
    episodes: list[VLNEpisode]  # the split's episodes, gt attached
    scenes_dir: Path
    data_dir: Path  # holds {split}/ folders


def load_benchmark(bench: DictConfig) -> Benchmark:
    """Episodes of ``benchmark.split`` (gt attached), the scenes directory and the data directory."""
    split = str(bench.split)
    if split not in SPLITS:
        raise SpikevlaError(f"benchmark.split={split}: unknown split (choose from {', '.join(SPLITS)})")
    data_dir = embedded_data_dir(bench) if bench.name == "embedded" else resolve_path(bench.data_dir)
    fmt = str(bench.format)
    if fmt == "r2r":
        episodes, _ = load_r2r(data_dir, split)
    elif fmt == "rxr":
        episodes = load_rxr(data_dir, split, list(bench.roles), list(bench.languages or []))
    else:
        raise SpikevlaError(f"benchmark.format={fmt}: choose r2r or rxr")
    scenes = resolve_path(bench.scenes_dir) if bench.get("scenes_dir") else data_dir / "scenes"
    if not episodes:
        raise SpikevlaError(f"benchmark.split={split}: no episodes in {data_dir} after role/language filters")
    return Benchmark(episodes, scenes, data_dir)


def select(episodes: list[VLNEpisode], limit: Any) -> list[VLNEpisode]:
    """First ``eval.episodes`` episodes (VLN-CE EVAL.EPISODE_COUNT; null or -1 = all)."""
    if limit is None or int(limit) < 0:
        return episodes
    if int(limit) == 0:
        raise SpikevlaError("eval.episodes=0: nothing to evaluate (use null for all)")
    return episodes[: int(limit)]


def sim_config(cfg: DictConfig):
    from spikevla_cli.vln.sim import SimConfig

    task, be = cfg.benchmark.task, cfg.backend
    return SimConfig(
        forward_step=float(task.forward_step),
        turn_angle=float(task.turn_angle),
        radius=float(task.agent_radius),
        sensor_height=float(task.rgb.position_y),
        width=int(task.rgb.width),
        height=int(task.rgb.height),
        hfov=float(task.rgb.hfov),
        allow_sliding=bool(task.allow_sliding),
        render=bool(be.get("render", True)),
        grid_resolution=float(be.get("grid_resolution", 0.05)),
        shortest_path_sensor=bool(be.get("shortest_path_sensor", True)),
    )


def make_env(cfg: DictConfig, bench: Benchmark, episodes: list[VLNEpisode] | None = None):
    """The backend named by ``backend.name`` (embedded | habitat) in ``backend.mode`` (discrete | legged)."""
    scenes_dir = bench.scenes_dir
    be = cfg.backend
    name, mode = str(be.name), str(be.get("mode", "discrete"))
    if name == "embedded":
        if mode == "discrete":
            from spikevla_cli.vln.sim import DiscreteSim

            return DiscreteSim(scenes_dir, sim_config(cfg))
        if mode == "legged":
            from spikevla_cli.vln.legged import LeggedSim

            return LeggedSim(scenes_dir, sim_config(cfg), be.legged)
        raise SpikevlaError(f"backend.mode={mode}: choose discrete or legged")
    if name == "habitat":
        if mode != "discrete":
            raise SpikevlaError(
                f"backend.mode={mode}: the habitat backend is discrete only (legged: backend=embedded)"
            )
        from spikevla_cli.vln.habitat_adapter import HabitatEnv

        return HabitatEnv(cfg, scenes_dir, episodes or bench.episodes, bench.data_dir)
    raise SpikevlaError(f"backend={name}: choose embedded or habitat")


def metrics_kwargs(cfg: DictConfig) -> dict:
    m = cfg.metrics
    sd = float(m.success_distance)
    if not (sd > 0 and math.isfinite(sd)):
        raise SpikevlaError(f"metrics.success_distance={sd}: must be a positive number of metres")
    return {"success_distance": sd, "dtw_threshold": float(m.dtw_threshold), "dtw_method": str(m.dtw)}
