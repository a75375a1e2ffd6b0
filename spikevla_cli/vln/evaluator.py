"""Episode loop with a resumable, kill -9 safe per-episode JSONL.

The evaluator knows only two small protocols: a :class:`VLNEnv` (the discrete or legged embedded simulator, or
the habitat adapter) and an :class:`Agent` (oracle/random/forward here, the VLA from the finetune stage). It never
imports a model. Each finished episode is one JSON line, written and fsync'ed before the next episode starts; a
rerun on the same file skips every episode already there and drops a torn last line, so no episode is duplicated
or lost.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Iterable
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

import numpy as np

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.dataset import VLNEpisode
from spikevla_cli.vln.metrics import EpisodeMeasures


@runtime_checkable
class VLNEnv(Protocol):
    """What the evaluator needs from a backend. Positions are Habitat frame ``(3,)``."""

    def reset(self, episode: VLNEpisode) -> dict: ...

    def step(self, action: int) -> dict: ...

    @property
    def position(self) -> np.ndarray: ...

    def geodesic_distance(self, position: np.ndarray, goals: list[list[float]]) -> float: ...


@runtime_checkable
class Agent(Protocol):
    """A VLN agent: ``reset`` per episode, ``act`` maps observations to 0 STOP / 1 FORWARD / 2 LEFT / 3 RIGHT.

    Optional: ``episode_energy_j() -> float`` (model agents report their inference energy per episode).
    """

    def reset(self, episode: VLNEpisode) -> None: ...

    def act(self, observations: dict) -> int: ...


def read_done(path: Path) -> dict[str, dict]:
    """Complete records of a JSONL keyed by episode_id; a torn final line (kill -9 mid-write) is cut off.

    A broken line anywhere else is not a torn write but a damaged file: refused with a one-line error instead
    of silently dropping the episodes after it.
    """
    done: dict[str, dict] = {}
    if not path.is_file():
        return done
    raw = path.read_bytes()
    lines = raw.splitlines(keepends=True)
    good_end = 0
    for k, line in enumerate(lines):
        last = k == len(lines) - 1
        try:
            rec = json.loads(line) if line.endswith(b"\n") else None
        except (json.JSONDecodeError, UnicodeDecodeError):
            rec = None
        if rec is None:
            if last:
                break
            raise SpikevlaError(
                f"eval.resume=true: {path} line {k + 1} is not a JSON record (damaged file; "
                "repair it, or use another hydra.run.dir or eval.resume=false)"
            )
        if not isinstance(rec, dict) or "episode_id" not in rec:
            raise SpikevlaError(f"eval.resume=true: {path} line {k + 1} has no episode_id")
        done[str(rec["episode_id"])] = rec
        good_end += len(line)
    if good_end != len(raw):
        with open(path, "r+b") as f:
            f.truncate(good_end)
    return done


def _read_meta(meta: Path) -> dict:
    try:
        old = json.loads(meta.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError, OSError) as e:
        raise SpikevlaError(
            f"eval.resume=true: {meta} is not valid JSON ({type(e).__name__}); delete it or use eval.resume=false"
        ) from e
    if not isinstance(old, dict):
        raise SpikevlaError(f"eval.resume=true: {meta} must hold a JSON object")
    return old


def _finite(x: Any) -> Any:
    """JSON has no inf/nan: store them as strings that float() reads back."""
    if isinstance(x, float) and not math.isfinite(x):
        return str(x)
    if isinstance(x, dict):  # e.g. habitat_metrics
        return {k: _finite(v) for k, v in x.items()}
    return x


def run_episode(
    env: VLNEnv, agent: Agent, ep: VLNEpisode, max_steps: int, metrics_kw: dict, frames: list | None = None
) -> dict:
    obs = env.reset(ep)
    agent.reset(ep)
    goals = [g["position"] for g in ep.goals]
    m = EpisodeMeasures(lambda p: env.geodesic_distance(p, goals), ep.gt_locations, **metrics_kw)
    m.reset(env.position)
    if frames is not None and "rgb" in obs:
        frames.append(obs["rgb"])
    # steps where the backend's shortest-path sensor was observed, and those where the agent took its action
    agree = sensed = 0
    for _ in range(max_steps):
        action = int(agent.act(obs))
        if "shortest_path_sensor" in obs:
            sensed += 1
            agree += action == int(obs["shortest_path_sensor"])
        obs = env.step(action)
        m.update(action, env.position)
        if frames is not None and "rgb" in obs:
            frames.append(obs["rgb"])
        if action == 0 or getattr(env, "episode_over", False):  # STOP, or the legged robot fell
            break
    rec = {"episode_id": ep.episode_id, "trajectory_id": ep.trajectory_id, "scene_id": ep.scene_id}
    rec.update(m.result())
    rec["reference_locations"] = ep.gt_locations or []
    if sensed:  # on-policy per-step accuracy: the oracle's action at the states the agent itself visits
        rec["oracle_agreement"] = agree / sensed
    if hasattr(agent, "episode_energy_j"):
        rec["energy_j"] = float(agent.episode_energy_j())
    if hasattr(agent, "episode_stats"):  # model agents: invalid_actions, vision_calls_per_step
        rec.update(agent.episode_stats())
    if hasattr(env, "episode_stats"):
        rec.update(env.episode_stats())
    return rec


def evaluate(
    env: VLNEnv,
    agent: Agent,
    episodes: Iterable[VLNEpisode],
    out_path: str | Path,
    *,
    resume: bool = True,
    max_steps: int = 500,
    metrics_kw: dict | None = None,
    video_episodes: int = 0,
    progress: bool = True,
    signature: dict | None = None,
) -> tuple[list[dict], dict[str, list]]:
    """Evaluate ``agent`` on ``episodes``; returns (records of all requested episodes, {episode_id: frames}).

    With ``resume`` the records already in ``out_path`` are reused; without it the file is started afresh.
    ``signature`` (what produced the records: agent, benchmark, backend, metrics) is kept in
    ``<out_path>.meta.json``; resuming with a different one is refused instead of mixing two evaluations.
    """
    from tqdm import tqdm

    episodes = list(episodes)
    out_path = Path(out_path)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    meta = out_path.with_name(out_path.name + ".meta.json")
    if not resume:
        out_path.unlink(missing_ok=True)
        meta.unlink(missing_ok=True)
    if signature is not None:
        sig = json.loads(json.dumps(signature, default=str))
        old = _read_meta(meta) if meta.is_file() and out_path.is_file() else sig
        if old != sig:
            diff = sorted(k for k in set(sig) | set(old) if sig.get(k) != old.get(k))
            raise SpikevlaError(
                f"eval.resume=true: {out_path} holds episodes of a different evaluation (differs in "
                f"{', '.join(diff)}); use another hydra.run.dir or eval.resume=false"
            )
        meta.write_text(json.dumps(sig, indent=1))
    done = read_done(out_path)
    todo = [e for e in episodes if e.episode_id not in done]
    videos: dict[str, list] = {}
    bar = tqdm(total=len(episodes), initial=len(episodes) - len(todo), disable=not progress, desc="episodes")
    with open(out_path, "a", encoding="utf-8") as f:
        for ep in todo:
            frames = [] if len(videos) < video_episodes else None
            rec = run_episode(env, agent, ep, max_steps, metrics_kw or {}, frames)
            if frames:
                videos[ep.episode_id] = frames
            f.write(json.dumps({k: _finite(v) for k, v in rec.items()}) + "\n")
            f.flush()
            os.fsync(f.fileno())
            done[ep.episode_id] = rec
            bar.update(1)
            bar.set_postfix(
                sr=f"{np.mean([done[e.episode_id]['success'] for e in episodes if e.episode_id in done]):.2f}"
            )
    bar.close()
    return [done[e.episode_id] for e in episodes], videos
