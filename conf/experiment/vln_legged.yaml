# @package _global_
# VLN-CE-Isaac analogue: the Go2 walks each action (`spikevla eval embedded experiment=vln_legged agent=oracle`).
backend:
  mode: legged
  legged:
    controller: auto     # the shipped Spike-A checkpoint when data/checkpoints/spike_a_dagger_go2_flat.pt exists
eval:
  video_episodes: 1
