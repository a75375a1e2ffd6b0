"""Population encoder (kernels, deterministic IF spikes, gradients) and rate decoder of Spike-A."""

from __future__ import annotations

import math

import pytest
import torch

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.snn.population import KERNELS, PopulationDecoder, PopulationEncoder, deterministic_if_encode
from spikevla_cli.snn.surrogate import rect_spike, straight_through_spike

# kernel value at r = 0, 0.5, 1, 2 (r = (x - mu) / sigma)
EXPECTED = {
    "laplacian": [1.0, math.exp(-0.5), math.exp(-1.0), math.exp(-2.0)],
    "gaussian": [1.0, math.exp(-0.125), math.exp(-0.5), math.exp(-2.0)],
    "triangular": [1.0, 0.5, 0.0, 0.0],
    "imq": [1.0, 1 / math.sqrt(1.25), 1 / math.sqrt(2.0), 1 / math.sqrt(5.0)],
}


@pytest.mark.parametrize("kernel", sorted(KERNELS))
def test_kernel_response(kernel: str) -> None:
    enc = PopulationEncoder(1, 1, kernel, mean_range=(-1.0, 1.0), sigma_init=1.0)
    with torch.no_grad():
        enc.log_sigma.fill_(0.0)  # sigma = 1
    x = torch.tensor([[0.0], [0.5], [-1.0], [2.0]])
    torch.testing.assert_close(enc(x)[:, 0], torch.tensor(EXPECTED[kernel]))


def test_laplacian_decays_slower_than_gaussian_far_out_and_imq_is_heavy_tailed() -> None:
    r = torch.tensor([3.0])
    lap, gau, imq, tri = (KERNELS[k](r).item() for k in ("laplacian", "gaussian", "imq", "triangular"))
    assert tri == 0.0 < gau < lap < imq


def test_centres_cover_the_input_range() -> None:
    enc = PopulationEncoder(3, 5, "laplacian", mean_range=(-3.0, 3.0), sigma_init=1.0)
    torch.testing.assert_close(enc.mu[1], torch.tensor([-3.0, -1.5, 0.0, 1.5, 3.0]))
    torch.testing.assert_close(torch.exp(enc.log_sigma), torch.full((3, 5), 1.5))
    assert enc(torch.zeros(2, 3)).shape == (2, 15)


def test_if_encoding_matches_hand_computation() -> None:
    # lambda=1, theta=1, eps=1e-3, T=5. A=0.5: m=0.5,1.0*,0.501,1.001*,0.502 -> spikes at t=2,4
    # A=1.0: spikes every step; A=0.3: m=.3,.6,.9,1.2*,.501 -> one spike; A=0 -> none
    a = torch.tensor([[0.5, 1.0, 0.3, 0.0]])
    s = deterministic_if_encode(a, timesteps=5)
    assert s.shape == (5, 1, 4)
    assert s[:, 0, 0].tolist() == [0, 1, 0, 1, 0]
    assert s[:, 0, 1].tolist() == [1, 1, 1, 1, 1]
    assert s[:, 0, 2].tolist() == [0, 0, 0, 1, 0]
    assert s[:, 0, 3].sum() == 0
    # lambda scales the stimulus: 2 * 0.5 fires every step
    assert deterministic_if_encode(a, 5, lam=2.0)[:, 0, 0].sum() == 5


def test_mu_and_sigma_receive_gradients() -> None:
    enc = PopulationEncoder(4, 5, "laplacian")
    x = torch.randn(8, 4)
    spikes = deterministic_if_encode(enc(x), timesteps=3)
    (spikes.mean(0) * torch.randn(8, 20)).sum().backward()
    assert enc.mu.grad is not None and enc.mu.grad.abs().sum() > 0
    assert enc.log_sigma.grad is not None and enc.log_sigma.grad.abs().sum() > 0


def test_surrogates_forward_heaviside_backward_window() -> None:
    x = torch.tensor([-1.0, -0.2, 0.0, 0.3, 0.9], requires_grad=True)
    y = rect_spike(x, 0.5)
    assert y.tolist() == [0, 0, 1, 1, 1]
    y.sum().backward()
    assert x.grad.tolist() == [0, 1, 1, 1, 0]
    z = torch.tensor([-0.4, 0.7], requires_grad=True)
    straight_through_spike(z).sum().backward()
    assert z.grad.tolist() == [1, 1]


def test_decoder_is_per_action_population_readout() -> None:
    dec = PopulationDecoder(act_dim=2, pop_dim=3)
    with torch.no_grad():
        dec.weight.copy_(torch.tensor([[1.0, 2.0, 3.0], [-1.0, 0.0, 1.0]]))
        dec.bias.copy_(torch.tensor([0.5, -0.5]))
    rates = torch.tensor([[1.0, 0.0, 1 / 3, 2 / 3, 1.0, 0.0]])
    torch.testing.assert_close(dec(rates), torch.tensor([[1.0 + 1.0 + 0.5, -2 / 3 + 0.0 - 0.5]]))


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [({"kernel": "mexican"}, "policy.kernel=mexican"), ({"pop_dim": 0}, "policy.pop_dim=0")],
)
def test_bad_encoder_config_raises(kwargs: dict, match: str) -> None:
    args = {"in_dim": 3, "pop_dim": 5, "kernel": "laplacian", **kwargs}
    with pytest.raises(SpikevlaError, match=match):
        PopulationEncoder(**args)


def test_bad_timesteps_raises() -> None:
    with pytest.raises(SpikevlaError, match="policy.timesteps=0"):
        deterministic_if_encode(torch.ones(1, 2), timesteps=0)


def test_if_encoder_epsilon_keeps_the_residual_that_fires_the_next_spike() -> None:
    # A = 0.4999, theta 1, T 4. eps 1e-3: m = .4999, .9998, 1.4997* -> .5007, 1.0006* -> spikes at t = 3, 4.
    # eps 0: the reset removes the full threshold: 1.4997* -> .4997, .9996 -> only one spike.
    a = torch.tensor([[0.4999]])
    assert deterministic_if_encode(a, 4, eps=1e-3)[:, 0, 0].tolist() == [0, 0, 1, 1]
    assert deterministic_if_encode(a, 4, eps=0.0)[:, 0, 0].tolist() == [0, 0, 1, 0]


@pytest.mark.parametrize("timesteps", [2, 3, 5])
def test_lam_auto_makes_every_count_level_reachable_and_evenly_spaced(timesteps: int) -> None:
    from spikevla_cli.models.spike_a import SpikingActor

    lam = SpikingActor(4, 1, [4], timesteps=timesteps, encoder={"lam": "auto"}).enc_cfg["lam"]
    assert lam == pytest.approx((timesteps + 1) / timesteps)
    levels = timesteps + 1
    # stimuli 0.01 inside each of the T+1 equal bins of [0, 1]: the count is the bin index
    a = torch.tensor([[k / levels + d for k in range(levels) for d in (0.01, 1 / levels - 0.01)]])
    counts = deterministic_if_encode(a, timesteps, lam=lam).sum(0)[0]
    assert counts.tolist() == [k for k in range(levels) for _ in range(2)]
    # lam = 1 (PopSAN): T spikes need A >= 1, i.e. the top level is unreachable for A < 1
    assert deterministic_if_encode(torch.tensor([[0.999]]), timesteps).sum() == timesteps - 1
