"""Spike-L settings (``conf/spike_l/default.yaml``, keys ``spike_l.*``) and their validation.

Every bad value is a :class:`SpikevlaError` naming the key, e.g.
``spike_l.merge_window=3: must divide spike_l.timesteps=16``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, dataclass, fields
from typing import Any

from spikevla_cli.errors import SpikevlaError

ALLOCATIONS = ("across", "within", "shared")
SECOND_ORDER = ("on", "off")


@dataclass
class SpikeLConfig:
    """What defines a Spike-L conversion (saved with it).

    Attributes:
        timesteps: T, fine spiking steps of a salient channel.
        merge_window: L, fine steps merged into one multi-level spike s in {0..L}; T' = T / L.
        salient_fraction: share of input channels (per modality) that get T' merged steps; the rest get one.
        allocation: ``across`` (one budget over (modality, channel) pairs: the modality whose channels matter
            more gets more of them), ``within`` (the same fraction in every modality), ``shared`` (one channel
            set for all tokens, modality-blind; SpikeLLM's setting, an ablation).
        alpha: leak of the token neuron (1 = no leak).
        beta: after-spike hyperpolarisation in units of the token's threshold V_th (1 = soft reset).
        weight_bits: bits of the weights of every spiking Linear (None keeps them in floating point).
        weight_group_size: input channels per weight scale/zero (None = one per output row).
        second_order: ``on`` quantises weights with GPTQ/OBS compensation (Hessian of the calibration
            activations), ``off`` rounds to nearest.
        salient_weight_fraction: share of weights per layer kept unquantised (largest w^2/[H^-1]_jj, PB-LLM).
        damp: GPTQ damping, fraction of mean(diag H) added to the diagonal.
        spike_lm_head: also spike the output head (off: it stays a dense Linear, counted as MACs).
    """

    timesteps: int = 16
    merge_window: int = 8
    salient_fraction: float = 0.1
    allocation: str = "across"
    alpha: float = 1.0
    beta: float = 1.0
    weight_bits: int | None = 4
    weight_group_size: int | None = 128
    second_order: str = "on"
    salient_weight_fraction: float = 0.0
    damp: float = 0.01
    spike_lm_head: bool = False

    @property
    def merged_steps(self) -> int:
        """T' = T / L."""
        return int(self.timesteps) // int(self.merge_window)

    @classmethod
    def from_mapping(cls, data: Mapping[str, Any] | None) -> SpikeLConfig:
        """Build from ``cfg.spike_l`` (unknown keys are an error naming them)."""
        data = dict(data or {})
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise SpikevlaError(f"spike_l.{unknown[0]}: unknown key; known: {', '.join(sorted(known))}")
        if isinstance(data.get("second_order"), bool):  # YAML reads a bare on/off as a boolean
            data["second_order"] = "on" if data["second_order"] else "off"
        return cls(**data).validate()

    def validate(self) -> SpikeLConfig:
        """Raise SpikevlaError naming the offending key for out-of-range values."""
        t, lw = self.timesteps, self.merge_window
        if not isinstance(t, int) or isinstance(t, bool) or t < 1:
            raise SpikevlaError(f"spike_l.timesteps={t}: must be a positive integer")
        if not isinstance(lw, int) or isinstance(lw, bool) or lw < 1:
            raise SpikevlaError(f"spike_l.merge_window={lw}: must be a positive integer")
        if t % lw:
            raise SpikevlaError(f"spike_l.merge_window={lw}: must divide spike_l.timesteps={t}")
        if not 0.0 <= float(self.salient_fraction) <= 1.0:
            raise SpikevlaError(f"spike_l.salient_fraction={self.salient_fraction}: must lie in [0, 1]")
        if self.allocation not in ALLOCATIONS:
            raise SpikevlaError(
                f"spike_l.allocation={self.allocation}: expected one of {', '.join(ALLOCATIONS)}"
            )
        if not 0.0 < float(self.alpha) <= 1.0:
            raise SpikevlaError(f"spike_l.alpha={self.alpha}: the leak must lie in (0, 1]")
        if float(self.beta) < 0.0:
            raise SpikevlaError(f"spike_l.beta={self.beta}: must be >= 0")
        if self.weight_bits is not None and not 2 <= int(self.weight_bits) <= 16:
            raise SpikevlaError(f"spike_l.weight_bits={self.weight_bits}: must lie in 2..16 or be null")
        if self.weight_group_size is not None and int(self.weight_group_size) < 1:
            raise SpikevlaError(f"spike_l.weight_group_size={self.weight_group_size}: must be >= 1 or null")
        if self.second_order not in SECOND_ORDER:
            raise SpikevlaError(f"spike_l.second_order={self.second_order}: expected on or off")
        if not 0.0 <= float(self.salient_weight_fraction) < 1.0:
            raise SpikevlaError(
                f"spike_l.salient_weight_fraction={self.salient_weight_fraction}: must lie in [0, 1)"
            )
        if not 0.0 <= float(self.damp) < 1.0:
            raise SpikevlaError(f"spike_l.damp={self.damp}: must lie in [0, 1)")
        return self

    def to_dict(self) -> dict:
        return asdict(self)
