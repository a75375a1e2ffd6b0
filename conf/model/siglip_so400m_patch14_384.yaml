# NaVILA's vision tower for `spikevla convert model=siglip_so400m_patch14_384 data=imagenet data.root=... device=cuda`.
# SigLIP so400m/14 at 384 px (27 blocks, hidden 1152, MLP 4304, 16 heads); loaded by HF id or a local checkpoint dir.
name: siglip_so400m_patch14_384
name_or_path: google/siglip-so400m-patch14-384
family: siglip
dtype: bf16                   # fp32 for the closest match to the ANN; bf16 halves weight/activation memory
config: null                  # taken from the checkpoint
