"""``spikevla finetune``: SFT of the NaVILA-style VLA on oracle trajectories (embedded houses or VLN-CE data).

Life cycle: check the config, load the train episodes (``data``), train or load the tokenizer, build the VLA
(``model``; LoRA with ``train.lora=on``), render/load the SFT cache, train with HF ``Trainer`` (resumable,
checkpoints in ``<output_dir>/checkpoints``), then save the final VLA to ``<output_dir>/vla`` (artifact ``vla``)
and log ``eval/loss`` and ``eval/action_accuracy`` of the final weights.
"""

from __future__ import annotations

import logging
from pathlib import Path

import torch
from omegaconf import DictConfig, OmegaConf

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.tracking import TrackedRun

log = logging.getLogger(__name__)
ON, OFF = (True, "on", "true", "True"), (False, None, "off", "false", "False")


def _switch(value: object, key: str) -> bool:
    if value in ON:
        return True
    if value in OFF:
        return False
    raise SpikevlaError(f"{key}={value}: choose on or off")


def check(cfg: DictConfig) -> None:
    """Bad values of the contract keys, before any compute."""
    if cfg.model.name not in ("vla_tiny", "navila_8b"):
        raise SpikevlaError(f"model={cfg.model.name}: choose vla_tiny or navila_8b")
    if cfg.data.name not in ("embedded", "vlnce"):
        raise SpikevlaError(f"data={cfg.data.name}: choose embedded or vlnce (data=imagenet is for convert)")
    if cfg.precision not in ("fp32", "bf16"):
        raise SpikevlaError(f"precision={cfg.precision}: choose fp32 or bf16")
    if cfg.precision == "bf16" and not (torch.cuda.is_available() and torch.cuda.is_bf16_supported()):
        raise SpikevlaError("precision=bf16: needs a CUDA GPU with bf16 support (use precision=fp32 here)")
    for key in ("train.lr", "train.batch_size", "train.epochs"):
        if not float(OmegaConf.select(cfg, key)) > 0:
            raise SpikevlaError(f"{key}={OmegaConf.select(cfg, key)}: must be > 0")
    if cfg.train.max_steps is not None and int(cfg.train.max_steps) < 1:
        raise SpikevlaError(f"train.max_steps={cfg.train.max_steps}: must be >= 1 (or null: train.epochs)")
    _switch(cfg.train.lora, "train.lora")
    if cfg.data.name == "embedded":
        from spikevla_cli.vla.actions import check_primitives

        check_primitives(cfg.data.sensor.forward_step, cfg.data.sensor.turn_angle, "data.sensor")
    from spikevla_cli.vla.sft.corpus import dagger_policies
    from spikevla_cli.vln.benchmark import resolve_path

    init, policies = OmegaConf.select(cfg, "model.init"), OmegaConf.select(cfg, "data.dagger.policy")
    checks = [("model.init", init)] if init else []  # a DAgger round's inputs exist before anything renders
    checks += [("data.dagger.policy", p) for p in dagger_policies(policies)]
    for key, value in checks:
        if not resolve_path(str(value)).is_dir():
            raise SpikevlaError(f"{key}={value}: no such directory (a vla/ dir written by spikevla finetune)")
    from transformers import SchedulerType

    try:
        SchedulerType(str(cfg.train.scheduler))
    except ValueError:
        choices = ", ".join(s.value for s in SchedulerType)
        raise SpikevlaError(f"train.scheduler={cfg.train.scheduler}: choose one of {choices}") from None


