# Full-scale NaVILA VLA for `spikevla finetune model=navila_8b` (SigLIP so400m-384 + mlp_downsample + Llama-3-8B).
# Needs model.vision.name_or_path and model.llm.name_or_path (HF ids or local dirs); use device=cuda precision=bf16.
name: navila_8b
frames: 8                     # NaVILA num_video_frames
image_size: 384               # NaVILA resizes frames to 384 (image_aspect_ratio resize)
select_layer: -2              # NaVILA mm_vision_select_layer -2
max_new_tokens: 32            # NaVILA eval max_new_tokens
prompt: null                  # null: NaVILA's navigation prompt
projector_path: null          # a projector.safetensors (e.g. from a VILA pre-training stage); null: random init
init: null                    # a vla/ dir of spikevla finetune: start from its weights and tokenizer (DAgger rounds)
tokenizer: {}
vision:
  name_or_path: google/siglip-so400m-patch14-384   # NaVILA's tower (27 x 27 patches -> 196 tokens per frame)
  config: null
llm:
  name_or_path: null          # e.g. meta-llama/Meta-Llama-3-8B-Instruct or a local dir (its tokenizer is used)
  tokenizer: null             # null: the LLM's own
  config: null
