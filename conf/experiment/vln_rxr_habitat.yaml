# @package _global_
# Paper setting, RxR-CE val_unseen English guide on habitat-sim (`spikevla eval rxr experiment=vln_rxr_habitat benchmark.data_dir=...`).
defaults:
  - override /backend: habitat
benchmark:
  split: val_unseen
  roles: [guide]
  languages: [en-US, en-IN]   # 3,669 episodes (VLN-CE EVAL.LANGUAGES)
