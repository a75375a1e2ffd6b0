# @package _global_
# Tiny CPU preset of `spikevla eval go2 debug=eval_go2`: 2 short episodes, no video.
defaults:
  - default
eval:
  episodes: 2
  num_envs: 2
  video: false
  env_overrides: {episode_length_s: 1.0}   # 50 control steps per episode
