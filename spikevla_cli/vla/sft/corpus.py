"""The finetune stage's data (``data`` group): train/eval episodes, the tokenizer corpus, the SFT datasets.

``data=embedded``: R2R-CE-format folders of embedded houses (``data.train_dirs``: the committed benchmark
and/or larger train sets made with ``scripts/gen_embedded_vln.py``), rolled out and rendered into the SFT
cache; the eval samples come from ``data.eval_dir``/``data.eval_split`` (the committed val_unseen).
``data=vlnce``: NaVILA's annotation files (``frames``, ``q``, ``a``) over frames rendered from R2R-CE/RxR-CE
(see :mod:`spikevla_cli.vla.sft.vlnce`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from omegaconf import DictConfig, OmegaConf

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.actions import ALL_ACTIONS

if TYPE_CHECKING:
    from spikevla_cli.vla.model import NavilaVLA
    from spikevla_cli.vla.sft.dataset import SFTDataset
    from spikevla_cli.vla.sft.vlnce import VLNCEDataset


@dataclass
class EpisodeSet:
    """Episodes grouped by the folder their scenes live in (scene ids repeat across generated folders)."""

    groups: list[tuple[Path, list]] = field(default_factory=list)  # (data dir, episodes)
    annotations: list[dict] | None = None  # data=vlnce

    @property
    def episodes(self) -> list:
        if self.annotations is not None:
            return self.annotations
        return [e for _, eps in self.groups for e in eps]

    @property
    def instructions(self) -> list[str]:
        if self.annotations is not None:
            return [a["q"] for a in self.annotations]
        return [e.instruction_text for e in self.episodes]


def _embedded(
    dirs: list,
    split: str,
    limit: int | None,
    keys: tuple[str, str, str] = ("data.train_dirs", "data.split", "data.episodes"),
) -> EpisodeSet:
    """Episodes with ground-truth actions of ``split`` in ``dirs``; ``keys`` name (dirs, split, limit) in errors."""
    from spikevla_cli.vln.benchmark import resolve_path
    from spikevla_cli.vln.dataset import load_r2r

    dirs_key, split_key, limit_key = keys
    shown = "[" + ",".join(str(d) for d in dirs) + "]" if dirs_key.endswith("dirs") else str(dirs[0])
    out, left = EpisodeSet(), None if limit is None else int(limit)
    if left is not None and left < 1:
        raise SpikevlaError(f"{limit_key}={limit}: must be >= 1 (or null: all)")
    for d in dirs:
        if left == 0:
            break
        p = resolve_path(str(d))
        if not p.is_dir():
            raise SpikevlaError(f"{dirs_key}={shown}: {p} is not a directory")
        if not (p / split).is_dir():
            splits = sorted(c.name for c in p.iterdir() if c.is_dir() and c.name != "scenes")
            if splits and (p / "scenes").is_dir():  # a dataset folder, without this split
                raise SpikevlaError(f"{split_key}={split}: {p} has no {split}/ (it has: {', '.join(splits)})")
            raise SpikevlaError(
                f"{dirs_key}={shown}: {p} has no {split}/ folder (make one with scripts/gen_embedded_vln.py --out {p})"
            )
        eps, _ = load_r2r(p, split)
        eps = [e for e in eps if e.gt_actions]
        eps = eps if left is None else eps[:left]
        left = None if left is None else left - len(eps)
        if eps:
            out.groups.append((p, eps))
    if not out.episodes:
        raise SpikevlaError(f"{dirs_key}={shown}: no {split} episodes with ground-truth actions")
    return out


def load_data(data: DictConfig) -> tuple[EpisodeSet, EpisodeSet | None]:
    """(train set, eval set or None) for ``data.name``."""
    if data.name == "vlnce":
        from spikevla_cli.vla.sft.vlnce import load_annotations

        train = EpisodeSet(annotations=load_annotations(data.root, data.train_file, data.episodes))
        ev = (
            EpisodeSet(annotations=load_annotations(data.root, data.eval_file, None))
            if data.get("eval_file")
            else None
        )
        return train, ev
    train = _embedded(list(data.train_dirs), str(data.split), data.episodes)
    ev = None
    if data.get("eval_dir") and int(data.get("eval_episodes") or 0) > 0:
        ev = _embedded([data.eval_dir], str(data.eval_split), data.eval_episodes,
                       ("data.eval_dir", "data.eval_split", "data.eval_episodes"))  # fmt: skip
    return train, ev


def tokenizer_corpus(model: DictConfig, instructions: list[str]) -> list[str]:
    """Instructions + the prompt + every action sentence (repeated so their merges are learnt first)."""
    from spikevla_cli.vla.prompt import NAVILA_PROMPT

    prompt = str(model.get("prompt") or NAVILA_PROMPT).replace("{history}", "").replace("{instruction}", "")
    n = max(1, len(instructions) // 10)
    return (
        list(instructions)
        + [p for p in prompt.split("<image>") if p.strip()] * n
        + [a.text() for a in ALL_ACTIONS] * n
    )


def dagger_policies(value: object) -> list[str]:
    """``data.dagger.policy`` as a list of VLA dirs: one path (a round adds its own policy's rollouts) or a list
    (DAgger proper: the rollouts of every earlier round's policy, aggregated)."""
    if not value:
        return []
    return [str(value)] if isinstance(value, str) else [str(v) for v in value]


def _dagger_jobs(cfg: DictConfig, episodes: EpisodeSet) -> list[tuple]:
    """``data.dagger``: (root, episodes, spec extras, policy) for the first ``episodes`` train episodes, per
    policy. Each policy's rollouts have their own cache key (its fingerprint), so an earlier round's rollouts
    are loaded from the cache, not rendered again, when the settings are the same."""
    dg = cfg.data.get("dagger")
    if not dg:
        return []
    from spikevla_cli.vla.sft.dagger import DaggerPolicy, fingerprint
    from spikevla_cli.vln.benchmark import resolve_path

    jobs = []
    for value in dagger_policies(dg.get("policy")):
        path = resolve_path(value)  # the stage's check() refused a missing directory
        policy = DaggerPolicy(path, int(cfg.model.frames), int(cfg.model.image_size))
        extra = {
            "noise": [float(dg.beta)],
            "max_steps": int(dg.max_steps),
            "dagger_policy": fingerprint(path),
        }
        if dg.get("continue_after_stop"):  # only in the key when on: caches of earlier rounds keep their keys
            extra["dagger_continue_after_stop"] = True
        left = None if dg.get("episodes") is None else int(dg.episodes)
        for root, eps in episodes.groups:
            eps = eps if left is None else eps[:left]
            left = None if left is None else left - len(eps)
            if eps:
                jobs.append((root, eps, extra, policy))
            if left == 0:
                break
    return jobs


def _augment(d: DictConfig, train: bool) -> tuple[int, int, bool]:
    """(stop duplicates, turn duplicates, mirror) of the train set; the eval set is never augmented."""
    if not train:
        return 1, 1, False
    return int(d.stop_duplicates), int(d.get("turn_duplicates") or 1), bool(d.get("mirror", False))


def sft_dataset(
    cfg: DictConfig, episodes: EpisodeSet, vla: NavilaVLA, train: bool
) -> SFTDataset | VLNCEDataset:
    """The SFT dataset of a split; embedded episodes are rendered into the cache first (once)."""
    from spikevla_cli.vla.sft.dataset import SFTDataset

    d = cfg.data
    if d.name == "vlnce":
        from spikevla_cli.vla.sft.vlnce import VLNCEDataset

        return VLNCEDataset(episodes.annotations, d.root, vla, *_augment(d, train))
    from functools import partial

    from spikevla_cli.vla.sft.cache import build_cache, load_shards
    from spikevla_cli.vln.embedded.sim import DiscreteSim, SimConfig

    s = d.sensor
    sim_cfg = SimConfig(forward_step=float(s.forward_step), turn_angle=float(s.turn_angle), radius=float(s.radius),
                        sensor_height=float(s.position_y), width=int(s.width), height=int(s.height),
                        hfov=float(s.hfov), render=True,
                        # the oracle's planning graph exists only with the sensor on (noisy rollouts need it)
                        shortest_path_sensor=train and (any(float(x) > 0 for x in d.noise)
                                                        or bool(dagger_policies((d.get("dagger") or {}).get("policy")))))  # fmt: skip
    jobs = [(root, eps, {}, None) for root, eps in episodes.groups]
    if train:
        jobs += _dagger_jobs(cfg, episodes)
    dirs, instructions, shard_group = [], [], []
    for g, (root, eps, extra, policy) in enumerate(jobs):
        spec = {
            "data_dir": str(root.resolve()),
            "split": str(d.split if train else d.eval_split),
            "episodes": [e.episode_id for e in eps],
            "image_size": int(cfg.model.image_size),
            "frames": int(cfg.model.frames),
            "noise": list(d.noise) if train else [0.0],
            "seed": int(cfg.seed),
            "max_steps": int(d.max_steps),
            "sensor": OmegaConf.to_container(s, resolve=True),
            **extra,
        }
        shards = build_cache(eps, partial(DiscreteSim, root / "scenes", sim_cfg), Path(str(d.cache_dir)),
                             spec, int(d.shard_episodes), bool(cfg.progress), policy=policy,
                             workers=int(d.get("render_workers") or 1))  # fmt: skip
        dirs += shards
        shard_group += [g] * len(shards)
        instructions.append([e.instruction_text for e in eps])
    frames, samples = load_shards(dirs, int(cfg.model.image_size))
    # instruction indices are per group: make them global
    offsets = np.cumsum([0] + [len(x) for x in instructions])
    samples["instruction"] = samples["instruction"] + offsets[np.asarray(shard_group)[samples["shard"]]]
    flat = [t for x in instructions for t in x]
    limit = None if train else d.get("eval_samples")
    stops, turns, mirror = _augment(d, train)
    ds = SFTDataset(frames, samples, flat, vla, stops, limit, int(cfg.seed), turns, mirror)
    dagger = np.asarray([j[3] is not None for j in jobs])[np.asarray(shard_group)[samples["shard"]]]
    ds.dagger_samples = int(dagger[ds.index].sum())  # DAgger decision points (with their stop duplicates)
    return ds
