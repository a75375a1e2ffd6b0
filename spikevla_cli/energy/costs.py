"""Cost presets (``conf/energy/*.yaml``) and pricing of MAC/AC counts into joules and ACE."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from importlib import resources
from typing import Any

import yaml

from spikevla_cli.errors import SpikevlaError


@dataclass(frozen=True)
class CostPreset:
    """Energy per operation (picojoules) and operand bit widths for ACE (PokeBNN: ACE = sum n_ij * i * j)."""

    name: str
    e_mac_pj: float
    e_ac_pj: float
    mac_bits: tuple[int, int]
    ac_bits: tuple[int, int]

    @property
    def ace_mac(self) -> int:
        """ACE weight of one MAC (product of its operand bit widths)."""
        return self.mac_bits[0] * self.mac_bits[1]

    @property
    def ace_ac(self) -> int:
        """ACE weight of one accumulate driven by a spike."""
        return self.ac_bits[0] * self.ac_bits[1]


@dataclass(frozen=True)
class Estimate:
    """Priced operation counts: ``energy_j`` in joules, ``ace`` in bit-operations."""

    energy_j: float
    ace: float
    macs: float
    acs: float


def _from_mapping(data: Mapping[str, Any], where: str) -> CostPreset:
    try:
        return CostPreset(
            name=str(data["name"]),
            e_mac_pj=float(data["e_mac_pj"]),
            e_ac_pj=float(data["e_ac_pj"]),
            mac_bits=tuple(int(b) for b in data["mac_bits"]),
            ac_bits=tuple(int(b) for b in data["ac_bits"]),
        )
    except (KeyError, TypeError, ValueError) as err:
        raise SpikevlaError(
            f"{where}: energy preset needs name, e_mac_pj, e_ac_pj, mac_bits, ac_bits ({err})"
        ) from None


def load_preset(preset: str | Mapping[str, Any] | CostPreset = "paper") -> CostPreset:
    """A preset by name (a file in ``conf/energy/``), from a config mapping (``cfg.energy``), or as given."""
    if isinstance(preset, CostPreset):
        return preset
    if isinstance(preset, Mapping) or hasattr(preset, "keys"):
        return _from_mapping(preset, "energy")
    path = resources.files("spikevla_cli.conf").joinpath("energy", f"{preset}.yaml")
    if not path.is_file():
        names = sorted(p.name[:-5] for p in resources.files("spikevla_cli.conf").joinpath("energy").iterdir())
        raise SpikevlaError(f"energy={preset}: unknown preset; available: {', '.join(n for n in names if n)}")
    return _from_mapping(yaml.safe_load(path.read_text()), f"conf/energy/{preset}.yaml")


def estimate(macs: float, acs: float, preset: str | Mapping[str, Any] | CostPreset = "paper") -> Estimate:
    """Energy (J) and ACE of ``macs`` dense multiply-accumulates plus ``acs`` spike-driven accumulates."""
    if macs < 0 or acs < 0:
        raise SpikevlaError(f"energy.estimate: operation counts must be >= 0 (macs={macs}, acs={acs})")
    p = load_preset(preset)
    energy = (p.e_mac_pj * macs + p.e_ac_pj * acs) * 1e-12
    return Estimate(
        energy_j=energy, ace=float(p.ace_mac * macs + p.ace_ac * acs), macs=float(macs), acs=float(acs)
    )
