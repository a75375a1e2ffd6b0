"""`spikevla convert` through the real CLI: metrics per T in MLflow, artifacts, trends, one-line errors."""

from __future__ import annotations

from pathlib import Path

import pytest
from mlflow.tracking import MlflowClient

from tests.conftest import run_cli


def _run(client: MlflowClient):
    exp = client.get_experiment_by_name("spikevla-convert")
    (run,) = client.search_runs([exp.experiment_id])
    return run


def _history(client: MlflowClient, run_id: str, key: str) -> dict[int, float]:
    return {m.step: m.value for m in client.get_metric_history(run_id, key)}


def test_smoke_run_logs_every_metric_per_t_and_the_artifacts(
    cli_overrides, mlflow_uri, tmp_path, capsys
) -> None:
    assert run_cli(["convert", "experiment=convert_smoke", *cli_overrides]) == 0
    client = MlflowClient(mlflow_uri)
    run = _run(client)
    assert run.info.status == "FINISHED"
    for key in ("mse", "cosine", "ifr", "afr", "energy_j", "ace"):
        assert sorted(_history(client, run.info.run_id, key)) == [1, 2, 4], key
    for key in ("ann_energy_j", "ann_ace", "mem_mb", "ann_mem_mb"):
        assert run.data.metrics[key] > 0, key
    energy = _history(client, run.info.run_id, "energy_j")
    assert energy[1] < energy[2] < energy[4]
    assert all(0 < v <= 3 for v in _history(client, run.info.run_id, "afr").values())
    assert all(0 < v <= 1 for v in _history(client, run.info.run_id, "cosine").values())
    names = {a.path for a in client.list_artifacts(run.info.run_id)}
    assert {"layer_stats.csv", "ann2snn_table.md", "mse_energy_vs_T.png", "snn_model"} <= names
    model_files = {Path(a.path).name for a in client.list_artifacts(run.info.run_id, "snn_model")}
    assert model_files == {"model.safetensors", "spikevla_snn.json"}
    csv = (tmp_path / "run" / "layer_stats.csv").read_text().splitlines()
    assert csv[0] == "T,layer,kind,dense_macs,firing_rate,sops,energy_j"
    assert csv[1].startswith("1,embeddings.patch_embedding,conv2d,")
    printed = capsys.readouterr().out
    assert "| Time-step T | MSE | IFR | AFR | Energy (J) |" in printed


def test_default_model_and_photos_mse_falls_and_energy_rises_with_t(cli_overrides, mlflow_uri) -> None:
    # The embedded default (tiny SigLIP tower, bundled photographs, T grid 2..16), with fewer images.
    args = [
        "convert",
        "calibration.num_images=8",
        "data.num_eval_images=8",
        "save_model=false",
        "progress=false",
    ]
    assert run_cli([*args, *cli_overrides]) == 0
    client = MlflowClient(mlflow_uri)
    run_id = _run(client).info.run_id
    mse, energy = _history(client, run_id, "mse"), _history(client, run_id, "energy_j")
    steps = sorted(mse)
    assert steps == [2, 4, 6, 8, 10, 12, 14, 16]
    assert all(mse[a] > mse[b] for a, b in zip(steps, steps[1:], strict=False)), mse
    assert all(energy[a] < energy[b] for a, b in zip(steps, steps[1:], strict=False)), energy


def test_imagenet_style_folder_runs_end_to_end(cli_overrides, mlflow_uri, tmp_path) -> None:
    from spikevla_cli.models.images import skimage_photo

    root = tmp_path / "val"
    for i, name in enumerate(
        ["astronaut", "coffee", "chelsea", "rocket", "camera", "coins", "moon", "clock"]
    ):
        (root / f"n{i % 2:08d}").mkdir(parents=True, exist_ok=True)
        skimage_photo(name).save(root / f"n{i % 2:08d}" / f"{name}.JPEG")
    args = [
        "convert",
        "experiment=convert_smoke",
        "data=imagenet",
        f"data.root={root}",
        "data.num_eval_images=4",
    ]
    assert run_cli([*args, "data.batch_size=4", "save_model=false", *cli_overrides]) == 0
    run = _run(MlflowClient(mlflow_uri))
    assert run.data.params["data.name"] == "imagenet" and run.data.metrics["mse"] > 0


@pytest.mark.parametrize(
    ("override", "key"),
    [
        (["snn.timesteps=[0,2]"], "snn.timesteps="),
        (["snn.percentile=120"], "snn.percentile=120"),
        (["model.name_or_path=/nonexistent/siglip"], "model.name_or_path=/nonexistent/siglip"),
        (["data=imagenet", "data.root=EMPTY"], "data.root="),
    ],
)
def test_bad_input_is_a_one_line_cli_error(override, key, cli_overrides, tmp_path, capsys) -> None:
    empty = tmp_path / "empty"
    empty.mkdir()
    override = [o.replace("EMPTY", str(empty)) for o in override]
    assert run_cli(["convert", "experiment=convert_smoke", *override, *cli_overrides]) == 2
    stderr = capsys.readouterr().err
    err = [line for line in stderr.splitlines() if "error:" in line]
    assert len(err) == 1 and key in err[0], stderr
    assert "Traceback" not in stderr


