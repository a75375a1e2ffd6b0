# Embedded image set for `spikevla convert` (default): real photographs bundled in scikit-image, no download.
# Calibration and evaluation use disjoint photographs; each contributes square crops, SigLIP-preprocessed.
name: embedded
root: null                    # unused here (the ImageNet-style folder loader reads data.root)
num_eval_images: 16           # MSE/cosine/firing-rate images (crops of eval_photos)
batch_size: 8                 # images per forward pass (the SNN runs (T+1) x this many at once)
crop_scale: 0.8               # crop side / short image side (the centre crop plus random ones)
calibration_photos: [astronaut, chelsea, rocket, hubble_deep_field, immunohistochemistry, camera, coins, clock, brick, page]
eval_photos: [coffee, stereo_motorcycle, retina, moon, text, gravel, grass, cell]
