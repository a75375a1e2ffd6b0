"""SFT with HF ``Trainer``: answer-only loss, checkpoint/resume, gradient checkpointing, bf16, DDP (torchrun).

Metrics reach MLflow through the project's tracker (contract names): ``train/loss``, ``train/lr``,
``train/tokens_per_s``, ``eval/loss``, ``eval/action_accuracy`` and ``eval/action_accuracy/<kind>``
(teacher-forced: a sample counts when every answer token is the argmax). Only rank 0 logs and saves.
Checkpoints go to ``<out>/checkpoints/checkpoint-<step>`` every ``save_steps`` steps, every ``save_every_s``
seconds and when SIGINT/SIGTERM arrives (the step finishes, the checkpoint is written, then the run ends
KILLED); ``train.resume`` continues from one with the same step counter, optimizer and scheduler.
"""

from __future__ import annotations

import signal
import time
import types
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from transformers import (
    EvalPrediction,
    Trainer,
    TrainerCallback,
    TrainerControl,
    TrainerState,
    TrainingArguments,
)

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.actions import KINDS

if TYPE_CHECKING:
    import torch
    from torch import nn
    from torch.nn.modules.module import _IncompatibleKeys

    from spikevla_cli.tracking import TrackedRun

_NAMES = {"loss": "train/loss", "learning_rate": "train/lr", "eval_loss": "eval/loss",
          "grad_norm": "train/grad_norm", "epoch": "train/epoch"}  # fmt: skip


class VLATrainer(Trainer):
    """Counts the tokens it trains on (``train/tokens_per_s`` = non-padding LLM positions per second)."""

    _tokens = 0
    _t_last = None

    def compute_loss(
        self, model: nn.Module, inputs: dict[str, Any], return_outputs: bool = False, **kw
    ) -> torch.Tensor | tuple[torch.Tensor, Any]:
        self._tokens += int(inputs["attention_mask"].sum())
        return super().compute_loss(model, inputs, return_outputs=return_outputs, **kw)

    def _save(self, output_dir: str | None = None, state_dict: dict | None = None) -> None:
        # The VLA is an nn.Module holding HF parts, so Trainer writes its state dict with safetensors, which
        # refuses tensors sharing memory (tie_word_embeddings: lm_head is embed_tokens). Keep the first name
        # of each shared tensor; resuming loads non-strictly and the tie restores the other.
        super()._save(
            output_dir, unique_tensors(state_dict if state_dict is not None else self.model.state_dict())
        )

    def _issue_warnings_after_load(self, load_result: _IncompatibleKeys) -> None:
        # Trainer loads a non-PreTrainedModel non-strictly; only the tied names _save dropped may be missing.
        sd = self.model.state_dict()
        missing = sorted(set(load_result.missing_keys) - (set(sd) - set(unique_tensors(sd))))
        if missing or load_result.unexpected_keys:
            raise SpikevlaError(
                f"train.resume: the checkpoint does not match the model (missing {missing[:3]}, "
                f"unexpected {sorted(load_result.unexpected_keys)[:3]})"
            )

    def log(self, logs: dict, *args, **kwargs) -> None:
        now = time.perf_counter()
        if "loss" in logs and self._t_last is not None:
            logs["tokens_per_s"] = self._tokens * self.args.world_size / max(now - self._t_last, 1e-9)
        if "loss" in logs or self._t_last is None:
            self._tokens, self._t_last = 0, now
        super().log(logs, *args, **kwargs)


class TrackerCallback(TrainerCallback):
    """Trainer logs -> the stage's MLflow run under the contract names (rank 0 only)."""

    def __init__(self, tracker: TrackedRun):
        self.tracker = tracker

    def on_log(
        self,
        args: TrainingArguments,
        state: TrainerState,
        control: TrainerControl,
        logs: dict[str, float] | None = None,
        **kw,
    ) -> None:
        if not state.is_world_process_zero or not logs:
            return
        out = {}
        for k, v in logs.items():
            if not isinstance(v, (int, float)):
                continue
            if k in _NAMES:
                out[_NAMES[k]] = v
            elif k == "tokens_per_s":
                out["train/tokens_per_s"] = v
            elif k.startswith("eval_action_accuracy"):
                out["eval/action_accuracy" + k.removeprefix("eval_action_accuracy").replace("_", "/")] = v
        if out:
            self.tracker.log_metrics(out, step=state.global_step)


