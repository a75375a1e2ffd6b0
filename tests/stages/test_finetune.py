"""`spikevla finetune` through the real CLI: config composition, bad input, the smoke run, resume, DDP."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from hydra import compose, initialize_config_module
from hydra.core.global_hydra import GlobalHydra
from mlflow.tracking import MlflowClient

from tests.conftest import REPO, run_cli

SMALL = ["device=cpu", "data.episodes=2", "data.eval_episodes=1", "data.eval_samples=8", "data.noise=[0.0]",
         "data.sensor.width=48", "data.sensor.height=48", "train.batch_size=4", "progress=false",
         "model.vision.config.num_hidden_layers=1", "model.llm.config.num_hidden_layers=1"]  # fmt: skip


def _compose(overrides: list[str]):
    GlobalHydra.instance().clear()
    with initialize_config_module("spikevla_cli.conf.finetune", version_base="1.3"):
        return compose("finetune", overrides=overrides, return_hydra_config=True)


def test_contract_keys_and_own_groups_win_over_convert_groups() -> None:
    cfg = _compose([])
    assert cfg.model.name == "vla_tiny" and cfg.data.name == "embedded" and "train_dirs" in cfg.data
    for key in ("model.vision.name_or_path", "model.llm.name_or_path", "model.frames", "model.image_size",
                "data.episodes", "train.max_steps", "train.epochs", "train.lr", "train.batch_size", "train.lora",
                "train.resume", "precision"):  # fmt: skip
        assert key.split(".")[-1] in _select_parent(cfg, key), key
    assert cfg.model.frames == 8 and cfg.precision == "fp32" and cfg.train.lora == "off"
    assert cfg.tracking.experiment == "spikevla-finetune" and "mlflow_sweep" in cfg.hydra.callbacks
    assert (
        _compose(["model=navila_8b", "data=vlnce"]).model.vision.name_or_path
        == "google/siglip-so400m-patch14-384"
    )


def _select_parent(cfg, key: str):
    node = cfg
    for part in key.split(".")[:-1]:
        node = node[part]
    return node


@pytest.mark.parametrize(
    ("override", "message"),
    [
        ("model.init=/nonexistent/vla", "model.init=/nonexistent/vla: no such directory"),
        ("data.dagger.policy=/nonexistent/vla", "data.dagger.policy=/nonexistent/vla: no such directory"),
        (
            "data.dagger.policy=[data,/nonexistent/r1]",
            "data.dagger.policy=/nonexistent/r1: no such directory",
        ),
        ("data.dagger.beta=1.5", "data.dagger.beta=1.5"),
    ],
)
def test_dagger_keys_fail_in_one_line(cli_overrides, capsys, override: str, message: str) -> None:
    assert run_cli(["finetune", *SMALL, override, *cli_overrides]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith(f"spikevla finetune: error: {message}"), err[-1]


def test_bad_input_is_one_line_through_the_cli(cli_overrides, capsys) -> None:
    assert run_cli(["finetune", "precision=bf16", "device=cpu", *cli_overrides]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert (
        err[-1]
        == "spikevla finetune: error: precision=bf16: needs a CUDA GPU with bf16 support (use precision=fp32 here)"
    )


@pytest.mark.parametrize(
    ("override", "message"),
    [
        ("train.lora=maybe", "train.lora=maybe: choose on or off"),
        ("train.lr=0", "train.lr=0"),
        ("data=imagenet", "data=imagenet: choose embedded or vlnce"),
        (
            "data.train_dirs=[/nonexistent/vln]",
            "data.train_dirs=[/nonexistent/vln]: /nonexistent/vln is not a dir",
        ),
        ("train.resume=/nonexistent/run", "train.resume=/nonexistent/run: no checkpoint"),
        ("data.episodes=0", "data.episodes=0: must be >= 1"),
        ("data=vlnce", "data.root=null"),
        (
            "data.sensor.forward_step=0.3",
            "data.sensor.forward_step=0.3: the VLA's actions are multiples of 25 cm",
        ),
        (
            "data.sensor.turn_angle=30",
            "data.sensor.turn_angle=30: the VLA's turns are multiples of 15 degrees",
        ),
    ],
)
def test_bad_values_are_rejected_before_compute(override: str, message: str) -> None:
    from spikevla_cli.errors import SpikevlaError
    from spikevla_cli.stages.finetune import check
    from spikevla_cli.vla.sft.corpus import load_data
    from spikevla_cli.vla.sft.train import resolve_resume

    cfg = _compose([override])
    with pytest.raises(SpikevlaError, match=message.replace("[", r"\[")):
        check(cfg)
        resolve_resume(cfg.train.resume)
        load_data(cfg.data)


def test_vlnce_annotation_errors(tmp_path: Path) -> None:
    from spikevla_cli.errors import SpikevlaError
    from spikevla_cli.vla.sft.vlnce import load_annotations

    (tmp_path / "train.json").write_text(json.dumps([{"q": "go", "a": "fly away", "frames": ["a.png"]}]))
    with pytest.raises(SpikevlaError, match="record 0 answer 'fly away' is not an action sentence"):
        load_annotations(tmp_path, "train.json")
    (tmp_path / "bad.json").write_text("[{")
    with pytest.raises(SpikevlaError, match="malformed JSON"):
        load_annotations(tmp_path, "bad.json")


@pytest.mark.slow
def test_smoke_run_then_resume_with_the_same_step_counter(cli_overrides, tmp_path: Path, mlflow_uri) -> None:
    assert run_cli(["finetune", "train.max_steps=4", "train.save_steps=2", "train.log_steps=2", *SMALL,
                    *cli_overrides]) == 0  # fmt: skip
    run = tmp_path / "run"
    assert (run / "vla" / "vla.json").is_file() and (run / "checkpoints" / "checkpoint-4").is_dir()
    client = MlflowClient(mlflow_uri)
    (r,) = client.search_runs([client.get_experiment_by_name("spikevla-finetune").experiment_id])
    assert {"train/loss", "train/lr", "train/tokens_per_s", "eval/loss", "eval/action_accuracy"} <= set(
        r.data.metrics
    )
    assert r.info.status == "FINISHED"
    over = [o.replace("/run", "/run2") for o in cli_overrides]
    assert run_cli(["finetune", "train.max_steps=6", f"train.resume={run}", *SMALL, *over]) == 0
    state = json.loads(
        (tmp_path / "run2" / "checkpoints" / "checkpoint-6" / "trainer_state.json").read_text()
    )
    # the resumed state carries the first run's log (steps 2, 4) and continues it on the same counter (6)
    assert state["global_step"] == 6 and [h["step"] for h in state["log_history"] if "loss" in h] == [2, 4, 6]
    steps = [
        m.step
        for m in client.get_metric_history(
            client.search_runs([r.info.experiment_id], order_by=["start_time DESC"])[0].info.run_id,
            "train/global_step",
        )
    ]
    assert steps == [6]
    # resumed at its own train.max_steps: nothing is trained (HF's loop alone would take a 7th step), the export
    # is checkpoint-6 exactly
    import torch

    from spikevla_cli.vla.model import NavilaVLA

    over3 = [o.replace("/run", "/run3") for o in cli_overrides]
    assert (
        run_cli(["finetune", "train.max_steps=6", f"train.resume={tmp_path / 'run2'}", *SMALL, *over3]) == 0
    )
    assert not (tmp_path / "run3" / "checkpoints").exists() or not any(
        (tmp_path / "run3" / "checkpoints").iterdir()
    )
    a = NavilaVLA.from_pretrained(tmp_path / "run2" / "vla").state_dict()
    b = NavilaVLA.from_pretrained(tmp_path / "run3" / "vla").state_dict()
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


@pytest.mark.slow
def test_a_dagger_round_starts_from_the_policy_and_adds_its_rollouts(
    cli_overrides, tmp_path, mlflow_uri
) -> None:
    """Round 0 (oracle data) -> round 1 with model.init = data.dagger.policy = round 0's vla/."""
    assert run_cli(["finetune", "train.max_steps=2", *SMALL, *cli_overrides]) == 0
    vla = tmp_path / "run" / "vla"
    over = [o.replace("/run", "/run2") for o in cli_overrides]
    dagger = [
        f"model.init={vla}",
        f"data.dagger.policy={vla}",
        "data.dagger.episodes=1",
        "data.dagger.max_steps=20",
    ]
    assert run_cli(["finetune", "train.max_steps=2", *SMALL, *dagger, *over]) == 0
    client = MlflowClient(mlflow_uri)
    r0, r1 = client.search_runs([client.get_experiment_by_name("spikevla-finetune").experiment_id],
                                order_by=["start_time ASC"])  # fmt: skip
    assert r0.data.metrics["data/dagger_samples"] == 0 and r1.data.metrics["data/dagger_samples"] > 0
    assert (
        r1.data.metrics["data/train_samples"]
        == r0.data.metrics["data/train_samples"] + r1.data.metrics["data/dagger_samples"]
    )
    # the round starts from round 0's weights: its tokenizer is round 0's, not a new one
    assert (tmp_path / "run2" / "vla" / "tokenizer" / "tokenizer.json").read_text() == (
        vla / "tokenizer" / "tokenizer.json"
    ).read_text()


