"""Compiled CPU loops (numba) for the elementwise time recurrences of the spiking units, and the lazy compiler.

The differential code runs T steps of a few elementwise ops per unit: the MT neuron ~7 ops per step, the
running means and their inverse 2 per step (timecode.py, neuron.py). In torch each op is a pass over a whole
slot, so a neuron reads and writes its wire ~7T times; the loops here keep each element's state in registers
and pass over the wire once. Each repeats its torch twin op for op in float32, so the numbers are the same bit
for bit (tests/snn/test_fused.py checks it); the torch code stays the reference and runs wherever these do not
(CUDA, other dtypes, an install without numba). Single-threaded, like the benches' one torch thread.
"""

from __future__ import annotations

import importlib.util
import math
from collections.abc import Callable

import numpy as np
import torch

_HAS_NUMBA = importlib.util.find_spec("numba") is not None  # a dependency; without it the torch code runs
_compiled: dict[Callable, Callable] = {}


def available() -> bool:
    """True where the compiled loops can run (numba importable)."""
    return _HAS_NUMBA


def compiled(fn: Callable) -> Callable:
    """``fn`` compiled by numba on first use (importing numba costs ~0.5 s that commands without a spiking
    model should not pay; compiling ~1-2 s once per loop, then numba's on-disk cache loads it)."""
    if fn not in _compiled:
        import numba

        _compiled[fn] = numba.njit(cache=True, nogil=True)(fn)
    return _compiled[fn]


def usable(*tensors: torch.Tensor) -> bool:
    """The compiled loops take contiguous float32 CPU tensors outside autograd (no gradient flows through them)."""
    return _HAS_NUMBA and all(
        t.device.type == "cpu" and t.dtype == torch.float32 and t.is_contiguous() and not t.requires_grad
        for t in tensors
    )


def _mt_train(  # pragma: no cover - compiled; tested against the torch loop
    s: np.ndarray, theta: np.ndarray, inner: int, levels_floor: float, out: np.ndarray
) -> None:
    """neuron.mt_spike_train on s (T+1, n) -> out (T+1, n). Element e has threshold theta[(e // inner) % C]
    (C = len(theta): one per tensor, or per channel of a slot laid out (outer, C, inner)). Compiled; the
    elements go in chunks whose state (membrane, 1 / (0.75 theta), ...) stays in cache over the T steps, and
    each step is a few branch-free passes over the chunk (they vectorise), the MT level taken from the float's
    sign and exponent bits through an int32 view, as the torch code does."""
    steps = s.shape[0] - 1
    n = s.shape[1]
    lam = np.float32(levels_floor * (1.0 - 2.0**-20))
    gain = np.float32(1.0 / 0.75)
    zero, one = np.float32(0.0), np.float32(1.0)
    chunk = 4096
    inv = np.empty(chunk, np.float32)
    s0inv = np.empty(chunk, np.float32)
    v = np.empty(chunk, np.float32)  # membrane after reset, in units of 0.75 theta
    u = np.empty(chunk, np.float32)
    th = np.empty(chunk, np.float32)
    bits = out.view(np.int32)
    mask = np.int32(-8388608)  # sign + exponent bits (neuron._SIGN_EXP_MASK)
    n_ch = theta.shape[0]
    ch, pos = 0, 0  # element e's channel and its place in the run of ``inner`` (counters: no division)
    for c0 in range(0, n, chunk):
        m = min(chunk, n - c0)
        for k in range(m):
            th[k] = theta[ch]
            pos += 1
            if pos == inner:
                pos = 0
                ch = ch + 1 if ch + 1 < n_ch else 0
            inv[k] = one / (np.float32(0.75) * th[k])
            s0inv[k] = s[0, c0 + k] * inv[k]
            out[0, c0 + k] = zero
        for step in range(1, steps + 1):
            row, brow, srow = out[step, c0 : c0 + m], bits[step, c0 : c0 + m], s[step, c0 : c0 + m]
            if step == 1:
                for k in range(m):
                    u[k] = srow[k] * inv[k]
            else:
                mult = np.float32(step / (step - 1))
                for k in range(m):
                    x = v[k] * mult
                    x = x - s0inv[k]
                    u[k] = x + srow[k] * inv[k]
            for k in range(m):  # hardshrink
                row[k] = u[k] if abs(u[k]) > lam else zero
            for k in range(m):
                brow[k] = brow[k] & mask
            for k in range(m):
                z = min(max(row[k], -one), one)
                v[k] = u[k] - gain * z
                row[k] = z * th[k]


