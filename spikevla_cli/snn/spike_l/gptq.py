"""Weight quantisation: round-to-nearest and second-order GPTQ/OBS compensation (shared by Spike-L and the
INT4 baselines).

Grid: asymmetric min-max per output row and group of ``group_size`` input channels, b bits,
scale = (max - min) / (2^b - 1), q = clamp(round((w - min) / scale), 0, 2^b - 1), w_hat = q * scale + min --
the grid of optimum-quanto's qint4 weights (tests/snn/spike_l/test_gptq.py checks they agree).

GPTQ (Frantar et al. 2023) minimises ||W X - W_hat X||^2 column by column with H = 2/N sum_n x_n x_n^T from
calibration inputs: after column j is rounded, the remaining columns absorb its error through the inverse
Hessian (the Optimal Brain Surgeon update), W[:, j:] -= (w_j - q_j) / U_jj * U_j,j: with U the upper Cholesky
factor of H^-1 (that row of U is H^-1's row j after columns < j were eliminated, scaled by 1/sqrt). Blocks of
columns defer the update to later columns (same numbers, fewer passes). Damping adds ``damp`` * mean(diag H).
Salient weights (PB-LLM): the ``salient_fraction`` of weights with the largest w^2 / U_jj^2 -- the OBS cost of
rounding them -- stay unquantised. This is the project's own code (SpikeLLM never released its GPTQ part).
"""

from __future__ import annotations

import torch


def _grid(w: torch.Tensor, bits: int) -> tuple[torch.Tensor, torch.Tensor]:
    """(scale, minimum) of the min-max grid along the last dim of ``w`` (..., g) -> (..., 1) each."""
    lo = w.amin(dim=-1, keepdim=True)
    hi = w.amax(dim=-1, keepdim=True)
    scale = ((hi - lo) / (2**bits - 1)).clamp_min(1e-12)
    return scale, lo


def _round(w: torch.Tensor, scale: torch.Tensor, lo: torch.Tensor, bits: int) -> torch.Tensor:
    return torch.clamp(torch.round((w - lo) / scale), 0, 2**bits - 1) * scale + lo


def group_size_for(in_features: int, requested: int | None) -> int | None:
    """The group size actually used: ``requested`` lowered in steps of 32 (not below 32) until it divides
    ``in_features``, else one group per row (None) -- optimum-quanto's rule for qint4, so both grids match."""
    if requested is None or in_features <= requested:
        return None
    g = int(requested)
    while in_features % g and g > 32:
        g -= 32
    return g if in_features % g == 0 else None


def rtn(weight: torch.Tensor, bits: int, group_size: int | None = None) -> torch.Tensor:
    """Round-to-nearest onto the grid. weight (out, in) -> dequantised (out, in), same dtype."""
    w = weight.detach().float()
    out, cin = w.shape
    g = cin if group_size is None else int(group_size)
    if cin % g:
        raise ValueError(f"weight_group_size={g}: must divide the input width {cin}")
    wg = w.view(out, cin // g, g)
    scale, lo = _grid(wg, bits)
    return _round(wg, scale, lo, bits).view(out, cin).to(weight.dtype)


def hessian(inputs: torch.Tensor) -> torch.Tensor:
    """H = 2/N sum x x^T of layer inputs (N, C) -> (C, C), float64 accumulate-friendly float32."""
    x = inputs.reshape(-1, inputs.shape[-1]).float()
    return 2.0 / max(x.shape[0], 1) * (x.t() @ x)


def gptq(
    weight: torch.Tensor,
    h: torch.Tensor,
    bits: int,
    group_size: int | None = None,
    damp: float = 0.01,
    block_size: int = 128,
    salient_fraction: float = 0.0,
) -> torch.Tensor:
    """GPTQ/OBS quantisation of ``weight`` (out, in) given the input Hessian ``h`` (in, in).

    Returns the dequantised weights (out, in). With h = identity (uncorrelated inputs) it equals :func:`rtn`.
    Groups: the grid of a group is set from the (already compensated) weights when its first column is reached.
    """
    w = weight.detach().float().clone()
    out, cin = w.shape
    g = cin if group_size is None else int(group_size)
    if cin % g:
        raise ValueError(f"weight_group_size={g}: must divide the input width {cin}")
    h = h.detach().float().clone()
    dead = torch.diag(h) == 0  # channels never active: any weight is free, set it to 0
    h[dead, dead] = 1.0
    w[:, dead] = 0.0
    h += damp * torch.mean(torch.diag(h)) * torch.eye(cin, dtype=h.dtype, device=h.device)
    u = torch.linalg.cholesky(torch.cholesky_inverse(torch.linalg.cholesky(h)), upper=True)
    keep = torch.zeros_like(w, dtype=torch.bool)
    if salient_fraction > 0:
        cost = w.pow(2) / torch.diag(u).pow(2)[None, :]
        k = int(round(salient_fraction * w.numel()))
        if k:
            keep.view(-1)[torch.topk(cost.view(-1), k).indices] = True
    q = torch.zeros_like(w)
    block = max(1, min(block_size, cin))
    if g < cin:
        block = max(g, block // g * g)  # groups never straddle a block: their grid sees compensated weights
    scale = lo = None
    for i1 in range(0, cin, block):
        i2 = min(i1 + block, cin)
        w1, u1 = w[:, i1:i2].clone(), u[i1:i2, i1:i2]
        err = torch.zeros_like(w1)
        for j in range(i2 - i1):
            col = i1 + j
            if (
                col % g == 0
            ):  # a group wider than the block (per-row grid) starts at column 0: nothing updated yet
                src = w1[:, j : j + g] if j + g <= i2 - i1 else torch.cat([w1[:, j:], w[:, i2 : col + g]], 1)
                scale, lo = _grid(src, bits)
            wj = w1[:, j]
            qj = _round(wj[:, None], scale, lo, bits)[:, 0]
            qj = torch.where(keep[:, col], wj, qj)
            e = (wj - qj) / u1[j, j]
            w1[:, j:] -= e[:, None] * u1[j, j:][None, :]
            q[:, col] = qj
            err[:, j] = e
        w[:, i2:] -= err @ u[i1:i2, i2:]
    return q.to(weight.dtype)


def output_error(weight: torch.Tensor, quantised: torch.Tensor, inputs: torch.Tensor) -> float:
    """Mean squared output error ||(W - W_hat) x||^2 / (N * out) over inputs (N, in)."""
    x = inputs.reshape(-1, inputs.shape[-1]).float()
    return float(((x @ (weight.float() - quantised.float()).t()) ** 2).mean())
