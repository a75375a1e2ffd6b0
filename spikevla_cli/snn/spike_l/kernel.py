"""The Spike-L encoder as one compiled loop on CPU (numba): gather, per-token statistics, spike tokens, scaling.

What it computes is :func:`spikevla_cli.snn.spike_l.plan.encode` on a modality's own layout (no padding): for each
row and branch b, z = min and range over the branch's channels, then the soft-reset IF neuron's multi-level spike
tokens in closed form (neuron.py: N(j L) = floor(j u + 1/2), u = (x - z) L / range, s[j] = N(j L) - N((j-1) L)),
each scaled by V_th,b / T_b, then the zero points. The weight multiply stays a torch matmul over the T' step
columns, as in the torch path: the spike tokens still hit the weights step by step.

Why a compiled loop: at the embedded VLA's size (width 128, 45 tokens) the torch encoder is ~25 small ops per
unit of ~5-10 us dispatch each, several times the unit's matmul; one loop over the row's channels does the same
arithmetic in a few microseconds. The arithmetic follows the torch path op for op in float32 (x - z, times
L / range, times j, plus 1/2, floor), so the spike tokens are the same bit for bit
(tests/snn/spike_l/test_kernel.py). Single-threaded (torch's intra-op threads do not apply): used for CPU tensors
only, the torch path elsewhere.
"""

from __future__ import annotations

import numpy as np
import torch

from spikevla_cli.snn import fused
from spikevla_cli.snn.spike_l.neuron import _EPS, INITIAL_POTENTIAL

_NO_HIST = np.zeros(1, dtype=np.int64)  # stands for the histogram when not recording (numba needs an array)


def _encode_rows(  # pragma: no cover - compiled; its results are tested against the torch encoder
    x: np.ndarray,
    order: np.ndarray,
    shape: np.ndarray,
    gather: np.ndarray,
    levels: float,
    out: np.ndarray,
    hist: np.ndarray,
    record: bool,
) -> None:
    """Every row of ``x`` (n, C) float32, in modality order, into ``out`` (n, K_max); ``hist`` (L+1,) counts levels.

    ``order`` = [starts (M+1), rows (n)]: rows starts[m]..starts[m+1]-1 of ``order[M+1:]`` are modality m's, and
    are written to out rows of the same positions. ``shape[m]`` = [branches, w_0, T_0, w_1, T_1]; ``gather[m]``
    lists modality m's channels branch by branch (w_b each). Columns of an out row of modality m: T_b * w_b spike
    columns per branch (step-major), then one zero point per branch (the K_m columns its weight stack reads).
    Compiled by numba on the first call (cached on disk); the body has plain Python semantics. The count
    j u + 1/2 is never negative, so its floor is a truncation to integer (cheaper than floor).
    """
    half = np.float32(INITIAL_POTENTIAL)
    eps = np.float32(_EPS)
    lv = np.float32(levels)
    n_mod = shape.shape[0]
    buf = np.empty(gather.shape[1], dtype=np.float32)
    for m in range(n_mod):
        nb = shape[m, 0]
        spike_cols = 0
        g_total = 0
        for b in range(nb):
            spike_cols += shape[m, 1 + 2 * b] * shape[m, 2 + 2 * b]
            g_total += shape[m, 1 + 2 * b]
        g = gather[m]
        for i in range(order[m], order[m + 1]):
            row = x[order[n_mod + 1 + i]]
            for k in range(g_total):  # the row's channels in branch order, contiguous
                buf[k] = row[g[k]]
            dst = out[i]
            g0 = 0
            o = 0
            for b in range(nb):
                w = shape[m, 1 + 2 * b]
                t_b = shape[m, 2 + 2 * b]
                xb = buf[g0 : g0 + w]
                lo = xb[0]
                hi = xb[0]
                for j in range(1, w):
                    lo = min(lo, xb[j])
                    hi = max(hi, xb[j])
                rng = max(hi - lo, eps)
                gain = lv / rng
                scale = rng * (np.float32(1.0) / (np.float32(t_b) * lv))  # V_th,b / T_b = range / (L T_b)
                if t_b == 1:
                    seg = dst[o : o + w]
                    for j in range(w):
                        seg[j] = np.float32(np.int32((xb[j] - lo) * gain + half)) * scale
                else:
                    for j in range(w):
                        u = (xb[j] - lo) * gain
                        prev = np.float32(0.0)
                        for t in range(t_b):
                            count = np.float32(np.int32(u * np.float32(t + 1) + half))
                            dst[o + t * w + j] = (count - prev) * scale
                            prev = count
                if (
                    record
                ):  # the levels again by the same arithmetic (a separate pass keeps the loops above lean)
                    for j in range(w):
                        u = (xb[j] - lo) * gain
                        prev = np.float32(0.0)
                        for t in range(t_b):
                            count = np.float32(np.int32(u * np.float32(t + 1) + half))
                            hist[np.int64(count - prev)] += 1
                            prev = count
                dst[spike_cols + b] = lo
                g0 += w
                o += t_b * w


class Layout:
    """Every modality's own layout of one unit as arrays for the compiled loop, from its salient masks (M, C).

    The same layout as plan.build_plan gives a modality on its own: the rest branch (1 step), then the salient
    branch (T' steps), each with its channels in ascending order, a branch the modality does not have left out.
    Built from the masks alone, so a modality that never occurs costs no weight stack.
    """

    def __init__(self, salient: torch.Tensor, merged_steps: int, merge_window: int) -> None:
        n_mod, c = salient.shape
        self.shape = np.zeros((n_mod, 5), dtype=np.int64)
        self.gather = np.zeros((n_mod, c), dtype=np.int64)
        self.columns, self.slots = [], []
        for m in range(n_mod):
            branches = [
                (torch.nonzero(mask).flatten(), t)
                for mask, t in ((~salient[m], 1), (salient[m], merged_steps))
            ]
            branches = [(idx, t) for idx, t in branches if idx.numel()]
            cols = torch.cat([idx for idx, _ in branches]).cpu().numpy()
            self.gather[m, : cols.shape[0]] = cols
            self.shape[m, 0] = len(branches)
            for b, (idx, t) in enumerate(branches):
                self.shape[m, 1 + 2 * b], self.shape[m, 2 + 2 * b] = idx.numel(), t
            self.slots.append(sum(idx.numel() * t for idx, t in branches))
            self.columns.append(self.slots[-1] + len(branches))
        self.levels = float(merge_window)


def encode_rows(x2: torch.Tensor, order: np.ndarray, layout: Layout, hist: np.ndarray | None) -> torch.Tensor:
    """Spike-token rows (n, max K_m) of the contiguous float32 CPU rows ``x2`` (n, C), in modality order (see
    :func:`_encode_rows`); ``hist`` (L+1,) int64, if given, gains the count of every spike level written."""
    out = torch.empty(x2.shape[0], max(layout.columns), dtype=torch.float32)
    record = hist is not None
    fused.compiled(_encode_rows)(x2.numpy(), order, layout.shape, layout.gather, layout.levels, out.numpy(),
                 hist if record else _NO_HIST, record)  # fmt: skip
    return out
