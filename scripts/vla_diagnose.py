"""What a VLA checkpoint has learnt, on the finetune eval samples (val_unseen decision points, oracle states).

1. Teacher-forced loss / action accuracy with the real frames, black frames, frames of another sample (shuffled
   within the set) and black history with the real current frame: how much the answer depends on the images.
2. Greedy answers (as in closed loop) against the labels: the kind confusion matrix and the most common
   (label, answer) pairs, which shows a model that collapsed onto the majority action.

python scripts/vla_diagnose.py [--checkpoint data/checkpoints/vla_embedded] [--json] [finetune overrides ...]
The overrides pick the eval samples exactly as `spikevla finetune` does (e.g. data.eval_episodes=30).
"""

from __future__ import annotations

import argparse
import collections
import json
import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from spikevla_cli.errors import SpikevlaError  # noqa: E402

FRAME_MODES = ("real", "black", "shuffled", "black_history")


def teacher_forced(vla, batch: dict, mode: str, seed: int = 0) -> dict:
    pv = batch["pixel_values"].clone()
    if mode == "black":
        pv.zero_()
    elif mode == "shuffled":
        pv = pv[torch.randperm(len(pv), generator=torch.Generator().manual_seed(seed))]
    elif mode == "black_history":
        pv[:, :-1] = 0
    with torch.no_grad():
        out = vla(**{**batch, "pixel_values": pv})
    correct, kind = out["logits"][:, 0], out["logits"][:, 1].long()
    from spikevla_cli.vla.actions import KINDS

    per = {k: round(float(correct[kind == i].mean()), 3) for i, k in enumerate(KINDS) if (kind == i).any()}
    return {"loss": round(float(out["loss"]), 4), "action_accuracy": round(float(correct.mean()), 3), **per}


def greedy(vla, ds, instructions: list[str]) -> dict:
    from spikevla_cli.vla.actions import KINDS, parse_action
    from spikevla_cli.vla.prompt import build_ids

    conf, pairs = collections.Counter(), collections.Counter()
    for i in range(len(ds)):
        j, item = int(ds.index[i]), ds[i]
        with torch.no_grad():
            visual = vla.encode_frames(item["pixel_values"])
        ids = build_ids(
            vla.tokenizer, vla.meta.prompt, instructions[int(ds.s["instruction"][j])], vla.meta.frames
        )
        got = parse_action(vla.answer(ids, visual))
        label = (KINDS[int(ds.s["kind"][j])], int(ds.s["repeat"][j]))
        conf[(label[0], got.kind)] += 1
        pairs[(f"{label[0]} {label[1]}", f"{got.kind} {got.repeat}")] += 1
    return {"confusion": {t: {p: conf[(t, p)] for p in KINDS} for t in KINDS},
            "top_pairs": [[t, p, n] for (t, p), n in pairs.most_common(10)]}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", default="data/checkpoints/vla_embedded")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--json", action="store_true", help="one JSON line only")
    ap.add_argument("overrides", nargs="*")
    a = ap.parse_args()
    torch.set_num_threads(a.threads)
    from hydra import compose, initialize_config_module

    from spikevla_cli.vla.model import NavilaVLA
    from spikevla_cli.vla.sft import corpus
    from spikevla_cli.vla.sft.dataset import Collator

    with initialize_config_module("spikevla_cli.conf.finetune", version_base=None):
        cfg = compose("finetune", overrides=["progress=false", *a.overrides])
    vla = NavilaVLA.from_pretrained(a.checkpoint, key="--checkpoint")
    _, ev = corpus.load_data(cfg.data)
    if ev is None:
        raise SpikevlaError("data.eval_episodes=0: no eval samples to diagnose")
    ds = corpus.sft_dataset(cfg, ev, vla, train=False)
    batch = Collator(vla.tokenizer.pad_token_id)([ds[i] for i in range(len(ds))])
    out = {"checkpoint": a.checkpoint, "samples": len(ds),
           "teacher_forced": {m: teacher_forced(vla, batch, m) for m in FRAME_MODES},
           **greedy(vla, ds, ev.instructions)}  # fmt: skip
    if not a.json:
        for m, r in out["teacher_forced"].items():
            print(f"frames={m:14s} {r}")
        for t, row in out["confusion"].items():
            print(f"label {t:8s} -> greedy {row}")
    print(json.dumps(out))


if __name__ == "__main__":
    try:
        main()
    except SpikevlaError as e:
        sys.exit(f"vla_diagnose: error: {e}")
