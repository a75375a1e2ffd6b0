"""Spike-A: population-coded spiking actor for rsl-rl-lib PPO (paper section "Spiking Neural Network for
Action Policy").

obs (normalised, B x D) -> population encoder (D*P receptive fields) -> deterministic soft-reset IF spikes
over T steps -> fully connected spiking layers (IF / LIF / current-based LIF, surrogate-gradient BPTT) ->
output populations (A x Q neurons) -> decoder a = W_d . mean_t(x) + b_d, where x is either the output
populations' membrane potential (``readout="membrane"``: non-spiking output neurons, the paper's decoder
equation, which averages m_K^t) or their spikes (``readout="rate"``: spike counts, the paper's text and PopSAN).
An optional PopSAN head squashes the mean: a = head_scale * tanh(.) (``head="tanh"``).
Neuron state is zeroed at every forward call, i.e. at every control step (PopSAN does the same).

:class:`SpikeAModel` subclasses rsl_rl's ``MLPModel`` so PPO, the observation normaliser and the Gaussian
action distribution are reused unchanged; only ``self.mlp`` is replaced by :class:`SpikingActor`.
Named in config as ``class_name: spikevla_cli.models.spike_a:SpikeAModel``.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from rsl_rl.models import MLPModel
from tensordict import TensorDict
from torch import nn

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.snn.bptt import deterministic_encode, membrane_weights, spiking_layer
from spikevla_cli.snn.population import PopulationDecoder, PopulationEncoder, deterministic_if_encode
from spikevla_cli.snn.surrogate import SURROGATES

NEURONS = ("if", "lif", "clif")
READOUTS = ("membrane", "rate")
HEADS = ("linear", "tanh")


class SpikingNeuron(nn.Module):
    """Charge -> fire -> reset over the leading time axis.

    * ``if``: v += I; s = H(v - th); v -= th*s (soft reset).
    * ``lif``: v = v_decay*v*(1 - s_prev) + I; s = H(v - th) (hard reset).
    * ``clif`` (PopSAN): c = c_decay*c + I; v = v_decay*v*(1 - s_prev) + c; s = H(v - th).
    Constants default to PopSAN's (th 0.5, c_decay 0.5, v_decay 0.75, rect window 0.5).

    Shapes: ``forward(current: (T, B, N)) -> spikes (T, B, N)``; ``step(I (B, N), state) -> (s, state)``.
    """

    def __init__(
        self,
        kind: str = "clif",
        threshold: float = 0.5,
        c_decay: float = 0.5,
        v_decay: float = 0.75,
        surrogate: str = "rect",
        width: float = 0.5,
    ):
        super().__init__()
        if kind not in NEURONS:
            raise SpikevlaError(f"policy.neuron={kind}: expected one of {list(NEURONS)}")
        if surrogate not in SURROGATES:
            raise SpikevlaError(f"policy.surrogate={surrogate}: expected one of {sorted(SURROGATES)}")
        self.kind, self.th, self.cd, self.vd = kind, float(threshold), float(c_decay), float(v_decay)
        self._spike, self.width = SURROGATES[surrogate], float(width)

    def step(self, current: torch.Tensor, state: tuple | None) -> tuple[torch.Tensor, tuple]:
        if state is None:  # zero state: every kind charges to v = c = I (no zero tensors, fewer ops)
            s = self._spike(current - self.th, self.width)
            v = current - self.th * s if self.kind == "if" else current
            return s, (current, v, s)
        c, v, s = state
        if self.kind == "if":
            v = v + current
            s = self._spike(v - self.th, self.width)
            v = v - self.th * s
        elif self.kind == "lif":
            v = self.vd * v * (1.0 - s) + current
            s = self._spike(v - self.th, self.width)
        else:
            c = self.cd * c + current
            v = self.vd * v * (1.0 - s) + c
            s = self._spike(v - self.th, self.width)
        return s, (c, v, s)

    def membrane(self, current: torch.Tensor) -> torch.Tensor:
        """Non-spiking readout: the same charge dynamics without threshold or reset, (T, B, N) -> (T, B, N).

        ``if``: v_t = v_{t-1} + I_t; ``lif``: v_t = v_decay*v_{t-1} + I_t; ``clif``: c_t = c_decay*c_{t-1} + I_t,
        v_t = v_decay*v_{t-1} + c_t (ILC-SAN's NonSpikingIFNode / "mean-mem" decode, generalised to the kind).
        """
        c = v = torch.zeros_like(current[0])
        out = []
        for t in range(current.shape[0]):
            if self.kind == "if":
                v = v + current[t]
            elif self.kind == "lif":
                v = self.vd * v + current[t]
            else:
                c = self.cd * c + current[t]
                v = self.vd * v + c
            out.append(v)
        return torch.stack(out)

    def forward(self, current: torch.Tensor) -> torch.Tensor:
        """(T, B, N) currents -> spikes, as one fused autograd node (snn.bptt; same values as :meth:`step`)."""
        return spiking_layer(current, self.kind, self.th, self.cd, self.vd, self.width)

    def membrane_mean(self, x: torch.Tensor, fc: nn.Linear) -> torch.Tensor:
        """mean_t of :meth:`membrane` (fc(x)) for x (T, B, N_in), by linearity one matmul on B rows (snn.bptt)."""
        a = membrane_weights(self.kind, x.shape[0], self.cd, self.vd)
        z = (x.new_tensor(a) @ x.reshape(x.shape[0], -1)).reshape(x.shape[1:])  # sum_t a_t x_t, one op
        bias = None if fc.bias is None else fc.bias * sum(a)
        return nn.functional.linear(z, fc.weight, bias)


class SpikingActor(nn.Module):
    """Population-coded SNN mapping normalised observations (B, D) to action means (B, A).

    ``forward`` runs layer by layer over all T steps (one matmul per layer on T*B rows, each layer's neuron loop
    one fused autograd node, the membrane readout one matmul on B rows: snn.bptt); :meth:`forward_stepwise` runs
    time step by time step through the whole network with plain autograd ops. Both compute the same function and
    the same gradients (tested).
    After a forward pass, :attr:`last_spikes` holds each spiking layer's (T, B, N) output for energy accounting.
    """

    def __init__(
        self,
        in_dim: int,
        out_dim: int,
        hidden_dims: Sequence[int] = (128, 128),
        timesteps: int = 3,
        pop_dim: int = 5,
        kernel: str = "laplacian",
        decoder_pop_dim: int = 10,
        neuron: str = "clif",
        mean_range: Sequence[float] = (-3.0, 3.0),
        sigma_init: float = 1.0,
        encoder: dict | None = None,
        neuron_cfg: dict | None = None,
        readout: str = "rate",  # conf default is membrane; rate here so pre-readout checkpoints load as trained
        head: str = "linear",
        head_scale: float = 3.0,
        decoder_init: float = 1.0,
    ):
        super().__init__()
        if readout not in READOUTS:
            raise SpikevlaError(f"policy.readout={readout}: expected one of {list(READOUTS)}")
        if head not in HEADS:
            raise SpikevlaError(f"policy.head={head}: expected one of {list(HEADS)}")
        if float(decoder_init) < 0 or float(head_scale) <= 0:
            raise SpikevlaError(
                f"policy.decoder_init={decoder_init}, policy.head_scale={head_scale}: need >= 0 and > 0"
            )
        if int(timesteps) < 1:
            raise SpikevlaError(f"policy.timesteps={timesteps}: must be >= 1")
        if int(decoder_pop_dim) < 1:
            raise SpikevlaError(f"policy.decoder_pop_dim={decoder_pop_dim}: must be >= 1")
        if not hidden_dims or any(int(h) < 1 for h in hidden_dims):
            raise SpikevlaError(f"policy.actor_dims={list(hidden_dims)}: need at least one layer, sizes >= 1")
        self.timesteps = int(timesteps)
        self.readout, self.head, self.head_scale = readout, head, float(head_scale)
        self.enc_cfg = {"lam": 1.0, "theta": 1.0, "eps": 1e-3, **(encoder or {})}
        if self.enc_cfg["lam"] == "auto":  # T+1 evenly spaced count levels over A in [0, 1] (docs/policy.md)
            self.enc_cfg["lam"] = float(self.enc_cfg["theta"]) * (self.timesteps + 1) / self.timesteps
        self.enc_cfg = {k: float(v) for k, v in self.enc_cfg.items()}
        self.encoder = PopulationEncoder(in_dim, pop_dim, kernel, mean_range, sigma_init)
        dims = [self.encoder.out_dim, *[int(h) for h in hidden_dims], int(out_dim) * int(decoder_pop_dim)]
        self.fcs = nn.ModuleList(nn.Linear(a, b) for a, b in zip(dims[:-1], dims[1:], strict=True))
        self.neurons = nn.ModuleList(SpikingNeuron(neuron, **(neuron_cfg or {})) for _ in self.fcs)
        self.decoder = PopulationDecoder(out_dim, decoder_pop_dim, float(decoder_init))
        self.last_spikes: list[torch.Tensor] = []

    def encode(self, x: torch.Tensor) -> torch.Tensor:
        """(B, D) -> encoder spike trains (T, B, D*P) (fused; ``encode_stepwise`` is the plain autograd form)."""
        return deterministic_encode(self.encoder(x), self.timesteps, **self.enc_cfg)

    def encode_stepwise(self, x: torch.Tensor) -> torch.Tensor:
        return deterministic_if_encode(self.encoder(x), self.timesteps, **self.enc_cfg)

    def _decode(self, x: torch.Tensor) -> torch.Tensor:
        a = self.decoder(x)
        return self.head_scale * torch.tanh(a / self.head_scale) if self.head == "tanh" else a

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        s = self.encode(x)
        spikes = [s]
        last = len(self.fcs) - 1
        for i, (fc, neuron) in enumerate(zip(self.fcs, self.neurons, strict=True)):
            if i == last and self.readout == "membrane":
                self.last_spikes = spikes
                return self._decode(neuron.membrane_mean(s, fc))
            s = neuron(fc(s))
            spikes.append(s)
        self.last_spikes = spikes
        return self._decode(s.mean(0))

    def forward_stepwise(self, x: torch.Tensor) -> torch.Tensor:
        """Same function as :meth:`forward`, evaluated one time step at a time through every layer with plain
        autograd ops (the reference the fused BPTT of :meth:`forward` is tested against)."""
        enc = self.encode_stepwise(x)
        states: list[tuple | None] = [None] * len(self.fcs)
        n_spiking = len(self.fcs) - (1 if self.readout == "membrane" else 0)
        out = self.neurons[-1]
        acc, c, v = 0.0, 0.0, 0.0
        for t in range(self.timesteps):
            s = enc[t]
            for i in range(n_spiking):
                s, states[i] = self.neurons[i].step(self.fcs[i](s), states[i])
            if self.readout == "membrane":  # non-spiking output neurons (SpikingNeuron.membrane, one step)
                cur = self.fcs[-1](s)
                if out.kind == "clif":
                    c = out.cd * c + cur
                    v = out.vd * v + c
                else:
                    v = (out.vd * v if out.kind == "lif" else v) + cur
                s = v
            acc = acc + s
        return self._decode(acc / self.timesteps)


class SpikeAModel(MLPModel):
    """rsl-rl-lib actor model whose body is :class:`SpikingActor` (obs normalisation + Gaussian head reused).

    Constructed by PPO as ``SpikeAModel(obs, obs_groups, "actor", num_actions, **cfg)``.
    """

    def __init__(
        self,
        obs: TensorDict,
        obs_groups: dict[str, list[str]],
        obs_set: str,
        output_dim: int,
        hidden_dims: Sequence[int] = (128, 128),
        obs_normalization: bool = True,
        distribution_cfg: dict | None = None,
        activation: str = "elu",
        **snn_cfg,
    ) -> None:
        super().__init__(
            obs, obs_groups, obs_set, output_dim, [8], activation, obs_normalization, distribution_cfg
        )
        out = self.distribution.input_dim if self.distribution is not None else output_dim
        if isinstance(out, (list, tuple)):
            raise SpikevlaError(
                "policy.distribution: Spike-A needs a GaussianDistribution (one mean per action)"
            )
        self.mlp = SpikingActor(self._get_latent_dim(), int(out), list(hidden_dims), **snn_cfg)

    def as_jit(self) -> nn.Module:
        raise NotImplementedError("Spike-A uses a custom autograd surrogate; export with as_onnx instead")
