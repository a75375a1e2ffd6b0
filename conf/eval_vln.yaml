# Primary config of `spikevla eval embedded|r2r|rxr` (VLN-CE evaluation; the command sets benchmark=<name>).
defaults:
  - tracking: default
  - energy: paper
  - hydra: default
  - benchmark: embedded
  - backend: embedded
  - agent: oracle
  - metrics: default
  - _self_               # after the groups so tracking.experiment below wins over tracking/default
  - experiment: null
  - debug: null
  - optional local: default

seed: 0
device: cpu              # auto|cpu|cuda; only model agents use it (oracle/random/forward run on CPU)
eval:
  episodes: null         # evaluate the first N episodes of the split; null = all (VLN-CE EVAL.EPISODE_COUNT -1)
  resume: true           # reuse episodes already in <hydra.run.dir>/episodes.jsonl
  video_episodes: 1      # egocentric RGB mp4 of the first N episodes evaluated in this run
  plot_episodes: 12      # top-down trajectory plots of the first N episodes
  progress: true         # tqdm bar over episodes
hydra:
  job:
    name: eval_vln
tracking:
  experiment: spikevla-eval-vln
