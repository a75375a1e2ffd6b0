"""Spiking wrappers of the dense ops: a neuron in front of every Linear/Conv2d input and both matmul operands.

Linear-layer conversion (paper eq. linear_step): the layer runs unchanged on the folded spike wire; since the
neuron's output has bias 0, the layer's own bias appears in every slot and the next unit takes it from the
bias pass (slot 0) as its initial state -- "the bias moved into the initial membrane potential".

Per-step statistics (DCGS SOPMonitor semantics, docs/convert.md "Operation counts"), recorded when the time
context asks for them: SOP_t = sum over nonzero (graded) input spikes of their fan-out; dense MACs = the ANN layer's.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

from spikevla_cli.snn import timecode as tc
from spikevla_cli.snn.graded import product_wire, telescoped_product
from spikevla_cli.snn.guard import inside_unit
from spikevla_cli.snn.neuron import DiffNeuron


class _Recorder(nn.Module):
    """Accumulates per-step SOPs (summed over images) and dense MACs per image across forward passes."""

    kind = "dense"

    def __init__(self) -> None:
        super().__init__()
        self.reset_stats()

    def reset_stats(self) -> None:
        self.sops_steps: torch.Tensor | None = None  # (T,) float64, summed over images seen
        self.images = 0
        self.dense_macs = 0.0  # per image

    def _add(self, sops: torch.Tensor, images: int, dense_per_image: float) -> None:
        sops = sops.detach().to("cpu", torch.float64)
        if self.sops_steps is None or self.sops_steps.numel() != sops.numel():
            self.sops_steps = torch.zeros_like(sops)
            self.images = 0
        self.sops_steps += sops
        self.images += images
        self.dense_macs = float(dense_per_image)


def _nnz_steps(z: torch.Tensor) -> torch.Tensor:
    """Nonzero count per time step of an unfolded wire (T+1, ...) -> (T,) (bias pass excluded)."""
    return torch.count_nonzero(z[1:].reshape(z.shape[0] - 1, -1), dim=1).to(torch.float64)


class SpikingLinear(_Recorder):
    """Differential neuron + the original ``nn.Linear``/``nn.Conv2d``.

    Shape: as the wrapped layer (time folded into batch in spiking mode).
    """

    def __init__(self, neuron: DiffNeuron, layer: nn.Module) -> None:
        super().__init__()
        if not isinstance(layer, (nn.Linear, nn.Conv2d)):
            raise TypeError(f"SpikingLinear wraps nn.Linear or nn.Conv2d, got {type(layer).__name__}")
        self.neuron = neuron
        self.layer = layer
        self.kind = "conv2d" if isinstance(layer, nn.Conv2d) else "linear"

    @property
    def weight(self) -> torch.Tensor:  # some HF code reads e.g. patch_embedding.weight.dtype
        return self.layer.weight

    @property
    def bias(self) -> torch.Tensor | None:
        return self.layer.bias

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        ctx = tc.current()
        z = self.neuron(x)
        if ctx is None:
            return self.layer(z)
        with inside_unit():
            y = self._linear_on_spikes(z, ctx) if isinstance(self.layer, nn.Linear) else self.layer(z)
            if ctx.record:
                self._record(tc.unfold(z, ctx), y, ctx)
        return y

    def _linear_on_spikes(self, z: torch.Tensor, ctx: tc.TimeContext) -> torch.Tensor:
        """W z + b for all slots; slot 0 (bias pass, spikes are 0 there) is just b, so it is not multiplied."""
        lin = self.layer
        rows = z.shape[0] // ctx.slots * math.prod(z.shape[1:-1])
        z2d = z.reshape(-1, lin.in_features)
        y2d = torch.empty(z2d.shape[0], lin.out_features, dtype=z.dtype, device=z.device)
        if lin.bias is None:
            y2d[:rows].zero_()
            torch.mm(z2d[rows:], lin.weight.t(), out=y2d[rows:])
        else:
            y2d[:rows] = lin.bias
            torch.addmm(lin.bias, z2d[rows:], lin.weight.t(), out=y2d[rows:])
        return y2d.view(*z.shape[:-1], lin.out_features)

    def _record(self, z: torch.Tensor, y: torch.Tensor, ctx: tc.TimeContext) -> None:
        b = ctx.batch
        if isinstance(self.layer, nn.Linear):
            rows = z[0].numel() // (b * self.layer.in_features)
            dense = rows * self.layer.in_features * self.layer.out_features
            sops = _nnz_steps(z) * self.layer.out_features
        else:
            conv = self.layer
            k = math.prod(conv.kernel_size)
            dense = (y.numel() // (ctx.slots * b)) * (conv.in_channels // conv.groups) * k
            sops = self._conv_sops(z)
        self._add(sops, b, dense)

    def _conv_sops(self, z: torch.Tensor) -> torch.Tensor:
        """Exact fan-out count: each nonzero input pixel feeds (out_channels/groups) x (#windows covering it)."""
        conv = self.layer
        steps = z.shape[0] - 1
        nz = (z[1:] != 0).to(torch.float32).flatten(0, 1)  # (T*B, C, H, W)
        g = conv.groups
        nz = nz.view(nz.shape[0], g, conv.in_channels // g, *nz.shape[2:]).sum(2)  # (T*B, g, H, W)
        ones = torch.ones(g, 1, *conv.kernel_size, dtype=nz.dtype, device=nz.device)
        windows = F.conv2d(
            nz, ones, stride=conv.stride, padding=conv.padding, dilation=conv.dilation, groups=g
        )
        per_step = windows.view(steps, -1).sum(1).to(torch.float64)
        return per_step * (conv.out_channels // g)


class SpikingMatMul(_Recorder):
    """Two operand neurons + the differential product unit for ``a @ b`` (q k^T, attn v).

    Shape: a (..., N, K), b (..., K, M) -> (..., N, M), time folded into the leading batch dim.
    """

    kind = "matmul"

    def __init__(self, neuron_a: DiffNeuron, neuron_b: DiffNeuron, mode: str = "telescoped") -> None:
        super().__init__()
        self.neuron_a = neuron_a
        self.neuron_b = neuron_b
        self.mode = mode

    def forward(self, a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
        ctx = tc.current()
        fast = ctx is not None and self.mode == "telescoped" and not ctx.record
        if fast and a.dtype == b.dtype == torch.float32:  # (a bf16 wire would round the spikes first)
            # the telescoped product reads only its operands' running means: the neurons hand them over
            # directly (bit for bit the means of their spikes), and the spike wires are never written
            ca, cb = self.neuron_a.decoded(a), self.neuron_b.decoded(b)
            with inside_unit():
                return tc.fold(telescoped_product(ca, cb))
        za, zb = self.neuron_a(a), self.neuron_b(b)
        if ctx is None:
            return torch.matmul(za, zb)
        with inside_unit():
            ua, ub = tc.unfold(za, ctx).float(), tc.unfold(zb, ctx).float()
            out = product_wire(ua, ub, self.mode, zero_bias=True)  # operands are spikes: slot 0 is 0
            if ctx.record:
                self._record(ua, ub, ctx)
            return tc.fold(out).to(a.dtype)

    def _record(self, a: torch.Tensor, b: torch.Tensor, ctx: tc.TimeContext) -> None:
        """Event-driven SOPs of the update a[t] c_b[t-1] + c_a[t-1] b[t] + a[t] b[t] / t (docs/convert.md,
        "Operation counts of the product units"): a spike a[t][n, k] accumulates row k of c_b[t-1] into
        output row n, one SOP per *nonzero* entry of that row (zeros are skipped, as an event-driven chip and
        DCGS's SOPMonitor do); likewise b[t][k, m] with column k of c_a[t-1]; a[t] b[t] costs one SOP per
        coincidence a[t][n, k] != 0 != b[t][k, m]. Shapes (T+1, B, ..., N, K) and (T+1, B, ..., K, M)."""
        n, k, m = a.shape[-2], a.shape[-1], b.shape[-1]
        per_image_products = a[0].numel() // (ctx.batch * n * k)
        dense = per_image_products * n * k * m
        nza, nzb = (a[1:] != 0).to(torch.float64), (b[1:] != 0).to(torch.float64)
        spikes_a_k = nza.sum(-2)  # (T, B, ..., K): spikes of a per inner index k
        spikes_b_k = nzb.sum(-1)  # (T, B, ..., K)
        coinc = (spikes_a_k * spikes_b_k).flatten(1).sum(1)
        # running means before step t: c[0] = 0 (operands are neuron outputs), c[t-1] for t >= 2
        ca, cb = tc.running_means(a)[:-1], tc.running_means(b)[:-1]
        row_nnz_cb = (cb[..., :, :] != 0).sum(
            -1, dtype=torch.float64
        )  # (T, B, ..., K): nonzeros of c_b[k, :]
        col_nnz_ca = (ca != 0).sum(-2, dtype=torch.float64)  # (T, B, ..., K): nonzeros of c_a[:, k]
        cross = (spikes_a_k * row_nnz_cb + spikes_b_k * col_nnz_ca).flatten(1).sum(1)
        self._add(coinc + cross, ctx.batch, dense)
