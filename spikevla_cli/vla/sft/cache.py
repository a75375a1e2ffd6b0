"""SFT samples from ground-truth trajectories, rendered once into an on-disk cache (NaVILA's recipe).

Each train episode is rolled out in the discrete simulator by the shortest-path oracle. At every decision point
the label is the oracle's next primitive merged with its identical successors (25/50/75 cm, 15/30/45 deg, stop;
the look-ahead runs the oracle itself, so the label is what the oracle would do); the sample is the frame history
up to that point. Rollouts with ``noise > 0`` execute a random one-primitive move instead of the label with that
probability (labels stay the oracle's), so the data covers states off the oracle path (closed-loop drift).
``policy(seen, episode)`` replaces the random move by a model's action: a DAgger round (vla/sft/dagger.py).

Cache layout (``<cache_dir>/<key>/``): ``shard_XXXX/{frames.u8, samples.npz, done}``, one shard per
``shard_episodes`` episodes; a finished shard is never rendered again, so an interrupted build resumes.
``frames.u8``: ``(n, S, S, 3)`` uint8; ``samples.npz``: ``frames (m, F)`` int32 (-1 = black padding; the last
column is the current frame), ``kind (m,)``, ``repeat (m,)``, ``instruction (m,)`` (index into the episode list).
"""

from __future__ import annotations

import hashlib
import json
import logging
import zipfile
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from spikevla_cli.vln.dataset import VLNEpisode
    from spikevla_cli.vln.embedded.sim import DiscreteSim

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.actions import KINDS, MAX_REPEAT, STOP, NavAction, merge_primitives
from spikevla_cli.vla.frames import resize_uint8
from spikevla_cli.vla.prompt import history_indices

log = logging.getLogger(__name__)
CACHE_VERSION = "sft-v1"


def oracle_action(sim: DiscreteSim, max_repeat: int = MAX_REPEAT) -> NavAction:
    """The oracle's next merged action at the simulator's pose (the pose is restored afterwards)."""
    uv, heading, collided = sim.uv.copy(), sim.heading, sim.collided
    render, sensor = sim.cfg.render, sim.cfg.shortest_path_sensor
    a0 = int(sim.follower.action(sim.uv, sim.heading, sim.goal_uv))
    n = 1
    if a0 != STOP:
        sim.cfg.render, sim.cfg.shortest_path_sensor = False, True
        try:
            while n < max_repeat and int(sim.step(a0)["shortest_path_sensor"]) == a0:
                n += 1
        finally:
            sim.cfg.render, sim.cfg.shortest_path_sensor = render, sensor
            sim.uv, sim.heading, sim.collided = uv, heading, collided
    return NavAction(KINDS[a0], 0 if a0 == STOP else n)


def replay(
    sim: DiscreteSim, episode: VLNEpisode, image_size: int, frames: int
) -> tuple[list, list[tuple[list[int], NavAction]]]:
    """NaVILA's recipe on a ground-truth episode: its actions merged, its frames rendered (no oracle calls)."""
    obs = sim.reset(episode)
    seen = [resize_uint8(obs["rgb"], image_size).numpy()]
    samples: list[tuple[list[int], NavAction]] = []
    for act in merge_primitives(episode.gt_actions):
        cur = len(seen) - 1
        samples.append((history_indices(cur, frames) + [cur], act))
        if act.kind == "stop":
            break
        for prim in act.primitives:
            seen.append(resize_uint8(sim.step(prim)["rgb"], image_size).numpy())
    return seen, samples


