# @package _global_
# tab:table4 (closed-loop low-level policy): `spikevla eval go2 experiment=paper_table4`
# The shipped ANN and Spike-A checkpoints on the same 16 uniform-command episodes (a multirun, one parent run).
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      checkpoint: data/checkpoints/ann_go2_flat.pt,data/checkpoints/spike_a_go2_flat.pt
tracking:
  tags:
    table: table4
