# Primary config of `spikevla finetune` (SFT of the NaVILA-style VLA). Its own model/ and data/ groups come first
# on the search path (convert owns conf/model and conf/data); the shared groups come from conf/ after them.
defaults:
  - tracking: default
  - energy: paper
  - hydra: default
  - model: vla_tiny           # full scale: model=navila_8b model.vision.name_or_path=... model.llm.name_or_path=...
  - data: embedded            # full scale: data=vlnce data.root=<annotations + rendered frames>
  - _self_
  - experiment: null
  - debug: null
  - optional local: default

seed: 0
device: auto                  # auto|cpu|cuda (torchrun: one process per GPU)
precision: fp32               # fp32 | bf16 (CUDA only)
progress: true                # tqdm bars (cache rendering, training)
torch_threads: 1              # torch intra-op threads (a shared 2-core CPU: 1; null: torch's default)
log_checkpoint_artifact: true # log the final VLA directory as MLflow artifact `vla`
train:
  max_steps: null             # optimizer steps; null: train.epochs over the data
  epochs: 1                   # NaVILA SFT: 1 epoch
  lr: 1.0e-4                  # NaVILA SFT (sft_8frames.sh)
  batch_size: 16              # per device (NaVILA: 10 x grad-accum 2)
  eval_batch_size: null       # null: batch_size
  grad_accum: 1
  scheduler: cosine           # NaVILA: cosine, warm-up 3 %, weight decay 0
  warmup_ratio: 0.03
  weight_decay: 0.0
  max_grad_norm: 1.0
  gradient_checkpointing: false   # NaVILA: true (memory); off here: tiny model, CPU time matters more
  lora: "off"                 # off | on (peft LoRA on the LLM)
  lora_config:                # NaVILA's optional LoRA (llava/train/args.py): r 64, alpha 16, dropout 0.05
    r: 64
    alpha: 16
    dropout: 0.05
    target_modules: [q_proj, k_proj, v_proj, o_proj, gate_proj, up_proj, down_proj]
    freeze_vision: false
  max_wall_s: null            # stop (with a checkpoint) after this many seconds of training
  resume: null                # a run dir or checkpoint-N dir: continue with the same step counter
  log_steps: 10
  save_steps: 500             # checkpoint every N steps ...
  save_every_s: 300           # ... and every N seconds of wall time (null: steps only)
  save_total_limit: 2
  eval_steps: null            # teacher-forced eval every N steps (null: only at the end)
  num_workers: 0              # dataloader workers
hydra:
  job:
    name: finetune
  searchpath:
    - pkg://spikevla_cli.conf  # shared groups (tracking, energy, hydra, experiment, debug, local)
tracking:
  experiment: spikevla-finetune
