"""VLA speed: SFT tokens/s and closed-loop steps/s (render / vision / LLM shares), cached vs uncached frame tokens.

    python scripts/bench_vla.py --json                                   # the shipped checkpoint, CPU
    python scripts/bench_vla.py --checkpoint outputs/finetune/<run>/vla --steps 60 --repeats 3 --json

SFT: optimizer steps of the checkpoint's architecture (fresh weights) on batches of real rendered frames and
prompts; tokens = non-padding LLM positions. Closed loop: ``agent=vla`` on val_unseen episodes of the committed
embedded benchmark; ``vision_calls_per_step`` counts frames through the tower per step (the per-frame token
cache keeps it <= 1; the ``uncached`` variant re-encodes all 8 frames at every query, as a naive loop would).
The last line of ``--json`` output is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("MUJOCO_GL", "osmesa")


def sft_tokens_per_s(ckpt: Path, batch: int, steps: int) -> float:
    import torch

    from spikevla_cli.vla.model import NavilaVLA
    from spikevla_cli.vla.prompt import IGNORE, answer_ids, build_ids

    vla = NavilaVLA.from_pretrained(ckpt)
    vla.train()
    tok, meta = vla.tokenizer, vla.meta
    ids = vla.expand(
        build_ids(tok, meta.prompt, "Walk out of the bedroom and stop next to the red lamp.", meta.frames)
    )
    ans = answer_ids(tok, "The next action is move forward 75 cm.")
    x = torch.tensor([ids + ans] * batch)
    labels = torch.tensor([[IGNORE] * len(ids) + ans] * batch)
    pix = torch.randint(0, 255, (batch, meta.frames, meta.image_size, meta.image_size, 3), dtype=torch.uint8)
    opt = torch.optim.AdamW(vla.parameters(), 1e-4)
    for i in range(steps + 1):
        if i == 1:  # first step warms up allocators
            t = time.perf_counter()
        loss = vla(x, torch.ones_like(x), pix, labels)["loss"]
        loss.backward()
        opt.step()
        opt.zero_grad()
    return x.numel() * steps / (time.perf_counter() - t)


def closed_loop(ckpt: Path, steps: int, cached: bool, threads: int) -> dict:
    from spikevla_cli.vla.evaluate.agent import VLAAgent
    from spikevla_cli.vln.dataset import load_r2r
    from spikevla_cli.vln.embedded.sim import DiscreteSim, SimConfig

    data = ROOT / "data" / "vln" / "embedded"
    eps, _ = load_r2r(data, "val_unseen")
    sim = DiscreteSim(data / "scenes", SimConfig(shortest_path_sensor=False))
    agent = VLAAgent(str(ckpt), torch_threads=threads)
    vis, llm = [0.0], [0.0]
    enc, ans = agent.vla.encode_frames, agent.vla.answer

    def timed_enc(frames):
        t0 = time.perf_counter()
        out = enc(frames)
        vis[0] += time.perf_counter() - t0
        return out

    def timed_ans(ids, visual):
        t0 = time.perf_counter()
        out = ans(ids, visual)
        llm[0] += time.perf_counter() - t0
        return out

    agent.vla.encode_frames, agent.vla.answer = timed_enc, timed_ans
    n, calls, t = 0, 0, time.perf_counter()
    for ep in eps:
        obs = sim.reset(ep)
        agent.reset(ep)
        for _ in range(500):
            if not cached:
                agent.tokens.clear()  # forget every frame's tokens: each query re-encodes its 8 frames
            a = agent.act(obs)
            obs = sim.step(a)
            n += 1
            if a == 0 or n >= steps:
                break
        calls += agent.stats["vision_calls"]
        if n >= steps:
            break
    wall = time.perf_counter() - t
    sim.close()
    return {"steps_per_s": n / wall, "vision_calls_per_step": calls / n, "render_share": sim.timers["render"] / wall,
            "vision_share": vis[0] / wall, "llm_share": llm[0] / wall}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--checkpoint", type=Path, default=ROOT / "data" / "checkpoints" / "vla_embedded")
    ap.add_argument("--batch", type=int, default=32)
    ap.add_argument("--sft-steps", type=int, default=5)
    ap.add_argument("--steps", type=int, default=40, help="closed-loop steps per repeat")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    import torch

    torch.set_num_threads(args.threads)
    runs = {"sft": [], "cached": [], "uncached": []}
    for _ in range(args.repeats):
        runs["sft"].append(sft_tokens_per_s(args.checkpoint, args.batch, args.sft_steps))
        runs["cached"].append(closed_loop(args.checkpoint, args.steps, True, args.threads))
        runs["uncached"].append(closed_loop(args.checkpoint, args.steps, False, args.threads))

    def med(rows, k):
        return statistics.median(r[k] for r in rows)

    out = {
        "checkpoint": str(args.checkpoint),
        "threads": args.threads,
        "sft_tokens_per_s": statistics.median(runs["sft"]),
        "sft_tokens_per_s_runs": [round(v, 1) for v in runs["sft"]],
        "steps_per_s": med(runs["cached"], "steps_per_s"),
        "steps_per_s_runs": [round(r["steps_per_s"], 2) for r in runs["cached"]],
        "vision_calls_per_step": max(r["vision_calls_per_step"] for r in runs["cached"]),
        **{k: round(med(runs["cached"], k), 3) for k in ("render_share", "vision_share", "llm_share")},
        "uncached_steps_per_s": med(runs["uncached"], "steps_per_s"),
        "uncached_vision_calls_per_step": med(runs["uncached"], "vision_calls_per_step"),
        "load_avg_1min": os.getloadavg()[0],
    }
    if not args.json:
        for k, v in out.items():
            print(f"{k:32s} {v}")
    print(json.dumps(out))


if __name__ == "__main__":
    main()
