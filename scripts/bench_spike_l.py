#!/usr/bin/env python
"""Spike-L simulation cost: wall time of one spiking LLM forward over the ANN's (target ratio <= 2.0).

    python scripts/bench_spike_l.py [--frames 8] [--tokens-per-frame 1] [--text-tokens 37] [--hidden 128]
        [--intermediate 352] [--heads 4] [--layers 4] [--vocab 2048] [--batches 1 8] [--repeats 7] [--threads 1]
        [--timesteps 16] [--merge-window 8] [--salient-fraction 0.1] [--json]

A random LlamaForCausalLM built from config (the defaults are the shipped embedded VLA's LLM shape and sequence:
width 128, MLP 352, 4 heads, 4 layers, 2,048 tokens; 8 frames x 1 visual token, then 37 text tokens = 45, the
median prompt of data/checkpoints/vla_embedded over the val_unseen instructions; NaVILA's token layout; the
checkpoint before 2026-12-17 had 4 tokens per frame and 88 positions: --tokens-per-frame 4 --text-tokens 56)
is converted with conf/spike_l/default.yaml's settings on 4 calibration batches, then the ANN forward and the
spiking forward (the same call, with the modality mask) are timed interleaved in ONE process, so load from
other processes hits both alike; medians.
With --json the last line is a JSON object with ``ratio`` (median times, the worst of the batch sizes), one ratio
per batch, ``ratio_min_b*`` (fastest over fastest run) and ``ratio_cpu`` (thread CPU time instead of wall time):
both less sensitive to other jobs on shared cores.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

import torch
import yaml
from transformers import LlamaConfig, LlamaForCausalLM

from spikevla_cli.snn.alloc import keep_freed_memory
from spikevla_cli.snn.spike_l import SpikeLConfig, convert_llm

CONF = Path(__file__).resolve().parents[1] / "conf" / "spike_l" / "default.yaml"


def _inputs(model, batch: int, n_vis: int, n_txt: int, seed: int) -> dict:
    """inputs_embeds = [visual tokens (random, embedding scale), text token embeddings], and the modality mask."""
    g = torch.Generator().manual_seed(seed)
    emb = model.get_input_embeddings().weight
    ids = torch.randint(0, emb.shape[0], (batch, n_txt), generator=g)
    vis = torch.randn(batch, n_vis, emb.shape[1], generator=g) * emb.std()
    mask = torch.zeros(batch, n_vis + n_txt, dtype=torch.bool)
    mask[:, :n_vis] = True
    with torch.no_grad():
        embeds = torch.cat([vis, emb[ids]], 1)
    return {"inputs_embeds": embeds, "modality_mask": mask}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=8)
    ap.add_argument("--tokens-per-frame", type=int, default=1)
    ap.add_argument("--text-tokens", type=int, default=37)
    ap.add_argument("--hidden", type=int, default=128)
    ap.add_argument("--layers", type=int, default=4)
    ap.add_argument("--intermediate", type=int, default=352, help="MLP width (0: 4 x hidden)")
    ap.add_argument("--heads", type=int, default=4, help="attention heads (0: hidden / 64)")
    ap.add_argument("--vocab", type=int, default=2048)
    ap.add_argument("--batches", type=int, nargs="+", default=[1, 8])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--timesteps", type=int)
    ap.add_argument("--merge-window", type=int)
    ap.add_argument("--salient-fraction", type=float)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    keep_freed_memory()
    settings = yaml.safe_load(CONF.read_text())
    for key in ("timesteps", "merge_window", "salient_fraction"):
        if getattr(args, key) is not None:
            settings[key] = getattr(args, key)
    cfg = SpikeLConfig.from_mapping(settings)
    torch.manual_seed(0)
    llm_cfg = LlamaConfig(
        hidden_size=args.hidden,
        intermediate_size=args.intermediate or 4 * args.hidden,
        num_hidden_layers=args.layers,
        num_attention_heads=args.heads or max(1, args.hidden // 64),
        vocab_size=args.vocab,
    )
    ann = LlamaForCausalLM(llm_cfg).eval()
    n_vis, n_txt = args.frames * args.tokens_per_frame, args.text_tokens
    cal = [_inputs(ann, 2, n_vis, n_txt, seed) for seed in range(4)]
    t0 = time.perf_counter()
    snn = convert_llm(ann, cal, cfg)
    convert_s = time.perf_counter() - t0

    def timed(fn) -> tuple[float, float]:
        """(wall, this thread's CPU time) of one call: CPU time is what preemption by other jobs leaves out."""
        t, c = time.perf_counter(), time.thread_time()
        with torch.no_grad():
            fn()
        return time.perf_counter() - t, time.thread_time() - c

    result = {"seq_len": n_vis + n_txt, "hidden": args.hidden, "layers": args.layers, "threads": args.threads,
              "timesteps": cfg.timesteps, "merge_window": cfg.merge_window, "merged_steps": cfg.merged_steps,
              "salient_fraction": cfg.salient_fraction, "convert_s": convert_s}  # fmt: skip
    ratios = []
    for b in args.batches:
        x = _inputs(ann, b, n_vis, n_txt, 100 + b)
        plain = {"inputs_embeds": x["inputs_embeds"]}
        ann_fn = lambda p=plain: ann(**p, use_cache=False)  # noqa: E731
        snn_fn = lambda x=x: snn(**x, use_cache=False)  # noqa: E731
        timed(ann_fn), timed(snn_fn)  # warm-up
        t_ann, t_snn, c_ann, c_snn = [], [], [], []
        for _ in range(args.repeats):
            for fn, wall, cpu in ((ann_fn, t_ann, c_ann), (snn_fn, t_snn, c_snn)):
                w, c = timed(fn)
                wall.append(w)
                cpu.append(c)
        a, s = statistics.median(t_ann), statistics.median(t_snn)
        result[f"ratio_cpu_b{b}"] = statistics.median(c_snn) / statistics.median(c_ann)
        ratios.append(s / a)
        result[f"t_ann_b{b}_s"], result[f"t_snn_b{b}_s"], result[f"ratio_b{b}"] = a, s, s / a
        result[f"ratio_min_b{b}"] = min(t_snn) / min(
            t_ann
        )  # least-disturbed runs: robust on a loaded machine
        spread = f"(spread {min(t_snn) / max(t_ann):.2f}-{max(t_snn) / min(t_ann):.2f})"
        print(f"batch {b}: t_ANN {a * 1e3:.1f} ms  t_SNN {s * 1e3:.1f} ms  ratio {s / a:.3f} {spread}  "
              f"min/min {min(t_snn) / min(t_ann):.3f}  cpu-time ratio {result[f'ratio_cpu_b{b}']:.3f}")  # fmt: skip
    result["ratio"] = max(ratios)
    result["ratio_cpu"] = max(result[f"ratio_cpu_b{b}"] for b in args.batches)
    print(f"ratio (worst batch) {result['ratio']:.3f}  (target <= 2.0)")
    if args.json:
        print(json.dumps(result))


if __name__ == "__main__":
    main()
