# R2R-CE (VLN-CE v1-3): `spikevla eval r2r benchmark.data_dir=/data/R2R_VLNCE_v1-3_preprocessed backend=habitat`.
name: r2r
format: r2r
data_dir: data/datasets/R2R_VLNCE_v1-3_preprocessed   # VLN-CE's layout; {split}/{split}.json.gz
scenes_dir: data/scene_datasets                         # MP3D: mp3d/{scan}/{scan}.glb
split: val_unseen                                       # 1,839 episodes, 11 scenes
roles: [guide]
languages: []
task:                             # VLN-CE habitat_extensions/config/vlnce_task.yaml
  forward_step: 0.25
  turn_angle: 15
  max_steps: 500
  allow_sliding: true
  agent_radius: 0.1
  rgb: {width: 224, height: 224, hfov: 90, position_y: 1.25}
