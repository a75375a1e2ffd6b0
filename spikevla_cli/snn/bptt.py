"""Fused BPTT for Spike-A: each layer's T-step neuron dynamics as one autograd node with a hand-written backward.

Spike-A's layers are small (<= 256 neurons), so a PPO update spends more time in autograd's per-op bookkeeping
(8-10 elementwise nodes per neuron per time step, each saving its inputs) than in the matmuls. Here the whole
T-step loop of a layer is one :class:`torch.autograd.Function`: the forward runs the same update equations as
``SpikingNeuron.step`` in the same order (bit-identical spikes), saves only the membrane (and the reset factor for lif/clif),
and the backward is the reverse-time recursion below. ``SpikingActor.forward_stepwise`` keeps the plain
autograd path; tests compare values and gradients of the two.

Backward recursions (g_x = dL/dx; sg_t = 1{|v_t - th| < width}, the rect surrogate; terms at t = T are 0):

* ``if`` (u_t = v_{t-1} + I_t, s_t = H(u_t - th), v_t = u_t - th s_t):
  g_s = G_t - th g_u(t+1);  g_u(t) = g_u(t+1) + g_s sg_t;  g_I(t) = g_u(t).
* ``lif`` / ``clif`` (c_t = cd c_{t-1} + I_t, v_t = vd v_{t-1} (1 - s_{t-1}) + c_t, s_t = H(v_t - th); lif: cd = 0):
  g_s = G_t - vd v_t g_v(t+1);  g_v(t) = g_s sg_t + vd (1 - s_t) g_v(t+1);  g_c(t) = g_v(t) + cd g_c(t+1);
  g_I(t) = g_c(t).

The gradient flows through the reset term s_{t-1} as in PopSAN's autograd code, so the fused and plain paths agree.
"""

from __future__ import annotations

from functools import lru_cache

import torch


class _SpikingLayer(torch.autograd.Function):
    # Every op writes into a preallocated float buffer or works in place: on this CPU a bool comparison plus a
    # cast costs ~10x an in-place float op of the same size (docs/policy.md, Speed). The surrogate is the rect
    # window, the only one in snn.surrogate.SURROGATES.
    @staticmethod
    def forward(  # type: ignore[override]
        ctx: torch.autograd.function.FunctionCtx,
        current: torch.Tensor,
        kind: str,
        th: float,
        cd: float,
        vd: float,
        width: float,
    ) -> torch.Tensor:
        spikes = torch.empty_like(current)
        volts = torch.empty_like(current)  # if: pre-reset u_t; lif/clif: v_t
        quiet = None if kind == "if" else torch.empty_like(current)  # 1 - s_t, the lif/clif reset factor
        c = current[0].clone() if kind == "clif" else None
        tmp = torch.empty_like(current[0])
        volts[0].copy_(current[0])
        for t in range(current.shape[0]):
            if t > 0:
                if kind == "if":  # u_t = (u_{t-1} - th s_{t-1}) + I_t
                    torch.mul(spikes[t - 1], th, out=tmp)
                    torch.sub(volts[t - 1], tmp, out=volts[t]).add_(current[t])
                else:  # v_t = vd v_{t-1} (1 - s_{t-1}) + c_t, c_t = cd c_{t-1} + I_t (lif: c_t = I_t)
                    if c is not None:
                        c.mul_(cd).add_(current[t])
                    torch.mul(volts[t - 1], vd, out=tmp).mul_(quiet[t - 1])
                    torch.add(tmp, current[t] if c is None else c, out=volts[t])
            torch.ge(volts[t], th, out=spikes[t])
            if quiet is not None:
                torch.lt(volts[t], th, out=quiet[t])
        ctx.save_for_backward(volts, quiet)
        ctx.kind, ctx.th, ctx.cd, ctx.vd, ctx.width = kind, th, cd, vd, width
        return spikes

    @staticmethod
    def backward(ctx: torch.autograd.function.FunctionCtx, grad: torch.Tensor) -> tuple:  # type: ignore[override]
        volts, quiet = ctx.saved_tensors
        kind, th, cd, vd = ctx.kind, ctx.th, ctx.cd, ctx.vd
        surrogate = (volts - th).abs_()
        torch.lt(surrogate, ctx.width, out=surrogate)
        grad = grad.contiguous()
        g_in = torch.empty_like(grad)
        g_v, g_next = torch.empty_like(grad[0]), torch.empty_like(grad[0])  # from step t + 1, for step t
        for t in range(grad.shape[0] - 1, -1, -1):
            last = t == grad.shape[0] - 1
            if kind == "if":  # g_s = G_t - th g_u(t+1); g_u(t) = g_u(t+1) + g_s sg_t
                if last:
                    torch.mul(grad[t], surrogate[t], out=g_in[t])
                else:
                    torch.add(grad[t], g_in[t + 1], alpha=-th, out=g_next).mul_(surrogate[t])
                    torch.add(g_next, g_in[t + 1], out=g_in[t])
                continue
            if last:
                torch.mul(grad[t], surrogate[t], out=g_v)
            else:  # g_s = G_t - vd v_t g_v(t+1); g_v(t) = g_s sg_t + vd (1 - s_t) g_v(t+1)
                torch.addcmul(grad[t], volts[t], g_v, value=-vd, out=g_next).mul_(surrogate[t])
                g_next.addcmul_(quiet[t], g_v, value=vd)
                g_v, g_next = g_next, g_v
            if kind == "lif" or last:
                g_in[t].copy_(g_v)
            else:  # g_c(t) = g_v(t) + cd g_c(t+1)
                torch.add(g_v, g_in[t + 1], alpha=cd, out=g_in[t])
        return g_in, None, None, None, None, None


