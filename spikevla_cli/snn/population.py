"""Population coding for Spike-A: receptive-field encoder, deterministic soft-reset IF spikes, rate decoder.

Paper, section "Spiking Neural Network for Action Policy": each scalar observation s is seen by P neurons with
trainable centres mu_k (initialised evenly over the input range) and widths sigma_k; their stimulus
A_k = phi((s - mu_k) / sigma_k) drives a deterministic IF neuron m += lambda*A; y = 1[m >= theta];
m -= (theta - eps)*y (PopSAN's regular encoder is lambda=1, theta=1, eps=1e-3). Actions are decoded from the
output populations' firing rates: a_i = W_d^(i) . mean_t(spikes_i) + b_d^(i).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import torch
from torch import nn

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.snn.surrogate import straight_through_spike


def _laplacian(r: torch.Tensor) -> torch.Tensor:
    return torch.exp(-r.abs())


def _gaussian(r: torch.Tensor) -> torch.Tensor:
    return torch.exp(-0.5 * r * r)


def _triangular(r: torch.Tensor) -> torch.Tensor:
    return torch.clamp(1.0 - r.abs(), min=0.0)


def _imq(r: torch.Tensor) -> torch.Tensor:
    return torch.rsqrt(1.0 + r * r)


#: Receptive-field kernels of the paper's kernel comparison (tab:table6); all map r = (s - mu)/sigma to [0, 1].
KERNELS: dict[str, Callable[[torch.Tensor], torch.Tensor]] = {
    "laplacian": _laplacian,
    "gaussian": _gaussian,
    "triangular": _triangular,
    "imq": _imq,
}


class PopulationEncoder(nn.Module):
    """Per-dimension population of P receptive fields with trainable centres and widths.

    Args:
        in_dim: observation size D.
        pop_dim: neurons per dimension P (>= 1).
        kernel: one of :data:`KERNELS`.
        mean_range: (lo, hi) over which the P centres are spread evenly (P=1: the midpoint).
        sigma_init: initial width in units of the centre spacing (hi - lo) / (P - 1).

    Shapes: ``forward(x: (B, D)) -> (B, D * P)`` stimulus in [0, 1], neuron index ``d * P + k``.
    """

    def __init__(
        self,
        in_dim: int,
        pop_dim: int,
        kernel: str,
        mean_range: tuple[float, float] = (-3.0, 3.0),
        sigma_init: float = 1.0,
    ):
        super().__init__()
        if kernel not in KERNELS:
            raise SpikevlaError(f"policy.kernel={kernel}: unknown kernel, expected one of {sorted(KERNELS)}")
        if int(pop_dim) < 1:
            raise SpikevlaError(f"policy.pop_dim={pop_dim}: must be >= 1")
        self.in_dim, self.pop_dim, self.kernel = int(in_dim), int(pop_dim), kernel
        lo, hi = float(mean_range[0]), float(mean_range[1])
        if self.pop_dim == 1:
            centres, spacing = torch.tensor([(lo + hi) / 2]), hi - lo
        else:
            centres, spacing = torch.linspace(lo, hi, self.pop_dim), (hi - lo) / (self.pop_dim - 1)
        if spacing <= 0 or float(sigma_init) <= 0:
            raise SpikevlaError(
                f"policy.sigma_init={sigma_init}, policy.mean_range={list(mean_range)}: need width > 0"
            )
        self.mu = nn.Parameter(centres.repeat(self.in_dim, 1))  # (D, P)
        self.log_sigma = nn.Parameter(torch.full((self.in_dim, self.pop_dim), math.log(sigma_init * spacing)))
        self._fn = KERNELS[kernel]

    @property
    def out_dim(self) -> int:
        """Number of encoder neurons D * P."""
        return self.in_dim * self.pop_dim

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        r = (x.unsqueeze(-1) - self.mu) / torch.exp(self.log_sigma)
        return self._fn(r).flatten(-2)


def deterministic_if_encode(
    stimulus: torch.Tensor, timesteps: int, lam: float = 1.0, theta: float = 1.0, eps: float = 1e-3
) -> torch.Tensor:
    """Soft-reset IF spike trains from a constant stimulus (membrane starts at 0 every call).

    m_t = m_{t-1} + lam*A; y_t = 1[m_t >= theta]; m_t -= (theta - eps)*y_t. The spike uses a straight-through
    gradient so the receptive-field parameters learn (PopSAN). Shapes: (B, N) -> (T, B, N).
    """
    if int(timesteps) < 1:
        raise SpikevlaError(f"policy.timesteps={timesteps}: must be >= 1")
    m = torch.zeros_like(stimulus)
    out = []
    for _ in range(int(timesteps)):
        m = m + lam * stimulus
        y = straight_through_spike(m - theta)
        m = m - (theta - eps) * y
        out.append(y)
    return torch.stack(out)


class PopulationDecoder(nn.Module):
    """Per-action linear readout of the output populations: a_i = sum_k W[i, k] x[i, k] + b[i], x = firing
    rates or mean membrane potentials. Weights start U(+-init_scale/sqrt(Q)), bias 0.

    Shapes: ``forward(x: (B, A * Q)) -> (B, A)`` with Q = neurons per action population.
    """

    def __init__(self, act_dim: int, pop_dim: int, init_scale: float = 1.0):
        super().__init__()
        self.act_dim, self.pop_dim = int(act_dim), int(pop_dim)
        bound = float(init_scale) / math.sqrt(self.pop_dim)  # init_scale 1: PyTorch's Conv1d/Linear default
        self.weight = nn.Parameter(torch.empty(self.act_dim, self.pop_dim).uniform_(-bound, bound))
        self.bias = nn.Parameter(torch.zeros(self.act_dim))

    def forward(self, rates: torch.Tensor) -> torch.Tensor:
        r = rates.reshape(*rates.shape[:-1], self.act_dim, self.pop_dim)
        return (r * self.weight).sum(-1) + self.bias