def _cfg(overrides: list[str]):
    from hydra import compose, initialize_config_module
    from hydra.core.global_hydra import GlobalHydra

    GlobalHydra.instance().clear()
    with initialize_config_module("spikevla_cli.conf", version_base="1.3"):
        return compose("convert", overrides=["experiment=convert_smoke", *overrides])


@pytest.mark.parametrize(
    ("override", "key"),
    [
        (["snn.timesteps=[-4]"], "snn.timesteps=[-4]"),
        (["snn.timesteps=[two]"], "snn.timesteps="),
        (["snn.percentile=0"], "snn.percentile=0.0"),
        (["snn.percentile=-3"], "snn.percentile=-3.0"),
        (["calibration.num_images=0"], "calibration.num_images=0"),
        (["calibration.granularity=rows"], "calibration.granularity=rows"),
        (["data=imagenet"], "data.root=None"),
    ],
)
def test_bad_values_name_key_and_value(override, key) -> None:
    from spikevla_cli.errors import SpikevlaError
    from spikevla_cli.stages.convert import conversion_config, load_images, timesteps_of

    cfg = _cfg(override)
    with pytest.raises(SpikevlaError) as err:
        conversion_config(cfg, timesteps_of(cfg))
        load_images(cfg, 32)
    assert str(err.value).startswith(key), err.value


@pytest.mark.slow
def test_full_embedded_default(cli_overrides, mlflow_uri) -> None:
    """`spikevla convert` exactly as `make demo` runs it (minutes on 2 cores)."""
    assert run_cli(["convert", *cli_overrides]) == 0
    client = MlflowClient(mlflow_uri)
    run_id = _run(client).info.run_id
    mse, energy = _history(client, run_id, "mse"), _history(client, run_id, "energy_j")
    steps = sorted(mse)
    assert all(mse[a] > mse[b] for a, b in zip(steps, steps[1:], strict=False))
    assert all(energy[a] < energy[b] for a, b in zip(steps, steps[1:], strict=False))


@pytest.mark.slow
def test_target_vla_converts_the_shipped_vla_and_compares_on_held_out_prompts(
    cli_overrides, mlflow_uri, tmp_path, monkeypatch
) -> None:
    """`spikevla convert target=vla`: Spike-V + Spike-L of data/checkpoints/vla_embedded, calibrated on 1 train
    episode, compared with the ANN on the next one (about a minute on 2 cores); then `eval ... agent=spikevla`
    with the same settings loads that conversion from agent.cache_dir instead of converting again."""
    cal = ["agent.calibration.episodes=1", "agent.calibration.samples_per_episode=2",
           f"agent.cache_dir={tmp_path / 'cache'}"]  # fmt: skip
    args = ["convert", "target=vla", *cal, "holdout_episodes=1"]
    assert run_cli([*args, *cli_overrides]) == 0
    assert len(list((tmp_path / "cache").iterdir())) == 1
    from spikevla_cli.vla.spiking import convert as sp

    def no_conversion(*a, **k):
        raise AssertionError("eval converted again instead of loading the cache")

    monkeypatch.setattr(sp, "convert_vla", no_conversion)
    over = [o.replace("/run", "/eval") for o in cli_overrides]
    vln = ["eval.episodes=1", "benchmark.task.max_steps=2", "eval.progress=false", "eval.video_episodes=0"]
    assert run_cli(["eval", "embedded", "agent=spikevla", *cal, *vln, *over]) == 0
    client = MlflowClient(mlflow_uri)
    run = _run(client)
    m = run.data.metrics
    assert m["calibration_prompts"] == 2 and m["prompts"] == 2  # 1 x 2 calibration, 1 x 2 held out: disjoint
    assert m["reload_max_abs_diff"] == 0  # the saved SpikeVLA reloads to the same logits
    assert 0 <= m["answer_agreement"] <= 1 and m["logit_rel_mse"] > 0  # spiking is not the ANN to the bit
    assert m["energy_j"] < m["ann_energy_j"] and m["ace"] < m["ann_ace"]  # the paper's claim, per query
    assert m["mem_mb"] < m["ann_mem_mb"]
    assert m["firing_rate/vision"] > 0 and m["firing_rate/language"] > 0
    files = {a.path for a in client.list_artifacts(run.info.run_id, "spike_vla")}
    assert "spike_vla/spikevla_vla.json" in files
