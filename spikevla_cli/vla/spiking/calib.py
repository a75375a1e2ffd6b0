"""Calibration prompts of SpikeVLA (vla/spiking/convert.py): frames + instruction of *train* episodes, never the
evaluated split, as ``[{"frames": (F, S, S, 3) uint8, "ids": prompt ids, "episode": k}]``, and the LLM
calibration batches built from them (``inputs_embeds`` with the frames' tokens, ``modality_mask``).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np
import torch

from spikevla_cli.errors import SpikevlaError

if TYPE_CHECKING:
    from spikevla_cli.vla.model import NavilaVLA


def calibration_samples(
    vla: NavilaVLA, cal: Mapping, eval_split: str | None = None, extra: int = 0
) -> list[dict]:
    """[{"frames": (F, S, S, 3) uint8, "ids": prompt ids, "episode": k}] from ground-truth replays of the first
    ``calibration.episodes`` (+ ``extra`` held-out ones, ``episode`` >= episodes) train episodes."""
    from spikevla_cli.vla.prompt import build_ids
    from spikevla_cli.vla.sft.cache import replay
    from spikevla_cli.vln.benchmark import resolve_path
    from spikevla_cli.vln.dataset import load_r2r
    from spikevla_cli.vln.embedded.sim import DiscreteSim, SimConfig

    if cal.get(
        "annotations"
    ):  # full scale: NaVILA-format train annotations over rendered R2R-CE/RxR-CE frames
        return _annotation_samples(vla, cal, extra)
    split, n = str(cal.get("split", "train")), int(cal.get("episodes", 8))
    if eval_split is not None and split == str(eval_split):
        raise SpikevlaError(
            f"agent.calibration.split={split}: must differ from the evaluated split {eval_split}"
        )
    root = resolve_path(str(cal.get("data_dir", "data/vln/embedded")))
    if not (root / split).is_dir():
        raise SpikevlaError(f"agent.calibration.data_dir={root}: has no {split}/ split")
    eps = [e for e in load_r2r(root, split)[0] if e.gt_actions][: n + int(extra)]
    if not eps:
        raise SpikevlaError(f"agent.calibration.episodes={n}: {root}/{split} has no episodes with actions")
    px, meta = int(cal.get("image_px", 96)), vla.meta
    sim = DiscreteSim(
        root / "scenes", SimConfig(width=px, height=px, render=True, shortest_path_sensor=False)
    )
    black = np.zeros((meta.image_size, meta.image_size, 3), np.uint8)
    out = []
    try:
        for j, ep in enumerate(eps):
            seen, samples = replay(sim, ep, meta.image_size, meta.frames)
            ids = build_ids(vla.tokenizer, meta.prompt, ep.instruction_text, meta.frames)
            pick = np.unique(np.linspace(0, len(samples) - 1, int(cal.get("samples_per_episode", 4))).round())
            for k in pick.astype(int):
                frames = np.stack([seen[i] if i >= 0 else black for i in samples[k][0]])
                out.append({"frames": torch.from_numpy(frames), "ids": ids, "episode": j})
    finally:
        if hasattr(sim, "close"):
            sim.close()
    return out


def _annotation_samples(vla: NavilaVLA, cal: Mapping, extra: int) -> list[dict]:
    """``agent.calibration.annotations=<dir>``: the first records of ``<dir>/<calibration.annotation_file>``
    (data=vlnce's schema: q, a, frames), ``samples_per_episode`` records per "episode"."""
    from spikevla_cli.vla.prompt import build_ids, history_indices
    from spikevla_cli.vla.sft.vlnce import VLNCEDataset, load_annotations

    per, n = int(cal.get("samples_per_episode", 4)), int(cal.get("episodes", 8)) + int(extra)
    root = cal["annotations"]
    recs = load_annotations(root, str(cal.get("annotation_file", "train.json")), n * per)
    ds, meta, out = VLNCEDataset(recs, root, vla), vla.meta, []
    for i, r in enumerate(recs):
        idx = history_indices(len(r["frames"]) - 1, meta.frames) + [len(r["frames"]) - 1]
        black = np.zeros((meta.image_size, meta.image_size, 3), np.uint8)
        frames = np.stack([ds._image(r["frames"][j]) if j >= 0 else black for j in idx])
        out.append({"frames": torch.from_numpy(frames), "episode": i // per,
                    "ids": build_ids(vla.tokenizer, meta.prompt, str(r["q"]), meta.frames)})  # fmt: skip
    return out


@torch.no_grad()
def llm_batches(vla: NavilaVLA, samples: list[dict]) -> list[dict]:
    """Spike-L / GPTQ calibration batches: inputs_embeds with the frames' tokens, the visual-position mask."""
    from spikevla_cli.vla.prompt import IMAGE_ID

    out = []
    for s in samples:
        x = torch.tensor([vla.expand(s["ids"])], device=vla.device)
        emb = vla.embed(x, vla.encode_frames(s["frames"]))
        out.append(
            {"inputs_embeds": emb, "attention_mask": torch.ones_like(x), "modality_mask": x == IMAGE_ID}
        )
    return out