def spiking_layer(
    current: torch.Tensor, kind: str, th: float, cd: float, vd: float, width: float
) -> torch.Tensor:
    """(T, B, N) input currents -> (T, B, N) spikes of an if/lif/clif layer from zero state (fused BPTT)."""
    return _SpikingLayer.apply(current, kind, th, cd, vd, width)


@lru_cache(maxsize=64)
def membrane_weights(kind: str, steps: int, cd: float, vd: float) -> tuple[float, ...]:
    """a_k with mean_t v_t = sum_k a_k I_k for the non-spiking (threshold-free) readout of ``kind``.

    The readout's charge dynamics are linear, so its T-step mean is a fixed weighting of the input currents:
    ``if`` v_t = sum_{k<=t} I_k; ``lif`` v_t = sum_{k<=t} vd^(t-k) I_k; ``clif`` c_t = sum_{k<=t} cd^(t-k) I_k,
    v_t = sum_{j<=t} vd^(t-j) c_j. With I_k = W x_k + b the readout becomes W (sum_k a_k x_k) + b sum_k a_k:
    one matmul on B rows instead of T*B, the same MAC count on event-driven hardware either way.
    """
    dv = 1.0 if kind == "if" else vd
    dc = cd if kind == "clif" else 0.0
    weights = []
    for k in range(steps):
        total = 0.0
        for t in range(k, steps):  # contribution of I_k to v_t, summed over the remaining steps
            total += sum(dv ** (t - j) * dc ** (j - k) for j in range(k, t + 1))
        weights.append(total / steps)
    return tuple(weights)  # cached: the constants of a readout are computed once, not every control step


@lru_cache(maxsize=64)
def _encode_gradient(steps: int, lam: float, theta: float, eps: float) -> tuple[float, ...]:
    """dy_t/dA of the straight-through encoder: p_1 = lam, p_t = lam + (1 - theta + eps) p_{t-1} (constants)."""
    p, coeffs = 0.0, []
    for _ in range(steps):
        p = lam + (1.0 - theta + eps) * p
        coeffs.append(p)
    return tuple(coeffs)


class _DeterministicEncode(torch.autograd.Function):
    @staticmethod
    def forward(  # type: ignore[override]
        ctx: torch.autograd.function.FunctionCtx,
        stimulus: torch.Tensor,
        steps: int,
        lam: float,
        theta: float,
        eps: float,
    ) -> torch.Tensor:
        out = torch.empty((steps, *stimulus.shape), dtype=stimulus.dtype, device=stimulus.device)
        drive = stimulus * lam
        m, tmp = drive.clone(), torch.empty_like(drive)
        for t in range(steps):
            if t > 0:
                m.sub_(torch.mul(out[t - 1], theta - eps, out=tmp)).add_(drive)
            torch.ge(m, theta, out=out[t])
        ctx.coeffs = torch.tensor(
            _encode_gradient(steps, lam, theta, eps), dtype=stimulus.dtype, device=stimulus.device
        )
        return out

    @staticmethod
    def backward(ctx: torch.autograd.function.FunctionCtx, grad: torch.Tensor) -> tuple:  # type: ignore[override]
        g = ctx.coeffs @ grad.reshape(grad.shape[0], -1)
        return g.reshape(grad.shape[1:]), None, None, None, None


def deterministic_encode(
    stimulus: torch.Tensor, steps: int, lam: float, theta: float, eps: float
) -> torch.Tensor:
    """Fused form of ``population.deterministic_if_encode`` (same spikes, same straight-through gradient)."""
    return _DeterministicEncode.apply(stimulus, int(steps), float(lam), float(theta), float(eps))
