"""Spike-L: the multimodal spiking LLM (docs/spike_l.md). Converts an HF causal LM built from nn.Linear.

from spikevla_cli.snn.spike_l import SpikeLConfig, convert_llm, recording
snn = convert_llm(llm, calibration_batches, SpikeLConfig())
with recording(snn) as rec:
    snn(input_ids=ids, modality_mask=visual)
rec.layer_stats(), rec.block_stats()
"""

from spikevla_cli.snn.spike_l.config import SpikeLConfig
from spikevla_cli.snn.spike_l.convert import attach, convert_llm, find_blocks
from spikevla_cli.snn.spike_l.modality import use_modality
from spikevla_cli.snn.spike_l.stats import ann_layer_stats, counting, energy, memory_mb, recording

__all__ = [
    "SpikeLConfig",
    "ann_layer_stats",
    "attach",
    "counting",
    "convert_llm",
    "energy",
    "find_blocks",
    "memory_mb",
    "use_modality",
    "recording",
]
