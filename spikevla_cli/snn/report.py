"""Metrics of a converted encoder versus T: feature error, firing rates, energy; tables and plots.

Definitions (docs/convert.md):
- mse(T): mean over images, tokens and channels of (c_T - a)^2, c_T the SNN's decoded ``last_hidden_state``
  after T steps, a the ANN's (the final-layer features of tab:ann2sn).
- cosine(T): mean over images and tokens of cos(c_T, a) along channels.
- IFR(T) (instantaneous firing rate) = sum_l SOP_l[T] / sum_l FLOPs_l: synaptic ops of step T alone over the
  dense MACs of one step, over every spiking layer (fan-out weighted, DCGS SOPMonitor).
- AFR(T) (average firing rate) = sum_l sum_{t<=T} SOP_l[t] / (T sum_l FLOPs_l), i.e. the mean of IFR(1..T).
- energy_j(T) = E_MAC FLOPs_1 + E_AC sum_{l>=2} SOPs_l(T) per image (paper eq. energy_spikevla).
"""

from __future__ import annotations

import csv
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import torch

from spikevla_cli.energy import CostPreset, LayerStat, load_preset, snn_energy

if TYPE_CHECKING:
    from matplotlib.figure import Figure


@dataclass
class FeatureError:
    """Running sums of squared error and cosine similarity between SNN and ANN features, per T."""

    sq: dict[int, float] = field(default_factory=dict)
    cos: dict[int, float] = field(default_factory=dict)
    elems: int = 0
    tokens: int = 0

    def add(self, t: int, snn: torch.Tensor, ann: torch.Tensor) -> None:
        """snn, ann: (B, N, C) features of one batch (or (B, C))."""
        s, a = snn.double(), ann.double()
        self.sq[t] = self.sq.get(t, 0.0) + float(((s - a) ** 2).sum())
        cos = torch.nn.functional.cosine_similarity(s, a, dim=-1, eps=1e-12)
        self.cos[t] = self.cos.get(t, 0.0) + float(cos.sum())

    def count(self, ann: torch.Tensor) -> None:
        self.elems += ann.numel()
        self.tokens += ann.numel() // ann.shape[-1]

    def mse(self, t: int) -> float:
        return self.sq[t] / self.elems

    def cosine(self, t: int) -> float:
        return self.cos[t] / self.tokens


def firing_rates(stats_by_t: dict[int, list[LayerStat]], t: int) -> tuple[float, float]:
    """(IFR(t), AFR(t)) from cumulative per-layer stats (see module docstring)."""
    dense = sum(s.dense_macs for s in stats_by_t[t])
    total = sum(s.sops for s in stats_by_t[t])
    prev = sum(s.sops for s in stats_by_t[t - 1]) if t > 1 else 0.0
    return (total - prev) / dense, total / (t * dense)


def rows_by_t(
    steps: Sequence[int], stats_by_t: dict[int, list[LayerStat]], err: FeatureError, preset: str | CostPreset
) -> list[dict[str, float]]:
    """One metrics row per T in ``steps``."""
    rows = []
    for t in steps:
        ifr, afr = firing_rates(stats_by_t, t)
        est = snn_energy(stats_by_t[t], preset)
        rows.append(
            {
                "T": t,
                "mse": err.mse(t),
                "cosine": err.cosine(t),
                "ifr": ifr,
                "afr": afr,
                "energy_j": est.energy_j,
                "ace": est.ace,
            }
        )
    return rows


def write_layer_csv(
    path: Path,
    steps: Sequence[int],
    stats_by_t: dict[int, list[LayerStat]],
    preset: str | Mapping[str, Any] | CostPreset,
) -> None:
    """layer_stats.csv: one row per (T, layer): op kind, dense MACs, input firing rate, SOPs, energy (J)."""
    p = load_preset(preset)
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["T", "layer", "kind", "dense_macs", "firing_rate", "sops", "energy_j"])
        for t in steps:
            for i, s in enumerate(stats_by_t[t]):
                # layer 1 is charged dense MACs (E_MAC FLOPs_1), every other layer E_AC per SOP
                e = p.e_mac_pj * s.dense_macs * 1e-12 if i == 0 else p.e_ac_pj * s.sops * 1e-12
                w.writerow([t, s.name, s.kind, int(s.dense_macs), f"{s.rate:.6f}", int(s.sops), f"{e:.6e}"])


def ann2snn_table(rows: Sequence[dict[str, float]]) -> str:
    """Markdown in the layout of the paper's tab:ann2sn (T, MSE, IFR, AFR, Energy (J))."""
    lines = ["| Time-step T | MSE | IFR | AFR | Energy (J) |", "|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['T']} | {r['mse']:.4f} | {r['ifr']:.4f} | {r['afr']:.4f} | {r['energy_j']:.4g} |")
    return "\n".join(lines) + "\n"


def plot_mse_energy(rows: Sequence[dict[str, float]], ann_energy_j: float) -> Figure:
    """Figure: MSE (log) and energy versus T, the ANN's energy as a reference line."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ts = [r["T"] for r in rows]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogy(ts, [r["mse"] for r in rows], "o-", color="tab:blue", label="MSE")
    ax.set_xlabel("time steps T")
    ax.set_ylabel("feature MSE vs ANN", color="tab:blue")
    ax2 = ax.twinx()
    ax2.plot(ts, [r["energy_j"] for r in rows], "s-", color="tab:red", label="SNN energy")
    ax2.axhline(ann_energy_j, color="tab:red", ls="--", lw=1, label="ANN energy")
    ax2.set_ylabel("energy per image (J)", color="tab:red")
    ax2.legend(loc="center right")
    ax.set_title("Spike-V: feature error and energy vs T")
    fig.tight_layout()
    return fig
