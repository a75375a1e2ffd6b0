"""The NaVILA-style VLA (docs/vla.md). The modules here are the model itself: action text (``actions``), prompt and
token layout (``prompt``), tokenizer, frames and their token cache, projector, checkpoint directory, the model and
its builder. Three subpackages use it, in this order (an import-linter contract in pyproject.toml holds it):

- ``sft``: ``spikevla finetune``'s data (oracle/DAgger cache, datasets, VLN-CE annotations) and its Trainer;
- ``spiking``: SpikeVLA, the VLA with a Spike-V tower and/or a Spike-L LLM, and its calibration prompts;
- ``evaluate``: the closed-loop agent (``agent=vla``), its energy meter, paired tests, the ANN-vs-SpikeVLA metrics.
"""