def rollout(
    sim: DiscreteSim, episode: VLNEpisode, image_size: int, frames: int, noise: float, rng: np.random.Generator, max_steps: int = 500,
    policy: Callable | None = None, continue_after_stop: bool = False,
) -> tuple[list, list[tuple[list[int], NavAction]]]:  # fmt: skip
    """One labelled rollout: (frames ``(S, S, 3)`` uint8, [(frame indices, oracle label)]).

    With ``noise == 0`` and no policy this is :func:`replay` of the episode's ground-truth actions.
    ``continue_after_stop``: a policy's stop where the oracle would not stop is labelled like any other state,
    then the oracle's action is executed instead, so the rollout goes on to the states after it.
    """
    if noise == 0 and policy is None and episode.gt_actions:
        return replay(sim, episode, image_size, frames)
    obs = sim.reset(episode)
    seen = [resize_uint8(obs["rgb"], image_size).numpy()]
    samples: list[tuple[list[int], NavAction]] = []
    steps = 0
    while steps < max_steps:
        cur = len(seen) - 1
        label = oracle_action(sim)
        samples.append((history_indices(cur, frames) + [cur], label))
        act = label
        if policy is not None and rng.random() < noise:
            act = policy(seen, episode)  # DAgger: the model acts, the oracle labels
            if continue_after_stop and act.kind == "stop" and label.kind != "stop":
                act = label  # a premature stop: its sample is recorded above; ending here would lose the rest
        elif policy is None and rng.random() < noise:
            act = NavAction(KINDS[int(rng.integers(1, 4))], 1)
        if act.kind == "stop":
            break
        for prim in act.primitives:
            obs = sim.step(prim)
            seen.append(resize_uint8(obs["rgb"], image_size).numpy())
            steps += 1
    return seen, samples


def cache_key(spec: dict) -> str:
    return hashlib.sha256(json.dumps({"v": CACHE_VERSION, **spec}, sort_keys=True).encode()).hexdigest()[:16]


def _render_shard(
    sim: DiscreteSim,
    episodes: Sequence,
    shard: list,
    d: Path,
    spec: dict,
    s: int,
    policy: Callable[[list, VLNEpisode], NavAction] | None,
) -> int:
    """Render one shard's rollouts into ``d`` (``frames.u8``, ``samples.npz``, then ``done``)."""
    d.mkdir(exist_ok=True)
    rng = np.random.default_rng([int(spec["seed"]), s])  # per shard: the same data for any number of workers
    rows, kinds, reps, instr, n_frames = [], [], [], [], 0
    with open(d / "frames.u8", "wb") as f:
        for i, lvl in shard:
            seen, samples = rollout(
                sim, episodes[i], int(spec["image_size"]), int(spec["frames"]), float(lvl), rng,
                int(spec["max_steps"]), policy, bool(spec.get("dagger_continue_after_stop", False)),
            )  # fmt: skip
            f.write(np.stack(seen).tobytes())
            for idx, lab in samples:
                rows.append([j + n_frames if j >= 0 else -1 for j in idx])
                kinds.append(lab.action_id)
                reps.append(lab.repeat)
                instr.append(i)
            n_frames += len(seen)
    np.savez(d / "samples.npz", frames=np.asarray(rows, np.int32), kind=np.asarray(kinds, np.int8),
             repeat=np.asarray(reps, np.int8), instruction=np.asarray(instr, np.int32))  # fmt: skip
    (d / "done").write_text(json.dumps({"frames": n_frames, "samples": len(rows)}))
    return len(shard)


_WORKER: dict = {}  # one render worker's state (set by its initializer)


def _worker_init(
    factory: Callable, episodes: Sequence, shards: list, root: Path, spec: dict, policy: Callable | None
) -> None:
    import torch

    torch.set_num_threads(1)
    _WORKER.update(sim=factory(), episodes=episodes, shards=shards, root=root, spec=spec, policy=policy)


def _worker_shard(s: int) -> int:
    w = _WORKER
    return _render_shard(
        w["sim"], w["episodes"], w["shards"][s], w["root"] / f"shard_{s:04d}", w["spec"], s, w["policy"]
    )


