# @package _global_
# Spike-A critic sizes (paper tab:action_ablation_C; [512,256,128]*): `spikevla train-policy -m experiment=paper_spike_a_critic`
# (2-core budget of docs/policy.md: `bash scripts/run_spike_a_ablations.sh`; evaluate: `python scripts/spike_a_ablations.py <sweep dir>`).
hydra:
  sweeper:
    params:
      policy.critic_dims: "[512,256,128],[512,256,256],[256,256,128]"
tracking:
  tags:
    table: action_ablation_C   # the report's tab:action_ablation_C (spikevla report finds the runs by this tag)
