"""Torch dataset and collator over the SFT cache: NaVILA prompt + frames -> (input_ids, labels, pixel_values).

Loss only on the answer: labels are ``IGNORE`` on the prompt and the image positions, the answer's token ids
(EOS included) elsewhere. Stop samples can be duplicated (NaVILA's augmentation: RxR stops 5x).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import torch

from spikevla_cli.vla.actions import KINDS, NavAction
from spikevla_cli.vla.prompt import IGNORE, answer_ids, build_ids


class SFTDataset(torch.utils.data.Dataset):
    """Samples of :func:`~spikevla_cli.vla.sft_data.load_shards`; item = one decision point."""

    def __init__(self, frames: list[np.ndarray], samples: dict, instructions: Sequence[str], vla,
                 stop_duplicates: int = 1, limit: int | None = None, seed: int = 0):  # fmt: skip
        self.frames, self.s = frames, samples
        index = np.arange(len(samples["kind"]))
        stops = index[samples["kind"] == KINDS.index("stop")]
        index = np.concatenate([index] + [stops] * max(0, int(stop_duplicates) - 1))
        if limit is not None and limit < len(index):  # a fixed random subset (eval sets)
            index = np.sort(np.random.default_rng(seed).choice(index, int(limit), replace=False))
        self.index = index
        self.size = frames[0].shape[1]
        tok, meta = vla.tokenizer, vla.meta
        self._prompt = {
            i: vla.expand(build_ids(tok, meta.prompt, t, meta.frames)) for i, t in enumerate(instructions)
        }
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
        k = self.s["kind"][self.index]
        return {name: int((k == i).sum()) for i, name in enumerate(KINDS)}

    def __getitem__(self, i: int) -> dict:
        j = int(self.index[i])
        shard, idx = int(self.s["shard"][j]), self.s["frames"][j]
        pix = np.zeros((len(idx), self.size, self.size, 3), np.uint8)  # black padding where idx < 0
        ok = idx >= 0
        pix[ok] = self.frames[shard][idx[ok]]
        prompt = self._prompt[int(self.s["instruction"][j])]
        ans = self._answers[(int(self.s["kind"][j]), int(self.s["repeat"][j]))]
        return {
            "input_ids": prompt + ans,
            "labels": [IGNORE] * len(prompt) + ans,
            "pixel_values": torch.from_numpy(pix),
            "kind": int(self.s["kind"][j]),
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
