"""Differential multi-threshold (MT) spiking neuron, the unit in front of every linear/conv/matmul input.

Dynamics (paper eq. diff_spiking_neuron_theta; DCGS MTH_diff_line; derivation in docs/convert.md), per step t >= 1
with input increment x[t] and graded output spike s[t] = theta * z[t]:

    I[t]   = c_r[t] + x[t]                        c_r[1] = b (the input's bias: initial membrane state)
    v[t]   = v[t-1] + I[t];   s[t] = MT(v[t]);   v[t] <- v[t] - s[t]      (soft reset, v[0] = 0)
    c_r[t+1] = c_r[t] + x[t]/t - s[t]/t

c_r[t+1] = c_in[t] - c_out[t] (decoded input minus decoded output), and by induction the membrane after reset
is v[t] = t * (c_in[t] - c_out[t]): the decoded error shrinks like |residual| / t. The value fed to the
quantiser therefore equals u[t] = t * (c_in[t] - c_out[t-1]); the implementation computes that directly
(one subtraction per step) instead of carrying v and c_r separately -- the same numbers, fewer passes.

MT quantiser: levels theta / 2^k, k = 0..n-1, signed; fires the largest level L with |u| >= 0.75 L (i.e.
rounds |u| to a power-of-two level), nothing if |u| < 0.75 theta / 2^(n-1), at most theta per step (the rest
stays in the membrane). Implemented on u / (0.75 theta) by keeping the float's sign+exponent bits, which is
exactly sign * 2^floor(log2 |r|).
"""

from __future__ import annotations

from collections.abc import Callable

import torch
from torch import nn

from spikevla_cli.snn import fused
from spikevla_cli.snn import timecode as tc
from spikevla_cli.snn.guard import inside_unit

_SIGN_EXP_MASK = -8388608  # int32 0xFF800000: sign bit + 8 exponent bits of an IEEE float32
FIRE_FRACTION = 0.75  # a level L fires once |u| >= 0.75 L (DCGS MTH neurons; rounds to the nearest level)


def mt_quantize_(r: torch.Tensor, num_levels: int, out: torch.Tensor | None = None) -> torch.Tensor:
    """r (float32, in units of 0.75*theta) -> sign(r) * 2^floor(log2|r|), clipped to 1, 0 below 2^-(n-1).

    Written into ``out`` (default: in place). The returned p is the fired level divided by theta.
    """
    out = r if out is None else out
    floor = 2.0 ** -(num_levels - 1)
    # hardshrink zeroes |r| <= lambda; lambda just below the smallest level keeps |r| == floor firing.
    torch.ops.aten.hardshrink.out(r, floor * (1 - 2**-20), out=out)
    out.view(torch.int32).bitwise_and_(_SIGN_EXP_MASK)
    return out.clamp_(-1.0, 1.0)


def mt_spike_train(
    s: torch.Tensor, theta: torch.Tensor, num_levels: int, means: bool = False
) -> torch.Tensor:
    """Spike train of a differential MT neuron for a whole wire (time-major, folded batch unfolded).

    Args:
        s: input wire, shape (T+1, B, ...); s[0] is the bias, s[t] - s[0] the increments.
        theta: thresholds broadcastable to one slot s[0] (per tensor or per channel), > 0.
        num_levels: n >= 1 levels theta/2^k.
        means: return the running means of the output wire (timecode.running_means of it) instead; the
            compiled loop then never writes the spikes (the product units need only the means).
    Returns:
        Output wire (T+1, B, ...) with bias 0 and the graded spikes theta*z[t] at t >= 1 (float32).

    Loop form (normalised by 0.75 theta): with v[t] = t * (c_in[t] - c_out[t]) the membrane after reset,
    u[1] = b + d[1] and u[t] = d[t] + t/(t-1) * v[t-1]; p = MT(u); v[t] = u - p/0.75. Five passes per step.
    """
    s = s.float()
    steps = s.shape[0] - 1
    theta = theta.float()
    if fused.usable(s, theta) and theta.dim() <= s.dim() - 1:  # the same ops compiled (fused.py)
        return fused.mt_spike_train(s, theta, num_levels, means)
    inv = 1.0 / (FIRE_FRACTION * theta)
    out = torch.empty_like(s)
    out[0].zero_()
    s0inv = s[0] * inv
    u = torch.empty_like(s[0])
    v = torch.zeros_like(s[0])
    gain = 1.0 / FIRE_FRACTION  # a fired level p is a spike theta * p = p / 0.75 in these units
    for i in range(steps):  # all ops on one slot at a time: it stays in cache
        step = i + 1
        if step == 1:
            torch.mul(s[1], inv, out=u)  # b + d[1]: the bias enters as the initial state
        else:
            torch.mul(v, step / (step - 1), out=u)
            u.sub_(s0inv).addcmul_(s[step], inv)
        z = out[step]
        mt_quantize_(u, num_levels, out=z)
        torch.sub(u, z, alpha=gain, out=v)
        z.mul_(theta)
    return tc.running_means(out) if means else out


