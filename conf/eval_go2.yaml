# Primary config of `spikevla eval go2 checkpoint=<file>` (closed-loop Go2 velocity tracking + actor energy).
defaults:
  - tracking: default
  - energy: paper
  - hydra: default
  - _self_               # after the groups so tracking.experiment below wins over tracking/default
  - experiment: null
  - debug: null
  - optional local: default

seed: 7                  # eval seed (commands, resets, obs noise); differs from the training seed 1
device: cpu
checkpoint: data/checkpoints/spike_a_go2_flat.pt   # a `spikevla train-policy` checkpoint (model_<it>.pt / last.pt)
eval:
  episodes: 16           # issue 3 asks for >= 16 episodes; a 16-episode eval varies by ~+-0.04 m/s between seeds
  commands: uniform      # uniform: training ranges, resampled every 5-10 s, no standing commands; navila: NaVILA vocabulary
  num_envs: 16           # episodes run in parallel
  threads: 1
  env_overrides: null    # mapping replacing keys of the checkpoint's env config, e.g. {episode_length_s: 10}
  video: true            # off-screen video of env 0 (MUJOCO_GL=osmesa or egl)
  video_format: mp4      # mp4 | gif
  video_steps: 500       # first 10 s of the episode
  video_every: 2         # render every 2nd control step -> 25 fps
  video_size: [240, 320] # height, width (px)
energy:
  count_neuron_updates: false  # true: also charge every Spike-A neuron's state update per step (not in the paper's SOPs)
hydra:
  job:
    name: eval_go2
tracking:
  experiment: spikevla-eval-go2
