# Primary config of `spikevla train-policy` (PPO for the Spike-A / ANN actor on Go2 velocity tracking in MuJoCo).
defaults:
  - tracking: default
  - energy: paper
  - hydra: default
  - env: go2_flat
  - policy: spike_a
  - train: ppo
  - _self_               # after the groups so tracking.experiment below wins over tracking/default
  - experiment: null
  - debug: null
  - optional local: default

seed: 1
device: cpu              # auto|cpu|cuda; the MuJoCo env and these small nets run on CPU
hydra:
  job:
    name: train_policy
tracking:
  experiment: spikevla-train-policy
