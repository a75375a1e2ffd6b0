"""Per-layer operation accounting: dense MACs of an ANN, SOPs of an SNN, model memory.

Conventions (shared by Spike-V, Spike-L and Spike-A, documented in README "Energy"):
- A synaptic operation (SOP, priced as one AC) is one accumulate caused by one nonzero input spike at one
  output it fans out to. Graded (multi-level) spikes count as one spike each: their level is a shift, not a
  multiply (DCGS SOPMonitor semantics), so they are never charged as MACs.
- ``LayerStat.sops`` is summed over the T time steps of one inference, so the paper's SOPs_l = r_l * T * FLOPs_l
  holds with ``rate`` = sops / (T * dense_macs).
- The first layer in a list is charged dense (E_MAC * FLOPs_1), as in the paper's E_SNN formula.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

import torch
from torch.utils.flop_counter import FlopCounterMode, sdpa_flop_count

from spikevla_cli.energy.costs import CostPreset, Estimate, estimate


@dataclass
class LayerStat:
    """Operation counts of one layer for one inference of ``timesteps`` steps.

    Attributes:
        name: module path, e.g. ``encoder.layers.0.mlp.fc1``.
        kind: op kind, e.g. ``linear``, ``conv2d``, ``matmul``.
        dense_macs: MACs of the equivalent ANN layer for one inference (one time step's worth).
        sops: synaptic operations summed over all time steps.
        timesteps: T.
    """

    name: str
    kind: str
    dense_macs: float
    sops: float
    timesteps: int

    @property
    def rate(self) -> float:
        """Average input firing rate r_l = SOPs_l / (T * FLOPs_l) (fan-out weighted)."""
        return self.sops / (self.timesteps * self.dense_macs) if self.dense_macs else 0.0


def snn_energy(stats: Sequence[LayerStat], preset: str | CostPreset = "paper") -> Estimate:
    """E_SNN = E_MAC * FLOPs_1 + E_AC * sum_{l>=2} SOPs_l (paper eq. energy_spikevla); first entry is layer 1."""
    if not stats:
        return estimate(0, 0, preset)
    return estimate(stats[0].dense_macs, sum(s.sops for s in stats[1:]), preset)


def ann_energy(macs: float, preset: str | CostPreset = "paper") -> Estimate:
    """E_ANN = E_MAC * FLOPs_ANN (paper eq. energy_ann)."""
    return estimate(macs, 0, preset)


def _cpu_flash_sdpa_flops(
    q_shape: torch.Size,
    k_shape: torch.Size,
    v_shape: torch.Size,
    *args,
    out_shape: tuple[torch.Size, ...] | None = None,
    **kwargs,
) -> int:
    # torch's table covers the CUDA SDPA kernels but not the CPU flash kernel; same count (QK^T + attn@V).
    return sdpa_flop_count(q_shape, k_shape, v_shape)


_EXTRA_FLOPS = {torch.ops.aten._scaled_dot_product_flash_attention_for_cpu: _cpu_flash_sdpa_flops}


def dense_macs(fn: Callable, *args, **kwargs) -> int:
    """MACs of one call ``fn(*args, **kwargs)``, counted at dispatch level (matmul, conv, bmm, SDPA).

    torch's FlopCounterMode reports FLOPs = 2 * MACs for these ops; elementwise ops are not counted,
    matching the paper's "dense compute dominated by MAC operations".
    """
    counter = FlopCounterMode(display=False, custom_mapping=_EXTRA_FLOPS)
    with torch.no_grad(), counter:
        fn(*args, **kwargs)
    return counter.get_total_flops() // 2


def memory_mb(module: torch.nn.Module, extra_tensors: Iterable[torch.Tensor] = ()) -> float:
    """Parameters + buffers + the given state tensors (e.g. neuron membranes), in MiB."""
    seen: set[int] = set()
    total = 0
    for t in [*module.parameters(), *module.buffers(), *extra_tensors]:
        if id(t) not in seen:
            seen.add(id(t))
            total += t.numel() * t.element_size()
    return total / 2**20
