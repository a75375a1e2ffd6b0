# Spike-V neuron and conversion settings for `spikevla convert` (DCGS-style differential coding, docs/convert.md).
timesteps: [2, 4, 6, 8, 10, 12, 14, 16]   # T grid of the paper's tab:ann2sn; one causal run at max(T) covers all
percentile: 99.9              # threshold percentile of |neuron input| (DCGS ViT recipe "99.9%")
threshold_scale: 8.0          # theta = 8 x percentile (DCGS converter.py hard-codes scale = 8)
num_levels: 6                 # MT levels theta/2^k, k < 6 (DCGS ViT test configs: num_thresholds 6)
product_mode: telescoped      # telescoped | expand: equal per unit, ~20 % of the conversion error apart end to end (spike flips; docs/convert.md)
quantizer: mt                 # mt | identity (identity = exactness check: SNN output equals the ANN's)
allow_unconverted: []         # aten op names allowed outside spiking units, e.g. [gelu]; anything else is an error
