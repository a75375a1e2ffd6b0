"""Token spiking dynamics of Spike-L: per-token zero point and threshold, fine steps, multi-level spike tokens.

Paper (section "Multimodal Spiking Large Language Model"), for token i with input current I_i per fine step t:

    U[t] = alpha * U[t-1] + I - beta * S[t-1],     S[t] = 1(U[t] >= V_th)                          (1)
    s[t'] = sum_{t = t'L}^{(t'+1)L - 1} S[t],      t' = 0..T'-1,  T' = T / L                      (2)
    h_c = V_th / T_c * sum_{t'} s_c[t'] + z,       z = min_c h_c (per token),  T_c in {1, T'}      (3)

Reading of (1): U is the potential before the reset, and the after-spike hyperpolarisation beta * S[t-1] *is*
the reset. The paper also writes V[t] = U[t] - V_th S[t] and feeds alpha V[t-1]; taking both resets would
subtract V_th + beta per spike, and alpha = 1, beta = V_th would then not be the soft-reset IF neuron it is
meant to generalise. With this reading alpha = 1, beta = V_th is exactly SpikeLLM's soft-reset IF
(tests/snn/spike_l/test_neuron.py checks it step by step).

Encoding of one token x (a row over the channels of one branch, salient or rest):
    z = min_c x_c,  V_th = (max_c x_c - z) / L,  I_c = (x_c - z) / L  (so 0 <= I_c <= V_th: at most one spike
    per fine step, and T_c * L fine steps can count up to T_c * L = the full range; no top level is lost),
    U[0] = V_th / 2 (rounds to the nearest level instead of truncating).
In units of V_th (r = I / V_th in [0, 1], u = U / V_th), the soft-reset IF neuron's spike count after k fine
steps is exactly N(k) = floor(k r + 1/2): with 0 <= r <= 1 the potential after reset stays in [0, 1), so
k r + 1/2 - N(k) in [0, 1). :func:`if_spike_tokens` evaluates (2) from that closed form (the default
alpha = 1, beta = 1, tested equal to the step loop); other alpha/beta run :func:`lif_spike_tokens`, the loop.
"""

from __future__ import annotations

import torch

INITIAL_POTENTIAL = 0.5  # U[0] = V_th / 2: round to nearest (ANN-SNN conversion practice, Bu et al. 2022)
_EPS = 1e-8  # a token whose branch is constant has range 0: it spikes nothing and decodes to z


