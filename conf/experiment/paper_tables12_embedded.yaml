# @package _global_
# tab:table1 / tab:table2 layouts on the embedded benchmark: `spikevla eval embedded experiment=paper_tables12_embedded`
# A multirun over the agents that exist (add agent=vla variants with `hydra.sweeper.params.agent=...`); one parent run.
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      agent: oracle,random,forward,blind_prior   # oracle bounds the benchmark; random/forward are the floor; blind_prior exploits its priors (never reads the instruction)
benchmark:
  split: val_unseen
tracking:
  tags:
    table: tables12_embedded
