# @package _global_
# tab:table3 layout (VLN-CE-Isaac analogue): `spikevla eval embedded experiment=paper_table3_legged`
# The Go2 walks every action in MuJoCo with the shipped Spike-A; a multirun over the agents: the oracle (ceiling),
# forward (blind floor), the VLA (NaVILA's row) and SpikeVLA (ours; `spikevla convert target=vla` first to convert
# it once, else each SpikeVLA job converts at start-up and caches it).
defaults:
  - /experiment/vln_legged@_here_
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      agent: oracle,forward,vla,spikevla   # random rarely leaves the start room when walked; forward is the blind floor
benchmark:
  split: val_unseen
tracking:
  tags:
    table: table3
