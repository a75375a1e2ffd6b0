"""The spiking Linear of Spike-L: one unit per group of nn.Linears that read the same input (q/k/v, gate/up).

For each token the unit looks up its modality's salient channel set and splits the input into two branches:
salient channels are encoded over T' merged steps, the rest over one (neuron.py, eqs. 1-3); each branch has
its own per-token zero point z_b = min over *its* channels and threshold V_th,b = range_b / L. The output is

    y = sum_b [ V_th,b / T_b * sum_{t'} s_b[t'] W_b^T  +  z_b * rowsum(W_b) ] + bias,

where W_b are the weight columns of branch b -- the zero-point correction covers only that branch's channels
(SpikeLLM's double-counted zero point is the case rowsum(W) over all channels). What runs is the spike tokens
s_b[t'] (integers 0..L) hitting the weights step by step -- a batched matmul over the T' steps, summed the way
the output membrane integrates them -- then one multiply by V_th,b / T_b and one add of z_b rowsum(W_b) per
output: those two are dense and counted as MACs. Shape: input (..., C) -> output (..., O_total) (members slice it).

Operation counts (recorded inside :func:`spikevla_cli.snn.spike_l.stats.recording`): a multi-level spike of
level s drives popcount(s) shifted accumulates at each of the O outputs it reaches (shift-add; level 0 is no
event). For power-of-two levels this is the one-SOP-per-graded-spike rule of Spike-V.
"""

from __future__ import annotations

import torch
from torch import nn

from spikevla_cli.snn.spike_l import modality
from spikevla_cli.snn.spike_l.neuron import _EPS, if_spikes_into, spike_tokens, token_code

CHUNK_ELEMENTS = (
    2**18
)  # input elements encoded per chunk (1 MiB of float32: mostly cache-resident across the passes)


def popcount(s: torch.Tensor, levels: int) -> torch.Tensor:
    """Total set bits of the integer-valued float tensor ``s`` with values in 0..levels."""
    v = s.to(torch.int64)
    total = torch.zeros((), dtype=torch.int64)
    for b in range(max(1, int(levels).bit_length())):
        total += ((v >> b) & 1).sum()
    return total


