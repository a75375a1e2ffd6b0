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
from spikevla_cli.snn.spike_l.neuron import spike_tokens, token_code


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
        self._split: dict[int, tuple] = {}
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

    def _branches(self, m: int) -> tuple:
        """(index, W columns, rowsum, merged steps) of the rest and salient branches of modality m (cached)."""
        if m not in self._split:
            mask = self.salient[m]
            out = []
            for idx, steps in ((torch.nonzero(~mask).flatten(), 1), (torch.nonzero(mask).flatten(), self.merged_steps)):
                if idx.numel():
                    w = self.weight.index_select(1, idx).contiguous()
                    out.append((idx, w.t().contiguous(), w.float().sum(1), steps))
            self._split[m] = tuple(out)
        return self._split[m]

    def _run(self, x: torch.Tensor, m: int) -> torch.Tensor:
        """x (n, C) tokens of modality m -> (n, O) float32, bias excluded."""
        n = x.shape[0]
        y = None
        for idx, wt, rowsum, steps in self._branches(m):
            xb = x.index_select(1, idx).float()
            r, v_th, z = token_code(xb, self.merge_window)
            s = spike_tokens(r, steps, self.merge_window, self.alpha, self.beta)  # (steps, n, k)
            acc = torch.mm(s.view(steps * n, -1).to(wt.dtype), wt).float()  # every step's spikes hit W
            acc = acc.view(steps, n, -1).sum(0) if steps > 1 else acc
            yb = torch.addcmul(z[:, None] * rowsum[None, :], acc, (v_th / steps)[:, None])
            y = yb if y is None else y.add_(yb)
            if self.record:
                self._count(s, n)
        return y if y is not None else torch.zeros(n, self.out_features, device=x.device)

    def _count(self, s: torch.Tensor, n: int) -> None:
        st = self.stats
        st["slots"] += s.numel()
        st["events"] += int(torch.count_nonzero(s))
        st["fine_spikes"] += int(s.sum())
        st["sops"] += int(popcount(s, self.merge_window)) * self.out_features
        st["extra_macs"] += 2 * n * self.out_features  # V_th/T_b scaling and z_b * rowsum per output

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if self._cache is not None and self._cache[0] is x and self._cache[1] == x._version:
            return self._cache[2]
        lead = x.shape[:-1]
        x2 = x.reshape(-1, self.in_features)
        batch, tokens = (lead[0], x2.shape[0] // max(lead[0], 1)) if len(lead) >= 1 else (1, 1)
        ids = modality.token_ids(batch, tokens, x.device) if x.dim() == 3 else None
        if ids is None or bool((ids == ids[0]).all()):
            y = self._run(x2, 0 if ids is None else int(ids[0]))
        else:
            y = torch.empty(x2.shape[0], self.out_features, device=x.device)
            for m in ids.unique().tolist():
                rows = torch.nonzero(ids == m).flatten()
                y.index_copy_(0, rows, self._run(x2.index_select(0, rows), m))
        if self.bias is not None:
            y += self.bias.float()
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
