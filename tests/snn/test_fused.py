"""The compiled time recurrences (fused.py) give the torch code's numbers bit for bit."""

from pathlib import Path

import pytest
import torch

from spikevla_cli.snn import fused, neuron
from spikevla_cli.snn import timecode as tc

pytestmark = pytest.mark.skipif(not fused.available(), reason="numba not installed")


def _torch_only(monkeypatch, fn, *args):
    with monkeypatch.context() as m:
        m.setattr(fused, "_HAS_NUMBA", False)
        return fn(*args)


@pytest.mark.parametrize("steps", [1, 3, 8, 16])
def test_mt_neuron_equals_the_torch_loop(monkeypatch, steps):
    g = torch.Generator().manual_seed(steps)
    s = torch.randn(steps + 1, 2, 33, 12, generator=g) * 2
    s[:, :, 0] = 0.0  # an idle channel
    s[1, :, 1] = 1e-3  # below the smallest level: stays in the membrane
    for theta in (torch.tensor(0.7), (torch.rand(12, generator=g) + 0.1).view(1, 1, 12)):
        for levels in (1, 4, 6):
            got = neuron.mt_spike_train(s, theta, levels)
            assert torch.equal(got, _torch_only(monkeypatch, neuron.mt_spike_train, s, theta, levels))
    conv = torch.randn(steps + 1, 2, 5, 4, 4, generator=g)  # per-channel thresholds on dim 1 of (B, C, H, W)
    theta = (torch.rand(5, generator=g) + 0.1).view(1, 5, 1, 1)
    assert torch.equal(neuron.mt_spike_train(conv, theta, 4),
                       _torch_only(monkeypatch, neuron.mt_spike_train, conv, theta, 4))  # fmt: skip


@pytest.mark.parametrize("steps", [1, 4, 8, 16])
def test_running_means_and_their_inverse_equal_the_torch_loops(monkeypatch, steps):
    g = torch.Generator().manual_seed(100 + steps)
    s = torch.randn(steps + 1, 3, 17, 9, generator=g) * 3
    assert torch.equal(tc.running_means(s), _torch_only(monkeypatch, tc.running_means, s))
    assert torch.equal(tc.encode_from_means(s), _torch_only(monkeypatch, tc.encode_from_means, s))
    bias = torch.randn(3, 17, 9, generator=g)
    assert torch.equal(tc.encode_from_means(s[1:], bias),
                       _torch_only(monkeypatch, tc.encode_from_means, s[1:], bias))  # fmt: skip


@pytest.mark.parametrize("view", ["q", "k^T"])
def test_permuted_attention_wires_take_the_compiled_loops_with_the_same_numbers(monkeypatch, view):
    """q and v are (B, H, N, d) views of a (B, N, H, d) projection, k^T a further transpose: the loops run
    on them in memory order, give the torch numbers and keep the input's strides."""
    g = torch.Generator().manual_seed(7)
    proj = torch.randn(9, 2, 11, 3, 5, generator=g) * 2  # (T+1, B, N, H, d)
    s = proj.permute(0, 1, 3, 2, 4) if view == "q" else proj.permute(0, 1, 3, 4, 2)
    assert not s.is_contiguous() and fused.usable(s)
    theta = (torch.rand(3, generator=g) + 0.1).view(1, 3, 1, 1)  # per head (channel_dim 1 of one slot)
    for fn, args in ((neuron.mt_spike_train, (s, theta, 6)), (neuron.mt_spike_train, (s, theta, 6, True)),
                     (tc.running_means, (s,)),
                     (tc.encode_from_means, (s,)), (tc.encode_from_means, (s[1:], s[0] * 0.5))):  # fmt: skip
        got, ref = fn(*args), _torch_only(monkeypatch, fn, *args)
        assert torch.equal(got, ref)
        assert got.stride() == s.stride() or fn is tc.encode_from_means
        assert fused.memory_order(got) == fused.memory_order(s)


def test_other_tensors_take_the_torch_code():
    x = torch.randn(3, 4)
    assert fused.usable(x)
    assert fused.usable(torch.randn(2, 3, 4).transpose(1, 2))  # a permutation with dim 0 outermost
    assert not fused.usable(x.t())  # dim 0 is not the outermost
    assert not fused.usable(torch.randn(4, 6)[:, ::2])  # not dense
    assert not fused.usable(x.double())
    assert not fused.usable(x.to(torch.bfloat16))
    assert not fused.usable(torch.randn(2, 3, requires_grad=True))  # numpy cannot carry a gradient


def test_the_neuron_rounds_its_input_update_as_torch_does_on_a_level_boundary(monkeypatch):
    """A membrane that lands one ulp from a level boundary: found in the embedded tower's first block, where
    the loop's u = x + s * inv, rounded twice, fired -theta/2 and torch's addcmul_, rounded once, -theta/4.
    The loop follows torch's rounding (fused.addcmul_rounds_once), and the other rounding would differ here."""
    seq = [0.15736587345600128, 1.7598798274993896, 0.7906918525695801, 0.26184606552124023,
           -0.10270977020263672, 0.08740782737731934, 0.35550785064697266, 0.11427569389343262,
           0.2259674072265625]  # fmt: skip
    s = torch.tensor(seq).view(9, 1, 1).expand(9, 1, 64).contiguous()  # 64 wide: torch's vector kernel
    theta = torch.tensor(24.236825942993164)
    got = neuron.mt_spike_train(s, theta, 6)
    assert torch.equal(got, _torch_only(monkeypatch, neuron.mt_spike_train, s, theta, 6))
    other = torch.empty_like(s)
    fused.compiled(fused._mt_train)(s.view(9, -1).numpy(), theta.view(1).numpy(), 1, 2.0**-5,
                                    other.view(9, -1).numpy(), False, not fused.addcmul_rounds_once())  # fmt: skip
    assert not torch.equal(got, other)


def _tower_outputs(monkeypatch, compiled: bool) -> torch.Tensor:
    from omegaconf import OmegaConf

    from spikevla_cli.models.vision import build_vision_model, image_size_of, model_inputs
    from spikevla_cli.snn.converter import ConversionConfig, convert

    root = Path(__file__).resolve().parents[2]
    ann = build_vision_model(OmegaConf.load(root / "conf/model/tiny_siglip.yaml"), seed=0)
    size = image_size_of(ann)
    g = torch.Generator().manual_seed(0)
    images = torch.rand(12, 3, size, size, generator=g) * 2 - 1
    snn = convert(ann, [model_inputs(ann, images[:4])], ConversionConfig(timesteps=8), progress=False)
    with monkeypatch.context() as m, torch.no_grad():
        if not compiled:
            m.setattr(fused, "_HAS_NUMBA", False)
        return snn(**model_inputs(ann, images[4:])).pooler_output


def test_the_embedded_tower_gives_the_torch_numbers_with_the_compiled_loops(monkeypatch):
    """The whole converted tower at T = 8, batch 8: millions of neuron updates, so rounding that differs only
    on level boundaries shows here although the per-call tests above miss it."""
    assert torch.equal(_tower_outputs(monkeypatch, True), _tower_outputs(monkeypatch, False))
