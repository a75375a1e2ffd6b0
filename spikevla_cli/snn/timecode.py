"""Differential time code: the wire format every converted unit reads and writes, with time folded into batch.

A spiking model of horizon T runs ONE forward pass on a batch of (T+1)*B samples, time-major:
slot 0 is the *bias pass* (the input is all zeros, so every constant of the network -- biases, position
embeddings, probe/cls tokens, attention masks -- shows up there), slot 1 carries the input, slots 2..T carry
zero input increments (DCGS "diff_rate" protocol; docs/convert.md "Time protocol").

Wire convention, for any tensor s flowing between units, viewed as s[0..T] of shape (T+1, B, ...):
  bias b = s[0], increments d[t] = s[t] - s[0] (t >= 1), decoded value c[t] = b + sum_{i<=t} d[i] / i.
Affine ops (linear layers with bias, residual adds, scalings, reshapes, constant additions) map this code
exactly onto itself, because L(s[t]) - L(s[0]) = W (s[t] - s[0]). Only the stateful units (neurons, graded
units, products) have to know about time; they read T and B from the active :class:`TimeContext`.
"""

from __future__ import annotations

import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import torch

from spikevla_cli.snn import fused


@dataclass
class TimeContext:
    """What a unit needs to unfold its folded input: horizon ``steps`` = T and real batch size ``batch`` = B."""

    steps: int
    batch: int
    record: bool = False  # collect per-step spike counts (SOPs) while running

    @property
    def slots(self) -> int:
        """T + 1 (bias pass + T steps)."""
        return self.steps + 1


_state = threading.local()


def current() -> TimeContext | None:
    """The active time context, or None when the model runs as the ANN (calibration, equivalence checks)."""
    return getattr(_state, "ctx", None)


@contextmanager
def time_context(ctx: TimeContext) -> Iterator[TimeContext]:
    """Run the enclosed forward pass in spiking mode with horizon ``ctx.steps``."""
    prev = current()
    _state.ctx = ctx
    try:
        yield ctx
    finally:
        _state.ctx = prev


def unfold(x: torch.Tensor, ctx: TimeContext) -> torch.Tensor:
    """((T+1)*B, ...) -> (T+1, B, ...) (a view)."""
    return x.view(ctx.slots, ctx.batch, *x.shape[1:])


def fold(x: torch.Tensor) -> torch.Tensor:
    """(T+1, B, ...) -> ((T+1)*B, ...)."""
    return x.reshape(x.shape[0] * x.shape[1], *x.shape[2:])


def step_index(steps: int, like: torch.Tensor, extra_dims: int) -> torch.Tensor:
    """t = 1..T as a float tensor of shape (T, 1, ..., 1) with ``extra_dims`` trailing singleton dims."""
    t = torch.arange(1, steps + 1, device=like.device, dtype=like.dtype)
    return t.view(steps, *([1] * extra_dims))


def running_means(s: torch.Tensor) -> torch.Tensor:
    """Decoded values c[0..T] of a wire s of shape (T+1, B, ...): c[0] = s[0], c[t] = c[t-1] + (s[t]-s[0])/t.

    Returns (T+1, B, ...). Computed slot by slot: two ops per step on one slot, which stays in cache, are
    cheaper on CPU than whole-sequence passes (and torch.cumsum over a leading dim is strided). On CPU the
    compiled loop of fused.py does the same ops in one pass per step.
    """
    if fused.usable(s):
        return fused.running_means(s)
    c = torch.empty_like(s)
    c[0] = s[0]
    for t in range(1, s.shape[0]):
        torch.add(c[t - 1], s[t], alpha=1.0 / t, out=c[t])
        c[t].add_(s[0], alpha=-1.0 / t)
    return c


def encode_from_means(c: torch.Tensor, bias: torch.Tensor | None = None) -> torch.Tensor:
    """Inverse of :func:`running_means`: wire s with s[0] = c[0], s[t] = c[0] + t * (c[t] - c[t-1]).

    This is the graded unit's output rule (paper eq. graded_single: x[t] = t * (F(c[t]) - F(c[t-1]))), with
    F(c[0]) -- the unit's response to the bias pass -- carried as the bias of the next unit.
    With ``bias`` given, ``c`` holds c[1..T] only and c[0] = ``bias`` (shape of one slot).
    """
    c0 = c[0] if bias is None else bias
    rest = c[1:] if bias is None else c
    if fused.usable(c0, rest):
        return fused.encode_from_means(c0, rest)
    out = torch.empty((rest.shape[0] + 1, *rest.shape[1:]), dtype=c.dtype, device=c.device)
    out[0] = c0
    for i in range(rest.shape[0]):
        t = i + 1
        prev = c0 if i == 0 else rest[i - 1]
        torch.add(c0, rest[i], alpha=float(t), out=out[t])
        out[t].add_(prev, alpha=-float(t))
    return out


def pulse_input(x: torch.Tensor, steps: int) -> torch.Tensor:
    """Input sequence [0, x, 0, ..., 0] folded to ((T+1)*B, ...): bias pass, then x once (decodes to x at every t)."""
    seq = torch.zeros((steps + 1, *x.shape), dtype=x.dtype, device=x.device)
    seq[1] = x
    return fold(seq)
