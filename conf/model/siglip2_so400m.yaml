# SpikeVLA's Spike-V backbone for `spikevla convert model=siglip2_so400m data=imagenet data.root=... device=cuda`.
# SigLIP2 so400m/14 at 384 px: 27 blocks, hidden 1152, MLP 4304, 16 heads, 729 tokens + attention-pooling head.
# Fixed-resolution SigLIP2 checkpoints use the SigLIP architecture (model_type siglip); loaded by id or local dir.
name: siglip2_so400m
name_or_path: google/siglip2-so400m-patch14-384
family: siglip
dtype: bf16                   # fp32 for the closest match to the ANN; bf16 halves weight/activation memory
config: null                  # taken from the checkpoint
