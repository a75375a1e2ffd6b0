"""scripts/vla_diagnose.py: the frame ablations change only the frames, greedy answers are counted per label."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import torch

from spikevla_cli.vla.sft.dataset import Collator, SFTDataset

_SPEC = importlib.util.spec_from_file_location(
    "vla_diagnose", Path(__file__).resolve().parents[2] / "scripts" / "vla_diagnose.py"
)
diag = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(diag)


def _dataset(vla, frames: np.ndarray) -> SFTDataset:
    m = 6
    samples = {"frames": np.tile(np.array([-1, 0, 1, 2], np.int32), (m, 1)),
               "kind": np.array([1, 2, 3, 0, 1, 1], np.int8), "repeat": np.array([1, 2, 3, 0, 1, 2], np.int8),
               "instruction": np.zeros(m, np.int32), "shard": np.zeros(m, np.int32)}  # fmt: skip
    return SFTDataset([frames], samples, ["Go to the kitchen."], vla)


def test_frame_modes(tiny_vla) -> None:
    g = np.random.default_rng(0)
    ds = _dataset(tiny_vla, g.integers(0, 256, (3, 32, 32, 3), dtype=np.uint8))
    batch = Collator(tiny_vla.tokenizer.pad_token_id)([ds[i] for i in range(len(ds))])
    with torch.no_grad():
        own = tiny_vla(**batch)
    real = diag.teacher_forced(tiny_vla, batch, "real")
    assert real["loss"] == round(float(own["loss"]), 4)
    assert real["action_accuracy"] == round(float(own["logits"][:, 0].mean()), 3)
    assert diag.teacher_forced(tiny_vla, batch, "black")["loss"] != real["loss"]  # the frames reach the loss
    # all samples share the same frames: shuffling them across samples changes nothing
    assert diag.teacher_forced(tiny_vla, batch, "shuffled") == real
    black = _dataset(tiny_vla, np.zeros((3, 32, 32, 3), np.uint8))
    bb = Collator(tiny_vla.tokenizer.pad_token_id)([black[i] for i in range(len(black))])
    assert diag.teacher_forced(tiny_vla, bb, "black") == diag.teacher_forced(tiny_vla, bb, "real")


def test_greedy_confusion_counts_every_sample(tiny_vla) -> None:
    ds = _dataset(tiny_vla, np.zeros((3, 32, 32, 3), np.uint8))
    out = diag.greedy(tiny_vla, ds, ["Go to the kitchen."])
    rows = out["confusion"]
    assert sum(sum(r.values()) for r in rows.values()) == len(ds)
    assert {t: sum(r.values()) for t, r in rows.items()} == {"stop": 1, "forward": 3, "left": 1, "right": 1}
    assert sum(n for _, _, n in out["top_pairs"]) == len(ds)
