#!/usr/bin/env python
"""Per-call cost of the compiled time recurrences (spikevla_cli/snn/fused.py) against the torch loops they stand for.

    python scripts/bench_fused.py [--timesteps 8] [--repeats 7] [--json]

Two wires of T+1 slots: the small tower's MLP-sized (8, 65, 96) slot and a 224 px ViT's attention maps
(8, 3, 197, 197). For each of the MT neuron (per-channel thresholds), the running means and their inverse:
median ms of the compiled loop and of the torch code (the same call with the compiled loops switched off), 1 thread,
interleaved. With --json the last line is a JSON object of those medians and their ratios.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import torch

from spikevla_cli.snn import fused, neuron
from spikevla_cli.snn import timecode as tc


def _ms(fn, calls: int) -> float:  # noqa: ANN001
    t = time.perf_counter()
    for _ in range(calls):
        fn()
    return (time.perf_counter() - t) / calls * 1e3


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--timesteps", type=int, default=8)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    if not fused.available():
        raise SystemExit("bench_fused: numba is not installed")
    torch.set_num_threads(1)
    g = torch.Generator().manual_seed(0)
    result = {"timesteps": args.timesteps}
    for name, slot, calls in (("small", (8, 65, 96), 20), ("attention", (8, 3, 197, 197), 3)):
        s = torch.randn(args.timesteps + 1, *slot, generator=g)
        theta = (torch.rand(slot[-1], generator=g) + 0.1).view(*([1] * (len(slot) - 1)), -1)
        ops = {"neuron": lambda s=s, th=theta: neuron.mt_spike_train(s, th, 6),
               "means": lambda s=s: tc.running_means(s), "encode": lambda s=s: tc.encode_from_means(s)}  # fmt: skip
        for op, fn in ops.items():
            fn()  # compile / warm up
            fast, ref = [], []
            for _ in range(args.repeats):
                fast.append(_ms(fn, calls))
                fused._HAS_NUMBA = False
                try:
                    ref.append(_ms(fn, calls))
                finally:
                    fused._HAS_NUMBA = True
            f, r = statistics.median(fast), statistics.median(ref)
            result.update({f"{name}_{op}_ms": f, f"{name}_{op}_torch_ms": r, f"{name}_{op}_speedup": r / f})
            print(f"{name:9s} {op:7s} compiled {f:8.3f} ms  torch {r:8.3f} ms  x{r / f:.2f}")
    if args.json:
        print(json.dumps(result))


if __name__ == "__main__":
    main()
