"""Theoretical energy and ACE, shared by every stage (paper appendix "Theoretical Energy Consumption").

``estimate(macs, acs, preset)`` prices operation counts; ``snn_energy``/``ann_energy`` apply the paper's
E_SNN = E_MAC*FLOPs_1 + E_AC*sum_{l>=2} SOPs_l and E_ANN = E_MAC*FLOPs; ``dense_macs`` counts an ANN's MACs.
"""

from spikevla_cli.energy.accounting import LayerStat, ann_energy, dense_macs, memory_mb, snn_energy
from spikevla_cli.energy.costs import CostPreset, Estimate, estimate, load_preset

__all__ = [
    "CostPreset",
    "Estimate",
    "LayerStat",
    "ann_energy",
    "dense_macs",
    "estimate",
    "load_preset",
    "memory_mb",
    "snn_energy",
]
