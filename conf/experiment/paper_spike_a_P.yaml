# @package _global_
# Spike-A population-size ablation (paper tab:action_ablation_P, P = 2, 3, 5*): `spikevla train-policy -m experiment=paper_spike_a_P`
# (CPU budget used for docs/policy.md: add `env.num_envs=64 train.iterations=150`; then `python scripts/spike_a_ablations.py`).
hydra:
  sweeper:
    params:
      policy.pop_dim: 2,3,5
