"""Schema of ``spikevla convert`` (conf/convert.yaml and its groups model, data, snn, calibration)."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import AfterValidator, Field, field_validator, model_validator

from spikevla_cli.schema.common import StageConfig
from spikevla_cli.schema.fields import (
    Bool,
    Fraction,
    KeyedError,
    Name,
    PosFloat,
    PosInt,
    Prob,
    Section,
    Text,
    TransformerSizes,
)
from spikevla_cli.schema.registry import register
from spikevla_cli.schema.spiking import SpikeL
from spikevla_cli.schema.vln import Agent


class TowerConfig(TransformerSizes):
    """``model.config``: the transformers config a tiny tower is built from (sizes must be positive)."""

    image_size: PosInt = None
    patch_size: PosInt = None
    num_channels: PosInt = None
    layer_norm_eps: PosFloat = None
    attention_dropout: Annotated[Prob, Field(lt=1)] = None
    hidden_act: Name = None
    vision_use_head: Bool = None

    @model_validator(mode="after")
    def _patch_fits(self) -> TowerConfig:
        if self.image_size and self.patch_size and self.patch_size > self.image_size:
            raise KeyedError("patch_size", f"larger than image_size={self.image_size}")
        return self


class Model(Section):
    name: Name = None
    name_or_path: Name | None = None
    family: Literal["siglip", "siglip2", "vit"] = None
    dtype: Literal["fp32", "float32", "bf16", "fp16"] = None
    config: TowerConfig | None = None


def _photos(v: list[str]) -> list[str]:
    import skimage.data

    unknown = [p for p in v if p.startswith("_") or not callable(getattr(skimage.data, p, None))]
    if unknown:
        raise ValueError(f"not a scikit-image photograph: {', '.join(unknown)} (see skimage.data)")
    return v


Photos = Annotated[list[Name], Field(min_length=1), AfterValidator(_photos)]


class Data(Section):
    name: Literal["embedded", "imagenet"] = None
    root: Name | None = None
    num_eval_images: PosInt = None
    batch_size: PosInt = None
    crop_scale: Fraction = None
    calibration_photos: Photos = None
    eval_photos: Photos = None


class Snn(Section):
    timesteps: PosInt | Annotated[list[PosInt], Field(min_length=1)] = None
    percentile: Annotated[PosFloat, Field(le=100)] = None
    threshold_scale: PosFloat = None
    num_levels: PosInt = None
    product_mode: Name = None  # values checked by snn.converter.ConversionConfig.validate (Spike-V owns them)
    quantizer: Name = None
    allow_unconverted: list[Text] = None

    @field_validator("timesteps", mode="before")
    @classmethod
    def _no_empty(cls, v: Any) -> Any:
        if isinstance(v, list) and not v:
            raise ValueError("expected at least one T")
        return v


class Calibration(Section):
    num_images: PosInt = None
    batch_size: PosInt = None
    granularity: Literal["per_channel", "per_tensor"] = None
    max_samples: PosInt = None


@register("convert")
class ConvertConfig(StageConfig):
    model: Model = None
    data: Data = None
    snn: Snn = None
    calibration: Calibration = None
    save_model: Bool = None
    progress: Bool = None
    target: Literal["tower", "vla"] = None
    holdout_episodes: PosInt = None
    spike_l: SpikeL = None
    # target=vla: the VLA agent's keys (conf/agent/vla.yaml); T vs merge_window: vla/spiking/convert.py
    agent: Agent = None
