# @package _global_
# Tiny CPU preset of `spikevla eval embedded debug=eval_vln`: 2 episodes, no video, one trajectory plot.
defaults:
  - default
eval:
  episodes: 2
  video_episodes: 0
  plot_episodes: 1
  progress: false
