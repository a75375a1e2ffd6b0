# Embedded default vision tower for `spikevla convert`: a tiny SigLIP-style SiglipVisionModel built from this config
# (seeded HF init, no download). Same module types as SigLIP/SigLIP2 so400m, scaled down for a 2-core CPU.
name: tiny_siglip
name_or_path: null            # null: build from `config`; an HF id or local checkpoint dir loads instead
family: siglip                # siglip | siglip2 | vit (transformers class family used with `config`)
dtype: fp32                   # fp32 | bf16 (neuron state is always kept in fp32)
config:
  hidden_size: 256            # so400m: 1152; 256 keeps matmuls (not elementwise neuron updates) dominant on CPU
  intermediate_size: 1024     # 4x hidden like ViT (so400m: 4304 = 3.74x)
  num_hidden_layers: 4        # so400m: 27
  num_attention_heads: 4      # head dim 64 (so400m: 16 heads x 72)
  image_size: 64
  patch_size: 8               # 8x8 = 64 tokens (so400m: 14 px patches, 27x27 = 729 tokens at 384 px)
  num_channels: 3
  hidden_act: gelu_pytorch_tanh   # SigLIP's MLP activation (tanh-approximated GELU)
  layer_norm_eps: 1.0e-6      # SigLIP default
  attention_dropout: 0.0
  vision_use_head: true       # SigLIP's attention-pooling head (probe + nn.MultiheadAttention + MLP)
