# @package _global_
# Settings that trained the ANN, DAgger and old-PPO checkpoints (data/checkpoints/README.md) on the 2-core CPU box:
# `spikevla train-policy experiment=policy_shipped` (ANN: `... policy=ann experiment=policy_shipped train.max_wall_s=3000`).
# The shipped from-scratch spike_a_go2_flat.pt used today's defaults instead (gait clock on, paper critic).
env:
  gait:
    enabled: false       # those runs predate the gait clock (48-d observation)
  nthread: 1             # one physics thread per run: Spike-A and the ANN trained side by side on 2 shared cores
policy:
  critic_dims: [256, 128]  # smaller ANN critic than the paper's [512, 256, 128]: it was half of the PPO update time
                           # here; the critic is not deployed, so actor energy/memory are unaffected
train:
  iterations: 100000     # upper bound; the wall-clock budget below ends the run (a checkpoint is written)
  max_wall_s: 4900       # ~82 min for Spike-A within the session