def mt_spike_train(s: torch.Tensor, theta: torch.Tensor, num_levels: int) -> torch.Tensor:
    """The MT neuron's output wire for s (T+1, B, ...) float32 contiguous and thresholds ``theta``
    broadcastable to one slot: what neuron.mt_spike_train returns."""
    slot = s.shape[1:]
    shape = (1,) * (len(slot) - theta.dim()) + tuple(theta.shape)  # aligned to the slot's dims
    axes = [i for i, d in enumerate(shape) if d != 1]
    if len(axes) > 1:  # thresholds over several dims: spell them out per element
        th, inner = theta.expand(slot).contiguous().view(-1), 1
    else:
        th = theta.contiguous().view(-1)
        inner = math.prod(slot[axes[0] + 1 :]) if axes else 1
    out = torch.empty_like(s)
    compiled(_mt_train)(s.view(s.shape[0], -1).numpy(), th.numpy(), inner, 2.0 ** -(num_levels - 1),
                        out.view(s.shape[0], -1).numpy())  # fmt: skip
    return out


def _means(s: np.ndarray, c: np.ndarray) -> None:  # pragma: no cover - compiled
    """timecode.running_means: c[0] = s[0], c[t] = c[t-1] + s[t] / t - s[0] / t, in that order.

    torch's add(x, y, alpha) is one fused multiply-add. A float32 product is exact in float64, so the float64
    sum rounded to float32 is that fma's result (a double rounding could differ, at odds of ~2^-29).
    """
    n = s.shape[1]
    acc = np.empty(n, np.float32)
    s0 = s[0]
    for e in range(n):
        acc[e] = s0[e]
        c[0, e] = s0[e]
    for t in range(1, s.shape[0]):
        a = np.float64(np.float32(1.0 / t))
        b = np.float64(np.float32(-1.0 / t))
        st, ct = s[t], c[t]
        for e in range(n):
            x = np.float32(np.float64(acc[e]) + a * np.float64(st[e]))
            y = np.float32(np.float64(x) + b * np.float64(s0[e]))
            acc[e] = y
            ct[e] = y


def running_means(s: torch.Tensor) -> torch.Tensor:
    c = torch.empty_like(s)
    compiled(_means)(s.view(s.shape[0], -1).numpy(), c.view(s.shape[0], -1).numpy())
    return c


def _encode(c0: np.ndarray, rest: np.ndarray, out: np.ndarray) -> None:  # pragma: no cover - compiled
    """timecode.encode_from_means: out[0] = c0, out[t] = c0 + t c[t] - t c[t-1] (c[0] = c0), in that order
    (fused multiply-adds as in :func:`_means`)."""
    n = c0.shape[0]
    for e in range(n):
        out[0, e] = c0[e]
    for i in range(rest.shape[0]):
        t = np.float64(i + 1)
        prev = c0 if i == 0 else rest[i - 1]
        r, o = rest[i], out[i + 1]
        for e in range(n):
            x = np.float32(np.float64(c0[e]) + t * np.float64(r[e]))
            o[e] = np.float32(np.float64(x) - t * np.float64(prev[e]))


def encode_from_means(c0: torch.Tensor, rest: torch.Tensor) -> torch.Tensor:
    """Wire (T+1, ...) from the bias slot c0 and the running means rest = c[1..T] (timecode.encode_from_means)."""
    out = torch.empty((rest.shape[0] + 1, *rest.shape[1:]), dtype=rest.dtype)
    compiled(_encode)(c0.reshape(-1).numpy(), rest.view(rest.shape[0], -1).numpy(),
                      out.view(out.shape[0], -1).numpy())  # fmt: skip
    return out
