"""Dense MAC counting (incl. functional matmul/SDPA), the paper's SNN energy formula, memory."""

from __future__ import annotations

import pytest
import torch
from torch import nn

from spikevla_cli.energy import LayerStat, ann_energy, dense_macs, estimate, memory_mb, snn_energy


def test_dense_macs_of_linear_conv_and_functional_ops() -> None:
    lin = nn.Linear(8, 4)
    assert dense_macs(lin, torch.zeros(3, 8)) == 3 * 8 * 4
    conv = nn.Conv2d(3, 16, kernel_size=4, stride=4)  # patch embedding: 8x8 image -> 2x2 patches
    assert dense_macs(conv, torch.zeros(1, 3, 8, 8)) == 2 * 2 * 16 * 3 * 4 * 4
    q, k = torch.zeros(2, 5, 6), torch.zeros(2, 5, 6)
    assert dense_macs(torch.matmul, q, k.transpose(1, 2)) == 2 * 5 * 6 * 5
    # SDPA: QK^T and attn@V, each B*H*N*N*d
    q4 = torch.zeros(1, 2, 5, 6)
    assert dense_macs(nn.functional.scaled_dot_product_attention, q4, q4, q4) == 2 * (2 * 5 * 5 * 6)


def test_snn_energy_charges_first_layer_dense_rest_as_acs() -> None:
    stats = [
        LayerStat("patch", "conv2d", dense_macs=1000, sops=400, timesteps=4),
        LayerStat("fc1", "linear", dense_macs=2000, sops=3000, timesteps=4),
        LayerStat("fc2", "linear", dense_macs=500, sops=100, timesteps=4),
    ]
    est = snn_energy(stats)
    assert est.macs == 1000 and est.acs == 3100
    assert est.energy_j == pytest.approx(estimate(1000, 3100).energy_j)
    assert stats[1].rate == pytest.approx(3000 / (4 * 2000))
    assert ann_energy(3500).energy_j == pytest.approx(4.6e-12 * 3500)
    assert snn_energy([]).energy_j == 0.0


def test_memory_mb_counts_params_buffers_and_state_once() -> None:
    lin = nn.Linear(256, 256)
    state = torch.zeros(1024)
    expected = ((256 * 256 + 256) * 4 + 1024 * 4) / 2**20
    assert memory_mb(lin, [state, state]) == pytest.approx(expected)
