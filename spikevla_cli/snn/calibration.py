"""Per-neuron thresholds from activation percentiles of the ANN on calibration images.

theta = threshold_scale * P_p(|x|), where x is the neuron's input in the ANN (a Linear/Conv2d input or a
matmul operand) and P_p its p-th percentile, per tensor or per channel. DCGS's transformer recipe is
p = 99.9, per "channel", scale 8 with 6 levels (levels 8P .. P/4; docs/convert.md "Thresholds"). Unlike DCGS,
(a) "channel" is the feature channel (last dim of (B, N, C) tokens, dim 1 of conv inputs, the head of
(B, H, N, d) attention operands), not the token index; (b) the percentile is a true quantile of a bounded
uniform subsample over all calibration batches (torch.kthvalue; torch.quantile refuses > 2^24 elements),
not a running mean of per-batch quantiles.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

import torch
from torch import nn
from tqdm.auto import tqdm

from spikevla_cli.snn.neuron import DiffNeuron


@dataclass
class CalibrationSpec:
    """How thresholds are computed (see module docstring)."""

    percentile: float = 99.9
    granularity: str = "per_channel"  # per_tensor | per_channel
    threshold_scale: float = 8.0
    max_samples: int = 2**20  # |x| values kept per neuron over the whole calibration set (per channel: / C)


class PercentileObserver:
    """Collects a uniform subsample of |x| for one neuron, at most ``budget`` values per call.

    Shape: per tensor, a flat sample; per channel, a (C, k) sample per call.
    """

    def __init__(self, channel_dim: int | None, budget: int, generator: torch.Generator) -> None:
        self.channel_dim = channel_dim
        self.budget = max(int(budget), 1)
        self.generator = generator
        self.samples: list[torch.Tensor] = []
        self._last: torch.Tensor | None = None
        self.max_abs = 0.0

    def __call__(self, x: torch.Tensor) -> None:
        if x is self._last:  # shared neuron (q/k/v): the same input arrives once per projection
            return
        self._last = x
        a = x.detach().abs().float()
        self.max_abs = max(self.max_abs, float(a.max())) if a.numel() else self.max_abs
        if self.channel_dim is None:
            a = a.reshape(1, -1)
        else:
            a = a.movedim(self.channel_dim, 0).reshape(a.shape[self.channel_dim], -1)
        keep = max(1, min(a.shape[1], self.budget // a.shape[0]))
        if keep < a.shape[1]:
            idx = torch.randperm(a.shape[1], generator=self.generator)[:keep].to(a.device)
            a = a[:, idx]
        self.samples.append(a.cpu())

    def percentile(self, p: float) -> torch.Tensor:
        """p-th percentile (0 < p <= 100) per row; shape () per tensor, (C,) per channel."""
        if not self.samples:
            raise RuntimeError("neuron saw no calibration data (is it on the model's forward path?)")
        a = torch.cat(self.samples, dim=1)
        k = min(a.shape[1], max(1, math.ceil(p / 100.0 * a.shape[1])))
        q = torch.kthvalue(a, k, dim=1).values
        return q[0] if self.channel_dim is None else q


def neurons_of(model: nn.Module) -> list[DiffNeuron]:
    """Unique DiffNeurons of ``model`` in registration order (shared neurons once)."""
    seen: dict[int, DiffNeuron] = {}
    for m in model.modules():
        if isinstance(m, DiffNeuron):
            seen.setdefault(id(m), m)
    return list(seen.values())


def calibrate(
    model: nn.Module,
    run_batch: Callable,
    batches: Sequence | Iterable,
    spec: CalibrationSpec,
    progress: bool = True,
    seed: int = 0,
) -> dict[str, int]:
    """Set every neuron's threshold from the ANN-mode activations on ``batches``.

    Args:
        model: a prepared model (neurons present, running as the ANN when no time context is active).
        run_batch: callable(batch) that runs the ANN forward on one calibration batch.
        batches: calibration batches (a sized sequence gives an even sample budget per batch).
        spec: percentile, granularity, scale, sample budget.
    Returns:
        Counts: ``{"neurons": ..., "batches": ...}``.
    """
    neurons = neurons_of(model)
    num_batches = len(batches) if hasattr(batches, "__len__") else 16
    gen = torch.Generator().manual_seed(seed)
    observers = []
    for n in neurons:
        per_channel = spec.granularity == "per_channel" and n.channel_dim is not None
        obs = PercentileObserver(n.channel_dim if per_channel else None, spec.max_samples // num_batches, gen)
        n.observer = obs
        observers.append(obs)
    seen = 0
    try:
        with torch.no_grad():
            for batch in tqdm(batches, desc="calibration", disable=not progress, leave=False):
                run_batch(batch)
                seen += 1
                for obs in observers:
                    obs._last = None
    finally:
        for n in neurons:
            n.observer = None
    for n, obs in zip(neurons, observers, strict=True):
        theta = spec.threshold_scale * obs.percentile(spec.percentile)
        # An input that is (nearly) always zero still needs theta > 0; it then simply never fires.
        floor = max(obs.max_abs, 1.0) * 1e-6
        n.set_threshold(theta.clamp_min(floor))
    return {"neurons": len(neurons), "batches": seen}
