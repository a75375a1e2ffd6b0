# @package _global_
# Spike-A time-step ablation (paper tab:action_ablation_T, T = 2, 3*, 5): `spikevla train-policy -m experiment=paper_spike_a_T`
# (2-core budget of docs/policy.md: `bash scripts/run_spike_a_ablations.sh`; evaluate: `python scripts/spike_a_ablations.py <sweep dir>`).
hydra:
  sweeper:
    params:
      policy.timesteps: 2,3,5
tracking:
  tags:
    table: action_ablation_T   # the report's tab:action_ablation_T (spikevla report finds the runs by this tag)
