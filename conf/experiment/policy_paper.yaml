# @package _global_
# Paper-scale Spike-A training (legged_gym / Isaac Lab budget: 4096 envs x 1500 iterations): `spikevla train-policy experiment=policy_paper`.
env:
  num_envs: 4096         # legged_gym / Isaac Lab / mujoco_playground rsl_rl train scripts
  nthread: 16            # one rollout thread per core of a workstation
train:
  iterations: 1500       # legged_gym Go2 / Isaac Lab rough Go2 max_iterations
  save_interval: 50