class SpikeLinear(nn.Module):
    """Spiking unit for Linears sharing one input.

    Attributes:
        weight: (O, C) fused weights of the members (quantised to ``weight_bits`` when set).
        bias: (O,) or None.
        salient: (M, C) bool, the salient input channels per modality (text, visual).
        members: ((name, start, end), ...) output slices of the original Linears.
        merged_steps, merge_window, alpha, beta: T', L and the neuron constants.
        record: collect operation counts while True (stats.recording sets it).
    """

    def __init__(
        self,
        weight: torch.Tensor,
        bias: torch.Tensor | None,
        salient: torch.Tensor,
        members: tuple[tuple[str, int, int], ...],
        merged_steps: int,
        merge_window: int,
        alpha: float = 1.0,
        beta: float = 1.0,
    ) -> None:
        super().__init__()
        self.weight = nn.Parameter(weight.detach().clone(), requires_grad=False)
        self.bias = None if bias is None else nn.Parameter(bias.detach().clone(), requires_grad=False)
        self.register_buffer("salient", salient.to(torch.bool).clone())
        self.members = tuple(members)
        self.merged_steps, self.merge_window = int(merged_steps), int(merge_window)
        self.alpha, self.beta = float(alpha), float(beta)
        self.record = False
        self._split: dict[int, tuple] = {}  # per modality: branches and stacked weights (simulation cache)
        self._cache: tuple | None = None
        self.reset_stats()

    @property
    def in_features(self) -> int:
        return self.weight.shape[1]

    @property
    def out_features(self) -> int:
        return self.weight.shape[0]

    def reset_stats(self) -> None:
        """Zero the counters: tokens, spike slots, nonzero spikes, fine spikes, SOPs, dense MACs."""
        self.stats = dict.fromkeys(("tokens", "slots", "events", "fine_spikes", "sops", "extra_macs"), 0)

    def _branches(self, m: int) -> tuple[list[tuple[torch.Tensor, int]], torch.Tensor]:
        """Modality m's branches [(channel index, merged steps)] (rest, then salient) and the stacked weights
        (K', O): each branch's columns W_b^T once per merged step, then one rowsum(W_b) row per branch (cached)."""
        if m not in self._split:
            mask = self.salient[m]
            branches, rows, sums = [], [], []
            for idx, steps in (
                (torch.nonzero(~mask).flatten(), 1),
                (torch.nonzero(mask).flatten(), self.merged_steps),
            ):
                if idx.numel():
                    w = self.weight.index_select(1, idx)
                    branches.append((idx, steps))
                    rows += [w.t()] * steps
                    sums.append(w.float().sum(1, keepdim=True).t().to(w.dtype))
            self._split[m] = (branches, torch.cat(rows + sums, 0).contiguous())
        return self._split[m]

    def _run(self, x: torch.Tensor, m: int, y: torch.Tensor) -> None:
        """x (n, C) tokens of modality m -> y (n, O) (written), bias included.

        One matmul evaluates all the terms of the module docstring: the spike tokens of every merged step meet
        their copy of the branch's weight columns (so the steps accumulate in the output, as in the membrane),
        and z_b meets rowsum(W_b). The factor V_th,b / T_b multiplies the spike tokens as they enter instead of
        the accumulated output: the same numbers by linearity, one pass over k inputs instead of O outputs.
        The operation counts charge it where an event-driven chip applies it (2 MACs per output and branch).
        """
        branches, wt = self._branches(m)
        n = x.numel() // self.in_features
        x = x.reshape(
            n, self.in_features
        )  # a strided token range: one block copy (index_select on it is slow)
        gathered = [x.index_select(1, idx).float() for idx, _ in branches]
        out = (
            y.view(n, self.out_features)
            if y.is_contiguous()
            else torch.empty(n, self.out_features, dtype=y.dtype, device=y.device)
        )
        rows = max(1, CHUNK_ELEMENTS // self.in_features)
        for r0 in range(0, n, rows):  # row chunks keep the encoder's passes in cache
            inp = self._encode([g[r0 : r0 + rows] for g in gathered], branches, wt.shape[0]).to(wt.dtype)
            if self.bias is None:
                torch.mm(inp, wt, out=out[r0 : r0 + rows])
            else:
                torch.addmm(self.bias, inp, wt, out=out[r0 : r0 + rows])
        if out.data_ptr() != y.data_ptr() or not y.is_contiguous():
            y.copy_(out.view(y.shape))

    def _encode(
        self, xs: list[torch.Tensor], branches: list[tuple[torch.Tensor, int]], width: int
    ) -> torch.Tensor:
        """Spike tokens of every branch (inputs ``xs``, (n, k_b) each), scaled by V_th,b / T_b, then the zero
        points: (n, K')."""
        n = xs[0].shape[0]
        inp = torch.empty(n, width, dtype=torch.float32, device=xs[0].device)
        col, zcol = 0, width - len(branches)
        for b, (xb, (idx, steps)) in enumerate(zip(xs, branches, strict=True)):
            k = idx.numel()
            lo, hi = xb.amin(1), xb.amax(1)
            rng = (hi - lo).clamp_min_(_EPS)
            dst = inp[:, col : col + steps * k]
            if self.alpha == 1.0 and self.beta == 1.0:
                if_spikes_into(dst, xb, lo, rng, steps, self.merge_window)
            else:
                r, _, _ = token_code(xb, self.merge_window)
                s = spike_tokens(r, steps, self.merge_window, self.alpha, self.beta)
                dst.copy_(s.permute(1, 0, 2).reshape(n, -1))
            if self.record:
                self._count(dst, n)
            dst.mul_((rng / (self.merge_window * steps))[:, None])  # V_th,b / T_b, V_th,b = range_b / L
            inp[:, zcol + b] = lo
            col += steps * k
        return inp

    def _count(self, s: torch.Tensor, n: int) -> None:
        st = self.stats
        st["slots"] += s.numel()
        st["events"] += int(torch.count_nonzero(s))
        st["fine_spikes"] += int(s.sum())
        st["sops"] += int(popcount(s, self.merge_window)) * self.out_features
        st["extra_macs"] += 2 * n * self.out_features  # V_th/T_b scaling and z_b * rowsum per output

    @torch.no_grad()  # inference only: Spike-L is a training-free conversion
    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if self._cache is not None and self._cache[0] is x and self._cache[1] == x._version:
            return self._cache[2]
        lead = x.shape[:-1]
        x2 = x.reshape(-1, self.in_features)
        batch, tokens = (lead[0], x2.shape[0] // max(lead[0], 1)) if len(lead) >= 1 else (1, 1)
        if x.dim() == 3:
            ids, runs, per_seq = modality.layout(batch, tokens, x.device)
        else:
            ids, runs, per_seq = None, [(0, x2.shape[0], modality.TEXT)], None
        y = torch.empty(x2.shape[0], self.out_features, dtype=self.weight.dtype, device=x.device)
        if len(runs) <= modality.NUM_MODALITIES:  # contiguous rows per modality: no gather/scatter
            for a, b, m in runs:
                self._run(x2[a:b], m, y[a:b])
        elif per_seq is not None:  # every sequence has the same [visual, text] layout: token ranges as views
            y3 = y.view(batch, tokens, -1)
            for a, b, m in per_seq:
                self._run(x[:, a:b], m, y3[:, a:b])
        else:  # mixed layouts: gather each modality's rows once
            for m in sorted({r[2] for r in runs}):
                rows = torch.nonzero(ids == m).flatten()
                part = torch.empty(rows.numel(), self.out_features, dtype=y.dtype, device=y.device)
                self._run(x2.index_select(0, rows), m, part)
                y.index_copy_(0, rows, part)
        if self.record:
            self.stats["tokens"] += x2.shape[0]
        y = y.to(x.dtype).view(*lead, self.out_features)
        self._cache = (x, x._version, y)
        return y

    def clear(self) -> None:
        """Drop the shared-input cache (after each forward of the whole model)."""
        self._cache = None


class MemberLinear(nn.Module):
    """Stands where an original nn.Linear stood: its slice of the group's output. Shape (..., C) -> (..., out)."""

    def __init__(self, group: SpikeLinear, start: int, end: int) -> None:
        super().__init__()
        self.group = group
        self.start, self.end = int(start), int(end)

    @property
    def weight(self) -> torch.Tensor:
        return self.group.weight[self.start : self.end]

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self.group(x)
        if self.start == 0 and self.end == self.group.out_features:
            return y
        return y[..., self.start : self.end]