def identity_spike_train(s: torch.Tensor) -> torch.Tensor:
    """The same neuron with an unquantised 'spike' u[t]: output decodes to the input exactly at every t.

    Output wire: bias 0, step 1 carries b + d[1] (the bias moved into the first step), steps t >= 2 carry d[t].
    Used by the exactness test to isolate the quantisation error from the conversion algebra.
    """
    out = s - s[0]
    out[1] = out[1] + s[0]
    out[0].zero_()
    return out


class DiffNeuron(nn.Module):
    """Differential MT spiking neuron on a folded wire; the identity when no time context is active (ANN mode).

    Attributes:
        theta: thresholds, shape () per tensor or (C,) per channel along ``channel_dim`` of one sample's input.
        num_levels: n, levels theta/2^k.
        channel_dim: dim of the (batched) input that per-channel thresholds index, e.g. -1 for (B, N, C).
        quantizer: "mt" (spiking) or "identity" (exactness checks).
        observer: callable receiving the ANN-mode input (calibration), or None.
    Shape: input ((T+1)*B, ...) in spiking mode, any in ANN mode; output same shape.
    """

    def __init__(self, num_levels: int = 6, channel_dim: int = -1, quantizer: str = "mt") -> None:
        super().__init__()
        if quantizer not in ("mt", "identity"):
            raise ValueError(f"snn.quantizer={quantizer}: expected mt or identity")
        self.num_levels = int(num_levels)
        self.channel_dim = int(channel_dim)
        self.quantizer = quantizer
        self.register_buffer("theta", torch.ones(()))
        self.observer: Callable[[torch.Tensor], None] | None = None
        self._cache: tuple[torch.Tensor, int, torch.Tensor] | None = None

    def theta_for(self, x: torch.Tensor, time_major: bool) -> torch.Tensor:
        """theta reshaped to broadcast against ``x`` (with a leading time dim when ``time_major``)."""
        if self.theta.dim() == 0:
            return self.theta
        nd = x.dim() - (1 if time_major else 0)
        shape = [1] * nd
        shape[self.channel_dim] = self.theta.numel()
        return self.theta.view(*([1] if time_major else []), *shape)

    def set_threshold(self, theta: torch.Tensor) -> None:
        """Install calibrated thresholds (scalar or (C,)); they must be > 0."""
        theta = theta.detach().to(torch.float32).clone()
        if not bool(torch.all(theta > 0)):
            raise ValueError("neuron thresholds must be > 0")
        self.theta = theta.to(self.theta.device)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        ctx = tc.current()
        if ctx is None:
            if self.observer is not None:
                self.observer(x)
            return x
        # q/k/v projections share one neuron: same input object -> reuse the spikes (computed once).
        if self._cache is not None and self._cache[0] is x and self._cache[1] == x._version:
            return self._cache[2]
        with inside_unit():
            s = tc.unfold(x, ctx)
            if self.quantizer == "identity":
                out = identity_spike_train(s.float())
            else:
                out = mt_spike_train(s, self.theta_for(s[0], time_major=False), self.num_levels)
            out = tc.fold(out).to(x.dtype)
        self._cache = (x, x._version, out)
        return out

    def decoded(self, x: torch.Tensor) -> torch.Tensor:
        """In spiking mode: the running means (T+1, B, ...) of the spike wire that ``forward(x)`` emits, bit
        for bit ``timecode.running_means(unfold(forward(x)))``, without materialising the spikes."""
        s = tc.unfold(x, tc.current())
        with inside_unit():
            if self.quantizer == "identity":
                return tc.running_means(identity_spike_train(s.float()))
            return mt_spike_train(s, self.theta_for(s[0], time_major=False), self.num_levels, means=True)

    def clear(self) -> None:
        """Drop the per-forward cache (state between forward passes is none: every pass replays t = 0..T)."""
        self._cache = None

    def extra_repr(self) -> str:
        return f"levels={self.num_levels}, theta={tuple(self.theta.shape)}, quantizer={self.quantizer}"
