"""Spike-A operation counting (SpikeCounter.ops): every op is charged, and the spiking actor of the paper's size
costs less energy than the same-size ANN."""

from __future__ import annotations

import pytest
import torch

from spikevla_cli.energy import dense_macs, estimate
from spikevla_cli.envs.evaluation import NEURON_UPDATE_OPS, SpikeCounter
from spikevla_cli.models.spike_a import SpikingActor


def _counted(actor: SpikingActor, batch: int = 64, x: torch.Tensor | None = None) -> SpikeCounter:
    counter = SpikeCounter(actor)
    with torch.no_grad():
        actor(torch.randn(batch, 48) if x is None else x)
    return counter


def _layer_inputs(actor: SpikingActor, x: torch.Tensor) -> list[torch.Tensor]:
    """Input spikes of fcs.0, fcs.1, ... recomputed layer by layer (independent of the counter's source)."""
    with torch.no_grad():
        s = actor.encode_stepwise(x)
        inputs = [s]
        for fc, neuron in zip(actor.fcs[:-1], actor.neurons[:-1], strict=True):
            s = neuron(fc(s))
            inputs.append(s)
    return inputs


@pytest.mark.parametrize("readout", ["membrane", "rate"])
def test_ops_charge_encoder_synapses_biases_and_readout(readout: str) -> None:
    torch.manual_seed(0)
    actor = SpikingActor(48, 12, [32, 16], timesteps=3, pop_dim=5, readout=readout, encoder={"lam": "auto"})
    x = torch.randn(64, 48)
    counter = _counted(actor, x=x)
    ops = counter.ops()
    spikes = [float((s != 0).sum()) / 64 for s in _layer_inputs(actor, x)]  # inputs of fcs.0, fcs.1, fcs.2
    assert spikes[2] > 0  # the last layer's input spikes are charged in both readouts
    assert ops["encoder_macs"] == 2 * 240  # receptive field + lambda scaling (lambda = 4/3 != 1)
    assert ops["encoder_acs"] == pytest.approx(3 * 240 + spikes[0])  # T membrane adds + one reset per spike
    for i, fan_out in enumerate((32, 16, 120)):
        assert ops[f"fcs.{i}_acs"] == pytest.approx(spikes[i] * fan_out + 3 * fan_out)
    if readout == "membrane":  # W_d on the real-valued mean membrane: MACs
        assert ops["readout_macs"] == 120 and ops["readout_acs"] == 2 * 120 + 12
    else:  # one weight add per output spike
        assert ops["readout_macs"] == 0 and ops["readout_acs"] == pytest.approx(counter.nnz[-1] / 64 + 12)
    assert ops["macs"] == sum(v for k, v in ops.items() if k.endswith("_macs"))


def test_neuron_updates_are_optional_and_counted_per_step() -> None:
    torch.manual_seed(0)
    actor = SpikingActor(48, 12, [32, 16], timesteps=3, neuron="clif")
    counter = _counted(actor)
    plain, full = counter.ops(), counter.ops(count_neuron_updates=True)
    mac, ac = NEURON_UPDATE_OPS["clif"]
    neurons = 32 + 16 + 120
    assert full["macs"] - plain["macs"] == mac * neurons * 3
    assert full["acs"] - plain["acs"] == ac * neurons * 3


def test_paper_size_spike_a_costs_less_than_the_same_size_ann() -> None:
    torch.manual_seed(0)
    actor = SpikingActor(48, 12, [128, 128], timesteps=3, pop_dim=5, encoder={"lam": "auto"})
    ops = _counted(actor).ops(count_neuron_updates=True)
    spike = estimate(ops["macs"], ops["acs"], "paper").energy_j
    mlp = torch.nn.Sequential(torch.nn.Linear(48, 128), torch.nn.ELU(), torch.nn.Linear(128, 128), torch.nn.ELU(),
                              torch.nn.Linear(128, 12))  # fmt: skip
    macs = dense_macs(mlp, torch.randn(1, 48))
    assert macs == 48 * 128 + 128 * 128 + 128 * 12
    assert spike < estimate(macs, 0, "paper").energy_j
