# Embedded default VLA for `spikevla finetune` (model=vla_tiny): SigLIP tower + NaVILA projector + Llama, built
# from these configs with seeded HF init (no download) and trained from scratch on a 2-core CPU.
name: vla_tiny
frames: 8                     # history + current (NaVILA num_video_frames = 8)
image_size: 64                # px; 224 px benchmark frames are resized (antialiased bilinear)
select_layer: -1              # vision hidden state fed to the projector (NaVILA: -2 of 27 layers)
max_new_tokens: 16            # greedy answer budget
prompt: null                  # null: NaVILA's navigation prompt (spikevla_cli/vla/prompt.py)
projector_path: null
init: null                    # a vla/ dir of spikevla finetune: start from its weights and tokenizer (DAgger rounds)
tokenizer:                    # BPE trained on the SFT instructions + prompt + action sentences
  vocab_size: 2048
  max_token_length: 64        # merges may span words up to this many characters: NaVILA's fixed prompt and the
                              # templated phrases become a few tokens (median 45 LLM positions on val_unseen, ~79 at 24)
vision:
  name_or_path: null          # null: build from `config`
  config:                     # SiglipVisionConfig; image_size comes from model.image_size
    hidden_size: 96           # so400m: 1152
    intermediate_size: 384    # 4x hidden (so400m: 4304)
    num_hidden_layers: 2      # so400m: 27
    num_attention_heads: 4
    patch_size: 32            # 2x2 patches -> 2x2 fold -> 1 token per frame (so400m@384: 27x27 -> 196); 16: 4 tokens,
                              # 1.9x slower SFT, and worse in closed loop at the 90-min budget (docs/vla.md)
    hidden_act: gelu_pytorch_tanh
    layer_norm_eps: 1.0e-6
    vision_use_head: false    # the projector reads patch tokens; SigLIP's pooling head is unused
llm:
  name_or_path: null          # null: build from `config` with the trained tokenizer
  config:                     # LlamaConfig (vocab/bos/eos/pad from the tokenizer)
    hidden_size: 128          # Llama-3-8B: 4096
    intermediate_size: 352    # ~2.75x hidden (Llama-3-8B: 14336 = 3.5x)
    num_hidden_layers: 4      # Llama-3-8B: 32
    num_attention_heads: 4
    num_key_value_heads: 4
    max_position_embeddings: 512
    rms_norm_eps: 1.0e-5
    tie_word_embeddings: false
