"""The dispatcher: registry-generated help, one-line errors for unknown stages and benchmarks."""

from __future__ import annotations

import subprocess
import sys

import pytest

from spikevla_cli.cli import STAGES, Stage, load_task, resolve
from tests.conftest import run_cli


def test_help_lists_every_registered_stage(capsys: pytest.CaptureFixture[str]) -> None:
    assert run_cli(["--help"]) == 0
    out = capsys.readouterr().out
    for name, entry in STAGES.items():
        subs = [name] if isinstance(entry, Stage) else [f"{name} {b}" for b in entry]
        for sub in subs:
            assert sub in out


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["frobnicate"], "unknown stage 'frobnicate'"),
        (["eval"], "needs a benchmark"),
        (["eval", "xyz"], "unknown benchmark 'xyz'"),
    ],
)
def test_bad_stage_is_one_line_error(
    argv: list[str], needle: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run_cli(argv) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and len(err.splitlines()) == 1


def test_positional_benchmark_becomes_an_override() -> None:
    stage, rest = resolve(["eval", "r2r", "eval.episodes=3"])
    assert (
        stage.config == "eval_vln" and stage.overrides == ("benchmark=r2r",) and rest == ["eval.episodes=3"]
    )
    stage, rest = resolve(["convert", "snn.percentile=99.0"])
    assert stage.config == "convert" and rest == ["snn.percentile=99.0"]


def test_every_registered_task_imports() -> None:
    stages = [e for v in STAGES.values() for e in ([v] if isinstance(v, Stage) else v.values())]
    for stage in stages:
        assert callable(load_task(stage)), stage.task


def test_python_dash_m_works() -> None:
    res = subprocess.run(
        [sys.executable, "-m", "spikevla_cli", "--help"], capture_output=True, text=True, check=False
    )
    assert res.returncode == 0 and "convert" in res.stdout


def test_cfg_job_prints_the_composed_config(capsys: pytest.CaptureFixture[str]) -> None:
    assert run_cli(["convert", "--cfg", "job", "snn.percentile=99.0"]) == 0
    out = capsys.readouterr().out
    assert "percentile: 99.0" in out and "timesteps:" in out


def test_unreachable_tracking_server_is_a_one_line_error(
    cli_overrides: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    args = ["convert", *cli_overrides, "tracking.uri=http://127.0.0.1:9", "tracking.connect_timeout_s=1"]
    assert run_cli(args) == 2
    err = [line for line in capsys.readouterr().err.splitlines() if "error" in line]
    assert err == [
        "spikevla convert: error: tracking.uri=http://127.0.0.1:9: MLflow server unreachable (ConnectionError); "
        "start it with `mlflow server` or use a sqlite:/// URI"
    ]


def test_bad_device_is_a_one_line_error(cli_overrides: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    assert run_cli(["convert", *cli_overrides, "device=tpu"]) == 2
    assert "device=tpu: expected auto, cpu, cuda or cuda:N" in capsys.readouterr().err
