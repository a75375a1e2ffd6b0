"""Benchmark loading (``benchmark`` group) and backend construction (``backend`` group) for ``eval_vln``.

Relative paths in the config resolve against the working directory first, then the project root (so
``spikevla eval embedded`` finds the committed ``data/vln/embedded`` from anywhere inside a clone). If the embedded
benchmark is missing altogether (an installed package without the repo) it is generated into
``~/.cache/spikevla/vln/<version>`` on first use (deterministic, about a minute per split); a user's
``benchmark.data_dir`` is used or refused, never replaced (:func:`embedded_data_dir`).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from omegaconf import DictConfig, OmegaConf

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.dataset import SPLITS, VLNEpisode, load_r2r, load_rxr

if TYPE_CHECKING:
    from spikevla_cli.vln.embedded.locomotion import Controller
    from spikevla_cli.vln.embedded.sim import SimConfig
    from spikevla_cli.vln.evaluator import VLNEnv

log = logging.getLogger(__name__)
PROJECT_ROOT = Path(__file__).resolve().parents[2]


def resolve_path(p: str | Path) -> Path:
    p = Path(str(p)).expanduser()
    if p.is_absolute() or p.exists():
        return p
    return PROJECT_ROOT / p if (PROJECT_ROOT / p).exists() else p


DEFAULT_EMBEDDED = "data/vln/embedded"


def embedded_data_dir(bench: DictConfig, split: str) -> Path:
    """The embedded benchmark directory for ``benchmark.version``: the user's, or generated into the cache.

    * ``data_dir`` with a ``VERSION`` file: used when it names ``benchmark.version``, refused otherwise.
    * ``data_dir`` without ``VERSION`` (a user's own R2R-CE-layout folder): used as is when it holds the split,
      refused otherwise; never replaced by generated data.
    * the default ``data/vln/embedded`` missing altogether (an installed package without the repo): the
      benchmark is generated into ``~/.cache/spikevla/vln/<version>`` on first use (deterministic).
    """
    from spikevla_cli.vln.embedded.generate import VERSION, EmbeddedSpec, generate

    want = str(bench.get("version") or VERSION)
    d = resolve_path(bench.data_dir)
    if (d / "VERSION").is_file():
        have = (d / "VERSION").read_text().strip()
        if have != want:
            raise SpikevlaError(
                f"benchmark.data_dir={bench.data_dir}: holds {have}, benchmark.version={want} "
                f"(regenerate: python scripts/gen_embedded_vln.py --out {bench.data_dir})"
            )
        return d
    if d.is_dir():
        if not (d / split / f"{split}.json.gz").is_file():
            raise SpikevlaError(
                f"benchmark.data_dir={bench.data_dir}: no VERSION file and no {split}/{split}.json.gz "
                "(not an embedded benchmark or R2R-CE folder)"
            )
        log.info("benchmark.data_dir=%s has no VERSION file: using it as an R2R-CE folder", d)
        return d
    if str(bench.data_dir) != DEFAULT_EMBEDDED:
        raise SpikevlaError(f"benchmark.data_dir={bench.data_dir}: directory not found")
    if want != VERSION:
        raise SpikevlaError(f"benchmark.version={want}: this release generates {VERSION} only")
    cache = Path("~/.cache/spikevla/vln").expanduser() / VERSION
    if not (cache / split / f"{split}.json.gz").is_file():
        log.info("embedded benchmark not found at %s: generating %s into %s", d, split, cache)
        generate(cache, EmbeddedSpec(**OmegaConf.to_container(bench.generate, resolve=True)), splits=(split,))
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
    data_dir = embedded_data_dir(bench, split) if bench.name == "embedded" else resolve_path(bench.data_dir)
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


def sim_config(cfg: DictConfig) -> SimConfig:
    from spikevla_cli.vln.embedded.sim import SimConfig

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
        shortest_path_sensor=bool(be.get("shortest_path_sensor", True)),
        stop_radius=float(be.get("stop_radius", 0.5)),
    )


def make_env(
    cfg: DictConfig,
    bench: Benchmark,
    episodes: list[VLNEpisode] | None = None,
    controller: Controller | None = None,
) -> VLNEnv:
    """The backend named by ``backend.name`` (embedded | habitat) in ``backend.mode`` (discrete | legged).

    ``controller``: the legged mode's locomotion controller (built by the stage from backend.legged).
    """
    scenes_dir = bench.scenes_dir
    be = cfg.backend
    name, mode = str(be.name), str(be.get("mode", "discrete"))
    if name == "embedded":
        if mode == "discrete":
            from spikevla_cli.vln.embedded.sim import DiscreteSim

            return DiscreteSim(scenes_dir, sim_config(cfg))
        if mode == "legged":
            from spikevla_cli.vln.embedded.legged import LeggedSim

            if controller is None:
                raise SpikevlaError("backend.mode=legged: no locomotion controller was built")
            return LeggedSim(scenes_dir, sim_config(cfg), be.legged, controller)
        raise SpikevlaError(f"backend.mode={mode}: choose discrete or legged")
    if name == "habitat":
        if mode != "discrete":
            raise SpikevlaError(
                f"backend.mode={mode}: the habitat backend is discrete only (legged: backend=embedded)"
            )
        from spikevla_cli.vln.habitat.adapter import HabitatEnv

        return HabitatEnv(cfg, scenes_dir, episodes or bench.episodes, bench.data_dir)
    raise SpikevlaError(f"backend={name}: choose embedded or habitat")


def metrics_kwargs(cfg: DictConfig) -> dict:
    m = cfg.metrics
    sd = float(m.success_distance)
    if not (sd > 0 and math.isfinite(sd)):
        raise SpikevlaError(f"metrics.success_distance={sd}: must be a positive number of metres")
    return {"success_distance": sd, "dtw_threshold": float(m.dtw_threshold), "dtw_method": str(m.dtw)}
