"""``spikevla eval embedded|r2r|rxr``: VLN-CE evaluation of an agent on a benchmark split.

Life cycle: load the split (R2R-CE / RxR-CE files), build the backend (embedded discrete/legged simulator or the
habitat adapter) and the agent, run the resumable episode loop into ``<output_dir>/episodes.jsonl``, then log the
mean metrics (contract names ``ne os sr spl ndtw sdtw path_length steps episodes`` [+ ``energy_j``]), a
VLN-CE-style ``stats_<agent>_<split>.json``, top-down trajectory plots and one episode video.
"""

from __future__ import annotations

import json
import logging
from typing import TYPE_CHECKING

from omegaconf import DictConfig

from spikevla_cli.agents import build_agent
from spikevla_cli.tracking import TrackedRun
from spikevla_cli.vln.benchmark import load_benchmark, make_env, metrics_kwargs, select
from spikevla_cli.vln.evaluator import evaluate
from spikevla_cli.vln.metrics import aggregate

if TYPE_CHECKING:
    from pathlib import Path

    from spikevla_cli.vln.embedded.house import House
    from spikevla_cli.vln.embedded.locomotion import Controller

log = logging.getLogger(__name__)
PER_EPISODE = ("ne", "success", "spl", "ndtw", "path_length", "steps")


def _houses(records: list[dict], scenes_dir: Path) -> dict[str, House | None]:
    from spikevla_cli.vln.embedded.house import House

    out = {}
    for rec in records:
        layout = (scenes_dir / rec["scene_id"]).with_suffix(".json")
        out[rec["scene_id"]] = House.load(layout) if layout.is_file() else None
    return out


def _signature(cfg: DictConfig) -> dict:
    """Config that determines the per-episode records (a resumed run must match it)."""
    from omegaconf import OmegaConf

    c = OmegaConf.to_container(cfg, resolve=True)
    bench = {k: v for k, v in c["benchmark"].items() if k != "generate"}
    backend = {k: v for k, v in c["backend"].items() if k not in ("render",)}
    return {"agent": c["agent"], "benchmark": bench, "backend": backend, "metrics": c["metrics"]}


def legged_controller(legged: DictConfig) -> Controller:
    """The legged backend's locomotion controller from ``backend.legged``: a trained policy checkpoint
    (Spike-A or ANN actor, rebuilt by models.policy_io) or the scripted trot.

    ``controller``: spike_a (needs the checkpoint) | scripted | auto (spike_a when the checkpoint file exists).
    """
    from pathlib import Path

    from spikevla_cli.errors import SpikevlaError
    from spikevla_cli.vln.benchmark import resolve_path
    from spikevla_cli.vln.embedded.locomotion import SpikeAController, TrotController

    kind, ckpt = str(legged.controller), legged.get("checkpoint")
    path = resolve_path(ckpt) if ckpt else None
    if legged.get("torch_threads"):  # a 50 Hz policy on a small MLP: extra intra-op threads only contend
        import torch

        torch.set_num_threads(int(legged.torch_threads))
    if kind == "auto":
        kind = "spike_a" if path is not None and Path(path).is_file() else "scripted"
    if kind == "scripted":
        return TrotController()
    if kind != "spike_a":
        raise SpikevlaError(f"backend.legged.controller={kind}: choose auto, spike_a or scripted")
    if path is None or not Path(path).is_file():
        raise SpikevlaError(f"backend.legged.checkpoint={ckpt}: file not found (controller=spike_a)")
    import torch
    from tensordict import TensorDict

    from spikevla_cli.envs import go2_constants as C
    from spikevla_cli.envs.gait import clock_dim
    from spikevla_cli.models.policy_io import build_actor, load_checkpoint

    state = load_checkpoint(str(path))
    extra = clock_dim(state["infos"]["spikevla"]["env"])  # the gait clock's (sin, cos), when trained with it

    class _Shapes:  # what build_actor reads from an env: observation shapes and the action count
        num_actions = C.NUM_JOINTS

        @staticmethod
        def get_observations():
            return TensorDict({"actor": torch.zeros(1, C.ACTOR_OBS_DIM + extra),
                               "critic": torch.zeros(1, C.CRITIC_OBS_DIM + extra)}, batch_size=[1])  # fmt: skip

    actor = build_actor(state, _Shapes(), f"backend.legged.checkpoint={ckpt}")
    return SpikeAController(actor, state["infos"]["spikevla"])


def run(cfg: DictConfig, tracker: TrackedRun) -> dict[str, float]:
    bench = load_benchmark(cfg.benchmark)
    episodes, scenes_dir = select(bench.episodes, cfg.eval.episodes), bench.scenes_dir
    metrics_kw = metrics_kwargs(cfg)
    if cfg.agent.get("name") == "vla":
        from spikevla_cli.vla.actions import check_primitives

        check_primitives(cfg.benchmark.task.forward_step, cfg.benchmark.task.turn_angle, "benchmark.task")
    agent = build_agent(cfg.agent)
    if hasattr(agent, "prepare"):  # agents that learn from the train split (blind_prior)
        agent.prepare(bench.data_dir, bench.scenes_dir)
    legged = str(cfg.backend.get("mode", "discrete")) == "legged"
    env = make_env(cfg, bench, episodes, legged_controller(cfg.backend.legged) if legged else None)
    out = tracker.output_dir / "episodes.jsonl"
    try:
        records, videos = evaluate(
            env, agent, episodes, out,
            resume=bool(cfg.eval.resume), max_steps=int(cfg.benchmark.task.max_steps), metrics_kw=metrics_kw,
            video_episodes=int(cfg.eval.video_episodes), progress=bool(cfg.eval.progress),
            signature=_signature(cfg),
        )  # fmt: skip
    finally:
        if hasattr(env, "close"):
            env.close()
    stats = aggregate(records)
    name = getattr(agent, "name", type(agent).__name__)
    stats_path = tracker.output_dir / f"stats_{name}_{cfg.benchmark.split}.json"
    stats_path.write_text(json.dumps(stats, indent=4))
    tracker.log_metrics(stats)
    for i, rec in enumerate(records):  # per-episode series (step = episode index) for MLflow's charts
        tracker.log_metrics({f"episode/{k}": float(rec[k]) for k in PER_EPISODE if k in rec}, step=i)
    tracker.log_artifact(out)
    tracker.log_artifact(stats_path)
    if int(cfg.eval.plot_episodes) > 0:
        from spikevla_cli.vln.plots import trajectory_figure

        shown = records[: int(cfg.eval.plot_episodes)]
        fig = trajectory_figure(shown, _houses(shown, scenes_dir))
        fig.savefig(tracker.output_dir / "trajectories.png", dpi=130)
        tracker.log_artifact(tracker.output_dir / "trajectories.png")
    for ep_id, frames in videos.items():
        from spikevla_cli.vln.plots import write_video

        tracker.log_artifact(write_video(frames, tracker.output_dir / f"episode_{ep_id}.mp4"))
    log.info("%s on %s/%s (%d episodes): %s", name, cfg.benchmark.name, cfg.benchmark.split, len(records),
             {k: round(v, 3) for k, v in stats.items()})  # fmt: skip
    return stats
