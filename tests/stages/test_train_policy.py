"""`spikevla train-policy`: a few PPO iterations on few envs write MLflow metrics and resumable checkpoints."""

from __future__ import annotations

from pathlib import Path

import pytest
import torch
from mlflow.tracking import MlflowClient

from spikevla_cli.tracking.rslrl import mlflow_tag
from tests.conftest import run_cli

TINY = [
    "train.iterations=2",
    "train.num_steps_per_env=8",
    "train.save_interval=1",
    "env.num_envs=4",
    "env.nthread=1",
    "env.episode_length_s=0.1",  # 5-step episodes so per-episode reward terms are logged
    "policy.actor_dims=[16,16]",
    "policy.critic_dims=[32]",
]


def _rundir(overrides: list[str], tmp_path: Path, name: str) -> list[str]:
    """The same overrides with the Hydra run dir moved to tmp_path/name."""
    return [f"hydra.run.dir={tmp_path / name}" if o.startswith("hydra.run.dir=") else o for o in overrides]


def _runs(uri: str):
    client = MlflowClient(uri)
    exp = client.get_experiment_by_name("spikevla-train-policy")
    return client, client.search_runs([exp.experiment_id], order_by=["attributes.start_time ASC"])


def test_mlflow_tag_mapping() -> None:
    assert mlflow_tag("Train/mean_reward") == "train/mean_reward"
    assert mlflow_tag("Loss/value") == "train/loss/value"
    assert mlflow_tag("reward/tracking_lin_vel") == "train/reward/tracking_lin_vel"
    assert mlflow_tag("Episode/foo") == "train/foo"
    assert mlflow_tag("Train/mean_reward/time") is None


@pytest.mark.parametrize(
    ("policy", "options"),
    [
        ("spike_a", []),
        (
            "spike_a",
            ["policy.readout=rate", "policy.head=tanh", "policy.encoder.lam=1.0", "policy.decoder_init=0.1"],
        ),
        ("ann", []),
    ],
)
def test_few_iterations_log_metrics_and_resume(
    policy: str, options: list[str], cli_overrides: list[str], mlflow_uri: str, tmp_path: Path
):
    TINY_P = [*TINY, *options]  # noqa: N806
    assert run_cli(["train-policy", f"policy={policy}", *TINY_P, *cli_overrides]) == 0
    client, runs = _runs(mlflow_uri)
    run = runs[0]
    assert run.info.status == "FINISHED"
    m = run.data.metrics
    for key in ("train/mean_reward", "train/mean_episode_length", "train/loss/surrogate", "train/perf/collection_time",
                "train/reward/tracking_lin_vel", "train/reward/orientation", "train/metrics/lin_vel_error"):  # fmt: skip
        assert key in m, key
    hist = client.get_metric_history(run.info.run_id, "train/loss/value")
    assert sorted(h.step for h in hist) == [0, 1]
    ckpt_dir = tmp_path / "run" / "checkpoints"
    last = ckpt_dir / "last.pt"
    ckpt = torch.load(last, weights_only=True)
    assert ckpt["iter"] == 1 and ckpt["infos"]["spikevla"]["policy"]["name"] == policy
    assert last.stat().st_size < 5 * 2**20
    prov = ckpt["infos"]["spikevla"]["train"]
    assert prov["teacher"] is None and prov["iterations"] == 2 and prov["wall_s"] > 0
    assert isinstance(prov["git_commit"], str) and prov["git_commit"]
    assert "train/command_dependence" in m and m["train/command_dependence"] >= 0

    resumed = _rundir(cli_overrides, tmp_path, "run2")
    assert run_cli(["train-policy", f"policy={policy}", *TINY_P, f"train.resume={last}", *resumed]) == 0
    ckpt2 = torch.load(tmp_path / "run2" / "checkpoints" / "last.pt", weights_only=True)
    assert ckpt2["iter"] == 3  # counter continues: iterations 2 and 3
    prov2 = ckpt2["infos"]["spikevla"]["train"]
    assert (
        prov2["iterations"] == 4 and prov2["wall_s"] > prov["wall_s"] and prov2["resumed_from"] == str(last)
    )
    _, runs = _runs(mlflow_uri)
    steps = {h.step for h in client.get_metric_history(runs[-1].info.run_id, "train/loss/value")}
    assert steps == {2, 3}


