# Embedded SFT data for `spikevla finetune` (data=embedded): oracle rollouts in the generated MuJoCo houses.
# Larger train sets: `python scripts/gen_embedded_vln.py --out <dir> --seed <s> --train-houses N ...` (see docs/vla.md).
name: embedded
train_dirs: [data/vln/embedded]   # R2R-CE-format folders with {split}/ and scenes/ (add generated ones here)
split: train
episodes: null                # first N train episodes over train_dirs (null: all)
eval_dir: data/vln/embedded   # teacher-forced eval samples (eval/loss, eval/action_accuracy)
eval_split: val_unseen
eval_episodes: 30             # episodes of eval_split rolled out for the eval samples (0: no eval)
eval_samples: 512             # a fixed random subset of their decision points
noise: [0.0, 0.2]             # one oracle rollout per level and episode; level = P(random move instead of the label)
stop_duplicates: 2            # stop samples repeated (NaVILA: RxR stops 5x)
turn_duplicates: 2            # turn samples repeated: the oracle's labels are ~60 % forward; x2 made the shipped
                              # checkpoint (closed-loop SR 0.082 vs 0.041 at x1, 0.045 at x3; docs/vla.md)
mirror: false                 # add a left-right mirrored copy of every sample (frames flipped, left<->right in text)
max_steps: 500                # primitive steps per rollout (VLN-CE MAX_EPISODE_STEPS)
cache_dir: ~/.cache/spikevla/vla_sft   # rendered frames + samples, keyed by everything above
shard_episodes: 250           # rollouts per cache shard (an interrupted build resumes at the shard)
render_workers: 2             # processes rendering shards (same cache for any count; not part of the cache key)
dagger:                       # DAgger round (vla/sft/dagger.py): a trained VLA drives, the oracle labels every state
  policy: null                # a vla/ dir of an earlier finetune run (use model.init= the same dir); null: no round;
                              # a list [<r0>/vla,<r1>/vla]: every listed policy's rollouts, aggregated (DAgger proper)
  episodes: 1000              # first N train episodes rolled out by the policy (one rollout each)
  beta: 0.5                   # P(the policy's action is executed) per decision point; else the oracle's
  max_steps: 200              # primitive steps per DAgger rollout (a stuck policy would burn VLN-CE's 500)
  continue_after_stop: true   # a premature stop of the policy is labelled, then the oracle's action is executed and
                              # the rollout goes on (VLN-CE's DAgger ends there); false: end the rollout at it
sensor:                       # conf/benchmark/embedded.yaml task (VLN-CE R2R), rendered smaller:
  width: 96                   # 96 px resized to 64 differs from 224 px resized to 64 by 0.5/255 mean |dpx|
  height: 96                  # (docs/vla.md) at a quarter of the render time
  hfov: 90
  position_y: 1.25
  forward_step: 0.25
  turn_angle: 15
  radius: 0.1
