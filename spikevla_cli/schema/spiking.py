"""Schema sections of SpikeVLA: the ``spike_l`` group (conf/spike_l/default.yaml) and the VLA agent's
conversion keys (``agent.spiking``, ``agent.modules``, ``agent.timesteps``, ``agent.quant``, ...).

Types, ranges and sets only; vla/spiking/convert.py ``settings`` repeats the cross-key rules at run time for callers
that bypass the CLI.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, Strict

from spikevla_cli.schema.fields import (
    Bool,
    Float,
    Int,
    Name,
    NonNegFloat,
    PosFloat,
    PosInt,
    Prob,
    Section,
    Text,
)


class SpikeL(Section):
    """``spike_l.*`` (and ``agent.spike_l.*`` overrides)."""

    timesteps: PosInt = None
    merge_window: PosInt = None
    salient_fraction: Prob = None
    allocation: Literal["across", "within", "shared"] = None
    alpha: Annotated[Float, Field(gt=0, le=1)] = None
    beta: NonNegFloat = None
    weight_bits: Annotated[int, Strict(), Field(ge=2, le=16)] | None = None
    weight_group_size: PosInt | None = None
    second_order: Literal["on", "off"] | Bool = None  # YAML reads a bare on/off as a boolean
    salient_weight_fraction: Annotated[Prob, Field(lt=1)] = None
    damp: Annotated[Prob, Field(lt=1)] = None
    spike_lm_head: Bool = None


class AgentSpikeL(SpikeL):
    """``agent.spike_l``: its ``timesteps`` is ``${..timesteps}``, so a bad T is named as ``agent.timesteps``."""

    # positive: checked at agent.timesteps (equal to it: vla/spiking/convert.py settings)
    timesteps: Int = None


class SpikeV(Section):
    """``agent.spike_v``: overrides of Spike-V's conversion keys (snn.* and calibration.* of ``spikevla convert``;
    unknown keys are refused with the known ones by vla/spiking/convert.py)."""

    num_levels: PosInt = None
    threshold_scale: PosFloat = None
    percentile: Annotated[PosFloat, Field(le=100)] = None
    granularity: Literal["per_channel", "per_tensor"] = None
    max_samples: PosInt = None
    product_mode: Literal["telescoped", "expand"] = None
    quantizer: Literal["mt", "identity"] = None
    allow_unconverted: list[Text] = None


class VlaCalibration(Section):
    """``agent.calibration``: the train episodes the conversion is calibrated on."""

    data_dir: Name = None
    split: Name = None
    episodes: PosInt = None
    samples_per_episode: PosInt = None
    image_px: PosInt = None
    batch_size: PosInt = None
    annotations: Name | None = None
    annotation_file: Name = None


VlaModule = Literal["vision", "llm"]
Quant = Literal["int4_rtn", "int4_gptq"]
