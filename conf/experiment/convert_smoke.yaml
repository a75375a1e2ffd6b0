# @package _global_
# Seconds-long smoke run of the whole stage: `spikevla convert experiment=convert_smoke` (tests use it).
model:
  config:
    hidden_size: 32
    intermediate_size: 64
    num_hidden_layers: 1
    num_attention_heads: 2
    image_size: 32
snn:
  timesteps: [1, 2, 4]
calibration:
  num_images: 4
  batch_size: 4
data:
  num_eval_images: 4
  batch_size: 4
progress: false
