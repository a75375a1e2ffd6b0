# @package _global_
# Paper preset (tab:ann2sn): `spikevla convert experiment=convert_paper data.root=/data/imagenet/val`.
# SigLIP2 so400m on GPU, ImageNet calibration on a split disjoint from the 1000 evaluation images.
defaults:
  - override /model: siglip2_so400m
  - override /data: imagenet

device: cuda
model:
  dtype: fp32                 # fp32 so the reported MSE is the neuron error, not bf16 rounding
calibration:
  num_images: 1024            # DCGS calibrates on ImageNet val itself; we keep a disjoint 1024-image split
  batch_size: 8
tracking:
  experiment: spikevla-convert-paper
