"""Weight quantisation: the grid against optimum-quanto, GPTQ against a naive OBS reference and against RTN."""

import pytest
import torch

from spikevla_cli.snn.spike_l.gptq import gptq, group_size_for, hessian, output_error, rtn


def _naive_obs(w: torch.Tensor, h: torch.Tensor, bits: int, damp: float) -> torch.Tensor:
    """GPTQ paper eq. (2)-(3) literally: per column, quantise, spread the error with H^-1, eliminate the column."""
    w = w.clone()
    cin = w.shape[1]
    h = h + damp * torch.mean(torch.diag(h)) * torch.eye(cin, dtype=h.dtype)
    hinv = torch.linalg.inv(h)
    lo, hi = w.amin(1, keepdim=True), w.amax(1, keepdim=True)  # per-row grid of the original row
    scale = (hi - lo) / (2**bits - 1)
    q = torch.zeros_like(w)
    for j in range(cin):
        q[:, j] = (torch.clamp(torch.round((w[:, j : j + 1] - lo) / scale), 0, 2**bits - 1) * scale + lo)[
            :, 0
        ]
        err = (w[:, j] - q[:, j]) / hinv[j, j]
        w[:, j:] -= err[:, None] * hinv[j, j:][None, :]
        hinv = hinv - hinv[:, j : j + 1] @ hinv[j : j + 1, :] / hinv[j, j]
    return q


def _correlated_inputs(n: int, c: int, seed: int = 0) -> torch.Tensor:
    g = torch.Generator().manual_seed(seed)
    mix = torch.randn(c, c, generator=g, dtype=torch.float64) / c**0.5
    return torch.randn(n, c, generator=g, dtype=torch.float64) @ (torch.eye(c, dtype=torch.float64) + 2 * mix)


def test_gptq_matches_naive_obs_reference():
    g = torch.Generator().manual_seed(1)
    w = torch.randn(12, 24, generator=g, dtype=torch.float64)
    h = hessian(_correlated_inputs(200, 24))
    h = h.double()
    ref = _naive_obs(w, h, bits=3, damp=0.01)
    for block in (24, 8, 5):  # lazy block updates give the same numbers
        got = gptq(w, h, bits=3, group_size=None, damp=0.01, block_size=block)
        assert torch.allclose(got, ref, atol=1e-9), block


def test_gptq_with_identity_hessian_is_round_to_nearest():
    w = torch.randn(16, 256)
    eye = torch.eye(256)
    assert torch.allclose(gptq(w, eye, 4, None, damp=0.0), rtn(w, 4, None), atol=1e-6)
    assert torch.allclose(gptq(w, eye, 4, 128, damp=0.0), rtn(w, 4, 128), atol=1e-6)


def test_gptq_beats_rtn_on_correlated_inputs_and_salient_weights_help():
    x = _correlated_inputs(2000, 64, seed=2).float()
    w = torch.randn(32, 64)
    h = hessian(x)
    e_rtn = output_error(w, rtn(w, 3, None), x)
    e_gptq = output_error(w, gptq(w, h, 3, None), x)
    e_split = output_error(w, gptq(w, h, 3, None, salient_fraction=0.05), x)
    assert e_gptq < 0.8 * e_rtn
    assert e_split < e_gptq


def test_grid_has_2_pow_bits_levels_per_group():
    w = torch.randn(8, 256)
    q = rtn(w, 4, 128).view(8, 2, 128)
    for row in q.reshape(16, 128):
        assert row.unique().numel() <= 16


def test_group_size_rule_matches_quanto():
    assert group_size_for(256, 128) == 128
    assert group_size_for(704, 128) == 64
    assert group_size_for(96, 128) is None
    assert group_size_for(4096, None) is None


@pytest.mark.parametrize("cin", [256, 704, 96])
def test_rtn_is_optimum_quanto_qint4(cin):
    quanto = pytest.importorskip("optimum.quanto")
    lin = torch.nn.Sequential(torch.nn.Linear(cin, 32))
    w = lin[0].weight.detach().clone()
    quanto.quantize(lin, weights=quanto.qint4)
    quanto.freeze(lin)
    ref = lin[0].weight.dequantize()
    assert torch.allclose(rtn(w, 4, group_size_for(cin, 128)), ref, atol=1e-6)
