"""Report figures, each from MLflow runs: MSE and energy vs T (convert), reward / tracking-error curves per ablation
value (train-policy sweeps), per-module energy ANN vs SNN, and the trajectory plots of eval runs (their artifacts).
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from spikevla_cli.report import tables_policy, vla_runs  # noqa: E402
from spikevla_cli.report.model import Table, paper_values  # noqa: E402
from spikevla_cli.report.runs import Run, RunStore  # noqa: E402

if TYPE_CHECKING:
    from matplotlib.figure import Figure as MplFigure

Figure = tuple[str, str]  # (file name inside the report dir, caption)
CURVES = {"train/mean_reward": "reward", "train/metrics/lin_vel_error": "lin. vel. error (m/s)",
          "train/metrics/ang_vel_error": "ang. vel. error (rad/s)"}  # fmt: skip


def _save(fig: MplFigure, out: Path, name: str) -> str:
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


VLA_MODULES = {
    "vision": "energy/vision_j",
    "projector": "energy/projector_j",
    "language": "energy/language_j",
}


def vla_pair(store: RunStore) -> tuple[Run | None, Run | None]:
    """(ANN VLA, full SpikeVLA) eval runs on the same episodes (benchmark, mode, split, count, step cap), newest
    first; the SpikeVLA is None when no such run exists, both None without an ANN VLA run logging module energy."""
    vla = [r for r in store.select(None, agent__name="vla") if r.stage.startswith("eval ")
           and vla_runs.own_instructions(r) and r.metric(*VLA_MODULES.values()) is not None]  # fmt: skip
    keys = ("benchmark.name", "backend.mode", "benchmark.split", "eval.episodes", "benchmark.task.max_steps")
    anns = [r for r in vla if vla_runs.variant(r).ann]
    snns = [r for r in vla if vla_runs.variant(r).full]
    for ann in anns:
        same = [s for s in snns if all(s.param(k) == ann.param(k) for k in keys)]
        if same:
            return ann, same[0]
    return (anns[0] if anns else None), None


def module_energy(store: RunStore, out: Path) -> list[Figure]:
    """Energy of each module as an ANN and as an SNN, where runs measured both (linear scale, own unit each).

    Panels: Spike-V (convert: J/image), Spike-A (eval go2: µJ/control step), and the VLA's vision / projector /
    language modules (eval embedded: J/episode, the ANN VLA beside the full SpikeVLA on the same episodes).
    """
    bars: list[
        tuple[str, list[str], list[float], list[float | None], str]
    ] = []  # (title, names, ann, snn, unit)
    conv = [
        r for r in store.select(tables_policy.CONVERT) if r.metric("energy_j") and r.metric("ann_energy_j")
    ]
    if conv:
        bars.append(("vision (Spike-V)", [""], [conv[0].metric("ann_energy_j")], [conv[0].metric("energy_j")],
                     "J/image"))  # fmt: skip
    go2 = store.select(tables_policy.EVAL_GO2)
    ann = [r for r in go2 if r.tags.get("spikevla.policy") == "ann" and r.metric("energy_uj")]
    snn = [r for r in go2 if r.tags.get("spikevla.policy") == "spike_a" and r.metric("energy_uj")]
    if ann and snn:
        bars.append(("action (Spike-A)", [""], [ann[0].metric("energy_uj")], [snn[0].metric("energy_uj")],
                     "µJ/step"))  # fmt: skip
    vann, vsnn = vla_pair(store)
    if vann is not None:
        names = [n for n, m in VLA_MODULES.items() if vann.metric(m) is not None]
        bars.append(("VLA modules (eval embedded)", names, [vann.metric(VLA_MODULES[n]) for n in names],
                     [vsnn.metric(VLA_MODULES[n]) if vsnn else None for n in names], "J/episode"))  # fmt: skip
    if not bars:
        return []
    widths = [max(3.2, 1.6 * len(names) + 1.6) for _, names, *_ in bars]
    fig, axes = plt.subplots(1, len(bars), figsize=(sum(widths), 3.4), squeeze=False,
                             gridspec_kw={"width_ratios": widths})  # fmt: skip
    for ax, (title, names, a, s, unit) in zip(axes[0], bars, strict=True):
        x = range(len(names))
        ax.bar([i - 0.2 for i in x], a, 0.4, color="tab:gray", label="ANN")
        ax.bar([i + 0.2 for i in x], [v or 0.0 for v in s], 0.4, color="tab:orange", label="SNN")
        for i, (av, sv) in enumerate(zip(a, s, strict=True)):
            note = f"{sv / av:.2f}x" if sv is not None and av else "SNN: not run"
            ax.text(i + 0.2, sv or 0.0, note, ha="center", va="bottom", fontsize=7)
        top = max([*a, *(v for v in s if v is not None)])
        ax.set(title=title, ylabel=unit, ylim=(0, 1.2 * top or 1.0))  # linear: bar heights compare as ratios
        ax.set_xticks(list(x), names)
        ax.legend(fontsize=7)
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
