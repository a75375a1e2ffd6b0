"""Surrogate-gradient spike functions for Spike-A (Heaviside forward, smooth/boxed backward).

``rect`` is PopSAN's ``PseudoSpikeRect``: d spike / d v = 1 inside |v - v_th| < width, else 0
(combra-lab/pop-spiking-deep-rl, SPIKE_PSEUDO_GRAD_WINDOW = 0.5). ``straight_through`` passes the gradient
unchanged, which is how PopSAN's deterministic encoder lets mu and sigma learn.
"""

from __future__ import annotations

import torch


class _RectSpike(torch.autograd.Function):
    """Heaviside(x) forward; backward 1{|x| < width}. ``x`` is the membrane minus threshold."""

    @staticmethod
    def forward(ctx: torch.autograd.function.FunctionCtx, x: torch.Tensor, width: float) -> torch.Tensor:  # type: ignore[override]
        ctx.save_for_backward(x)
        ctx.width = width
        return (x >= 0).to(x.dtype)

    @staticmethod
    def backward(ctx: torch.autograd.function.FunctionCtx, grad: torch.Tensor) -> tuple[torch.Tensor, None]:  # type: ignore[override]
        (x,) = ctx.saved_tensors
        return grad * (x.abs() < ctx.width).to(grad.dtype), None


def rect_spike(x: torch.Tensor, width: float = 0.5) -> torch.Tensor:
    """Spike = 1[x >= 0] with a rectangular surrogate gradient of half-width ``width``. Shape preserved."""
    return _RectSpike.apply(x, width)


def straight_through_spike(x: torch.Tensor) -> torch.Tensor:
    """Spike = 1[x >= 0] whose gradient w.r.t. ``x`` is the identity (straight-through estimator)."""
    hard = (x >= 0).to(x.dtype)
    return x + (hard - x).detach()


SURROGATES = {"rect": rect_spike}
