# SpikeVLA (Spike-V on the tower + Spike-L on the LLM, T = agent.timesteps) of the fine-tuned VLA:
# `spikevla eval embedded agent=spikevla` = `agent=vla agent.spiking=true`. Converted at start-up, or loaded from
# agent.cache_dir when `spikevla convert target=vla` (same checkpoint and settings) ran first.
defaults:
  - vla
  - _self_
spiking: true
