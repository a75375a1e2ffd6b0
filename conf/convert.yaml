# Primary config of `spikevla convert` (Spike-V: ANN->SNN conversion of the vision tower; MSE/IFR/AFR/energy vs T).
defaults:
  - tracking: default
  - energy: paper
  - hydra: default
  - model: tiny_siglip        # full scale: model=siglip2_so400m | model=siglip_so400m_patch14_384
  - data: embedded            # full scale: data=imagenet data.root=/data/imagenet/val
  - snn: spike_v
  - calibration: default
  - _self_                    # after the groups so tracking.experiment below wins over tracking/default
  - experiment: null
  - debug: null
  - optional local: default

seed: 0
device: auto                  # auto|cpu|cuda
save_model: true              # write + log the converted model (safetensors + json) as artifact `snn_model`
progress: true                # tqdm bars on calibration and the T sweep
hydra:
  job:
    name: convert
tracking:
  experiment: spikevla-convert
