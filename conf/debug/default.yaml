# @package _global_
# Debug preset shared by every stage: CPU only, own MLflow experiment. `spikevla <stage> debug=default`.
# Stage-specific tiny presets live beside it (debug/<stage>.yaml).
device: cpu
tracking:
  experiment: debug
