"""Differential time code: the wire format every converted unit reads and writes, with time folded into batch.

A spiking model of horizon T runs ONE forward pass on a batch of (T+1)*B samples, time-major:
slot 0 is the *bias pass* (the input is all zeros, so every constant of the network -- biases, position
embeddings, probe/cls tokens, attention masks -- shows up there), slot 1 carries the input, slots 2..T carry
zero input increments (DCGS "diff_rate" protocol, notes/conversion.md sec. 1.2).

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

    Returns (T+1, B, ...). Cost: a few elementwise passes and one cumsum, all over the folded batch.
    """
    b = s[0]
    t = step_index(s.shape[0] - 1, s, s.dim() - 1)
    c = torch.cumsum((s[1:] - b) / t, dim=0) + b
    return torch.cat([b.unsqueeze(0), c], dim=0)


def encode_from_means(c: torch.Tensor) -> torch.Tensor:
    """Inverse of :func:`running_means`: wire s with s[0] = c[0], s[t] = c[0] + t * (c[t] - c[t-1]).

    This is the graded unit's output rule (paper eq. graded_single: x[t] = t * (F(c[t]) - F(c[t-1]))), with
    F(c[0]) -- the unit's response to the bias pass -- carried as the bias of the next unit.
    """
    t = step_index(c.shape[0] - 1, c, c.dim() - 1)
    return torch.cat([c[:1], c[:1] + t * (c[1:] - c[:-1])], dim=0)


def pulse_input(x: torch.Tensor, steps: int) -> torch.Tensor:
    """Input sequence [0, x, 0, ..., 0] folded to ((T+1)*B, ...): bias pass, then x once (decodes to x at every t)."""
    seq = torch.zeros((steps + 1, *x.shape), dtype=x.dtype, device=x.device)
    seq[1] = x
    return fold(seq)