def build_cache(
    episodes: Sequence, sim_factory: Callable, root: Path, spec: dict, shard_episodes: int = 250,
    progress: bool = True, policy: Callable | None = None, workers: int = 1,
) -> list[Path]:  # fmt: skip
    """Render the samples of ``episodes`` for every noise level in ``spec['noise']``; returns the shard dirs.

    ``spec``: ``image_size``, ``frames``, ``noise`` (list of levels; one rollout per level and episode),
    ``seed``, ``max_steps`` and anything else that identifies the data (it is hashed into the directory name).
    ``workers > 1`` renders shards in that many spawned processes (``sim_factory`` must pickle, e.g. a
    ``functools.partial``; each worker has its own simulator); every shard
    is seeded by its index, so the cache is byte-identical for any number of workers. A DAgger ``policy``
    must pickle too (:class:`~spikevla_cli.vla.sft.dagger.DaggerPolicy` loads its model in each worker).
    """
    from tqdm import tqdm

    base = Path(root).expanduser()
    root = base / cache_key(spec)
    try:
        root.mkdir(parents=True, exist_ok=True)
        (root / "spec.json").write_text(json.dumps(spec, indent=1, default=str))
    except OSError as e:
        raise SpikevlaError(
            f"data.cache_dir={base}: cannot write the SFT cache there ({e.strerror})"
        ) from None
    jobs = [(i, lvl) for lvl in spec["noise"] for i in range(len(episodes))]
    shards = [jobs[k : k + shard_episodes] for k in range(0, len(jobs), shard_episodes)]
    dirs = [root / f"shard_{s:04d}" for s in range(len(shards))]
    todo = [s for s, d in enumerate(dirs) if not (d / "done").is_file()]
    bar = tqdm(total=len(jobs), disable=not progress, desc="SFT rollouts")
    bar.update(len(jobs) - sum(len(shards[s]) for s in todo))
    if workers > 1 and len(todo) > 1:
        import multiprocessing as mp

        # spawn, not fork: a forked child of a process holding an OSMesa/llvmpipe context deadlocks
        ctx = mp.get_context("spawn")
        args = (sim_factory, episodes, shards, root, spec, policy)
        with ctx.Pool(min(int(workers), len(todo)), initializer=_worker_init, initargs=args) as pool:
            for n in pool.imap_unordered(_worker_shard, todo):
                bar.update(n)
    elif todo:
        sim = sim_factory()
        for s in todo:
            bar.update(_render_shard(sim, episodes, shards[s], dirs[s], spec, s, policy))
        if hasattr(sim, "close"):
            sim.close()
    bar.close()
    return dirs


def load_shards(
    dirs: Sequence[Path], image_size: int, key: str = "data.cache_dir"
) -> tuple[list[np.ndarray], dict[str, np.ndarray]]:
    """Frames (one memmap per shard) and the samples of all shards (``shard`` column added).

    A shard is checked against its ``done`` record (frame and sample counts) and its sample rows against its
    frames, so a truncated or overwritten shard is a one-line error naming ``key`` (the cache root), not an
    index error in the middle of training.
    """
    frames, parts = [], []
    frame_bytes = image_size * image_size * 3
    for s, d in enumerate(dirs):
        where = f"{key}={d.parent.parent}: SFT cache shard {d.parent.name}/{d.name}"
        fix = f"delete {d} to render it again"
        try:
            done = json.loads((d / "done").read_text())
            smp = dict(np.load(d / "samples.npz"))
            raw = np.memmap(d / "frames.u8", dtype=np.uint8, mode="r")
            n_frames, n_samples = int(done["frames"]), int(done["samples"])
            rows = smp["frames"]
            if rows.ndim != 2 or any(len(smp[k]) != len(rows) for k in ("kind", "repeat", "instruction")):
                raise ValueError("samples.npz columns have different lengths")
        except (OSError, ValueError, KeyError, TypeError, EOFError, zipfile.BadZipFile) as e:
            raise SpikevlaError(f"{where} is unreadable ({str(e).splitlines()[0][:120]}); {fix}") from None
        if raw.size != n_frames * frame_bytes:
            raise SpikevlaError(
                f"{where} is corrupt: frames.u8 holds {raw.size} bytes, {n_frames} frames of {image_size} px need "
                f"{n_frames * frame_bytes}; {fix}"
            )
        if len(rows) != n_samples or (len(rows) and int(rows.max()) >= n_frames):
            raise SpikevlaError(
                f"{where} is corrupt: samples.npz does not match its {n_frames} frames; {fix}"
            )
        frames.append(raw.reshape(-1, image_size, image_size, 3))
        smp["shard"] = np.full(len(smp["kind"]), s, np.int32)
        parts.append(smp)
    if not parts or sum(len(p["kind"]) for p in parts) == 0:
        raise SpikevlaError("SFT data: no samples (empty training set)")
    samples = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    return frames, samples
