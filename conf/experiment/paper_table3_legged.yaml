# @package _global_
# tab:table3 layout (VLN-CE-Isaac analogue): `spikevla eval embedded experiment=paper_table3_legged`
# The Go2 walks every action in MuJoCo with the shipped Spike-A; a multirun over the agents.
defaults:
  - /experiment/vln_legged@_here_
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      agent: oracle,forward   # random rarely leaves the start room when walked; forward is the blind floor
benchmark:
  split: val_unseen
tracking:
  tags:
    table: table3
