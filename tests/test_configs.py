"""Every primary config and every experiment/* composes; contract keys exist; numbers live in conf/."""

from __future__ import annotations

from pathlib import Path

import pytest
from hydra import compose, initialize_config_module
from hydra.core.global_hydra import GlobalHydra
from hydra.errors import HydraException
from omegaconf import OmegaConf

CONF = Path(__file__).resolve().parents[1] / "conf"
PRIMARY = sorted(p.stem for p in CONF.glob("*.yaml"))
EXPERIMENTS = sorted(p.stem for p in (CONF / "experiment").glob("*.yaml"))


def _compose(config: str, overrides: list[str]) -> OmegaConf:
    GlobalHydra.instance().clear()
    with initialize_config_module("spikevla_cli.conf", version_base="1.3"):
        return compose(config, overrides=overrides, return_hydra_config=True)


@pytest.mark.parametrize("config", PRIMARY)
def test_primary_config_composes_with_shared_keys(config: str) -> None:
    cfg = _compose(config, [])
    for key in ("seed", "device", "tracking.uri", "tracking.experiment", "energy.e_mac_pj"):
        assert OmegaConf.select(cfg, key) is not None, f"{config}.yaml lacks {key}"
    assert cfg.device in ("auto", "cpu", "cuda")
    assert cfg.hydra.job.name, f"{config}.yaml must set hydra.job.name"
    assert "mlflow_sweep" in cfg.hydra.callbacks
    OmegaConf.resolve(OmegaConf.masked_copy(cfg, [k for k in cfg if k != "hydra"]))


@pytest.mark.parametrize("experiment", EXPERIMENTS)
def test_every_experiment_composes_with_some_stage(experiment: str) -> None:
    errors = []
    for config in PRIMARY:
        try:
            _compose(config, [f"experiment={experiment}"])
            return
        except HydraException as err:
            errors.append(f"{config}: {err}")
    pytest.fail(f"experiment={experiment} composes with no primary config: {errors}")


def test_config_files_open_with_a_comment() -> None:
    for path in CONF.rglob("*.yaml"):
        first = path.read_text().lstrip().splitlines()[0]
        assert first.startswith("#"), f"{path.relative_to(CONF)} must open with a one-line comment"
