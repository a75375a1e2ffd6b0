"""Schema of ``spikevla eval embedded|r2r|rxr`` (conf/eval_vln.yaml: benchmark, backend, agent, metrics, eval).

Config values only: the dataset files themselves (episode records, scene paths) are checked by the VLN loader.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import AfterValidator, Field, Strict, model_validator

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
)
from spikevla_cli.schema.registry import register
from spikevla_cli.schema.spiking import AgentSpikeL, Quant, SpikeV, VlaCalibration, VlaModule


class Rgb(Section):
    width: PosInt = None
    height: PosInt = None
    hfov: Annotated[PosFloat, Field(lt=180)] = None
    position_y: Float = None


class Task(Section):
    forward_step: PosFloat = None
    turn_angle: Annotated[PosFloat, Field(le=180)] = None
    max_steps: PosInt = None
    allow_sliding: Bool = None
    agent_radius: PosFloat = None
    rgb: Rgb = None


class Generate(Section):
    seed: Int = None
    train_houses: PosInt = None
    unseen_houses: PosInt = None
    train_per_house: PosInt = None
    val_seen_per_house: PosInt = None
    val_unseen_per_house: PosInt = None
    min_geodesic: PosFloat = None
    max_geodesic: PosFloat = None
    max_steps: PosInt = None

    @model_validator(mode="after")
    def _ordered(self) -> Generate:
        if self.min_geodesic and self.max_geodesic and self.min_geodesic > self.max_geodesic:
            raise ValueError(f"min_geodesic {self.min_geodesic} > max_geodesic {self.max_geodesic}")
        return self


class Benchmark(Section):
    name: Name = None
    format: Literal["r2r", "rxr"] = None
    data_dir: Name = None
    scenes_dir: Name | None = None
    split: Name = None
    roles: list[Annotated[str, Strict()]] = None
    languages: list[Annotated[str, Strict()]] = None  # en-US, ...; a number is a typo
    task: Task = None
    generate: Generate = None


class Legged(Section):
    controller: Literal["auto", "spike_a", "scripted"] = None
    checkpoint: Name | None = None
    forward_speed: PosFloat = None
    turn_rate: PosFloat = None
    settle_steps: NonNegInt = None
    camera_pos: Annotated[list[Float], Field(min_length=3, max_length=3)] = None
    stop_radius: PosFloat = None
    plan_margin: NonNegFloat = None
    fall_height: NonNegFloat = None
    fall_tilt: PosFloat = None
    stuck_actions: PosInt = None
    stuck_radius: NonNegFloat = None
    torch_threads: PosInt = None


class Backend(Section):
    name: Literal["embedded", "habitat"] = None
    mode: Literal["discrete", "legged"] = None
    render: Bool = None
    grid_resolution: PosFloat = None
    shortest_path_sensor: Bool = None
    legged: Legged = None
    config: Name = None
    simulator: Name = None
    overrides: list[Text] = None


def _distribution(v: list[float]) -> list[float]:
    if not math.isclose(sum(v), 1.0, abs_tol=1e-6):
        raise ValueError(f"probabilities must sum to 1 (sum {sum(v):.6g})")
    return v


class Agent(Section):
    name: Name = None
    target: Name = Field(None, alias="_target_")
    probs: Annotated[list[Prob], Field(min_length=4, max_length=4), AfterValidator(_distribution)] = None
    forward_steps: PosInt = None
    seed: Int = None
    checkpoint: Name | None = None  # agent=vla: a VLA directory (its files are checked when it is loaded)
    instructions: Literal["own", "shuffled"] = None
    stop_bias: Float = None  # agent=vla: added to the stop answer's logit (0: NaVILA's plain greedy decoding)
    torch_threads: PosInt | None = None
    # agent=vla (SpikeVLA: docs/spike_l.md)
    spiking: Bool = None
    modules: list[VlaModule] = None
    timesteps: PosInt = None
    spike_l: AgentSpikeL = None
    # Spike-V ConversionConfig overrides (unknown keys: vla/spiking/convert.py names them)
    spike_v: SpikeV = None
    quant: Quant | None = None
    calibration: VlaCalibration = None
    # agent=blind_prior (metres)
    at_furniture: PosFloat = None
    front_offset: PosFloat = None
    stop_radius: PosFloat = None
    plan_margin: NonNegFloat = None

    @model_validator(mode="after")
    def _spiking_rules(self) -> Agent:
        if self.spiking and self.quant is not None:
            raise KeyedError(
                "quant",
                "cannot be combined with agent.spiking=true (Spike-L quantises its own weights: "
                "agent.spike_l.weight_bits); the INT4 baselines run with agent.spiking=false",
            )
        if self.spiking and self.modules is not None and not self.modules:
            raise KeyedError("modules", "name at least one of vision, llm to spike")
        mw = self.spike_l.merge_window if self.spike_l is not None else None
        llm = self.modules is None or "llm" in self.modules
        if self.spiking and llm and mw and self.timesteps and self.timesteps % mw:
            raise KeyedError("timesteps", f"not divisible by agent.spike_l.merge_window={mw} (T' = T / L)")
        return self


class Metrics(Section):
    dtw: Literal["exact", "fastdtw"] = None
    success_distance: PosFloat = None
    dtw_threshold: PosFloat = None


class Eval(Section):
    episodes: PosInt | Literal[-1] | None = None  # null or -1: all (VLN-CE EVAL.EPISODE_COUNT)
    resume: Bool = None
    video_episodes: NonNegInt = None
    plot_episodes: NonNegInt = None
    progress: Bool = None


@register("eval_vln")
class EvalVlnConfig(StageConfig):
    benchmark: Benchmark = None
    backend: Backend = None
    agent: Agent = None
    metrics: Metrics = None
    eval: Eval = None

    @model_validator(mode="after")
    def _vla_inputs(self) -> EvalVlnConfig:
        """agent=vla reads the camera and calibrates on another split: refused here, before the VLA loads."""
        a = self.agent
        if a is None or a.name != "vla":
            return self
        if self.backend is not None and self.backend.render is False:
            raise KeyedError(
                "backend.render", "agent=vla reads the egocentric rgb frames (set backend.render=true)"
            )
        calibrates = a.spiking or a.quant == "int4_gptq"  # Spike-V/Spike-L thresholds, GPTQ Hessians
        cal, split = a.calibration, self.benchmark.split if self.benchmark is not None else None
        if calibrates and cal is not None and not cal.annotations and split and cal.split == split:
            raise KeyedError("agent.calibration.split", f"must differ from the evaluated split {split}")
        return self
