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

from typing import NamedTuple

import torch
from torch import nn

from spikevla_cli.snn.spike_l import modality
from spikevla_cli.snn.spike_l.neuron import _EPS, if_counts_into, spike_tokens, token_code

CHUNK_ELEMENTS = (
    2**18
)  # input elements encoded per chunk (1 MiB of float32: mostly cache-resident across the passes)


def level_histogram(s: torch.Tensor, levels: int) -> list[int]:
    """How many entries of the integer-valued float tensor ``s`` (values in 0..levels) hold each level."""
    return torch.bincount(s.reshape(-1).to(torch.int64), minlength=int(levels) + 1).tolist()


def popcount(s: torch.Tensor, levels: int) -> int:
    """Total set bits of the integer-valued float tensor ``s`` with values in 0..levels."""
    return sum(count * v.bit_count() for v, count in enumerate(level_histogram(s, levels)))


class _Split(NamedTuple):
    """One modality's encoding plan: branches [(channel index, merged steps)] (rest, then salient); the stacked
    weights (K', O): each branch's columns W_b^T once per merged step, then one rowsum(W_b) row per branch;
    ``gather`` (branches * width,) the channels of every branch padded to ``width``; 1 / (L T_b) per branch;
    ``columns`` the widths of the encoder output's parts: T_b k_b per branch, then one zero-point column each."""

    branches: list[tuple[torch.Tensor, int]]
    weights: torch.Tensor
    gather: torch.Tensor
    width: int
    inv_steps: torch.Tensor
    columns: list[int]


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
        self._levels = torch.tensor(float(self.merge_window))  # L as a 0-dim tensor: one op for L / range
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

    def _branches(self, m: int) -> _Split:
        """Modality m's branches (rest, then salient), their stacked weights and the joint gather (cached)."""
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
            # every branch padded to the widest by repeating its own first channel: min and max are unchanged
            width = max(idx.numel() for idx, _ in branches)
            gather = torch.cat([torch.cat([idx, idx[:1].expand(width - idx.numel())]) for idx, _ in branches])
            steps = torch.tensor([float(t) for _, t in branches], device=self.weight.device)
            columns = [idx.numel() * t for idx, t in branches] + [len(branches)]
            inv_steps = (1.0 / (steps * self.merge_window)).view(-1, 1)  # (branches, 1) against (n, branches, 1)
            self._split[m] = _Split(
                branches,
                torch.cat(rows + sums, 0).contiguous(),
                gather,
                width,
                inv_steps,
                columns,
            )
        return self._split[m]

    def _run(self, x: torch.Tensor, m: int, y: torch.Tensor) -> None:
        """x (n, C) tokens of modality m -> y (n, O) (written), bias included.

        One matmul evaluates all the terms of the module docstring: the spike tokens of every merged step meet
        their copy of the branch's weight columns (so the steps accumulate in the output, as in the membrane),
        and z_b meets rowsum(W_b). The factor V_th,b / T_b multiplies the spike tokens as they enter instead of
        the accumulated output: the same numbers by linearity, one pass over k inputs instead of O outputs.
        The operation counts charge it where an event-driven chip applies it (2 MACs per output and branch).
        """
        split = self._branches(m)
        c = self.weight.shape[1]
        n = x.numel() // c
        x = x.reshape(n, c)  # a strided token range: one block copy (index_select on it is slow)
        # all branches in one gather, (n, branches, widest): their statistics then cost one op for all
        gathered = x.index_select(1, split.gather).float().view(n, len(split.branches), split.width)
        out = (
            y.view(n, self.out_features)
            if y.is_contiguous()
            else torch.empty(n, self.out_features, dtype=y.dtype, device=y.device)
        )
        wt = split.weights
        rows = max(1, CHUNK_ELEMENTS // c)
        if n <= rows and out.data_ptr() == y.data_ptr():  # one chunk, written in place (batch 1 and most calls)
            inp = self._encode(gathered, split).to(wt.dtype)
            if self.bias is None:
                torch.mm(inp, wt, out=out)
            else:
                torch.addmm(self.bias, inp, wt, out=out)
            return
        for r0 in range(0, n, rows):  # row chunks keep the encoder's passes in cache
            inp = self._encode(gathered[r0 : r0 + rows], split).to(wt.dtype)
            if self.bias is None:
                torch.mm(inp, wt, out=out[r0 : r0 + rows])
            else:
                torch.addmm(self.bias, inp, wt, out=out[r0 : r0 + rows])
        if out.data_ptr() != y.data_ptr() or not y.is_contiguous():
            y.copy_(out.view(y.shape))

    def _encode(self, xg: torch.Tensor, split: _Split) -> torch.Tensor:
        """Spike tokens of every branch (inputs ``xg`` (n, branches, widest), padded), scaled by V_th,b / T_b,
        then the zero points: (n, K'). Per-token statistics of all branches are computed together; per-branch
        views come from one split/unbind each (at batch 1 Python indexing costs as much as the arithmetic)."""
        n = xg.shape[0]
        inp = torch.empty(n, split.weights.shape[0], dtype=torch.float32, device=xg.device)
        *dsts, zero_points = inp.split(split.columns, 1)
        # (n, branches, 1) statistics: unbind(1) then gives each branch's (n, 1) column without more ops
        lo = torch.amin(xg, 2, keepdim=True, out=zero_points.unsqueeze(2))  # the zero points, written in place
        rng = xg.amax(2, keepdim=True).sub_(lo).clamp_min_(_EPS)  # torch.aminmax is several times slower on CPU
        fused = self.alpha == 1.0 and self.beta == 1.0
        if fused:
            a = torch.div(self._levels, rng)  # L / range
            gains, lows = a.unbind(1), lo.unbind(1)
        scales = rng.mul_(split.inv_steps).unbind(1)  # V_th,b / T_b = range_b / (L T_b)
        for b, (xb, dst, (idx, steps)) in enumerate(zip(xg.unbind(1), dsts, split.branches, strict=True)):
            if idx.numel() < split.width:
                xb = xb[:, : idx.numel()]
            if fused:
                if_counts_into(dst, xb, lows[b], gains[b], steps)
            else:
                r, _, _ = token_code(xb, self.merge_window)
                s = spike_tokens(r, steps, self.merge_window, self.alpha, self.beta)
                dst.copy_(s.permute(1, 0, 2).reshape(n, -1))
            if self.record:
                self._count(dst, n)
            dst.mul_(scales[b])
        return inp

    def _count(self, s: torch.Tensor, n: int) -> None:
        """Add the counts of spike tokens ``s`` (levels 0..L) of n tokens: one histogram gives all of them."""
        hist = level_histogram(s, self.merge_window)
        st = self.stats
        st["slots"] += s.numel()
        st["events"] += s.numel() - hist[0]
        st["fine_spikes"] += sum(v * count for v, count in enumerate(hist))
        st["sops"] += sum(v.bit_count() * count for v, count in enumerate(hist)) * self.out_features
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
        self.__dict__["_cache"] = (x, x._version, y)  # plain attribute: nn.Module.__setattr__ is slow
        return y

    def clear(self) -> None:
        """Drop the shared-input cache (after each forward of the whole model)."""
        self.__dict__["_cache"] = None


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
