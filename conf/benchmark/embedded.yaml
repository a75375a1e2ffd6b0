# Embedded benchmark: procedural MuJoCo houses in R2R-CE format (`spikevla eval embedded`; data: scripts/gen_embedded_vln.py).
name: embedded
format: r2r                       # file layout: r2r ({split}.json.gz + _gt) | rxr ({split}_{role}.json.gz)
data_dir: data/vln/embedded       # committed; generated into ~/.cache/spikevla/vln/ if absent
scenes_dir: null                  # null: <data_dir>/scenes
split: val_unseen                 # train | val_seen | val_unseen (scenes disjoint from train)
roles: [guide]                    # rxr format only
languages: []                     # rxr format only; [] = every language
task:                             # VLN-CE habitat_extensions/config/vlnce_task.yaml (R2R)
  forward_step: 0.25              # m, FORWARD_STEP_SIZE
  turn_angle: 15                  # deg, TURN_ANGLE
  max_steps: 500                  # ENVIRONMENT.MAX_EPISODE_STEPS
  allow_sliding: true             # HABITAT_SIM_V0.ALLOW_SLIDING
  agent_radius: 0.1               # m, habitat default agent radius
  rgb: {width: 224, height: 224, hfov: 90, position_y: 1.25}   # RGB sensor: px, px, deg, m above the floor
generate:                         # spikevla_cli.vln.embedded.EmbeddedSpec (only when data_dir is missing)
  seed: 0
  train_houses: 12                # train + val_seen scenes
  unseen_houses: 6                # val_unseen scenes (disjoint)
  train_per_house: 16
  val_seen_per_house: 4
  val_unseen_per_house: 10        # 60 val_unseen episodes
  min_geodesic: 4.0               # m; R2R-CE paths average ~9.9 m
  max_geodesic: 16.0
  max_steps: 500
