"""Differential graded units: single-input nonlinear operators and two-input products on the differential code.

Single input F (LayerNorm, GELU incl. tanh approximation, Softmax, ...; paper eq. graded_single):
    c[t] = c[t-1] + x[t]/t,   out[t] = t * (F(c[t]) - F(c[t-1])),
with c[0] = the bias-pass input and F(c[0]) carried as the output's bias, so the output decodes to F(c[t])
exactly. F is the original ANN module applied to running means (DCGS exp_comp_neuron).

Two inputs (q k^T and attn v; paper eq. graded_binary), with increments a[t], b[t] and running means c_a, c_b:
    t * (c_a[t] c_b[t] - c_a[t-1] c_b[t-1]) = a[t] c_b[t-1] + c_a[t-1] b[t] + a[t] b[t] / t.
Derivation: c_a[t] = c_a[t-1] + a[t]/t (same for b); multiply out c_a[t] c_b[t] and subtract c_a[t-1] c_b[t-1].
The means on the right are the *previous* ones (the paper writes c_b[t]; with means that already contain
step t the last term would have to be -a b / t). Summing out[i]/i over i telescopes to c_a[t] c_b[t]:
the decoded product is exact, whatever the spikes.
"""

from __future__ import annotations

import torch
from torch import nn

from spikevla_cli.snn import timecode as tc
from spikevla_cli.snn.guard import inside_unit


class GradedUnit(nn.Module):
    """Differential graded unit around a single-input module ``fn``; plain ``fn`` in ANN mode.

    Shape: input ((T+1)*B, ...) in spiking mode; output of the same leading shape as ``fn`` gives.
    """

    def __init__(self, fn: nn.Module) -> None:
        super().__init__()
        self.fn = fn

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        ctx = tc.current()
        if ctx is None:
            return self.fn(x)
        with inside_unit():
            # running means in >= fp32: a bf16 model would otherwise accumulate rounding over t
            work = torch.promote_types(x.dtype, torch.float32)
            c = tc.running_means(tc.unfold(x, ctx).to(work))  # (T+1, B, ...)
            fc = self.fn(tc.fold(c).to(x.dtype))  # F on all T+1 running means at once: time folded into batch
            return tc.fold(tc.encode_from_means(tc.unfold(fc, ctx).to(work))).to(fc.dtype)


def product_wire(
    a: torch.Tensor, b: torch.Tensor, mode: str = "telescoped", zero_bias: bool = False
) -> torch.Tensor:
    """Output wire of the differential product unit for matmul a @ b.

    Args:
        a: wire (T+1, B, ..., N, K); b: wire (T+1, B, ..., K, M) (bias in slot 0, increments after).
        mode: "expand" evaluates the event-driven three-term update per step (batched over t);
            "telescoped" evaluates t * (P[t] - P[t-1]) with P[t] = c_a[t] @ c_b[t] (one matmul per step).
            Both give the same numbers up to rounding per unit (tests check it); end to end the rounding
            flips spikes downstream, so whole-model outputs differ (docs/convert.md); telescoped is ~3x cheaper.
        zero_bias: both operands are neuron outputs (slot 0 is exactly 0), which skips the bias terms.
    Returns:
        Wire (T+1, B, ..., N, M): bias c_a[0] @ c_b[0], increments as above.
    """
    ca = tc.running_means(a)
    cb = tc.running_means(b)
    if mode == "telescoped":
        if zero_bias:
            return telescoped_product(ca, cb)
        return tc.encode_from_means(torch.matmul(ca, cb))
    if mode != "expand":
        raise ValueError(f"snn.product_mode={mode}: expected expand or telescoped")
    da, db = (a[1:], b[1:]) if zero_bias else (a[1:] - a[:1], b[1:] - b[:1])
    t = tc.step_index(a.shape[0] - 1, a, a.dim() - 1)
    bias = torch.matmul(ca[:1], cb[:1])
    inc = torch.matmul(da, cb[:-1]) + torch.matmul(ca[:-1], db) + torch.matmul(da / t, db)
    return torch.cat([bias, bias + inc], dim=0)


def telescoped_product(ca: torch.Tensor, cb: torch.Tensor) -> torch.Tensor:
    """Telescoped product wire from the operands' running means (T+1, B, ..., N, K) and (T+1, B, ..., K, M)
    when both operands are spike wires (c[0] = 0, so P[0] = 0: one matmul fewer)."""
    p = torch.matmul(ca[1:], cb[1:])
    return tc.encode_from_means(p, bias=torch.zeros_like(p[0]))


class MatMul(nn.Module):
    """``a @ b`` as a module, so attention products can be found and converted (ANN-equivalent)."""

    def forward(self, a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
        return torch.matmul(a, b)


class Softmax(nn.Softmax):
    """Softmax over ``dim`` computed in float32 like HF's eager attention, cast back to the input dtype."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.softmax(x, dim=self.dim, dtype=torch.float32).to(x.dtype)
