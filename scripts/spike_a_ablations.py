"""Evaluate the jobs of Spike-A ablation sweeps and print the paper-layout tables with the paper's values beside.

    spikevla train-policy -m experiment=paper_spike_a_T [budget overrides]      # one sweep per table
    python scripts/spike_a_ablations.py multirun/train_policy/<time> [...] [--episodes 16] [--json]

Every job directory (``<sweep>/<n>/`` with ``.hydra/overrides.yaml`` and ``checkpoints/last.pt``) is evaluated
with one ``spikevla eval go2 -m checkpoint=...`` sweep (uniform commands, 16 episodes, seed 7, no video) into a
private sqlite store ``eval.db`` beside the sweep dirs; rows are grouped by the swept key (policy.timesteps, policy.pop_dim, policy.kernel,
policy.actor_dims, policy.critic_dims); the kernel sweep's ``laplacian`` job doubles as the baseline row of the
other tables when their sweep leaves the baseline out. With ``--json`` the last line is one JSON object
{table: [rows]}.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]

#: Paper values (spikevla.tex): (lin, ang, mem MB, energy uJ, ACE 1e6) per row of tab:action_ablation_T/P/A/C;
#: tab:table6 gives (reward, MEL, mem MB, energy uJ, ACE 1e6) per kernel. Baselines are marked * in the paper.
PAPER = {
    "policy.timesteps": {"2": (0.44, 0.55, 2.35, 0.07, 1.24), "3": (0.35, 0.47, 2.35, 0.10, 1.76),
                         "5": (0.35, 0.45, 2.35, 0.31, 5.53)},
    "policy.pop_dim": {"2": (0.77, 0.59, 0.98, 0.03, 0.53), "3": (0.65, 0.68, 1.43, 0.15, 2.62),
                       "5": (0.35, 0.47, 2.35, 0.10, 1.76)},
    "policy.actor_dims": {"[128,128]": (0.35, 0.47, 2.35, 0.10, 1.76), "[256,128]": (0.43, 0.48, 4.63, 0.17, 2.96),
                          "[256,256]": (0.34, 0.49, 4.48, 0.34, 6.14)},
    "policy.critic_dims": {"[512,256,128]": (0.35, 0.47, 2.35, 0.10, 1.76),
                           "[512,256,256]": (0.49, 0.54, 2.35, 0.09, 1.58),
                           "[256,256,128]": (0.44, 0.51, 2.35, 0.15, 2.72)},
    "policy.kernel": {"gaussian": (23.10, 973.11, 2.35, 0.41, 7.34), "imq": (22.73, 939.35, 2.35, 0.68, 12.06),
                      "triangular": (25.15, 966.29, 2.35, 0.25, 4.42), "laplacian": (26.72, 983.94, 2.35, 0.31, 5.53)},
}  # fmt: skip
KEYS = tuple(PAPER)
#: The paper's baseline (T=3, P=5, Laplacian, actor [128,128], critic [512,256,128]): a job of the kernel sweep
#: with ``laplacian`` is also the baseline row of the other four tables (so a sweep may leave its baseline out).
BASELINE = {"policy.timesteps": "3", "policy.pop_dim": "5", "policy.kernel": "laplacian",
            "policy.actor_dims": "[128,128]", "policy.critic_dims": "[512,256,128]"}  # fmt: skip
METRICS = ("lin_vel_error", "ang_vel_error", "mean_reward", "mean_episode_length", "fall_rate", "mem_mb",
           "energy_uj", "ace", "standing_lin_vel_error", "standing_ang_vel_error")  # fmt: skip


def swept(job: Path) -> tuple[str, str] | None:
    """(swept key, value) of one job from its Hydra overrides."""
    ov = yaml.safe_load((job / ".hydra" / "overrides.yaml").read_text()) or []
    for o in ov:
        k, _, v = str(o).partition("=")
        if k in KEYS:
            return k, v.replace(" ", "").strip("'\"")
    return None


def evaluate(ckpts: list[Path], uri: str, episodes: int, sweep_dir: Path) -> dict[Path, dict[str, float]]:
    """One `spikevla eval go2 -m checkpoint=a,b,...` subprocess for all checkpoints; metrics read from MLflow."""
    from mlflow.tracking import MlflowClient

    cmd = [sys.executable, "-m", "spikevla_cli", "eval", "go2", "-m", "checkpoint=" + ",".join(map(str, ckpts)),
           "eval.video=false", f"eval.episodes={episodes}", f"tracking.uri={uri}", f"hydra.sweep.dir={sweep_dir}"]  # fmt: skip
    subprocess.run(cmd, check=True, cwd=REPO, env=os.environ.copy())
    client = MlflowClient(uri)
    exp = client.get_experiment_by_name("spikevla-eval-go2")
    out = {}
    for ckpt in ckpts:
        runs = client.search_runs([exp.experiment_id], f"tags.`spikevla.checkpoint` = '{ckpt}'",
                                  order_by=["attributes.start_time DESC"], max_results=1)  # fmt: skip
        out[ckpt] = {m: float(runs[0].data.metrics[m]) for m in METRICS if m in runs[0].data.metrics}
    return out


def table(key: str, rows: list[dict]) -> str:
    """Markdown table in the paper's layout (ours | paper) for one swept key."""
    if key == "policy.kernel":
        head = "| kernel | reward (ours / paper) | MEL | lin | ang | Mem MB | Eng µJ | ACE 1e6 |\n|---|---|---|---|---|---|---|---|"
        fmt = "| {v} | {r:.2f} / {p[0]} | {mel:.0f} / {p[1]} | {lin:.3f} | {ang:.3f} | {mem:.3f} / {p[2]} | {e:.3f} / {p[3]} | {ace:.2f} / {p[4]} |"  # noqa: E501
    else:
        head = f"| {key} | lin m/s (ours / paper) | ang rad/s | reward | MEL | Mem MB | Eng µJ | ACE 1e6 |\n|---|---|---|---|---|---|---|---|"  # noqa: E501
        fmt = "| {v} | {lin:.3f} / {p[0]} | {ang:.3f} / {p[1]} | {r:.2f} | {mel:.0f} | {mem:.3f} / {p[2]} | {e:.3f} / {p[3]} | {ace:.2f} / {p[4]} |"  # noqa: E501
    lines = [head]
    for row in rows:
        m = row["metrics"]
        lines.append(fmt.format(v=row["value"], p=PAPER[key].get(row["value"], ("–",) * 5), r=m["mean_reward"],
                                mel=m["mean_episode_length"], lin=m["lin_vel_error"], ang=m["ang_vel_error"],
                                mem=m["mem_mb"], e=m["energy_uj"], ace=m["ace"] / 1e6))  # fmt: skip
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("sweeps", nargs="+", type=Path, help="multirun dirs of train-policy sweeps")
    ap.add_argument("--episodes", type=int, default=16)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    tables: dict[str, list[dict]] = {}
    jobs: list[tuple[str, str, Path, Path]] = []
    for sweep in args.sweeps:
        for job in sorted(p for p in sweep.iterdir() if (p / ".hydra" / "overrides.yaml").is_file()):
            kv, ckpt = swept(job), job / "checkpoints" / "last.pt"
            if kv is None or not ckpt.is_file():
                print(f"skip {job}: no swept key or no checkpoints/last.pt", file=sys.stderr)
                continue
            jobs.append((kv[0], kv[1], job, ckpt.resolve()))
    out_dir = args.sweeps[0].resolve().parent / "eval"
    metrics = evaluate([j[3] for j in jobs], f"sqlite:///{out_dir}.db", args.episodes, out_dir)
    for key, value, job, ckpt in jobs:
        tables.setdefault(key, []).append({"value": value, "job": str(job), "metrics": metrics[ckpt]})
        print(f"{key}={value}: " + ", ".join(f"{k} {v:.4g}" for k, v in metrics[ckpt].items()), flush=True)
    base = next((r for r in tables.get("policy.kernel", []) if r["value"] == "laplacian"), None)
    for key, rows in tables.items():
        if base is not None and key != "policy.kernel" and all(r["value"] != BASELINE[key] for r in rows):
            rows.append({**base, "value": BASELINE[key]})
        order = list(PAPER[key])
        rows.sort(key=lambda r: order.index(r["value"]) if r["value"] in order else len(order))
        print(f"\n{key}\n{table(key, rows)}")
    if args.json:
        print(json.dumps(tables))


if __name__ == "__main__":
    main()
