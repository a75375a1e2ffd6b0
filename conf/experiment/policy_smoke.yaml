# @package _global_
# Seconds-long smoke run of the whole pipeline: `spikevla train-policy experiment=policy_smoke` (then eval go2 on its last.pt).
env:
  num_envs: 4
  nthread: 1
  episode_length_s: 0.2  # 10-step episodes so every logged term appears
train:
  iterations: 2
  num_steps_per_env: 8
  save_interval: 1
policy:
  actor_dims: [16, 16]
  critic_dims: [32]
tracking:
  experiment: debug
