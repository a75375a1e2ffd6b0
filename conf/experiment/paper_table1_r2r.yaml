# @package _global_
# tab:table1 at full scale: `spikevla eval r2r experiment=paper_table1_r2r benchmark.data_dir=/data/R2R_VLNCE_v1-3_preprocessed benchmark.scenes_dir=/data/scene_datasets`
# R2R-CE val_unseen (1,839 episodes) on habitat-sim, a multirun over the agents (needs habitat-sim + MP3D scenes).
defaults:
  - /experiment/vln_r2r_habitat@_here_
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      agent: oracle,random,forward
tracking:
  tags:
    table: table1
