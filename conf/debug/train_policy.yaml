# @package _global_
# Tiny CPU preset of `spikevla train-policy debug=train_policy` (also under the paper presets:
# `spikevla train-policy -m experiment=paper_spike_a_T debug=train_policy`): one short PPO iteration per job.
defaults:
  - default
env:
  num_envs: 4
  nthread: 1
  episode_length_s: 0.2  # 10-step episodes so every logged term appears
train:
  iterations: 1
  num_steps_per_env: 8
  save_interval: 1
