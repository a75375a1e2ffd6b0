"""Report figures, each from MLflow runs: MSE and energy vs T (convert), reward / tracking-error curves per ablation
value (train-policy sweeps), per-module energy ANN vs SNN, and the trajectory plots of eval runs (their artifacts).
"""

from __future__ import annotations

import shutil
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from spikevla_cli.report import tables_policy  # noqa: E402
from spikevla_cli.report.model import Table, paper_values  # noqa: E402
from spikevla_cli.report.runs import RunStore  # noqa: E402

Figure = tuple[str, str]  # (file name inside the report dir, caption)
CURVES = {"train/mean_reward": "reward", "train/metrics/lin_vel_error": "lin. vel. error (m/s)",
          "train/metrics/ang_vel_error": "ang. vel. error (rad/s)"}  # fmt: skip


def _save(fig, out: Path, name: str) -> str:
    fig.tight_layout()
    fig.savefig(out / name, dpi=110)
    plt.close(fig)
    return name


def mse_energy(store: RunStore, out: Path, paper: bool) -> list[Figure]:
    """MSE and energy per image vs T of the latest convert run (the paper's SigLIP2 numbers dashed)."""
    runs = [r for r in store.select(tables_policy.CONVERT) if r.metric("mse") is not None]
    if not runs:
        return []
    run = runs[0]
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.4))
    for ax, key, ylabel, col in (
        (axes[0], "mse", "MSE (final-layer features)", 1),
        (axes[1], "energy_j", "energy (J/image)", 4),
    ):
        steps, values = zip(*store.history(run, key), strict=True) if store.history(run, key) else ((), ())
        ax.plot(steps, values, "o-", label=f"ours ({run.param('model.name', default='?')})")
        if paper:
            rows = paper_values()["ann2sn"]["rows"]
            ax.plot(
                [r[0] for r in rows],
                [r[col] for r in rows],
                "s--",
                alpha=0.7,
                label="paper (SigLIP2, tab:ann2sn)",
            )
        if key == "energy_j" and run.metric("ann_energy_j"):
            ax.axhline(run.metric("ann_energy_j"), color="gray", ls=":", label="ours: ANN")
        ax.set(xlabel="T", ylabel=ylabel, yscale="log")
        ax.legend(fontsize=7)
    return [(_save(fig, out, "mse_energy_vs_T.png"), "Spike-V: MSE and energy vs T (log scale)")]


def training_curves(store: RunStore, out: Path) -> list[Figure]:
    """One figure per ablation table that has a sweep: reward and tracking errors per iteration, per value."""
    figs = []
    for key in tables_policy.ABLATIONS:
        param, runs = tables_policy.ablation_runs(store, key)
        if not runs:
            continue
        fig, axes = plt.subplots(1, len(CURVES), figsize=(12, 3.2))
        for run in runs:
            for ax, metric in zip(axes, CURVES, strict=True):
                hist = store.history(run, metric)
                if hist:
                    ax.plot(*zip(*hist, strict=True), label=f"{param.split('.')[-1]}={run.param(param)}")
        for ax, name in zip(axes, CURVES.values(), strict=True):
            ax.set(xlabel="PPO iteration", ylabel=name)
            ax.legend(fontsize=7)
        figs.append((_save(fig, out, f"curves_{key}.png"), f"{key}: training curves per {param} value"))
    return figs


def module_energy(store: RunStore, out: Path) -> list[Figure]:
    """Energy of each module as an ANN and as an SNN, where runs measured both (log scale, own unit each)."""
    bars: list[tuple[str, float, float, str]] = []  # (module, ann, snn, unit)
    conv = [
        r for r in store.select(tables_policy.CONVERT) if r.metric("energy_j") and r.metric("ann_energy_j")
    ]
    if conv:
        bars.append(
            ("vision (Spike-V)", conv[0].metric("ann_energy_j"), conv[0].metric("energy_j"), "J/image")
        )
    go2 = store.select(tables_policy.EVAL_GO2)
    ann = [r for r in go2 if r.tags.get("spikevla.policy") == "ann" and r.metric("energy_uj")]
    snn = [r for r in go2 if r.tags.get("spikevla.policy") == "spike_a" and r.metric("energy_uj")]
    if ann and snn:
        bars.append(("action (Spike-A)", ann[0].metric("energy_uj"), snn[0].metric("energy_uj"), "µJ/step"))
    vla = [r for r in store.runs if r.param("agent.name") == "vla" and r.metric("energy/language_j")]
    ann_l = [r for r in vla if r.param("agent.spiking") in ("False", "false")]
    snn_l = [r for r in vla if r.param("agent.spiking") in ("True", "true")]
    if ann_l and snn_l:
        bars.append(
            (
                "language (Spike-L)",
                ann_l[0].metric("energy/language_j"),
                snn_l[0].metric("energy/language_j"),
                "J/episode",
            )
        )
    if not bars:
        return []
    fig, axes = plt.subplots(1, len(bars), figsize=(3.2 * len(bars), 3.2), squeeze=False)
    for ax, (name, a, s, unit) in zip(axes[0], bars, strict=True):
        ax.bar(["ANN", "SNN"], [a, s], color=["tab:gray", "tab:orange"])
        ax.set(title=name, ylabel=unit, ylim=(0, 1.15 * max(a, s)))  # linear: bar heights compare as ratios
        ax.text(1, s, f"{s / a:.2f}x", ha="center", va="bottom", fontsize=8)
    return [
        (_save(fig, out, "energy_modules.png"), "Energy per module, ANN vs SNN (ratio above the SNN bar)")
    ]


def trajectories(store: RunStore, tables: list[Table], out: Path, limit: int) -> list[Figure]:
    """The ``trajectories.png`` artifact of the eval runs behind the VLN tables' rows (up to ``limit``)."""
    figs: list[Figure] = []
    seen: set[str] = set()
    for table in tables:
        for row in table.rows:
            if (
                len(figs) >= limit
                or not row.run_id
                or row.run_id in seen
                or not table.key.startswith("table")
            ):
                continue
            seen.add(row.run_id)
            run = next((r for r in store.runs if r.run_id == row.run_id), None)
            if run is None or not run.stage.startswith("eval ") or run.stage == "eval go2":
                continue
            path = store.artifact(run, "trajectories.png")
            if path is not None:
                name = f"trajectories_{table.key}_{len(figs)}.png"
                shutil.copyfile(path, out / name)
                figs.append((name, f"{table.key}: {row.label} trajectories (run {run.run_id[:8]})"))
    return figs