@pytest.mark.slow
def test_two_process_ddp_on_cpu(tmp_path: Path) -> None:
    """torchrun --nproc_per_node=2 (gloo): both ranks train, rank 0 alone logs one MLflow run and saves."""
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    cmd = [sys.executable, "-m", "torch.distributed.run", "--nproc_per_node=2", "--master_port=29533",
           "-m", "spikevla_cli", "finetune", "train.max_steps=2", *SMALL, f"hydra.run.dir={tmp_path / 'run'}",
           f"tracking.uri=sqlite:///{tmp_path / 'mlruns.db'}"]  # fmt: skip
    res = subprocess.run(cmd, cwd=REPO, env=env, capture_output=True, text=True, timeout=900)
    assert res.returncode == 0, res.stderr[-3000:]
    assert (tmp_path / "run" / "vla" / "vla.json").is_file()
    state = json.loads((tmp_path / "run" / "checkpoints" / "checkpoint-2" / "trainer_state.json").read_text())
    assert state["global_step"] == 2 and state["train_batch_size"] == 4
    client = MlflowClient(f"sqlite:///{tmp_path / 'mlruns.db'}")
    runs = client.search_runs([client.get_experiment_by_name("spikevla-finetune").experiment_id])
    assert len(runs) == 1 and runs[0].info.status == "FINISHED"
