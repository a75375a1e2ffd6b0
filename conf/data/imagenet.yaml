# ImageNet-style folder for `spikevla convert data=imagenet data.root=/data/imagenet/val` (class sub-folders or flat).
# A seeded shuffle of all images; the first calibration.num_images calibrate, the next num_eval_images evaluate.
name: imagenet
root: null                    # required: the folder (e.g. ImageNet val)
num_eval_images: 1000         # feature-MSE images, disjoint from the calibration images
batch_size: 8                 # the SNN runs (T+1) x batch images at once (17 x 8 at T=16); lower it if memory runs out
