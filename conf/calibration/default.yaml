# Threshold calibration for `spikevla convert`: percentile of each neuron's ANN input over calibration images.
num_images: 32                # calibration images (disjoint from the evaluation images)
batch_size: 8
granularity: per_channel      # per_channel (feature channel; per head for attention operands) | per_tensor
max_samples: 1048576          # |x| values kept per neuron (2^20; uniform subsample, exact kthvalue on it)
