"""A Hydra multirun gives one MLflow parent run and one child per job, with the basic, joblib and submitit_local
launchers; a failed job's run is FAILED and the other jobs go on."""

from __future__ import annotations

import pytest
from mlflow.tracking import MlflowClient

from tests.conftest import run_cli

SMOKE = ["experiment=convert_smoke", "save_model=false"]


def _runs(uri: str) -> list:
    client = MlflowClient(uri)
    exp = client.get_experiment_by_name("spikevla-convert")
    return client.search_runs([exp.experiment_id])


LAUNCHERS = [
    pytest.param([], id="basic"),
    pytest.param(["hydra/launcher=joblib", "hydra.launcher.n_jobs=2"], id="joblib"),
    # each job is a fresh `python -m submitit` process (the SLURM code path, run locally): slow on 2 cores
    pytest.param(
        ["hydra/launcher=submitit_local", "hydra.launcher.timeout_min=10"],
        id="submitit_local",
        marks=pytest.mark.slow,
    ),
]


@pytest.mark.parametrize("launcher", LAUNCHERS)
def test_multirun_has_one_parent_and_a_child_per_job(
    launcher: list[str], cli_overrides: list[str], mlflow_uri: str
) -> None:
    code = run_cli(["convert", "-m", *SMOKE, "snn.percentile=99.0,99.9", *launcher, *cli_overrides])
    assert code == 0
    runs = _runs(mlflow_uri)
    parents = [r for r in runs if r.data.tags.get("spikevla.sweep") == "parent"]
    assert len(parents) == 1 and parents[0].info.status == "FINISHED"
    children = [r for r in runs if r.data.tags.get("mlflow.parentRunId") == parents[0].info.run_id]
    assert sorted(r.data.params["snn.percentile"] for r in children) == ["99.0", "99.9"]
    assert all(r.info.status == "FINISHED" for r in children) and len(runs) == 3
    assert len({r.info.run_name for r in children}) == 2  # distinct names although every job has seed 0


@pytest.mark.parametrize("launcher", LAUNCHERS)
def test_failing_sweep_job_does_not_poison_the_sweep(
    launcher: list[str],
    cli_overrides: list[str],
    mlflow_uri: str,
    capsys: pytest.CaptureFixture[str],
    tmp_path,
) -> None:
    # Job 0 has a bad percentile: one-line error before any run or compute; job 1 still runs; the parent ends
    # FAILED, exit 2.
    code = run_cli(["convert", "-m", *SMOKE, "snn.percentile=120,99.0", *launcher, *cli_overrides])
    assert code == 2
    err = capsys.readouterr().err + "".join(p.read_text() for p in (tmp_path / "sweep").rglob("*.err"))
    assert "1 of 2 sweep jobs failed" in err
    if "joblib" not in " ".join(
        launcher
    ):  # loky workers' stderr is their own; submitit's lands in .submitit/*/*.err
        assert "spikevla convert: error: snn.percentile=120" in err
    runs = _runs(mlflow_uri)
    status = {r.data.params.get("snn.percentile", "parent"): r.info.status for r in runs}
    assert status == {"99.0": "FINISHED", "parent": "FAILED"}


@pytest.mark.parametrize(
    "launcher",
    [pytest.param([], id="basic"),
     pytest.param(["hydra/launcher=joblib", "hydra.launcher.n_jobs=2"], id="joblib", marks=pytest.mark.slow)],
)  # fmt: skip
def test_a_job_failing_inside_its_run_is_failed_and_the_next_job_runs(
    launcher: list[str], cli_overrides: list[str], mlflow_uri: str, capsys, tmp_path
) -> None:
    # Job 0's VLA checkpoint passes every start-up check (all files there) but its LLM weights are truncated:
    # the run starts, loading fails inside it -> that child FAILED with a one-line error; job 1 runs to the end.
    import shutil

    from tests.conftest import REPO

    bad = tmp_path / "truncated_vla"
    shutil.copytree(REPO / "data" / "checkpoints" / "vla_embedded", bad)
    weights = bad / "llm" / "model.safetensors"
    weights.write_bytes(weights.read_bytes()[:300_000])
    code = run_cli(["eval", "embedded", "-m", "agent=vla", f"agent.checkpoint={bad},data/checkpoints/vla_embedded",
                    "eval.episodes=1", "benchmark.task.max_steps=5", "eval.progress=false", "eval.video_episodes=0",
                    *launcher, *cli_overrides])  # fmt: skip
    assert code == 2
    err = capsys.readouterr().err
    assert "1 of 2 sweep jobs failed" in err
    if not launcher:  # loky workers' stderr is their own
        assert f"spikevla eval embedded: error: agent.checkpoint={bad}: cannot load llm/" in err
    client = MlflowClient(mlflow_uri)
    runs = client.search_runs([client.get_experiment_by_name("spikevla-eval-vln").experiment_id])
    (parent,) = [r for r in runs if r.data.tags.get("spikevla.sweep") == "parent"]
    children = {r.data.params.get("agent.checkpoint"): r for r in runs if r is not parent}
    assert parent.info.status == "FAILED"
    assert children[str(bad)].info.status == "FAILED"
    good = children["data/checkpoints/vla_embedded"]
    assert good.info.status == "FINISHED" and good.data.metrics["episodes"] == 1
    assert all(r.data.tags.get("mlflow.parentRunId") == parent.info.run_id for r in children.values())


def test_shipped_slurm_launcher_config_composes() -> None:
    # conf/hydra/launcher/slurm.yaml: Hydra's submitit_slurm plugin with the documented spikevla settings
    from hydra import compose, initialize_config_module
    from hydra.core.global_hydra import GlobalHydra

    GlobalHydra.instance().clear()
    with initialize_config_module("spikevla_cli.conf", version_base="1.3"):
        cfg = compose(
            "train_policy", ["hydra/launcher=slurm", "hydra.launcher.partition=gpu"], return_hydra_config=True
        )
    GlobalHydra.instance().clear()
    launcher = cfg.hydra.launcher
    assert launcher._target_ == "hydra_plugins.hydra_submitit_launcher.submitit_launcher.SlurmLauncher"
    assert (launcher.partition, launcher.timeout_min, launcher.gpus_per_node) == ("gpu", 240, 1)
    assert (
        launcher.submitit_folder == f"{cfg.hydra.sweep.dir}/.submitit/%j"
    )  # nodes find the parent run id beside it
