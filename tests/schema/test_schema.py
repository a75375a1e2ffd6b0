"""The validation layer: every shipped config passes, bad values name their key, the registry works."""

from __future__ import annotations

from pathlib import Path

import pytest
from hydra import compose, initialize_config_module
from hydra.core.global_hydra import GlobalHydra
from hydra.errors import HydraException
from omegaconf import OmegaConf

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.schema import SCHEMAS, check, format_value, register, schema_for, validate
from spikevla_cli.schema.common import StageConfig
from spikevla_cli.schema.fields import PosInt, Section

CONF = Path(__file__).resolve().parents[2] / "conf"
PRIMARY = sorted(p.stem for p in CONF.glob("*.yaml"))
EXPERIMENTS = sorted(p.stem for p in (CONF / "experiment").glob("*.yaml"))


def _compose(config: str, overrides: list[str] | None = None):
    GlobalHydra.instance().clear()
    with initialize_config_module("spikevla_cli.conf", version_base="1.3"):
        return compose(config, overrides=overrides or [])


def test_every_primary_config_has_a_schema() -> None:
    assert set(PRIMARY) <= set(SCHEMAS), (
        f"register a schema for {set(PRIMARY) - set(SCHEMAS)} (schema/__init__)"
    )


@pytest.mark.parametrize("config", PRIMARY)
def test_shipped_defaults_validate(config: str) -> None:
    validate(config, _compose(config))


@pytest.mark.parametrize("experiment", EXPERIMENTS)
def test_every_experiment_preset_validates(experiment: str) -> None:
    composed = []
    for config in PRIMARY:
        try:
            cfg = _compose(config, [f"experiment={experiment}"])
        except HydraException:  # a preset is written for one stage's config tree
            continue
        validate(config, cfg)
        composed.append(config)
    assert composed, f"experiment={experiment} composes with no primary config ({', '.join(PRIMARY)})"


@pytest.mark.parametrize(
    ("config", "override", "message"),
    [
        ("convert", "snn.percentile=abc", "snn.percentile=abc: expected a number"),
        ("convert", "snn.timesteps=[2,1.5]", "snn.timesteps=[2,1.5]: expected an integer"),
        ("convert", "calibration.batch_size=0", "calibration.batch_size=0: must be > 0"),
        ("convert", "energy.e_mac_pj=nan", "energy.e_mac_pj=nan: must be a finite number"),
        ("convert", "+extra.deep.x=inf", "extra.deep.x=inf: must be a finite number"),  # no schema names it
        (
            "convert",
            "calibration.granularity=pixel",
            "calibration.granularity=pixel: expected per_channel or per_tensor",
        ),
        ("train_policy", "env.episode_length_s=-5", "env.episode_length_s=-5: must be > 0"),
        (
            "train_policy",
            "env.commands.lin_vel_x=[1,-1]",
            "env.commands.lin_vel_x=[1,-1]: expected [low, high]",
        ),
        (
            "train_policy",
            "policy.class_name=builtins:print",
            "policy.class_name=builtins:print: not an allowed",
        ),
        ("eval_go2", "eval.video=maybe", "eval.video=maybe: expected true or false"),
        ("eval_vln", "metrics.dtw_threshold=0", "metrics.dtw_threshold=0: must be > 0"),
        ("eval_vln", "tracking.uri=garbage://x", "tracking.uri=garbage://x: unsupported scheme 'garbage://'"),
    ],
)
def test_bad_values_name_key_value_and_reason(config: str, override: str, message: str) -> None:
    with pytest.raises(SpikevlaError) as err:
        validate(config, _compose(config, [override]))
    assert str(err.value).startswith(message) and "\n" not in str(err.value)


def test_an_unresolvable_interpolation_is_one_line() -> None:
    with pytest.raises(SpikevlaError, match=r"^seed=\$\{oc.env:SPIKEVLA_NOPE\}: cannot resolve"):
        validate("convert", _compose("convert", ["seed=${oc.env:SPIKEVLA_NOPE}"]))


