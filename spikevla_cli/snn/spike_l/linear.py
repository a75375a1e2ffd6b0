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

Two encoders make the spike tokens, tested equal bit for bit: on CPU a compiled loop (kernel.py; each
modality's rows in its own exact layout, one call per unit), elsewhere (CUDA) torch ops on one padded layout
that every modality shares (plan.py). Either way the weight multiply is a torch matmul over the step columns.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import torch
from torch import nn

from spikevla_cli.snn import fused
from spikevla_cli.snn.spike_l import kernel, modality
from spikevla_cli.snn.spike_l.plan import Plan, build_plan, encode

CHUNK_ELEMENTS = (
    2**18
)  # input elements encoded per chunk (1 MiB of float32: mostly cache-resident across the passes)


def level_histogram(s: torch.Tensor, levels: int) -> list[int]:
    """How many entries of the integer-valued float tensor ``s`` (values in 0..levels) hold each level."""
    return torch.bincount(s.reshape(-1).to(torch.int64), minlength=int(levels) + 1).tolist()


def popcount(s: torch.Tensor, levels: int) -> int:
    """Total set bits of the integer-valued float tensor ``s`` with values in 0..levels."""
    return _set_bits(level_histogram(s, levels))


def _set_bits(hist: list[int]) -> int:
    """Total set bits of the levels counted by ``hist`` (hist[v] entries of level v)."""
    return sum(count * v.bit_count() for v, count in enumerate(hist))


class SpikeLinear(nn.Module):
    """Spiking unit for Linears sharing one input.

    Attributes:
        weight: (O, C) fused weights of the members (quantised to ``weight_bits`` when set).
        bias: (O,) or None.
        salient: (M, C) bool, the salient input channels per modality (text, visual).
        members: ((name, start, end), ...) output slices of the original Linears.
        merged_steps, merge_window, alpha, beta: T', L and the neuron constants.
        record: collect operation counts while True (stats.recording sets it).
        encoder: "auto" (the compiled loop of kernel.py for CPU tensors, the torch ops elsewhere) or "torch"
            (the torch ops everywhere: the reference the compiled loop is tested against).
    """

    encoder = "auto"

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
        self._plans: dict[int | None, Plan] = {}  # column layouts and weight stacks (simulation cache)
        self._kernel_layout: kernel.Layout | None = None  # the modalities' layouts as arrays for kernel.py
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

    def _plan(self, m: int | None = None) -> Plan:
        """Column layout and weight stacks (plan.py), built on first use: ``None`` the layout every modality
        shares (rows of all modalities encoded at once, padded), ``m`` modality m's own (exact, no padding: for
        blocks of one modality's rows, where the matmul rather than the op count dominates)."""
        if m not in self._plans:
            salient = self.salient if m is None else self.salient[m : m + 1]
            self._plans[m] = build_plan(self.weight, salient, self.merged_steps, self.merge_window)
        return self._plans[m]

    def _encode(self, xg: torch.Tensor, plan: Plan, runs: list[tuple[int, int, int]]) -> torch.Tensor:
        """Spike-token rows of the gathered inputs ``xg`` (their modality runs ``runs``), counted if recording."""

        def count(b: int, s: torch.Tensor) -> None:  # only the real channels of each row's modality
            for r0, r1, m in runs:
                k = plan.sizes[m][b]
                if k:
                    self._count(s[r0:r1].unflatten(1, (plan.steps[b], plan.widths[b]))[:, :, :k], r1 - r0)

        return encode(xg, plan, self.merge_window, self._levels, self.alpha, self.beta,
                      count if self.record else None)  # fmt: skip

    def _matmul(self, inp: torch.Tensor, plan: Plan, m: int, out: torch.Tensor) -> torch.Tensor:
        """Rows inp (n, K') of modality m times its weight stack, plus the bias, written into ``out`` (n, O)."""
        w = plan.stacks[m]
        inp = inp.to(w.dtype)
        return torch.mm(inp, w, out=out) if self.bias is None else torch.addmm(self.bias, inp, w, out=out)

    def _count(self, s: torch.Tensor, n: int) -> None:
        """Add the counts of spike tokens ``s`` (levels 0..L) of n tokens: one histogram gives all of them."""
        self._add_counts(level_histogram(s, self.merge_window), s.numel(), n)

    def _add_counts(self, hist: list[int], slots: int, branch_rows: int) -> None:
        """Counts from a level histogram of ``slots`` spike slots; ``branch_rows`` = tokens x branches encoded."""
        st = self.stats
        st["slots"] += slots
        st["events"] += slots - hist[0]
        st["fine_spikes"] += sum(v * count for v, count in enumerate(hist))
        st["sops"] += _set_bits(hist) * self.out_features
        # V_th/T_b scaling and z_b * rowsum per output
        st["extra_macs"] += 2 * branch_rows * self.out_features

    def _compiled(self, x2: torch.Tensor, runs: list[tuple[int, int, int]]) -> torch.Tensor:
        """All rows through the compiled encoder (kernel.py) in one call, each modality in its own exact layout,
        then one matmul per modality: (n, C) -> (n, O)."""
        n = x2.shape[0]
        order, parts = _row_order(tuple(runs), modality.NUM_MODALITIES)
        lay = self._layout()
        hist = np.zeros(self.merge_window + 1, dtype=np.int64) if self.record else None
        enc = kernel.encode_rows(x2.float().contiguous(), order, lay, hist)
        y = torch.empty(n, self.out_features, dtype=self.weight.dtype, device=x2.device)
        for m, r0, r1, span, idx in parts:
            inp = enc[r0:r1, : lay.columns[m]]
            if span is not None:
                self._matmul(inp, self._plan(m), 0, out=y[span[0] : span[1]])
            else:
                part = torch.empty(r1 - r0, self.out_features, dtype=y.dtype)
                y.index_copy_(0, idx, self._matmul(inp, self._plan(m), 0, out=part))
        if hist is not None:
            slots = sum((r1 - r0) * lay.slots[m] for m, r0, r1, _, _ in parts)
            branch_rows = sum((r1 - r0) * int(lay.shape[m, 0]) for m, r0, r1, _, _ in parts)
            self._add_counts(hist.tolist(), slots, branch_rows)
        return y

    def _layout(self) -> kernel.Layout:
        """Every modality's own layout as arrays for the compiled loop (built on first use)."""
        if self._kernel_layout is None:
            self._kernel_layout = kernel.Layout(self.salient, self.merged_steps, self.merge_window)
        return self._kernel_layout

    def _gather(self, x2: torch.Tensor, plan: Plan, runs: list, ids: torch.Tensor | None) -> torch.Tensor:
        """Rows (n, C) -> (n, branches, width): each row's modality channels in the shared layout."""
        xg = torch.empty(x2.shape[0], plan.gather.shape[1], dtype=x2.dtype, device=x2.device)
        if len(runs) <= 2 * modality.NUM_MODALITIES:  # contiguous runs: one index_select each
            for a, b, m in runs:
                torch.index_select(x2[a:b], 1, plan.gathers[m], out=xg[a:b])
        else:  # mixed layouts: a per-row gather
            torch.gather(x2, 1, plan.gather[ids], out=xg)
        return xg.float().view(x2.shape[0], len(plan.steps), plan.width)

    def _rows(self, xg: torch.Tensor, plan: Plan, runs: list, y: torch.Tensor) -> None:
        """Encode the gathered rows and multiply each run by its modality's weights into y (n, O), in row
        chunks of CHUNK_ELEMENTS inputs (the encoder's passes stay in cache)."""
        n = xg.shape[0]
        rows = max(1, CHUNK_ELEMENTS // self.weight.shape[1])
        for r0 in range(0, n, rows):
            r1 = min(n, r0 + rows)
            part = [(max(a, r0) - r0, min(b, r1) - r0, m) for a, b, m in runs if a < r1 and b > r0]
            inp = self._encode(xg[r0:r1], plan, part)
            for a, b, m in part:
                self._matmul(inp[a:b], plan, m, out=y[r0 + a : r0 + b])

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if self._cache is not None and self._cache[0] is x and self._cache[1] == x._version:
            return self._cache[2]
        if (
            torch.is_grad_enabled()
        ):  # inference only (a training-free conversion); a check is cheaper than a decorator
            with torch.no_grad():
                return self.forward(x)
        c = self.weight.shape[1]
        lead = x.shape[:-1]
        x2 = x.reshape(-1, c)
        n = x2.shape[0]
        batch, tokens = (lead[0], n // max(lead[0], 1)) if len(lead) >= 1 else (1, 1)
        if x.dim() == 3:
            ids, runs, per_seq = modality.layout(batch, tokens, x.device)
        else:
            ids, runs, per_seq = None, [(0, n, modality.TEXT)], None
        if self.encoder == "auto" and x.device.type == "cpu" and fused.available():
            y = self._compiled(x2, runs)
        elif len(runs) > modality.NUM_MODALITIES and per_seq is not None:
            # every sequence has the same [visual, text] layout: each token range over the batch is one block of
            # one modality, gathered straight from the (batch, tokens, C) view (no row copy), encoded and
            # multiplied on its own (enough rows to amortise the ops); the blocks' outputs are concatenated
            x3, outs = x2.view(batch, tokens, c), []
            for a, b, m in per_seq:
                own, rows = self._plan(m), batch * (b - a)  # modality m is entry 0 of its own plan
                xg = torch.index_select(x3[:, a:b], 2, own.gathers[0]).float()
                out = torch.empty(batch, b - a, self.out_features, dtype=self.weight.dtype, device=x.device)
                self._rows(xg.view(rows, len(own.steps), own.width), own, [(0, rows, 0)], out.view(rows, -1))
                outs.append(out)
            y = torch.cat(outs, 1).view(n, self.out_features)
        else:  # contiguous runs (batch 1, text only: every modality encoded at once) or mixed layouts
            plan = self._plan()
            y = torch.empty(n, self.out_features, dtype=self.weight.dtype, device=x.device)
            self._rows(self._gather(x2, plan, runs, ids), plan, runs, y)
        if self.record:
            self.stats["tokens"] += n
        y = y.to(x.dtype).view(*lead, self.out_features)
        self.__dict__["_cache"] = (x, x._version, y)  # plain attribute: nn.Module.__setattr__ is slow
        return y

    def clear(self) -> None:
        """Drop the shared-input cache (after each forward of the whole model)."""
        self.__dict__["_cache"] = None


@lru_cache(maxsize=64)
def _row_order(runs: tuple[tuple[int, int, int], ...], n_mod: int) -> tuple[np.ndarray, list[tuple]]:
    """The rows of ``runs`` grouped by modality, for kernel.encode_rows: ``order`` = [starts (n_mod + 1), rows], and
    per modality present (m, first, end position in that order, (start, end) rows if one run else None, rows)."""
    groups = [[(a, b) for a, b, mm in runs if mm == m] for m in range(n_mod)]
    rows = [np.concatenate([np.arange(a, b, dtype=np.int64) for a, b in g]) if g else np.zeros(0, np.int64)
            for g in groups]  # fmt: skip
    starts = np.cumsum([0] + [r.shape[0] for r in rows])
    parts = [(m, int(starts[m]), int(starts[m + 1]), groups[m][0] if len(groups[m]) == 1 else None,
              torch.from_numpy(rows[m])) for m in range(n_mod) if groups[m]]  # fmt: skip
    return np.concatenate([starts.astype(np.int64), *rows]), parts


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
        y = self.group.forward(x)  # not group(x): nn.Module.__call__ costs as much as a small op at batch 1
        if self.start == 0 and self.end == self.group.out_features:
            return y
        return y[..., self.start : self.end]
