# @package _global_
# Spike-A receptive-field kernels (paper tab:table6; Laplacian*): `spikevla train-policy -m experiment=paper_spike_a_kernels`
# (2-core budget of docs/policy.md: `bash scripts/run_spike_a_ablations.sh`; evaluate: `python scripts/spike_a_ablations.py <sweep dir>`).
hydra:
  sweeper:
    params:
      policy.kernel: laplacian,gaussian,triangular,imq
tracking:
  tags:
    table: table6   # the report's tab:table6 (spikevla report finds the runs by this tag)
