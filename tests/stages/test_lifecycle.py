"""The stage life cycle (stages/__init__.py + signals.py): SIGINT/SIGTERM end every stage the same way, at every
point; a sweep whose jobs all failed exits 2; a bad config never reaches compute or MLflow."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from mlflow.tracking import MlflowClient

from tests.conftest import run_cli

REPO = Path(__file__).resolve().parents[2]
VLN = [
    "agent=forward",
    "eval.episodes=1",
    "backend.render=false",
    "eval.plot_episodes=0",
    "eval.progress=false",
]
# stage argv, the function inside the stage's run that the signal hits, its experiment
STAGES = {
    "convert": (["convert", "experiment=convert_smoke"], "spikevla_cli.stages.convert.convert", "spikevla-convert"),
    "eval embedded": (["eval", "embedded", *VLN], "spikevla_cli.stages.eval_vln.evaluate", "spikevla-eval-vln"),
    "eval r2r": (["eval", "r2r", *VLN, "benchmark.data_dir=data/vln/embedded", "benchmark.scenes_dir=data/vln/embedded/scenes"],
                 "spikevla_cli.stages.eval_vln.evaluate", "spikevla-eval-vln"),
    "eval go2": (["eval", "go2", "checkpoint=data/checkpoints/ann_go2_flat.pt", "eval.episodes=1", "eval.num_envs=1",
                  "eval.video=false", "eval.env_overrides={episode_length_s:0.1}"],
                 "spikevla_cli.stages.eval_go2.run_episodes", "spikevla-eval-go2"),
    "report": (["report", "report.plots=false"], "spikevla_cli.stages.report.collect", "spikevla-report"),
}  # fmt: skip


def _statuses(uri: str, experiment: str) -> list[str]:
    client = MlflowClient(uri)
    exp = client.get_experiment_by_name(experiment)
    return [r.info.status for r in client.search_runs([exp.experiment_id])] if exp else []


def _signal_inside(target: str, signum: int, monkeypatch) -> list[str]:
    module, _, name = target.rpartition(".")
    calls: list[str] = []

    def hit(*args, **kwargs):
        calls.append(name)
        os.kill(os.getpid(), signum)
        time.sleep(5)  # the handler interrupts this sleep
        raise AssertionError("the signal did not interrupt the stage")

    monkeypatch.setattr(f"{module}.{name}", hit)
    return calls


@pytest.mark.parametrize(
    ("stage", "signum"),
    [
        pytest.param(s, signal.SIGTERM, id=f"{s}-SIGTERM", marks=[pytest.mark.go2] * (s == "eval go2"))
        for s in STAGES
    ]
    + [pytest.param("convert", signal.SIGINT, id="convert-SIGINT")],
)
def test_a_signal_inside_a_stage_kills_its_run(
    stage, signum, cli_overrides, mlflow_uri, monkeypatch, capsys
) -> None:
    argv, target, experiment = STAGES[stage]
    calls = _signal_inside(target, signum, monkeypatch)
    before = signal.getsignal(signal.SIGTERM)
    assert run_cli([*argv, *cli_overrides]) == 128 + signum
    assert calls and _statuses(mlflow_uri, experiment) == ["KILLED"]
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1] == f"spikevla {stage}: interrupted (signal {signum}, run marked KILLED)"
    assert signal.getsignal(signal.SIGTERM) is before


def test_a_signal_while_the_run_is_created_waits_for_it(cli_overrides, mlflow_uri, monkeypatch) -> None:
    """SIGTERM during MLflow's run creation: the run is created, then ends KILLED; the stage never starts."""
    from spikevla_cli.tracking import run as run_mod

    real = run_mod.git_state

    def term_then_git(*args, **kwargs):
        os.kill(os.getpid(), signal.SIGTERM)  # arrives between connect() and create_run()
        return real(*args, **kwargs)

    monkeypatch.setattr(run_mod, "git_state", term_then_git)
    started = _signal_inside("spikevla_cli.stages.convert.convert", signal.SIGINT, monkeypatch)
    assert run_cli(["convert", "experiment=convert_smoke", *cli_overrides]) == 143
    assert started == [] and _statuses(mlflow_uri, "spikevla-convert") == ["KILLED"]


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_signal_during_start_up_is_one_line_and_no_run(signum, tmp_path: Path) -> None:
    db = tmp_path / "m.db"
    proc = subprocess.Popen(
        [sys.executable, "-m", "spikevla_cli", "convert", f"tracking.uri=sqlite:///{db}", f"hydra.run.dir={tmp_path}"],
        cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    deadline = time.time() + 60
    while time.time() < deadline:  # wait until the CLI's SIGTERM handler is installed (imports still ahead)
        caught = int(Path(f"/proc/{proc.pid}/status").read_text().split("SigCgt:")[1].split()[0], 16)
        if caught & (1 << (signal.SIGTERM - 1)):
            break
        time.sleep(0.005)
    proc.send_signal(signum)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 128 + signum
    name = signal.Signals(signum).name
    assert err.strip().splitlines() == [f"spikevla convert: interrupted by {name} before a run started"]
    assert not db.exists()


def test_a_sweep_whose_every_job_failed_exits_2(cli_overrides, mlflow_uri, capsys) -> None:
    assert run_cli(["eval", "embedded", "-m", "eval.episodes=abc,0", *VLN[2:], *cli_overrides]) == 2
    err = capsys.readouterr().err
    assert "spikevla eval embedded: error: eval.episodes=abc: expected an integer" in err
    assert "spikevla eval embedded: error: 2 of 2 sweep jobs failed (see above)" in err
    client = MlflowClient(mlflow_uri)
    runs = client.search_runs([client.get_experiment_by_name("spikevla-eval-vln").experiment_id])
    assert [(r.data.tags.get("spikevla.sweep"), r.info.status) for r in runs] == [("parent", "FAILED")]


def test_a_bad_value_stops_before_the_stage_and_mlflow(
    cli_overrides, mlflow_uri, tmp_path, monkeypatch, capsys
) -> None:
    started = _signal_inside("spikevla_cli.stages.convert.convert", signal.SIGINT, monkeypatch)
    assert run_cli(["convert", "calibration.batch_size=0", *cli_overrides]) == 2
    assert capsys.readouterr().err.strip() == "spikevla convert: error: calibration.batch_size=0: must be > 0"
    assert started == [] and not (tmp_path / "mlruns.db").exists()