def test_values_print_as_typed() -> None:
    assert format_value([1.5, None, True, {"a": 1}]) == "[1.5,null,true,{a:1}]"


def test_unknown_keys_pass_and_missing_keys_are_the_stage_business() -> None:
    class Tiny(Section):
        n: PosInt = None

    check(Tiny, {"other": "anything"})  # neither the unknown key nor the absent n is an error
    with pytest.raises(SpikevlaError, match=r"^p.n=0: must be > 0$"):
        check(Tiny, {"n": 0}, "p")


def test_registry_binds_a_new_stage_and_refuses_a_second_schema() -> None:
    @register("_test_stage")
    class TestStage(StageConfig):
        size: PosInt = None

    try:
        assert schema_for("_test_stage") is TestStage and schema_for("_no_such_stage") is StageConfig
        with pytest.raises(SpikevlaError, match="size=-1"):
            check(TestStage, OmegaConf.to_container(OmegaConf.create({"size": -1})))
        with pytest.raises(ValueError, match="already registered"):

            @register("_test_stage")
            class Other(StageConfig):
                pass

    finally:
        SCHEMAS.pop("_test_stage")


def _compose_finetune(overrides: list[str]):
    # finetune has its own config directory (conf/finetune: model/, data/) first on its search path
    GlobalHydra.instance().clear()
    with initialize_config_module("spikevla_cli.conf.finetune", version_base="1.3"):
        return compose("finetune", overrides=overrides)


def test_finetune_defaults_validate_and_bad_values_name_their_key() -> None:
    validate("finetune", _compose_finetune([]))
    for override, message in [
        ("train.lr=0", "train.lr=0: must be > 0"),
        ("train.batch_size=abc", "train.batch_size=abc: expected an integer"),
        ("precision=fp16", "precision=fp16"),
        ("train.lora_config.dropout=1.5", "train.lora_config.dropout=1.5: must be <= 1"),
        ("model.prompt=no_placeholders", "model.prompt=no_placeholders: needs {history}"),  # not model={...}
    ]:
        with pytest.raises(SpikevlaError) as err:
            validate("finetune", _compose_finetune([override]))
        assert str(err.value).startswith(message), (override, str(err.value))


def test_report_bad_values_name_their_key() -> None:
    for override, message in [
        ("report.trajectories=-1", "report.trajectories=-1: must be >= 0"),
        ("report.max_runs=0", "report.max_runs=0: must be > 0"),
        ("report.status=[DONE]", "report.status"),
    ]:
        with pytest.raises(SpikevlaError) as err:
            validate("report", _compose("report", [override]))
        assert str(err.value).startswith(message), (override, str(err.value))


def test_vla_agent_cross_key_rules_name_their_key() -> None:
    """agent=vla needs rgb frames and calibrates on another split than it is evaluated on (before it loads)."""
    for overrides, message in [
        (["agent=vla", "backend.render=false"], "backend.render=false: agent=vla reads the egocentric rgb"),
        (["agent=vla", "agent.spiking=true", "agent.calibration.split=val_unseen"],
         "agent.calibration.split=val_unseen: must differ from the evaluated split val_unseen"),
        (["agent=vla", "agent.quant=int4_gptq", "benchmark.split=val_seen", "agent.calibration.split=val_seen"],
         "agent.calibration.split=val_seen: must differ"),
        (["agent=vla", "agent.timesteps=0"], "agent.timesteps=0: must be > 0"),  # not agent.spike_l.timesteps
        (["agent=vla", "+agent.spike_v.percentile=abc"], "agent.spike_v.percentile=abc: expected a number"),
    ]:  # fmt: skip
        with pytest.raises(SpikevlaError) as err:
            validate("eval_vln", _compose("eval_vln", overrides))
        assert str(err.value).startswith(message), (overrides, str(err.value))
    # the ANN VLA does not calibrate; a blind agent does not need frames
    validate("eval_vln", _compose("eval_vln", ["agent=vla", "agent.calibration.split=val_unseen"]))
    validate("eval_vln", _compose("eval_vln", ["agent=forward", "backend.render=false"]))
