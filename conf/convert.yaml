# Primary config of `spikevla convert` (Spike-V: ANN->SNN conversion of the vision tower; MSE/IFR/AFR/energy vs T).
# `spikevla convert target=vla agent.checkpoint=data/checkpoints/vla_embedded`: SpikeVLA (Spike-V tower + Spike-L LLM) of the VLA.
defaults:
  - tracking: default
  - energy: paper
  - hydra: default
  - model: tiny_siglip        # full scale: model=siglip2_so400m | model=siglip_so400m_patch14_384
  - data: embedded            # full scale: data=imagenet data.root=/data/imagenet/val
  - snn: spike_v
  - calibration: default
  - agent: vla                # target=vla: the VLA checkpoint, agent.modules, agent.timesteps, agent.calibration
  - spike_l: default          # target=vla: Spike-L settings (agent.spike_l overrides them)
  - _self_                    # after the groups so tracking.experiment below wins over tracking/default
  - experiment: null
  - debug: null
  - optional local: default

seed: 0
target: tower                 # tower: Spike-V of `model` | vla: SpikeVLA of agent.checkpoint (docs/spike_l.md)
agent:
  spike_l: ${spike_l}         # target=vla: the top-level spike_l group is Spike-L's settings (set spike_l.*)
holdout_episodes: 2           # target=vla: train episodes after the calibration ones, for the ANN-vs-SpikeVLA metrics
device: auto                  # auto|cpu|cuda
save_model: true              # write + log the converted model (safetensors + json) as artifact `snn_model`
progress: true                # tqdm bars on calibration and the T sweep
hydra:
  job:
    name: convert
tracking:
  experiment: spikevla-convert
