# RxR-CE (VLN-CE RxR_VLNCE_v0): `spikevla eval rxr benchmark.data_dir=/data/RxR_VLNCE_v0 backend=habitat`.
name: rxr
format: rxr
data_dir: data/datasets/RxR_VLNCE_v0   # {split}/{split}_{role}.json.gz (+ _gt)
scenes_dir: data/scene_datasets
split: val_unseen
roles: [guide]                         # VLN-CE eval: DATASET.ROLES
languages: [en-US, en-IN]              # VLN-CE EVAL.LANGUAGES (English: 3,669 val_unseen guide episodes)
task:                                  # R2R-style action space, as recent VLA papers evaluate RxR-CE (see docs/vln.md)
  forward_step: 0.25
  turn_angle: 15
  max_steps: 500
  allow_sliding: true
  agent_radius: 0.1
  rgb: {width: 224, height: 224, hfov: 90, position_y: 1.25}
