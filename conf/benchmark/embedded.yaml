# Embedded benchmark: procedural MuJoCo houses in R2R-CE format (`spikevla eval embedded`; data: scripts/gen_embedded_vln.py).
name: embedded
format: r2r                       # file layout: r2r ({split}.json.gz + _gt) | rxr ({split}_{role}.json.gz)
data_dir: data/vln/embedded       # committed; generated into ~/.cache/spikevla/vln/<version> if absent
version: embedded-v3              # the data_dir's VERSION must match (a data_dir without VERSION: R2R-CE folder)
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
generate:                         # spikevla_cli.vln.embedded.generate.EmbeddedSpec (scripts/gen_embedded_vln.py)
  seed: 0
  train_houses: 20                # train + val_seen houses (house_0000..); a bigger train split adds houses
  unseen_houses: 20               # val_unseen houses (house_1000..), disjoint from every train size
  train_per_house: 40             # 800 committed train episodes; --episodes 5000 -> 125 houses
  val_seen_per_house: 5           # 100 val_seen episodes
  val_unseen_per_house: 11        # 220 val_unseen episodes
  min_geodesic: 4.0               # m; R2R-CE paths are 4-20 m, ~10 m on average
  max_geodesic: 18.0              # m; goal rooms uniform among those 4-18 m away (mean ~11 m, R2R-CE ~10 m)
  max_steps: 500