def token_code(x: torch.Tensor, merge_window: int) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Per-token zero point, threshold and normalised current of a branch.

    Args:
        x: (n, C) tokens x channels of one branch.
        merge_window: L.
    Returns:
        r (n, C) in [0, 1] = I / V_th; v_th (n,) = range / L; z (n,) = per-token minimum.
    """
    z = x.amin(dim=-1)
    rng = (x.amax(dim=-1) - z).clamp_min(_EPS)
    r = (x - z[:, None]) / rng[:, None]
    return r, rng / merge_window, z


def if_spike_tokens(r: torch.Tensor, merged_steps: int, merge_window: int) -> torch.Tensor:
    """Multi-level spike tokens of the soft-reset IF neuron (alpha = 1, beta = V_th), closed form.

    Args:
        r: (n, C) normalised current in [0, 1].
        merged_steps: T_c' merged steps (1 or T').
        merge_window: L.
    Returns:
        s: (T_c', n, C) float with integer values in {0..L}.
    """
    if merged_steps == 1:
        return torch.floor_(r * merge_window + INITIAL_POTENTIAL).unsqueeze(0)
    k = torch.arange(0, merged_steps + 1, dtype=r.dtype, device=r.device) * merge_window
    counts = torch.floor(k.view(-1, 1, 1) * r.unsqueeze(0) + INITIAL_POTENTIAL)  # N(t' L), t' = 0..T_c'
    return counts[1:] - counts[:-1]


def if_counts_into(
    out: torch.Tensor, x: torch.Tensor, lo: torch.Tensor, a: torch.Tensor, merged_steps: int
) -> torch.Tensor:
    """The closed form fused for speed: with u = L r = (x - lo) a, N(j L) = floor(j u + 1/2).

    At batch 1 the tensors are small and the cost is the number of ops, so each line is one fused op: x - lo,
    then one multiply-add and a floor for one step; for T_c' > 1 u, then j u + 1/2 for all j at once, a floor and
    the differences N(j L) - N((j-1) L) in place, T_c' - 1 subtractions (N(0) = floor(1/2) = 0).
    x - lo comes first: x a - lo a would cancel catastrophically when the range is small next to |lo| (a token
    whose branch is constant has a = L / 1e-8), where x - lo is exact and gives no spike.
    Args: out (n, T_c' * k), may be a column slice; x (n, k); lo, a (n, 1): minimum and L / range.
    """
    diff = x - lo
    if merged_steps == 1:
        return torch.addcmul(_HALF, diff, a, out=out).floor_()
    counts = out.unflatten(1, (merged_steps, x.shape[1]))  # (n, T_c', k) view of the output columns
    torch.addcmul(
        _HALF, diff.mul_(a).unsqueeze(1), _step_multipliers(merged_steps, diff), out=counts
    ).floor_()
    steps = counts.unbind(1)
    for i in range(merged_steps - 1, 0, -1):  # from the last, so each step still subtracts an undifferenced N
        steps[i].sub_(steps[i - 1])
    return out


_HALF = torch.tensor(INITIAL_POTENTIAL)
_MULTIPLIERS: dict[tuple[int, torch.dtype, torch.device], torch.Tensor] = {}


def _step_multipliers(merged_steps: int, like: torch.Tensor) -> torch.Tensor:
    """j = 1..T_c' as a (1, T_c', 1) tensor (cached per count, dtype and device)."""
    key = (merged_steps, like.dtype, like.device)
    if key not in _MULTIPLIERS:
        j = torch.arange(1, merged_steps + 1, dtype=like.dtype, device=like.device)
        _MULTIPLIERS[key] = j.view(1, -1, 1)
    return _MULTIPLIERS[key]


def lif_spike_tokens(
    r: torch.Tensor, merged_steps: int, merge_window: int, alpha: float = 1.0, beta: float = 1.0
) -> torch.Tensor:
    """Multi-level spike tokens of eq. (1) run step by step (any leak alpha and hyperpolarisation beta).

    Args:
        r: (n, C) current in units of V_th; merged_steps, merge_window: T_c', L.
        alpha: leak; beta: hyperpolarisation in units of V_th.
    Returns:
        s: (T_c', n, C) counts of fine spikes per merge window.
    """
    u = torch.full_like(r, INITIAL_POTENTIAL)
    fired = torch.zeros_like(r)
    out = torch.zeros((merged_steps, *r.shape), dtype=r.dtype, device=r.device)
    for t in range(merged_steps * merge_window):
        u = alpha * u + r - beta * fired
        fired = (u >= 1.0).to(r.dtype)
        out[t // merge_window] += fired
    return out


def spike_tokens(
    r: torch.Tensor, merged_steps: int, merge_window: int, alpha: float = 1.0, beta: float = 1.0
) -> torch.Tensor:
    """Eq. (1)-(2): the closed form for the IF case, the step loop otherwise. Shape (T_c', n, C)."""
    if alpha == 1.0 and beta == 1.0:
        return if_spike_tokens(r, merged_steps, merge_window)
    return lif_spike_tokens(r, merged_steps, merge_window, alpha, beta)


def decode(s: torch.Tensor, v_th: torch.Tensor, z: torch.Tensor) -> torch.Tensor:
    """Eq. (3): h = V_th / T_c * sum_t' s[t'] + z for spike tokens s (T_c', n, C) -> (n, C)."""
    return s.sum(0) * (v_th / s.shape[0])[:, None] + z[:, None]