@pytest.mark.parametrize(
    "bad",
    ["policy.kernel=mexican_hat", "policy.timesteps=0", "policy.pop_dim=0", "train.iterations=0"],
)
def test_bad_input_exits_2(bad: str, cli_overrides: list[str], capsys) -> None:
    assert run_cli(["train-policy", *TINY, bad, *cli_overrides]) == 2
    err = capsys.readouterr().err
    last = err.strip().splitlines()[-1]  # (mlflow's own INFO lines may precede it)
    assert last.startswith("spikevla train-policy: error:") and bad.split("=")[0] in last
    assert "Traceback" not in err


def test_resume_from_wrong_architecture_or_non_checkpoint(cli_overrides: list[str], tmp_path: Path) -> None:
    assert run_cli(["train-policy", *TINY, *cli_overrides]) == 0
    last = tmp_path / "run" / "checkpoints" / "last.pt"
    other = _rundir(cli_overrides, tmp_path, "run3")
    assert run_cli(["train-policy", *TINY, "policy.actor_dims=[32,16]", f"train.resume={last}", *other]) == 2
    junk = tmp_path / "junk.pt"
    junk.write_text("not a checkpoint")
    assert run_cli(["train-policy", *TINY, f"train.resume={junk}", *other]) == 2


def test_ctrl_c_saves_checkpoint_and_marks_killed(cli_overrides: list[str], mlflow_uri: str, tmp_path: Path,
                                                   monkeypatch) -> None:  # fmt: skip
    from rsl_rl.runners import OnPolicyRunner

    def interrupted_learn(self, *args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(OnPolicyRunner, "learn", interrupted_learn)
    assert run_cli(["train-policy", *TINY, *cli_overrides]) == 130
    assert (tmp_path / "run" / "checkpoints" / "interrupted.pt").is_file()
    _, runs = _runs(mlflow_uri)
    assert runs[0].info.status == "KILLED"


def test_sigterm_takes_the_checkpoint_path(
    cli_overrides: list[str], mlflow_uri: str, tmp_path: Path, monkeypatch, capsys
):
    import os
    import signal

    from rsl_rl.runners import OnPolicyRunner

    def terminated_learn(self, *args, **kwargs):
        os.kill(os.getpid(), signal.SIGTERM)

    before = signal.getsignal(signal.SIGTERM)
    monkeypatch.setattr(OnPolicyRunner, "learn", terminated_learn)
    assert run_cli(["train-policy", *TINY, *cli_overrides]) == 143  # 128 + SIGTERM, as a shell reports it
    ckpt = torch.load(tmp_path / "run" / "checkpoints" / "interrupted.pt", weights_only=True)
    assert ckpt["infos"]["spikevla"]["format"] == "spikevla-policy/1"
    assert signal.getsignal(signal.SIGTERM) is before  # the CLI's and the stage's handlers are both restored
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1] == "spikevla train-policy: interrupted (signal 15, run marked KILLED)"
    _, runs = _runs(mlflow_uri)
    assert runs[0].info.status == "KILLED"


def test_kernel_sweep_runs_one_job_per_kernel(cli_overrides: list[str], mlflow_uri: str) -> None:
    """`spikevla train-policy -m policy.kernel=...` (tab:table6 as a sweep), smoke-sized."""
    assert (
        run_cli(
            ["train-policy", "-m", "policy.kernel=laplacian,imq", "experiment=policy_smoke", *cli_overrides]
        )
        == 0
    )
    client = MlflowClient(mlflow_uri)
    exp = client.get_experiment_by_name("debug")
    runs = [r for r in client.search_runs([exp.experiment_id]) if "policy.kernel" in r.data.params]
    assert sorted(r.data.params["policy.kernel"] for r in runs) == ["imq", "laplacian"]
    assert all(r.info.status == "FINISHED" and "train/loss/value" in r.data.metrics for r in runs)


def test_tracking_errors_never_end_training(tmp_path: Path, monkeypatch) -> None:
    from spikevla_cli.tracking import rslrl

    writer = rslrl.MlflowLogWriter(str(tmp_path), run_id="0", tracking_uri=f"sqlite:///{tmp_path / 'm.db'}")
    calls = []

    def locked(*args, **kwargs):
        calls.append(1)
        raise RuntimeError("database is locked")

    monkeypatch.setattr(writer.run, "log_metrics", locked)
    monkeypatch.setattr(rslrl.time, "sleep", lambda s: None)
    writer.add_scalar("Loss/value", 1.0, 0)
    writer.add_scalar("Loss/value", 2.0, 1)  # step change flushes step 0: fails 3 times, is dropped
    writer.stop()
    assert len(calls) == 6


