# @package _global_
# tab:table2 at full scale: `spikevla eval rxr experiment=paper_table2_rxr benchmark.data_dir=/data/RxR_VLNCE_v0 benchmark.scenes_dir=/data/scene_datasets`
# RxR-CE val_unseen English guide episodes (3,669) on habitat-sim, a multirun over the agents.
defaults:
  - /experiment/vln_rxr_habitat@_here_
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      agent: oracle,random,forward
tracking:
  tags:
    table: table2
