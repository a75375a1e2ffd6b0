"""MLflow runs: params batching, config artifact, statuses, nesting under a user's active run, fail-fast URIs."""

from __future__ import annotations

import mlflow
import pytest
from mlflow.tracking import MlflowClient
from omegaconf import OmegaConf

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.tracking import start_run


def _cfg(uri: str, **extra: object) -> OmegaConf:
    base = {
        "seed": 0,
        "tracking": {
            "uri": uri,
            "experiment": "t",
            "run_name": None,
            "artifact_location": None,
            "tags": {"k": "v"},
        },
        "many": {f"p{i}": i for i in range(250)},  # > 100 params: needs several log_batch calls
        "long": "y" * 7000,
    }
    base.update(extra)
    return OmegaConf.create(base)


def test_run_logs_params_config_metrics_and_finishes(mlflow_uri: str) -> None:
    with start_run(_cfg(mlflow_uri), "unit") as run:
        run.log_metrics({"mse": 0.5, "train/reward/x": 1.0}, step=4)
        run_id = run.run_id
    client = MlflowClient(mlflow_uri)
    got = client.get_run(run_id)
    assert got.info.status == "FINISHED"
    assert got.data.params["many.p249"] == "249" and len(got.data.params["long"]) == 6000
    assert got.data.tags["spikevla.stage"] == "unit" and got.data.tags["spikevla.k"] == "v"
    assert "git.commit" in got.data.tags
    hist = client.get_metric_history(run_id, "mse")
    assert [(m.step, m.value) for m in hist] == [(4, 0.5)]
    assert "config.yaml" in [a.path for a in client.list_artifacts(run_id)]


@pytest.mark.parametrize(("exc", "status"), [(RuntimeError, "FAILED"), (KeyboardInterrupt, "KILLED")])
def test_failed_or_interrupted_run_is_never_left_running(mlflow_uri: str, exc: type, status: str) -> None:
    with pytest.raises(exc), start_run(_cfg(mlflow_uri), "unit") as run:
        run_id = run.run_id
        raise exc()
    assert MlflowClient(mlflow_uri).get_run(run_id).info.status == status


def test_nested_inside_an_active_parent_run(mlflow_uri: str) -> None:
    mlflow.set_tracking_uri(mlflow_uri)
    exp = mlflow.set_experiment("outer")
    with mlflow.start_run(experiment_id=exp.experiment_id) as parent:
        with start_run(_cfg(mlflow_uri), "unit") as run:
            run.log_metrics({"x": 1.0})
        assert mlflow.active_run().info.run_id == parent.info.run_id  # the user's run is untouched
    child = MlflowClient(mlflow_uri).get_run(run.run_id)
    assert child.data.tags["mlflow.parentRunId"] == parent.info.run_id
    assert child.info.status == "FINISHED"


def test_unreachable_server_fails_before_any_run() -> None:
    cfg = _cfg("http://127.0.0.1:9")  # discard port: nothing listens
    cfg.tracking.connect_timeout_s = 1
    with (
        pytest.raises(SpikevlaError, match=r"tracking.uri=http://127.0.0.1:9: MLflow server unreachable"),
        start_run(cfg, "unit"),
    ):
        pytest.fail("the body must not run")
