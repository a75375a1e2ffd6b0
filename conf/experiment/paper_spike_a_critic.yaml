# @package _global_
# Spike-A critic sizes (paper tab:action_ablation_C; [512,256,128]*): `spikevla train-policy -m experiment=paper_spike_a_critic`
# (CPU budget used for docs/policy.md: add `env.num_envs=64 train.iterations=150`; then `python scripts/spike_a_ablations.py`).
hydra:
  sweeper:
    params:
      policy.critic_dims: "[512,256,128],[512,256,256],[256,256,128]"
