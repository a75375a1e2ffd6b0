#!/usr/bin/env python
"""Spike-V simulation cost: t_SNN(T) / (T * t_ANN) on the embedded encoder (target <= 1.5 at T = 8).

    python scripts/bench_convert.py [--timesteps 8] [--batch 8] [--repeats 7] [--threads 2] [--json]
        [--set config.image_size=224 config.patch_size=16 ...]   # another tower shape (conf/model keys)
        [--profile]   # also where one spiking forward's time goes, by unit kind (forward hooks)
        [--mmap] [--no-huge-pages] [--default-malloc]   # memory settings to compare (snn/alloc.py)

Builds the embedded default tower (conf/model/tiny_siglip.yaml), calibrates it on the embedded photographs
(conf/data/embedded.yaml, conf/calibration/default.yaml), then times in ONE process, interleaved so that load
from other processes hits both alike: the ANN forward on a batch of evaluation photographs, and the spiking
model called like the ANN (T steps, decoded output; the time loop folded into the batch). Reports medians;
the ANN is also timed alone before the spiking model first runs, and the ratio uses the faster ANN median.
With --json the last line is a JSON object with at least ``ratio``.
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import time
from pathlib import Path

import torch
from omegaconf import DictConfig, OmegaConf

from spikevla_cli.models import images
from spikevla_cli.models.vision import build_vision_model, image_size_of, model_inputs
from spikevla_cli.snn.alloc import keep_freed_memory
from spikevla_cli.snn.converter import ConversionConfig, convert
from spikevla_cli.snn.graded import GradedUnit
from spikevla_cli.snn.layers import SpikingLinear, SpikingMatMul
from spikevla_cli.snn.neuron import DiffNeuron

CONF = Path(__file__).resolve().parents[1] / "conf"


def embedded_tower(
    n_eval: int, overrides: list[str] | None = None
) -> tuple[torch.nn.Module, list[dict], dict, DictConfig]:
    """The embedded default tower (conf/model/tiny_siglip.yaml, seed 0; ``overrides``: dotlist changes of it),
    its calibration batches and a batch of ``n_eval`` evaluation photographs as model inputs, as ``spikevla
    convert`` makes them; also the model config. Shared with scripts/compare_product_modes.py."""
    model_cfg = OmegaConf.load(CONF / "model" / "tiny_siglip.yaml")
    if overrides:
        model_cfg = OmegaConf.merge(model_cfg, OmegaConf.from_dotlist(overrides))
    data_cfg = OmegaConf.load(CONF / "data" / "embedded.yaml")
    cal_cfg = OmegaConf.load(CONF / "calibration" / "default.yaml")
    ann = build_vision_model(model_cfg, seed=0)
    size = image_size_of(ann)
    cal = images.embedded_split(
        data_cfg.calibration_photos, cal_cfg.num_images, size, data_cfg.crop_scale, 0, "n"
    )
    ev = images.embedded_split(data_cfg.eval_photos, n_eval, size, data_cfg.crop_scale, 1, "n")
    batches = [model_inputs(ann, b) for b in cal.split(cal_cfg.batch_size)]
    return ann, batches, model_inputs(ann, ev), model_cfg


def profile_shares(snn: torch.nn.Module, x: dict) -> dict[str, float]:
    """Seconds by unit kind in one spiking forward (forward hooks; each kind without the units inside it):
    ``neurons``, ``linears`` (the dense layers on spikes), ``products`` (q k^T and attn v on running means),
    ``graded:<F>`` F itself on all T+1 running means, ``graded:code`` the graded units' running means and
    re-encoding, ``other`` (residual adds, reshapes, embeddings), ``total``."""
    spent: dict[str, float] = {}
    stack: list[list[float]] = []  # [start, time spent in hooked units inside]
    handles = []

    def pre(m: torch.nn.Module, *_: object) -> None:
        stack.append([time.perf_counter(), 0.0])

    def post(name: str):  # noqa: ANN202
        def hook(m: torch.nn.Module, *_: object) -> None:
            start, inner = stack.pop()
            incl = time.perf_counter() - start
            spent[name] = spent.get(name, 0.0) + incl - inner
            if stack:
                stack[-1][1] += incl

        return hook

    kinds = ((DiffNeuron, "neurons"), (SpikingLinear, "linears"), (SpikingMatMul, "products"),
             (GradedUnit, "graded:code"))  # fmt: skip
    for m in snn.modules():
        name = next((k for cls, k in kinds if isinstance(m, cls)), None)
        if name is None:
            continue
        handles += [m.register_forward_pre_hook(pre), m.register_forward_hook(post(name))]
        if isinstance(m, GradedUnit):  # F itself, inside the unit
            f = f"graded:{type(m.fn).__name__}"
            handles += [m.fn.register_forward_pre_hook(pre), m.fn.register_forward_hook(post(f))]
    t0 = time.perf_counter()
    with torch.no_grad():
        snn(**x)
    total = time.perf_counter() - t0
    for h in handles:
        h.remove()
    spent["other"] = total - sum(spent.values())
    spent["total"] = total
    return spent


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--timesteps", type=int, default=8)
    ap.add_argument("--batch", type=int, default=8)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--threads", type=int, default=1, help="1: on shared cores OpenMP barriers dominate")
    ap.add_argument("--product-mode", default="telescoped", choices=["telescoped", "expand"])
    ap.add_argument("--default-malloc", action="store_true", help="skip keep_freed_memory() (glibc defaults)")
    ap.add_argument(
        "--mmap", action="store_true", help="keep_freed_memory(mmap=True): blocks > 32 MiB mapped"
    )
    ap.add_argument("--no-huge-pages", action="store_true", help="keep_freed_memory(huge_pages=False)")
    ap.add_argument(
        "--set", nargs="+", default=[], metavar="KEY=VALUE", help="conf/model/tiny_siglip.yaml changes"
    )
    ap.add_argument("--profile", action="store_true", help="time one spiking forward by unit kind")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    # as `spikevla convert` does; before any tensor is made, since c10 reads THP_MEM_ALLOC_ENABLE once
    tuned = not args.default_malloc and keep_freed_memory(mmap=args.mmap, huge_pages=not args.no_huge_pages)

    ann, batches, x, model_cfg = embedded_tower(args.batch, args.set)
    cfg = ConversionConfig(timesteps=args.timesteps, product_mode=args.product_mode)
    t0 = time.perf_counter()
    snn = convert(ann, batches, cfg, progress=False)
    calib_s = time.perf_counter() - t0

    def timed(fn) -> float:
        t = time.perf_counter()
        with torch.no_grad():
            fn()
        return time.perf_counter() - t

    ann_fn, snn_fn = (lambda: ann(**x)), (lambda: snn(**x))
    timed(ann_fn)  # warm-up (allocator, oneDNN primitives)
    # The ANN alone first: once the spiking model has run, the ANN interleaved with it was up to 1.3x slower
    # in some runs (the heap full of its freed wires); the ratio takes the faster of the two ANN medians.
    a_alone = statistics.median(timed(ann_fn) for _ in range(args.repeats))
    timed(snn_fn)
    t_ann, t_snn = [], []
    r0 = resource.getrusage(resource.RUSAGE_SELF)
    for _ in range(args.repeats):
        t_ann.append(timed(ann_fn))
        t_snn.append(timed(snn_fn))
    r1 = resource.getrusage(resource.RUSAGE_SELF)  # kernel time and page faults: the ANN's are ~0
    sys_s, faults = (r1.ru_stime - r0.ru_stime) / args.repeats, (r1.ru_minflt - r0.ru_minflt) / args.repeats
    a_inter, s = statistics.median(t_ann), statistics.median(t_snn)
    a = min(a_alone, a_inter)
    ratio = s / (args.timesteps * a)
    rows = [
        (
            "encoder",
            f"{model_cfg.name} ({model_cfg.config.num_hidden_layers} blocks, hidden {model_cfg.config.hidden_size}, "
            f"{model_cfg.config.image_size} px / patch {model_cfg.config.patch_size})",
        ),
        ("batch / T / threads", f"{args.batch} / {args.timesteps} / {args.threads}"),
        ("malloc keeps freed memory", str(tuned)),
        (
            "blocks > 32 MiB mapped / huge pages",
            f"{args.mmap or not tuned} / {tuned and not args.no_huge_pages}",
        ),
        ("t_ANN (median, s): alone / interleaved", f"{a_alone:.4f} / {a_inter:.4f}"),
        (f"t_SNN(T={args.timesteps}) (median, s)", f"{s:.4f}"),
        ("ratio t_SNN / (T t_ANN)", f"{ratio:.3f}  (target <= 1.5)"),
        ("t_SNN spread (min-max, s)", f"{min(t_snn):.4f}-{max(t_snn):.4f}"),
        ("kernel time / page faults per ANN+SNN pair", f"{sys_s:.3f} s / {faults:.0f}"),
        ("calibration + conversion (s)", f"{calib_s:.2f}"),
    ]
    if args.profile:
        shares = profile_shares(snn, x)
        for k, v in sorted(shares.items(), key=lambda kv: -kv[1]):
            if k != "total":
                rows.append((f"  profile: {k}", f"{v:.3f} s  {100 * v / shares['total']:.0f} %"))
        rows.append(("  profile: one hooked forward (s)", f"{shares['total']:.3f}"))
    width = max(len(k) for k, _ in rows)
    for k, v in rows:
        print(f"{k:<{width}}  {v}")
    if args.json:
        print(json.dumps({"ratio": ratio, "t_ann_s": a, "t_ann_alone_s": a_alone, "t_ann_interleaved_s": a_inter, "t_snn_s": s, "timesteps": args.timesteps,
                          "batch": args.batch, "threads": args.threads,
                          "t_snn_all_s": t_snn, "sys_s_per_pair": sys_s, "page_faults_per_pair": faults, "calibration_s": calib_s, "malloc_tuned": tuned,
                          "mmap": args.mmap or not tuned, "huge_pages": tuned and not args.no_huge_pages,
                          "image_size": model_cfg.config.image_size, "hidden": model_cfg.config.hidden_size,
                          "layers": model_cfg.config.num_hidden_layers}))  # fmt: skip


if __name__ == "__main__":
    main()
