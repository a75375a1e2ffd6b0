"""How a spiking Linear lays out its spike tokens: one column layout shared by every modality.

Each modality m splits the input channels into branches b (rest: 1 merged step, salient: T' steps) of k_b(m)
channels. The shared layout gives branch b the width w_b = max_m k_b(m): T_b * w_b spike columns, then one
zero-point column per branch. Modality m gathers its own channels into that layout, padding a branch it fills
with fewer than w_b channels by repeating one of that branch's channels (min and max, hence the zero point and
threshold, are unchanged), and its weight stack has zero rows at the padded columns, so they add nothing.
With one layout, the tokens of every modality are encoded by the same few ops at once; only the matmul is per
modality (its own weights). Padding costs matmul columns only where the modalities' branch sizes differ.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import torch

from spikevla_cli.snn.spike_l.neuron import _EPS, if_counts_into, spike_tokens, token_code


class Plan(NamedTuple):
    """The shared layout of one spiking Linear.

    steps: merged steps T_b per branch (rest first); widths: w_b; sizes: (M, branches) real k_b(m) (0: the
    modality has no such channel); gather: (M, branches * width) channel index per modality, every branch
    padded to ``width`` = max w_b; weights: (M, K', O) stacked weights (W_b^T once per merged step, zero rows
    at padding, then rowsum(W_b) per branch); inv_steps: (branches, 1) 1 / (L T_b); columns: the encoder
    output's parts, T_b w_b per branch then the zero points.
    """

    steps: list[int]
    widths: list[int]
    sizes: list[list[int]]
    gather: torch.Tensor
    weights: torch.Tensor
    width: int
    inv_steps: torch.Tensor
    columns: list[int]
    gathers: list[torch.Tensor]  # gather[m] and weights[m] as views (Python indexing once, not per call)
    stacks: list[torch.Tensor]


def build_plan(weight: torch.Tensor, salient: torch.Tensor, merged_steps: int, merge_window: int) -> Plan:
    """The layout for weights (O, C) and salient channel masks (M, C)."""
    masks = [(~salient[m], salient[m]) for m in range(salient.shape[0])]
    index = [[torch.nonzero(mask).flatten() for mask in pair] for pair in masks]  # [m][b]
    keep = [b for b in range(2) if max(ix[b].numel() for ix in index) > 0]  # drop a branch no modality has
    steps = [(1, merged_steps)[b] for b in keep]
    widths = [max(ix[b].numel() for ix in index) for b in keep]
    width = max(widths)
    gathers, stacks, sizes = [], [], []
    for ix in index:
        cols, rows, sums = [], [], []
        for b, w_b, t_b in zip(keep, widths, steps, strict=True):
            idx = ix[b]
            pad = idx[:1] if idx.numel() else torch.zeros(1, dtype=torch.long, device=weight.device)
            cols.append(torch.cat([idx, pad.expand(width - idx.numel())]))
            w = torch.zeros(w_b, weight.shape[0], dtype=weight.dtype, device=weight.device)
            w[: idx.numel()] = weight.index_select(1, idx).t()
            rows += [w] * t_b
            sums.append(weight.index_select(1, idx).float().sum(1, keepdim=True).t().to(weight.dtype))
        gathers.append(torch.cat(cols))
        stacks.append(torch.cat(rows + sums, 0))
        sizes.append([ix[b].numel() for b in keep])
    inv = 1.0 / (torch.tensor([float(t) for t in steps], device=weight.device) * merge_window)
    columns = [t * w for t, w in zip(steps, widths, strict=True)] + [len(keep)]
    gather, weights = torch.stack(gathers), torch.stack(stacks).contiguous()
    return Plan(steps, widths, sizes, gather, weights, width, inv.view(-1, 1), columns,
                list(gather.unbind(0)), list(weights.unbind(0)))  # fmt: skip


def encode(
    xg: torch.Tensor,
    plan: Plan,
    merge_window: int,
    levels: torch.Tensor,
    alpha: float = 1.0,
    beta: float = 1.0,
    on_spikes: Callable[[int, torch.Tensor], None] | None = None,
) -> torch.Tensor:
    """Spike tokens of every branch, scaled by V_th,b / T_b, then the zero points: (n, K').

    ``xg`` (n, branches, width): the gathered inputs. Per-token statistics of all branches are computed
    together; per-branch views come from one split/unbind each (at batch 1 Python indexing costs as much as
    the arithmetic). ``levels`` is L as a 0-dim tensor (one op for L / range). ``on_spikes(b, s)``, if given,
    sees branch b's spike tokens s (n, T_b * w_b; integers 0..L, padding included) before they are scaled.
    """
    n = xg.shape[0]
    inp = torch.empty(n, plan.weights.shape[1], dtype=torch.float32, device=xg.device)
    *dsts, zero_points = inp.split(plan.columns, 1)
    # (n, branches, 1) statistics: unbind(1) then gives each branch's (n, 1) column without more ops
    lo = torch.amin(xg, 2, keepdim=True, out=zero_points.unsqueeze(2))  # the zero points, written in place
    rng = xg.amax(2, keepdim=True).sub_(lo).clamp_min_(_EPS)  # torch.aminmax is up to 3x slower on CPU
    fused = alpha == 1.0 and beta == 1.0
    if fused:
        gains, lows = torch.div(levels, rng).unbind(1), lo.unbind(1)  # L / range, z
    scales = rng.mul_(plan.inv_steps).unbind(1)  # V_th,b / T_b = range_b / (L T_b)
    for b, (xb, dst, steps, w_b) in enumerate(zip(xg.unbind(1), dsts, plan.steps, plan.widths, strict=True)):
        if w_b < plan.width:
            xb = xb[:, :w_b]
        if fused:
            if_counts_into(dst, xb, lows[b], gains[b], steps)
        else:
            r, _, _ = token_code(xb, merge_window)
            dst.copy_(spike_tokens(r, steps, merge_window, alpha, beta).permute(1, 0, 2).reshape(n, -1))
        if on_spikes is not None:
            on_spikes(b, dst)
        dst.mul_(scales[b])
    return inp
