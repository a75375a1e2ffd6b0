# @package _global_
# Spike-A receptive-field kernels (paper tab:table6; Laplacian*): `spikevla train-policy -m experiment=paper_spike_a_kernels`
# (CPU budget used for docs/policy.md: add `env.num_envs=64 train.iterations=150`; then `python scripts/spike_a_ablations.py`).
hydra:
  sweeper:
    params:
      policy.kernel: laplacian,gaussian,triangular,imq
