"""Schemas of ``spikevla finetune`` (conf/finetune/finetune.yaml) and ``spikevla report`` (conf/report.yaml).

The VLA's own consistency rules (tokenizer vs model, frames vs projector, bf16 only on CUDA) need the model and
stay in ``spikevla_cli/vla``; here only types, sizes and sets, checked before any data is rendered.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from spikevla_cli.schema.common import StageConfig
from spikevla_cli.schema.fields import (
    Bool,
    Float,
    Int,
    KeyedError,
    Name,
    NonNegFloat,
    NonNegInt,
    PosFloat,
    PosInt,
    Prob,
    Section,
    Text,
    TransformerSizes,
)
from spikevla_cli.schema.registry import register

OnOff = Literal["on", "off", True, False]  # YAML 1.1 reads a bare on/off as a bool


class LoraConfig(Section):
    r: PosInt = None
    alpha: PosFloat = None
    dropout: Prob = None
    target_modules: Annotated[list[Name], Field(min_length=1)] = None
    freeze_vision: Bool = None


class FinetuneTrain(Section):
    """``train``: HF Trainer's arguments (``scheduler`` is checked against transformers' SchedulerType by the
    stage, which imports transformers anyway)."""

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


class Sensor(Section):
    width: PosInt = None
    height: PosInt = None
    hfov: Annotated[PosFloat, Field(lt=180)] = None  # degrees (a pinhole camera sees less than 180)
    position_y: Float = None
    forward_step: PosFloat = None
    turn_angle: PosFloat = None
    radius: PosFloat = None


class Dagger(Section):
    policy: Name | list[Name] | None = None  # one VLA dir, or every earlier round's (aggregated DAgger)
    episodes: PosInt | None = None
    beta: Prob = None
    max_steps: PosInt = None
    continue_after_stop: Bool = None


class FinetuneData(Section):
    name: Literal["embedded", "vlnce"] = None  # data=imagenet is convert's group
    train_dirs: Annotated[list[Name], Field(min_length=1)] = None
    split: Name = None
    episodes: PosInt | None = None
    eval_dir: Name | None = None
    eval_split: Name = None
    eval_episodes: NonNegInt | None = None
    eval_samples: PosInt | None = None
    noise: Annotated[list[Prob], Field(min_length=1)] = None
    stop_duplicates: PosInt = None
    turn_duplicates: PosInt = None
    mirror: Bool = None
    max_steps: PosInt = None
    cache_dir: Name = None
    shard_episodes: PosInt = None
    render_workers: PosInt = None
    sensor: Sensor = None
    dagger: Dagger = None
    root: Name | None = None  # data=vlnce
    train_file: Name = None
    eval_file: Name | None = None


class VisionConfig(TransformerSizes):
    """``model.vision.config``: a SiglipVisionConfig (the tiny tower is built from it)."""

    patch_size: PosInt = None
    layer_norm_eps: PosFloat = None
    hidden_act: Literal["gelu", "gelu_pytorch_tanh", "gelu_new", "relu", "silu", "quick_gelu"] = None
    vision_use_head: Bool = None


class LlmConfig(TransformerSizes):
    """``model.llm.config``: a LlamaConfig (vocabulary and special ids come from the tokenizer)."""

    num_key_value_heads: PosInt = None
    max_position_embeddings: PosInt = None
    rms_norm_eps: PosFloat = None
    tie_word_embeddings: Bool = None

    @model_validator(mode="after")
    def _kv_heads_divide(self) -> LlmConfig:
        heads, kv = self.num_attention_heads, self.num_key_value_heads
        if heads and kv and heads % kv:
            raise KeyedError("num_key_value_heads", f"does not divide num_attention_heads={heads}")
        return self


class Tower(Section):
    name_or_path: Name | None = None
    config: VisionConfig = None


class Llm(Section):
    name_or_path: Name | None = None
    tokenizer: Name | None = None
    config: LlmConfig = None


class TokenizerConfig(Section):
    vocab_size: Annotated[int, Field(strict=True, ge=16)] = None  # room for the 4 specials and the alphabet
    max_token_length: PosInt = None


class VlaModel(Section):
    name: Literal["vla_tiny", "navila_8b"] = None
    frames: PosInt = None
    image_size: PosInt = None
    select_layer: Int = None
    max_new_tokens: PosInt = None
    prompt: Text | None = None
    projector_path: Name | None = None
    init: Name | None = None
    tokenizer: TokenizerConfig = None
    vision: Tower = None
    llm: Llm = None

    @model_validator(mode="after")
    def _consistent(self) -> VlaModel:
        if self.prompt is not None and (self.prompt.count("<image>") != 1 or "{history}" not in self.prompt
                                        or "{instruction}" not in self.prompt):  # fmt: skip
            raise KeyedError("prompt", "needs {history}, one <image> (the current frame) and {instruction}")
        built = self.vision is not None and self.vision.config is not None and not self.vision.name_or_path
        patch = self.vision.config.patch_size if built else None
        if patch and self.image_size and patch > self.image_size:
            raise KeyedError("image_size", f"smaller than one patch (model.vision.config.patch_size={patch})")
        if built and self.vision.config.num_hidden_layers and self.select_layer is not None:
            n = self.vision.config.num_hidden_layers  # hidden_states holds n + 1 entries (embeddings first)
            if not -(n + 1) <= self.select_layer <= n:
                raise KeyedError("select_layer", f"the vision tower has {n} layers (choose -{n + 1}..{n})")
        return self


@register("finetune")
class FinetuneConfig(StageConfig):
    precision: Literal["fp32", "bf16"] = None
    progress: Bool = None
    torch_threads: PosInt | None = None
    log_checkpoint_artifact: Bool = None
    train: FinetuneTrain = None
    data: FinetuneData = None
    model: VlaModel = None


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
