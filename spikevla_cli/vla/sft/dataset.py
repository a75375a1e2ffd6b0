"""Torch dataset and collator over the SFT cache: NaVILA prompt + frames -> (input_ids, labels, pixel_values).

Loss only on the answer: labels are ``IGNORE`` on the prompt and the image positions, the answer's token ids
(EOS included) elsewhere. Stop samples can be duplicated (NaVILA's augmentation: RxR stops 5x), turn samples too
(the oracle's labels are ~60 % forward, and a model trained on them answers "forward" almost always).

Mirroring (``mirror=True``) adds a left-right mirrored copy of every sample: every frame flipped horizontally,
"left" and "right" swapped in the instruction and in the action. A mirrored house is as plausible as the
original and the oracle's mirrored path is the shortest path in it, so the copy is a correct sample that
forces the two turn directions to be learnt from the same evidence.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import torch

from spikevla_cli.vla.actions import KINDS, MIRRORED, NavAction
from spikevla_cli.vla.prompt import IGNORE, answer_ids, build_ids, mirror_text

if TYPE_CHECKING:
    from spikevla_cli.vla.model import NavilaVLA

_MIRROR_KIND = np.array([KINDS.index(MIRRORED.get(k, k)) for k in KINDS])  # kind id -> its mirrored kind id


class SFTDataset(torch.utils.data.Dataset):
    """Samples of :func:`~spikevla_cli.vla.sft.cache.load_shards`; item = one decision point."""

    def __init__(self, frames: list[np.ndarray], samples: dict, instructions: Sequence[str], vla: NavilaVLA,
                 stop_duplicates: int = 1, limit: int | None = None, seed: int = 0,
                 turn_duplicates: int = 1, mirror: bool = False):  # fmt: skip
        self.frames, self.s = frames, samples
        index = np.arange(len(samples["kind"]))
        kind = samples["kind"]
        stops = index[kind == KINDS.index("stop")]
        turns = index[(kind == KINDS.index("left")) | (kind == KINDS.index("right"))]
        index = np.concatenate(
            [index] + [stops] * max(0, int(stop_duplicates) - 1) + [turns] * max(0, int(turn_duplicates) - 1)
        )
        mirrored = np.zeros(len(index), bool)
        if mirror:  # a mirrored copy of every (duplicated) sample
            index, mirrored = np.concatenate([index, index]), np.concatenate([mirrored, ~mirrored])
        if limit is not None and limit < len(index):  # a fixed random subset (eval sets)
            pick = np.sort(np.random.default_rng(seed).choice(len(index), int(limit), replace=False))
            index, mirrored = index[pick], mirrored[pick]
        self.index, self.mirrored = index, mirrored
        self.size = frames[0].shape[1]
        tok, meta = vla.tokenizer, vla.meta
        texts = dict(enumerate(instructions))
        self._prompt = {i: vla.expand(build_ids(tok, meta.prompt, t, meta.frames)) for i, t in texts.items()}
        self._prompt_m = (
            {
                i: vla.expand(build_ids(tok, meta.prompt, mirror_text(t), meta.frames))
                for i, t in texts.items()
            }
            if mirror
            else {}
        )
        self._answers = {}
        for k in range(len(KINDS)):
            for r in range(0, 4):
                self._answers[(k, r)] = answer_ids(tok, NavAction(KINDS[k], r).text())

    def __len__(self) -> int:
        return len(self.index)

    @property
    def max_length(self) -> int:
        """Tokens of the longest sample (longest prompt + longest answer): must fit the LLM's positions."""
        return max(map(len, self._prompt.values())) + max(map(len, self._answers.values()))

    def kind_counts(self) -> dict[str, int]:
        k = self.s["kind"][self.index].astype(int)
        k = np.where(self.mirrored, _MIRROR_KIND[k], k)
        return {name: int((k == i).sum()) for i, name in enumerate(KINDS)}

    def _kind(self, i: int) -> int:
        k = int(self.s["kind"][int(self.index[i])])
        return int(_MIRROR_KIND[k]) if self.mirrored[i] else k

    def __getitem__(self, i: int) -> dict:
        j, m = int(self.index[i]), bool(self.mirrored[i])
        shard, idx = int(self.s["shard"][j]), self.s["frames"][j]
        pix = np.zeros((len(idx), self.size, self.size, 3), np.uint8)  # black padding where idx < 0
        ok = idx >= 0
        pix[ok] = self.frames[shard][idx[ok]]
        if m:
            pix = np.ascontiguousarray(pix[:, :, ::-1])  # (frames, H, W, C): flip W
        prompt = (self._prompt_m if m else self._prompt)[int(self.s["instruction"][j])]
        kind = self._kind(i)
        ans = self._answers[(kind, int(self.s["repeat"][j]))]
        return {
            "input_ids": prompt + ans,
            "labels": [IGNORE] * len(prompt) + ans,
            "pixel_values": torch.from_numpy(pix),
            "kind": kind,
        }


class Collator:
    """Right-pads ``input_ids`` (pad id), ``labels`` (IGNORE) and builds the attention mask."""

    def __init__(self, pad_id: int):
        self.pad_id = int(pad_id)

    def __call__(self, batch: list[dict]) -> dict:
        n = max(len(b["input_ids"]) for b in batch)
        ids = torch.full((len(batch), n), self.pad_id, dtype=torch.long)
        labels = torch.full((len(batch), n), IGNORE, dtype=torch.long)
        mask = torch.zeros((len(batch), n), dtype=torch.long)
        for r, b in enumerate(batch):
            k = len(b["input_ids"])
            ids[r, :k] = torch.tensor(b["input_ids"])
            labels[r, :k] = torch.tensor(b["labels"])
            mask[r, :k] = 1
        return {"input_ids": ids, "labels": labels, "attention_mask": mask,
                "pixel_values": torch.stack([b["pixel_values"] for b in batch]),
                "kind": torch.tensor([b["kind"] for b in batch])}  # fmt: skip
