# @package _global_
# Paper setting, R2R-CE val_unseen on habitat-sim (`spikevla eval r2r experiment=vln_r2r_habitat benchmark.data_dir=...`).
defaults:
  - override /backend: habitat
benchmark:
  split: val_unseen      # 1,839 episodes (Table 1)
eval:
  video_episodes: 1
