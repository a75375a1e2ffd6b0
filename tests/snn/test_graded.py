"""Graded units and the two-input product: exact telescoping of the differential code."""

from __future__ import annotations

import pytest
import torch
from torch import nn
from transformers.activations import GELUTanh

from spikevla_cli.snn import timecode as tc
from spikevla_cli.snn.graded import GradedUnit, product_wire


def _random_wire(*shape: int, seed: int = 0) -> torch.Tensor:
    return torch.randn(*shape, generator=torch.Generator().manual_seed(seed), dtype=torch.float64)


def test_running_means_match_the_recursion_and_encode_inverts_them() -> None:
    s = _random_wire(7, 2, 3)
    c = tc.running_means(s)
    ref = [s[0]]
    for t in range(1, 7):
        ref.append(ref[-1] + (s[t] - s[0]) / t)
    assert torch.allclose(c, torch.stack(ref), atol=1e-12)
    assert torch.allclose(tc.encode_from_means(c), s, atol=1e-12)


@pytest.mark.parametrize(
    "fn", [nn.LayerNorm(5, dtype=torch.float64), nn.GELU(), GELUTanh(), nn.Softmax(dim=-1)], ids=str
)
def test_graded_unit_output_decodes_to_f_of_running_mean(fn: nn.Module) -> None:
    steps, batch = 6, 3
    x = _random_wire(steps + 1, batch, 4, 5, seed=1)
    unit = GradedUnit(fn)
    with torch.no_grad(), tc.time_context(tc.TimeContext(steps, batch)):
        out = tc.unfold(unit(tc.fold(x)), tc.TimeContext(steps, batch))
    c_in = tc.running_means(x)
    c_out = tc.running_means(out)
    for t in range(steps + 1):  # decoded output is F(c[t]) exactly, the bias pass included
        assert torch.allclose(c_out[t], fn(c_in[t]), atol=1e-12)
    # per step the unit emits t * (F(c[t]) - F(c[t-1])) on top of the bias F(c[0])
    assert torch.allclose(out[3] - out[0], 3 * (fn(c_in[3]) - fn(c_in[2])), atol=1e-12)
    assert torch.equal(unit(x[1]), fn(x[1]))  # ANN mode: the original op


@pytest.mark.parametrize("zero_bias", [False, True])
def test_two_input_expansion_telescopes_with_previous_means(zero_bias: bool) -> None:
    steps = 8
    a = _random_wire(steps + 1, 2, 3, 4, 5, seed=2)
    b = _random_wire(steps + 1, 2, 3, 5, 6, seed=3)
    if zero_bias:
        a[0].zero_()
        b[0].zero_()
    ca, cb = tc.running_means(a), tc.running_means(b)
    # Per step, with increments x_a, x_b and PREVIOUS means c_a[t-1], c_b[t-1]:
    # t (c_a[t] c_b[t] - c_a[t-1] c_b[t-1]) = x_a c_b[t-1] + c_a[t-1] x_b + x_a x_b / t
    for t in range(1, steps + 1):
        xa, xb = a[t] - a[0], b[t] - b[0]
        lhs = t * (ca[t] @ cb[t] - ca[t - 1] @ cb[t - 1])
        assert torch.allclose(lhs, xa @ cb[t - 1] + ca[t - 1] @ xb + xa @ xb / t, atol=1e-10)
        # the paper's literal form with c_b[t] (means including step t) is off by 2 x_a x_b / t
        paper = xa @ cb[t] + ca[t] @ xb + xa @ xb / t
        assert not torch.allclose(paper, lhs, atol=1e-6)
    for mode in ("expand", "telescoped"):
        out = product_wire(a, b, mode, zero_bias=zero_bias)
        decoded = tc.running_means(out)
        for t in range(steps + 1):  # decoded product is exactly c_a[t] @ c_b[t]
            assert torch.allclose(decoded[t], ca[t] @ cb[t], atol=1e-10)
    assert torch.allclose(
        product_wire(a, b, "expand", zero_bias), product_wire(a, b, "telescoped", zero_bias), atol=1e-10
    )
    with pytest.raises(ValueError):
        product_wire(a, b, "bogus")