def run(cfg: DictConfig, tracker: TrackedRun) -> dict[str, float]:
    from accelerate import PartialState

    from spikevla_cli.runtime import dtype_of, resolve_device
    from spikevla_cli.vla.build import apply_lora, build_tokenizer, build_vla
    from spikevla_cli.vla.sft import corpus
    from spikevla_cli.vla.sft.train import (
        SaveAndStopCallback,
        TrackerCallback,
        VLATrainer,
        action_metrics,
        finished_step,
        load_finished,
        resolve_resume,  # fmt: skip
        training_args,
    )

    check(cfg)
    if cfg.get("torch_threads"):
        torch.set_num_threads(int(cfg.torch_threads))
    device = resolve_device(cfg.device)
    resume = resolve_resume(cfg.train.resume)
    state = PartialState(cpu=device.type == "cpu")
    out_dir = tracker.output_dir
    if state.num_processes > 1:  # every rank writes where rank 0's Hydra run dir is (timestamps may differ)
        from accelerate.utils import broadcast_object_list

        out_dir = Path(broadcast_object_list([str(out_dir)])[0])
    train_set, eval_set = corpus.load_data(cfg.data)
    init = cfg.model.get("init")
    if init:  # continue from a finetuned VLA (a DAgger round): its weights, its tokenizer
        from spikevla_cli.vla.model import NavilaVLA
        from spikevla_cli.vln.benchmark import resolve_path

        init = resolve_path(str(init))

        vla = NavilaVLA.from_pretrained(init, key="model.init", dtype=dtype_of(str(cfg.precision))).train()
        tok = vla.tokenizer
        for k in ("frames", "image_size"):  # the SFT cache is rendered for the config's values
            if int(getattr(vla.meta, k)) != int(cfg.model[k]):
                raise SpikevlaError(
                    f"model.init={init}: its {k}={getattr(vla.meta, k)} but model.{k}={cfg.model[k]}"
                )
    else:
        if resume:  # the tokenizer a resumed run trained with (retraining it gives the same, but be exact)
            from spikevla_cli.vla.tokenizer import load_tokenizer

            tok = load_tokenizer(resume, "train.resume")  # Trainer saves it into every checkpoint
        else:
            tok = build_tokenizer(cfg.model, corpus.tokenizer_corpus(cfg.model, train_set.instructions))
        vla = build_vla(cfg.model, tok, seed=int(cfg.seed), precision=str(cfg.precision))
    if _switch(cfg.train.lora, "train.lora"):
        vla = apply_lora(vla, cfg.train.lora_config)
    with state.main_process_first():  # rank 0 renders the cache, the others then read it
        train_ds = corpus.sft_dataset(cfg, train_set, vla, train=True)
        eval_ds = corpus.sft_dataset(cfg, eval_set, vla, train=False) if eval_set is not None else None
    positions, longest = int(vla.llm.config.max_position_embeddings), getattr(train_ds, "max_length", 0)
    if longest > positions:  # RoPE would run past the positions the model is built for: meaningless results
        raise SpikevlaError(
            f"model.llm.config.max_position_embeddings={positions}: the longest SFT sample has {longest} tokens"
        )
    n_params = sum(p.numel() for p in vla.parameters())
    tracker.log_metrics({"data/train_samples": len(train_ds), "data/train_episodes": len(train_set.episodes),
                         "data/eval_samples": len(eval_ds or []), "model/params_m": n_params / 1e6,
                         "data/dagger_samples": getattr(train_ds, "dagger_samples", 0),
                         **{f"data/train_{k}": v for k, v in train_ds.kind_counts().items()}})  # fmt: skip
    log.info("SFT: %d samples (%s), %.2f M parameters, %d tokens per frame", len(train_ds),
             train_ds.kind_counts(), n_params / 1e6, vla.tokens_per_frame)  # fmt: skip

    args = training_args(cfg.train, out_dir, device.type, str(cfg.precision),
                         bool(cfg.progress), int(cfg.seed))  # fmt: skip
    saver = SaveAndStopCallback(cfg.train.get("save_every_s"), cfg.train.get("max_wall_s"))
    from spikevla_cli.vla.sft.dataset import Collator

    trainer = VLATrainer(model=vla, args=args, train_dataset=train_ds, eval_dataset=eval_ds,
                         data_collator=Collator(tok.pad_token_id), compute_metrics=action_metrics, processing_class=tok,
                         callbacks=[TrackerCallback(tracker), saver])  # fmt: skip
    saver.install()
    try:
        if finished_step(resume, cfg.train.max_steps) is None:
            trainer.train(resume_from_checkpoint=resume)
        else:  # the checkpoint is at train.max_steps: export it as it is (HF would train one step more)
            load_finished(trainer, resume)
    finally:
        saver.uninstall()
    if saver.stop_signal is not None:  # the checkpoint is written; the run ends KILLED, exit 128 + signum
        from spikevla_cli.signals import Interrupted

        raise Interrupted(saver.stop_signal)
    metrics = {"train/global_step": float(trainer.state.global_step)}
    if eval_ds is not None:
        ev = trainer.evaluate()
        metrics.update({k.replace("eval_", "eval/").replace("action_accuracy_", "action_accuracy/"): float(v)
                        for k, v in ev.items() if isinstance(v, (int, float)) and "runtime" not in k
                        and "per_second" not in k and "preparation_time" not in k})  # fmt: skip
    if state.is_main_process:
        out = vla.save_pretrained(out_dir / "vla")
        tracker.log_metrics(metrics, step=trainer.state.global_step)
        if cfg.get("log_checkpoint_artifact", True):
            tracker.log_artifact(out, "vla")
        log.info("VLA saved to %s: %s", out, {k: round(v, 4) for k, v in metrics.items()})
    return metrics