def _interrupt_on_update(monkeypatch, call: int, how: str) -> None:
    """Interrupt the PPO update of iteration ``call`` (0-based): Ctrl-C inside it, or a SIGTERM sent from it."""
    import os
    import signal

    from rsl_rl.algorithms import PPO

    real, calls = PPO.update, []

    def update(self):
        calls.append(1)
        if len(calls) == call + 1:
            if how == "ctrl_c":
                raise KeyboardInterrupt
            os.kill(os.getpid(), signal.SIGTERM)
        return real(self)

    monkeypatch.setattr(PPO, "update", update)


@pytest.mark.parametrize(("how", "finished"), [("ctrl_c", 4), ("sigterm", 5)])
def test_interrupted_checkpoint_is_the_last_finished_iteration(
    how: str, finished: int, cli_overrides: list[str], mlflow_uri: str, tmp_path: Path, monkeypatch
):
    """save_interval=1, interrupted in iteration 5: Ctrl-C loses iteration 5 (iter=4, model_4's weights),
    SIGTERM lets it finish (iter=5, its updated weights); the resume continues at iter+1, nothing skipped."""
    _interrupt_on_update(monkeypatch, 5, how)
    tiny = [o for o in TINY if not o.startswith("train.iterations")] + ["train.iterations=8"]
    assert run_cli(["train-policy", *tiny, *cli_overrides]) == (
        130 if how == "ctrl_c" else 143
    )  # 128 + signum
    ckpts = tmp_path / "run" / "checkpoints"
    cut = torch.load(ckpts / "interrupted.pt", weights_only=True)
    model4 = torch.load(ckpts / "model_4.pt", weights_only=True)["actor_state_dict"]
    assert cut["iter"] == finished and cut["infos"]["spikevla"]["train"]["iterations"] == finished + 1
    same = all(torch.equal(cut["actor_state_dict"][k], v) for k, v in model4.items())
    assert same == (finished == 4)  # Ctrl-C: exactly model_4's weights; SIGTERM: iteration 5's update is in
    assert not (ckpts / "model_5.pt").exists() or finished == 5
    monkeypatch.undo()
    resumed = _rundir(cli_overrides, tmp_path, "run2")
    tail = [o for o in tiny if not o.startswith("train.iterations")] + ["train.iterations=2"]
    assert run_cli(["train-policy", *tail, f"train.resume={ckpts / 'interrupted.pt'}", *resumed]) == 0
    client, runs = _runs(mlflow_uri)
    steps = sorted(h.step for h in client.get_metric_history(runs[-1].info.run_id, "train/loss/value"))
    assert steps == [finished + 1, finished + 2]


@pytest.mark.parametrize(
    ("preset", "key", "values"),
    [
        ("T", "policy.timesteps", "2,3,5"),
        ("P", "policy.pop_dim", "2,3,5"),
        ("kernels", "policy.kernel", "laplacian,gaussian,triangular,imq"),
        ("actor", "policy.actor_dims", "[128,128],[256,128],[256,256]"),
        ("critic", "policy.critic_dims", "[512,256,128],[512,256,256],[256,256,128]"),
    ],
)
def test_paper_ablation_presets_sweep_the_paper_values(preset: str, key: str, values: str) -> None:
    from hydra import compose, initialize_config_module
    from hydra.core.global_hydra import GlobalHydra

    GlobalHydra.instance().clear()
    with initialize_config_module("spikevla_cli.conf", version_base="1.3"):
        cfg = compose("train_policy", [f"experiment=paper_spike_a_{preset}"], return_hydra_config=True)
    GlobalHydra.instance().clear()
    assert cfg.hydra.sweeper.params[key] == values
    # everything the paper fixes stays at its baseline unless swept
    base = {"policy.timesteps": 3, "policy.pop_dim": 5, "policy.kernel": "laplacian"}
    for k, v in base.items():
        if k != key:
            assert cfg.policy[k.split(".")[1]] == v
    assert list(cfg.policy.actor_dims) == [128, 128] and list(cfg.policy.critic_dims) == [512, 256, 128]
