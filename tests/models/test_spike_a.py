"""Spike-A actor: single-step == multi-step (values and gradients), surrogate gradients reach every layer, rsl_rl model surface."""

from __future__ import annotations

import pytest
import torch
from tensordict import TensorDict

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.models.spike_a import SpikeAModel, SpikingActor, SpikingNeuron


@pytest.mark.parametrize("readout", ["membrane", "rate"])
@pytest.mark.parametrize("neuron", ["if", "lif", "clif"])
def test_single_step_equals_multi_step(neuron: str, readout: str) -> None:
    torch.manual_seed(0)
    actor = SpikingActor(
        48, 12, [64, 32], timesteps=4, pop_dim=5, neuron=neuron, readout=readout, head="tanh"
    )
    x = torch.randn(16, 48) * 2
    fused, plain = actor(x), actor.forward_stepwise(x)  # fused BPTT (snn.bptt) vs plain autograd step loop
    torch.testing.assert_close(fused, plain)
    params = list(actor.parameters())
    for g_fused, g_plain in zip(
        torch.autograd.grad(fused.square().sum(), params),
        torch.autograd.grad(plain.square().sum(), params),
        strict=True,
    ):
        torch.testing.assert_close(g_fused, g_plain, rtol=1e-4, atol=1e-5)


def test_neuron_dynamics_by_hand() -> None:
    i = torch.tensor([[0.3], [0.3], [0.3]]).unsqueeze(-1)  # (T=3, B=1, N=1)
    # IF soft reset, th 0.5: v=.3, .6* -> .1, .4 -> spikes 0 1 0
    assert SpikingNeuron("if", threshold=0.5)(i).flatten().tolist() == [0, 1, 0]
    # CLIF: c=.3,.45,.525; v=.3, .225+.45=.675* , 0+.525*  -> 0 1 1
    assert SpikingNeuron("clif")(i).flatten().tolist() == [0, 1, 1]


def test_membrane_readout_by_hand() -> None:
    i = torch.full((3, 1, 1), 0.4)  # constant current, T=3
    # CLIF without firing: c = .4, .6, .7; v = .4, .3+.6 = .9, .675+.7 = 1.375
    torch.testing.assert_close(SpikingNeuron("clif").membrane(i).flatten(), torch.tensor([0.4, 0.9, 1.375]))
    torch.testing.assert_close(SpikingNeuron("if").membrane(i).flatten(), torch.tensor([0.4, 0.8, 1.2]))


def test_membrane_readout_is_the_decoder_of_the_mean_membrane() -> None:
    torch.manual_seed(0)
    actor = SpikingActor(8, 2, [16], timesteps=3, pop_dim=3, decoder_pop_dim=4, readout="membrane")
    x = torch.randn(5, 8)
    hidden = actor.neurons[0](actor.fcs[0](actor.encode(x)))
    mean_m = actor.neurons[1].membrane(actor.fcs[1](hidden)).mean(0)
    torch.testing.assert_close(actor(x), actor.decoder(mean_m))
    # rate readout of the same weights decodes spike counts instead: different values, counts in [0, 1]
    actor.readout = "rate"
    rates = actor.neurons[1](actor.fcs[1](hidden)).mean(0)
    torch.testing.assert_close(actor(x), actor.decoder(rates))


def test_tanh_head_bounds_and_decoder_init() -> None:
    torch.manual_seed(0)
    x = torch.randn(32, 48) * 3
    tanh = SpikingActor(48, 12, [32], head="tanh", head_scale=0.5, decoder_init=50.0)
    assert tanh(x).abs().max() <= 0.5
    zero = SpikingActor(48, 12, [32], decoder_init=0.0)
    torch.testing.assert_close(zero(x), torch.zeros(32, 12))  # zero weights, zero bias


@pytest.mark.parametrize("readout", ["membrane", "rate"])
def test_surrogate_gradient_reaches_every_layer(readout: str) -> None:
    torch.manual_seed(0)
    actor = SpikingActor(48, 12, [128, 128], timesteps=3, pop_dim=5, readout=readout)
    loss = actor(torch.randn(64, 48) * 2).pow(2).sum()
    loss.backward()
    for name, p in actor.named_parameters():
        assert p.grad is not None and p.grad.abs().sum() > 0, name


def test_state_resets_every_call() -> None:
    actor = SpikingActor(8, 2, [16], timesteps=3)
    x = torch.randn(4, 8)
    torch.testing.assert_close(actor(x), actor(x))


def test_rsl_rl_model_surface() -> None:
    obs = TensorDict({"actor": torch.randn(5, 48)}, batch_size=[5])
    dist = {"class_name": "GaussianDistribution", "init_std": 1.0, "std_type": "scalar"}
    model = SpikeAModel(
        obs, {"actor": ["actor"]}, "actor", 12, [128, 128], True, dist, timesteps=3, pop_dim=5
    )
    mean = model(obs)
    sample = model(obs, stochastic_output=True)
    assert mean.shape == sample.shape == (5, 12)
    assert model.get_output_log_prob(sample).shape == (5,)
    assert isinstance(model.mlp, SpikingActor)
    n_params = sum(p.numel() for p in model.parameters())
    assert 40_000 < n_params < 70_000  # 240->128->128->120 + encoder mu/sigma + decoder + std


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"timesteps": 0}, "policy.timesteps=0"),
        ({"pop_dim": 0}, "policy.pop_dim=0"),
        ({"kernel": "cosine"}, "policy.kernel=cosine"),
        ({"neuron": "hh"}, "policy.neuron=hh"),
        ({"readout": "spikes"}, "policy.readout=spikes"),
        ({"head": "sigmoid"}, "policy.head=sigmoid"),
        ({"decoder_init": -1.0}, "policy.decoder_init=-1.0"),
    ],
)
def test_bad_config_is_one_line_error(kwargs: dict, match: str) -> None:
    with pytest.raises(SpikevlaError, match=match):
        SpikingActor(48, 12, [128, 128], **kwargs)


def test_checkpoints_without_readout_key_load_as_rate_readout() -> None:
    # checkpoints written before policy.readout existed record no readout and decoded spike counts
    assert SpikingActor(8, 2, [4]).readout == "rate"
