"""Compiled CPU loops (numba) for the elementwise time recurrences of the spiking units, and the lazy compiler.

The differential code runs T steps of a few elementwise ops per unit: the MT neuron ~7 ops per step, the
running means and their inverse 2 per step (timecode.py, neuron.py). In torch each op is a pass over a whole
slot, so a neuron reads and writes its wire ~7T times; the loops here keep each element's state in registers
and pass over the wire once. Each repeats its torch twin op for op in float32, rounding once where torch's
kernels fuse a multiply-add, so the numbers are the same bit for bit (tests/snn/test_fused.py checks it); the
torch code stays the reference and runs wherever these do not (CUDA, other dtypes, an install without numba).
Single-threaded, like the benches' one torch thread.
"""

from __future__ import annotations

import functools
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


def memory_order(t: torch.Tensor) -> list[int] | None:
    """The dims of ``t`` from outermost to innermost in memory, dim 0 first, when ``t`` is a permutation of a
    contiguous tensor whose dim 0 is outermost; else None. Attention hands its units such wires: q and v are
    (B, H, N, d) views of a (B, N, H, d) projection and k^T a transposed view of k. Elementwise loops run on
    them in memory order and leave the same strides, so they need no copy."""
    if t.is_contiguous():
        return list(range(t.dim()))
    perm = sorted(range(t.dim()), key=lambda d: (d != 0, -t.stride(d), d))
    return perm if t.permute(perm).is_contiguous() else None


def _flat(t: torch.Tensor, perm: list[int]) -> np.ndarray:
    """(T+1, n) numpy view of wire ``t`` in memory order ``perm`` (no copy)."""
    m = t.permute(perm)
    return m.view(m.shape[0], -1).numpy()


def usable(*tensors: torch.Tensor) -> bool:
    """The compiled loops take float32 CPU tensors outside autograd (no gradient flows through them) that are
    contiguous or, for a wire, a permutation of a contiguous one with time outermost (:func:`memory_order`)."""
    return _HAS_NUMBA and all(
        t.device.type == "cpu"
        and t.dtype == torch.float32
        and not t.requires_grad
        and memory_order(t) is not None
        for t in tensors
    )


def _mt_train(  # pragma: no cover - compiled; tested against the torch loop
    s: np.ndarray, theta: np.ndarray, inner: int, levels_floor: float, out: np.ndarray, means: bool, fma: bool
) -> None:
    """neuron.mt_spike_train on s (T+1, n) -> out (T+1, n); with ``means``, out gets the running means of the
    spike wire instead (timecode.running_means of it, the same float ops as :func:`_means`: a spike wire's
    slot 0 is 0, so its -s[0]/t term adds -0.0, which changes nothing). Element e has threshold theta[(e // inner) % C]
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
    acc = np.zeros(chunk, np.float32)  # running mean of the output (``means``)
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
            acc[k] = zero
        for step in range(1, steps + 1):
            row, brow, srow = out[step, c0 : c0 + m], bits[step, c0 : c0 + m], s[step, c0 : c0 + m]
            if step == 1:
                for k in range(m):
                    u[k] = srow[k] * inv[k]
            # Separate loops per case, not a branch inside one: with the branch inside, numba did not vectorise
            # them and the neuron took 1.9x as long (0.84 vs 0.44 ms on the small tower's slot).
            elif fma:  # torch's addcmul_ rounds once (:func:`addcmul_rounds_once`); float64 holds the product
                mult = np.float32(step / (step - 1))
                for k in range(m):
                    x = v[k] * mult
                    x = x - s0inv[k]
                    u[k] = np.float32(np.float64(x) + np.float64(srow[k]) * np.float64(inv[k]))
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
            if means:
                a = np.float64(np.float32(1.0 / step))
                for k in range(m):
                    z = min(max(row[k], -one), one)
                    v[k] = u[k] - gain * z
                    acc[k] = np.float32(np.float64(acc[k]) + a * np.float64(z * th[k]))
                    row[k] = acc[k]
            else:
                for k in range(m):
                    z = min(max(row[k], -one), one)
                    v[k] = u[k] - gain * z
                    row[k] = z * th[k]


@functools.cache
def addcmul_rounds_once() -> bool:
    """Whether torch's CPU ``addcmul_`` (the neuron's u += s * inv) rounds x + a b once, as a fused multiply-add.
    Its vectorised kernels do where the compiler contracted them (the AVX2/AVX-512 builds here); a kernel
    without FMA rounds the product first. The neuron's loop follows whichever torch does, so that the
    spikes stay the torch loop's bit for bit: an ulp in u flips a spike where u sits on a level boundary
    (2 of 1.2 M spikes of one block of the embedded tower, before this check)."""
    g = torch.Generator().manual_seed(0)
    x, a, b = (torch.randn(4096, generator=g) for _ in range(3))
    once = (x.double() + a.double() * b.double()).float()
    return torch.equal(x.clone().addcmul_(a, b), once)


def mt_spike_train(
    s: torch.Tensor, theta: torch.Tensor, num_levels: int, means: bool = False
) -> torch.Tensor:
    """The MT neuron's output wire for a wire s (T+1, B, ...) that :func:`usable` takes and thresholds ``theta``
    broadcastable to one slot: what neuron.mt_spike_train returns (``means``: the running means of it)."""
    perm = memory_order(s)
    slot_perm = [d - 1 for d in perm[1:]]
    slot = s.permute(perm).shape[1:]  # one slot's shape in memory order
    aligned = (1,) * (s.dim() - 1 - theta.dim()) + tuple(theta.shape)  # theta aligned to the slot's dims
    theta = theta.reshape(aligned).permute(slot_perm)
    axes = [i for i, d in enumerate(theta.shape) if d != 1]
    if len(axes) > 1:  # thresholds over several dims: spell them out per element
        th, inner = theta.expand(slot).contiguous().view(-1), 1
    else:
        th = theta.contiguous().view(-1)
        inner = math.prod(slot[axes[0] + 1 :]) if axes else 1
    out = torch.empty_like(s)  # s's strides: the same memory order
    compiled(_mt_train)(_flat(s, perm), th.numpy(), inner, 2.0 ** -(num_levels - 1), _flat(out, perm), means,
                        addcmul_rounds_once())  # fmt: skip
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
    perm = memory_order(s)
    c = torch.empty_like(s)  # s's strides
    compiled(_means)(_flat(s, perm), _flat(c, perm))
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
    perm = memory_order(rest)
    inv = sorted(range(len(perm)), key=perm.__getitem__)
    slot_perm = [d - 1 for d in perm[1:]]
    mem = rest.permute(perm)
    out = torch.empty((mem.shape[0] + 1, *mem.shape[1:]), dtype=rest.dtype)  # in rest's memory order
    c0 = c0.expand(rest.shape[1:]).permute(slot_perm).contiguous()
    compiled(_encode)(
        c0.view(-1).numpy(), mem.reshape(mem.shape[0], -1).numpy(), out.view(out.shape[0], -1).numpy()
    )
    return out.permute(inv)
