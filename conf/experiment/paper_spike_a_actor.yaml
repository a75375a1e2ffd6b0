# @package _global_
# Spike-A actor sizes (paper tab:action_ablation_A): `spikevla train-policy -m experiment=paper_spike_a_actor`
# (the paper stars [256,128] here but uses [128,128] in its T and P tables; [128,128] is this project's default).
# 2-core budget of docs/policy.md: `bash scripts/run_spike_a_ablations.sh`; evaluate: `python scripts/spike_a_ablations.py <sweep dir>`.
hydra:
  sweeper:
    params:
      policy.actor_dims: "[128,128],[256,128],[256,256]"
tracking:
  tags:
    table: action_ablation_A   # the report's tab:action_ablation_A (spikevla report finds the runs by this tag)