class SaveAndStopCallback(TrainerCallback):
    """Checkpoint every ``every_s`` s; stop with a checkpoint after ``max_wall_s`` s or on SIGINT/SIGTERM."""

    def __init__(self, every_s: float | None, max_wall_s: float | None = None):
        self.every_s, self.last, self.stop_signal = every_s, time.monotonic(), None
        self.deadline = time.monotonic() + float(max_wall_s) if max_wall_s else None
        self.out_of_time = False
        self._old = {}

    def install(self) -> None:
        for sig in (signal.SIGINT, signal.SIGTERM):
            self._old[sig] = signal.signal(sig, self._handle)

    def uninstall(self) -> None:
        for sig, h in self._old.items():
            signal.signal(sig, h)

    def _handle(self, signum: int, frame: types.FrameType | None) -> None:
        if (
            self.stop_signal is not None
        ):  # a second signal: stop now (exit 128 + signum, see signals.exit_code)
            raise KeyboardInterrupt(f"signal {signum}")
        self.stop_signal = signum

    def on_step_end(
        self, args: TrainingArguments, state: TrainerState, control: TrainerControl, **kw
    ) -> TrainerControl:
        if self.stop_signal is not None:
            control.should_save = control.should_training_stop = True
        elif self.deadline is not None and time.monotonic() > self.deadline:
            control.should_save = control.should_training_stop = self.out_of_time = True
        elif self.every_s and time.monotonic() - self.last > self.every_s:
            control.should_save = True
        return control

    def on_save(self, args: TrainingArguments, state: TrainerState, control: TrainerControl, **kw) -> None:
        self.last = time.monotonic()


def unique_tensors(state_dict: Mapping) -> dict:
    """``state_dict`` without the later names of tensors that share storage with an earlier one."""
    out, seen = {}, set()
    for k, v in state_dict.items():
        ptr = (v.untyped_storage().data_ptr(), v.storage_offset(), tuple(v.shape)) if v.numel() else None
        if ptr is not None and ptr in seen:
            continue
        seen.add(ptr)
        out[k] = v
    return out


def action_metrics(pred: EvalPrediction) -> dict[str, float]:
    """``eval/action_accuracy`` overall and per action kind from the model's ``(correct, kind)`` rows."""
    stats = np.asarray(pred.predictions).reshape(-1, 2)
    correct, kind = stats[:, 0], stats[:, 1].round().astype(int)
    out = {"action_accuracy": float(correct.mean())}
    for i, name in enumerate(KINDS):
        if (kind == i).any():
            out[f"action_accuracy_{name}"] = float(correct[kind == i].mean())
    return out


def resolve_resume(resume: str | Path | None) -> str | None:
    """``train.resume`` = a checkpoint dir or a run dir (its latest complete ``checkpoints/checkpoint-*``).

    In a run dir a checkpoint a kill -9 cut short (unreadable trainer state, no weights) is passed over for the
    one before it; a checkpoint dir named directly must be complete.
    """
    if resume in (None, "", False):
        return None
    p = Path(str(resume)).expanduser()
    if (p / "trainer_state.json").is_file():
        why = _incomplete(p)
        if why:
            raise SpikevlaError(f"train.resume={resume}: {why}")
        return str(p)
    for base in (p / "checkpoints", p):
        cks = sorted(
            base.glob("checkpoint-*"),
            key=lambda c: int(c.name.split("-")[-1]) if c.name.split("-")[-1].isdigit() else -1,
        )
        cks = [c for c in cks if (c / "trainer_state.json").is_file()]
        good = [c for c in cks if not _incomplete(c)]
        if good:
            return str(good[-1])
        if cks:
            raise SpikevlaError(f"train.resume={resume}: no complete checkpoint ({_incomplete(cks[-1])})")
    raise SpikevlaError(f"train.resume={resume}: no checkpoint (checkpoint-*/trainer_state.json) found there")


