# @package _global_
# Spike-A population-size ablation (paper tab:action_ablation_P, P = 2, 3, 5*): `spikevla train-policy -m experiment=paper_spike_a_P`
# (2-core budget of docs/policy.md: `bash scripts/run_spike_a_ablations.sh`; evaluate: `python scripts/spike_a_ablations.py <sweep dir>`).
hydra:
  sweeper:
    params:
      policy.pop_dim: 2,3,5
tracking:
  tags:
    table: action_ablation_P   # the report's tab:action_ablation_P (spikevla report finds the runs by this tag)
