"""Cost presets reproduce the paper's energy <-> ACE pairs; pricing is exact arithmetic."""

from __future__ import annotations

import pytest

from spikevla_cli.energy import estimate, load_preset
from spikevla_cli.errors import SpikevlaError


def test_paper_preset_values() -> None:
    p = load_preset("paper")
    assert (p.e_mac_pj, p.e_ac_pj, p.ace_mac, p.ace_ac) == (4.6, 0.9, 128, 16)


def test_navila_ann_energy_matches_its_ace() -> None:
    # Paper tab:table2: NaVILA (ANN) 141.25 J <-> 3930.21e12 ACE. All dense MACs.
    macs = 141.25 / 4.6e-12
    est = estimate(macs, 0, "paper")
    assert est.energy_j == pytest.approx(141.25, rel=1e-12)
    assert est.ace == pytest.approx(3930.21e12, rel=1e-4)


def test_spike_a_energy_matches_its_ace() -> None:
    # Paper tab:action_ablation_T: Spike-A at T=5, 0.31 uJ <-> 5.53e6 ACE; almost all spike-driven ACs.
    acs = 0.31e-6 / 0.9e-12
    assert estimate(0, acs).ace == pytest.approx(5.53e6, rel=0.01)


def test_pricing_is_linear_and_exact() -> None:
    est = estimate(1_000_000, 2_000_000, "paper")
    assert est.energy_j == pytest.approx((4.6e6 + 1.8e6) * 1e-12, rel=1e-12)
    assert est.ace == 128 * 1_000_000 + 16 * 2_000_000
    int8 = estimate(1_000_000, 2_000_000, "int8_45nm")
    assert int8.energy_j < est.energy_j


def test_preset_from_mapping_and_errors() -> None:
    custom = {"name": "x", "e_mac_pj": 1.0, "e_ac_pj": 0.5, "mac_bits": [8, 8], "ac_bits": [8, 1]}
    assert estimate(2, 2, custom).energy_j == pytest.approx(3e-12)
    with pytest.raises(SpikevlaError, match="energy=nope"):
        load_preset("nope")
    with pytest.raises(SpikevlaError, match="e_ac_pj"):
        load_preset({"name": "broken", "e_mac_pj": 1.0})
    with pytest.raises(SpikevlaError, match="macs=-1"):
        estimate(-1, 0)
