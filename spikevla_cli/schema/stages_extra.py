"""Schemas of ``spikevla finetune`` (conf/finetune/finetune.yaml) and ``spikevla report`` (conf/report.yaml).

The VLA's own consistency rules (tokenizer vs model, frames vs projector, bf16 only on CUDA) need the model and
stay in ``spikevla_cli/vla``; here only types, sizes and sets, checked before any data is rendered.
"""

from __future__ import annotations

from typing import Literal

from spikevla_cli.schema.common import StageConfig
from spikevla_cli.schema.fields import Bool, Name, NonNegFloat, NonNegInt, PosFloat, PosInt, Prob, Section
from spikevla_cli.schema.registry import register

OnOff = Literal["on", "off", True, False]  # YAML 1.1 reads a bare on/off as a bool


class LoraConfig(Section):
    r: PosInt = None
    alpha: PosFloat = None
    dropout: Prob = None
    target_modules: list[Name] = None
    freeze_vision: Bool = None


class FinetuneTrain(Section):
    max_steps: PosInt | None = None
    epochs: PosFloat = None
    lr: PosFloat = None
    batch_size: PosInt = None
    eval_batch_size: PosInt | None = None
    grad_accum: PosInt = None
    scheduler: Name = None
    warmup_ratio: Prob = None
    weight_decay: NonNegFloat = None
    max_grad_norm: PosFloat = None
    gradient_checkpointing: Bool = None
    lora: OnOff = None
    lora_config: LoraConfig = None
    max_wall_s: PosFloat | None = None
    resume: Name | None = None
    log_steps: PosInt = None
    save_steps: PosInt = None
    save_every_s: PosFloat | None = None
    save_total_limit: PosInt | None = None
    eval_steps: PosInt | None = None
    num_workers: NonNegInt = None


class FinetuneData(Section):
    episodes: PosInt | None = None
    eval_episodes: NonNegInt | None = None


@register("finetune")
class FinetuneConfig(StageConfig):
    precision: Literal["fp32", "bf16"] = None
    progress: Bool = None
    torch_threads: PosInt | None = None
    log_checkpoint_artifact: Bool = None
    train: FinetuneTrain = None
    data: FinetuneData = None


class Report(Section):
    experiments: list[Name] | None = None
    parent_run: Name | None = None
    tag: Name | None = None
    status: list[Literal["FINISHED", "FAILED", "KILLED", "RUNNING"]] = None
    # paper_values and formats are checked by the stage itself (report/ names the allowed values)
    out: Name | None = None
    main: Name = None
    plots: Bool = None
    trajectories: NonNegInt = None
    max_runs: PosInt = None


@register("report")
class ReportConfig(StageConfig):
    report: Report = None


__all__ = ["FinetuneConfig", "ReportConfig"]