def finished_step(resume: str | None, max_steps: int | None) -> int | None:
    """The step of ``resume`` if it has already reached ``train.max_steps`` (None: there is training left).

    With ``max_steps`` HF Trainer's loop takes one optimizer step past such a checkpoint before it checks the limit,
    so a resumed run that should only export would change the weights; :func:`load_finished` is used instead. With
    ``train.epochs`` there is no such step (the epoch loop is already exhausted), so nothing is needed there.
    """
    if not resume or max_steps is None:
        return None
    step = _step(Path(resume))
    return step if step >= int(max_steps) else None


def load_finished(trainer: Trainer, resume: str) -> None:
    """Weights and state of a finished checkpoint, loaded as ``trainer.train(resume_from_checkpoint=)`` would."""
    from transformers import TrainerState

    trainer._load_from_checkpoint(resume)  # HF's own loader: full weights, safetensors or bin, LoRA adapters
    trainer.state = TrainerState.load_from_json(str(Path(resume) / "trainer_state.json"))


def _incomplete(ckpt: Path) -> str | None:
    """Why HF Trainer could not resume from ``ckpt`` (None: it can)."""
    try:
        _step(ckpt)
    except (OSError, ValueError, KeyError, TypeError) as e:
        return f"{ckpt.name}/trainer_state.json is unreadable ({type(e).__name__}: {e})"
    weights = ("model.safetensors", "pytorch_model.bin", "adapter_model.safetensors")
    if not any((ckpt / w).is_file() for w in weights):
        return f"{ckpt.name} has no model weights ({', '.join(weights)})"
    return None


def training_args(
    t: Mapping, out_dir: Path, device: str, precision: str, progress: bool, seed: int
) -> TrainingArguments:
    """``TrainingArguments`` from the ``train`` group (cosine schedule, 3 % warm-up, wd 0 as NaVILA's SFT)."""
    epochs = float(t["epochs"])
    kw = dict(
        output_dir=str(out_dir / "checkpoints"),
        max_steps=int(t["max_steps"]) if t.get("max_steps") else -1,
        num_train_epochs=epochs,
        learning_rate=float(t["lr"]),
        per_device_train_batch_size=int(t["batch_size"]),
        per_device_eval_batch_size=int(t.get("eval_batch_size") or t["batch_size"]),
        gradient_accumulation_steps=int(t.get("grad_accum", 1)),
        lr_scheduler_type=str(t.get("scheduler", "cosine")),
        warmup_steps=float(t.get("warmup_ratio", 0.03)),
        weight_decay=float(t.get("weight_decay", 0.0)),
        max_grad_norm=float(t.get("max_grad_norm", 1.0)),
        logging_steps=int(t.get("log_steps", 10)),
        save_steps=int(t.get("save_steps", 500)),
        save_total_limit=int(t.get("save_total_limit", 2)),
        eval_strategy="steps" if t.get("eval_steps") else "no",
        eval_steps=int(t["eval_steps"]) if t.get("eval_steps") else None,
        bf16=precision == "bf16",
        activation_checkpointing=bool(t.get("gradient_checkpointing", False)),
        use_cpu=device == "cpu",
        seed=int(seed),
        dataloader_num_workers=int(t.get("num_workers", 0)),
        remove_unused_columns=False,
        report_to=[],
        disable_tqdm=not progress,
        ddp_find_unused_parameters=False,
    )
    return TrainingArguments(**kw)


def _step(ckpt: Path) -> int:
    """``global_step`` of a Trainer checkpoint (its ``trainer_state.json``)."""
    import json

    return int(json.loads((ckpt / "trainer_state.json").read_text())["global_step"])
