#!/usr/bin/env python
"""Spike-L settings vs the ANN on a random tiny Llama (the tiny VLA's LLM shape), beside the INT4 baselines.

    python scripts/spike_l_ablation.py [--hidden 256] [--layers 4] [--json]

Same model, calibration and evaluation inputs (visual tokens + text, held-out seeds) for every row. Columns:
relative logit MSE vs the ANN, next-token (argmax) agreement with the ANN, energy per sequence (preset
`paper`), fraction of additions, memory, firing rate and mean merged steps per channel (block mean).
Random weights: these are conversion-error numbers, not task accuracy (that needs the trained VLA).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import torch
from transformers import LlamaConfig, LlamaForCausalLM

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_spike_l import _inputs  # noqa: E402

from spikevla_cli.snn.spike_l import SpikeLConfig, ann_layer_stats, convert_llm, energy, memory_mb, recording  # noqa: E402
from spikevla_cli.snn.spike_l.quant import int4_memory_mb, quantize_int4  # noqa: E402

ROWS = [
    ("T=8 L=4 (T'=2)", dict(timesteps=8, merge_window=4)),
    ("T=16 L=8 (T'=2, default)", dict()),
    ("T=16 L=4 (T'=4)", dict(timesteps=16, merge_window=4)),
    ("T=32 L=16 (T'=2)", dict(timesteps=32, merge_window=16)),
    ("default, salient 0", dict(salient_fraction=0.0)),
    ("default, salient 0.2", dict(salient_fraction=0.2)),
    ("default, allocation shared", dict(allocation="shared")),
    ("default, allocation within", dict(allocation="within")),
    ("default, second_order off (RTN W4)", dict(second_order="off")),
    ("default, fp weights", dict(weight_bits=None)),
    ("default, alpha 0.95 (leak)", dict(alpha=0.95)),
]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hidden", type=int, default=256)
    ap.add_argument("--layers", type=int, default=4)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(0)
    cfg = LlamaConfig(hidden_size=args.hidden, intermediate_size=4 * args.hidden, num_hidden_layers=args.layers,
                      num_attention_heads=max(1, args.hidden // 64), vocab_size=1024)  # fmt: skip
    ann = LlamaForCausalLM(cfg).eval()
    cal = [_inputs(ann, 2, 128, 48, s) for s in range(4)]
    test = [_inputs(ann, 2, 128, 48, 1000 + s) for s in range(2)]
    with torch.no_grad():
        refs = [ann(inputs_embeds=t["inputs_embeds"]).logits for t in test]
    e_ann = energy(ann_layer_stats(ann, test[0]))
    rows = [{"row": "ANN (fp32)", "rel_mse": 0.0, "agree": 1.0, "energy_j": e_ann["energy_j"],
             "addition_fraction": 0.0, "mem_mb": memory_mb(ann)}]  # fmt: skip

    def score(model, kw):
        mse, agree = 0.0, 0.0
        with torch.no_grad():
            for t, r in zip(test, refs, strict=True):
                out = model(inputs_embeds=t["inputs_embeds"], **kw(t)).logits
                mse += float((out - r).pow(2).mean() / r.pow(2).mean()) / len(test)
                agree += float((out.argmax(-1) == r.argmax(-1)).float().mean()) / len(test)
        return mse, agree

    for name, kw in ROWS:
        snn = convert_llm(ann, cal, SpikeLConfig(**kw))
        mse, agree = score(snn, lambda t: {"modality_mask": t["modality_mask"]})
        with recording(snn) as rec, torch.no_grad():
            snn(**test[0])
        e = energy(rec.layer_stats())
        blocks = rec.block_stats()
        rows.append({"row": f"Spike-L {name}", "rel_mse": mse, "agree": agree, "energy_j": e["energy_j"],
                     "addition_fraction": e["addition_fraction"], "mem_mb": memory_mb(snn),
                     "firing_rate": sum(b["firing_rate"] for b in blocks) / len(blocks),
                     "mean_steps": sum(b["mean_steps"] for b in blocks) / len(blocks)})  # fmt: skip
    for method in ("int4_rtn", "int4_gptq"):
        q = quantize_int4(ann, method, cal)
        mse, agree = score(q, lambda t: {})
        rows.append({"row": f"INT4 {method[5:].upper()} (W4A16)", "rel_mse": mse, "agree": agree,
                     "energy_j": e_ann["energy_j"], "addition_fraction": 0.0, "mem_mb": int4_memory_mb(q)})  # fmt: skip
    print(
        "| row | rel. logit MSE | next-token agreement | energy (J/seq) | additions | mem (MB) | firing rate | mean steps |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        fr = f"{r['firing_rate']:.3f}" if "firing_rate" in r else "-"
        ms = f"{r['mean_steps']:.3f}" if "mean_steps" in r else "-"
        print(f"| {r['row']} | {r['rel_mse']:.4f} | {r['agree']:.3f} | {r['energy_j']:.3e} | "
              f"{r['addition_fraction']:.3f} | {r['mem_mb']:.2f} | {fr} | {ms} |")  # fmt: skip
    if args.json:
        print(json.dumps({"rows": rows}))


if __name__ == "__main__":
    main()
