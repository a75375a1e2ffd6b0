"""Quick optimisability check of Spike-A decoder/encoder/lr variants (no PPO): how well does each variant regress
onto a trained ANN's actions in a fixed number of Adam steps, and how much of its initial action spread is
caused by sensor noise alone?

    python scripts/diag_spike_a.py [--teacher data/checkpoints/ann_go2_flat.pt] [--steps 200] [--json]

States come from rolling out the teacher (64 envs x 150 control steps, observation noise on as in training);
every variant sees the same states, labels, batches and seed. Reported per variant: ``mse`` (last 20 steps'
mean, action units), ``noise_share`` (at init: variance of the action mean across 8 noise draws of the same
state / total variance of the action mean over states), ``enc_levels`` (share of encoder neurons emitting
0..T spikes). With ``--json`` the last line is one JSON object {variant: {...}}.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

import numpy as np
import torch

REPO = Path(__file__).resolve().parents[1]
os.environ.setdefault("MENAGERIE_ROOT", str(REPO.parent / "shared" / "menagerie"))

from spikevla_cli.envs.go2_velocity import Go2VelocityEnv  # noqa: E402
from spikevla_cli.models.policy_io import build_actor, load_checkpoint  # noqa: E402
from spikevla_cli.models.spike_a import SpikingActor  # noqa: E402

#: variant name -> (SpikingActor kwargs, Adam lr)
VARIANTS: dict[str, tuple[dict, float]] = {
    "rate lr3e-4 lam1 (old default)": ({"readout": "rate", "encoder": {"lam": 1.0}}, 3e-4),
    "rate lr1e-3 lam1": ({"readout": "rate", "encoder": {"lam": 1.0}}, 1e-3),
    "rate lr1e-3 lam_auto": ({"readout": "rate", "encoder": {"lam": "auto"}}, 1e-3),
    "rate lr1e-3 tanh": ({"readout": "rate", "head": "tanh", "encoder": {"lam": "auto"}}, 1e-3),
    "membrane lr3e-4 lam_auto": ({"readout": "membrane", "encoder": {"lam": "auto"}}, 3e-4),
    "membrane lr1e-3 lam1": ({"readout": "membrane", "encoder": {"lam": 1.0}}, 1e-3),
    "membrane lr1e-3 lam_auto (default)": ({"readout": "membrane", "encoder": {"lam": "auto"}}, 1e-3),
    "membrane lr1e-3 tanh": ({"readout": "membrane", "head": "tanh", "encoder": {"lam": "auto"}}, 1e-3),
    "membrane lr1e-3 dec_init0.1": (
        {"readout": "membrane", "decoder_init": 0.1, "encoder": {"lam": "auto"}},
        1e-3,
    ),
    "membrane lr1e-3 sigma_init2": (
        {"readout": "membrane", "sigma_init": 2.0, "encoder": {"lam": "auto"}},
        1e-3,
    ),
    "membrane lr1e-3 sigma_init3": (
        {"readout": "membrane", "sigma_init": 3.0, "encoder": {"lam": "auto"}},
        1e-3,
    ),
}


def collect(teacher_path: str, num_envs: int, steps: int, seed: int):
    """Teacher rollout: (clean obs, noisy obs, teacher actions, obs normaliser)."""
    ckpt = load_checkpoint(teacher_path)
    env_cfg = dict(ckpt["infos"]["spikevla"]["env"])
    env = Go2VelocityEnv(env_cfg, num_envs, seed=seed)
    teacher = build_actor(ckpt, env, f"--teacher={teacher_path}")
    xs, ys = [], []
    obs = env.get_observations()
    for _ in range(steps):
        with torch.inference_mode():
            a = teacher(obs)
        xs.append(obs["actor"].clone())
        ys.append(a.clone())
        obs, _, _, _ = env.step(a)
    env.close()
    return torch.cat(xs), torch.cat(ys), teacher.obs_normalizer, env_cfg


def noise_share(actor: SpikingActor, x: torch.Tensor, norm, env_cfg: dict, gen: torch.Generator) -> float:
    """Share of the init action-mean variance explained by re-drawing the observation noise (same states)."""
    from spikevla_cli.envs import go2_constants as C

    base = x[:256]
    outs = []
    for _ in range(8):
        xn = base.clone()
        for key in ("linvel", "gyro", "gravity", "joint_pos", "joint_vel"):
            sl = C.OBS_SLICES[key]
            lvl = float(env_cfg["noise"][key])
            xn[:, sl] += (torch.rand(xn[:, sl].shape, generator=gen) * 2 - 1) * lvl
        with torch.no_grad():
            outs.append(actor(norm(xn)))
    y = torch.stack(outs)  # (8, B, A)
    within = y.var(0).mean()
    total = y.reshape(-1, y.shape[-1]).var(0).mean()
    return float(within / total)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--teacher", default=str(REPO / "data/checkpoints/ann_go2_flat.pt"))
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--batch", type=int, default=512)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--only", default="", help="run the variants whose name contains this text")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    x, y, norm, env_cfg = collect(args.teacher, 64, 150, seed=3)
    results = {}
    for name, (kw, lr) in VARIANTS.items():
        if args.only not in name:
            continue
        torch.manual_seed(0)
        gen = torch.Generator().manual_seed(1)
        actor = SpikingActor(x.shape[1], y.shape[1], [128, 128], timesteps=3, pop_dim=5, **kw)
        share = noise_share(actor, x, norm, env_cfg, gen)
        with torch.no_grad():
            counts = actor.encode(norm(x[:2048])).sum(0)
        levels = [round(float((counts == k).float().mean()), 3) for k in range(actor.timesteps + 1)]
        opt = torch.optim.Adam(actor.parameters(), lr=lr)
        losses, t0 = [], time.time()
        for _ in range(args.steps):
            idx = torch.randint(0, len(x), (args.batch,), generator=gen)
            loss = torch.mean((actor(norm(x[idx])) - y[idx]) ** 2)
            opt.zero_grad()
            loss.backward()
            opt.step()
            losses.append(float(loss))
        results[name] = {"mse": float(np.mean(losses[-20:])), "noise_share": share, "enc_levels": levels,
                         "s_per_step": (time.time() - t0) / args.steps}  # fmt: skip
        print(
            f"{name:40s} mse {results[name]['mse']:.3f}  noise_share {share:.2f}  levels {levels}", flush=True
        )
    if args.json:
        print(json.dumps(results))


if __name__ == "__main__":
    main()
