"""`spikevla eval go2`: contract metrics, standing reference, CSV + video artifacts, bad checkpoints."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest
import torch
import yaml
from mlflow.tracking import MlflowClient

from spikevla_cli.envs.gait import clock_dim
from tests.conftest import run_cli

REPO = Path(__file__).resolve().parents[2]
CONTRACT = ("lin_vel_error", "ang_vel_error", "mean_episode_length", "max_episode_length", "mean_reward",
            "fall_rate", "energy_uj", "ace", "mem_mb", "standing_lin_vel_error", "standing_ang_vel_error")  # fmt: skip
TINY_TRAIN = ["train.iterations=1", "train.num_steps_per_env=4", "env.num_envs=2", "env.nthread=1",
              "policy.actor_dims=[16,16]", "policy.critic_dims=[16]"]  # fmt: skip
SHORT = ["eval.episodes=2", "eval.num_envs=2", "eval.env_overrides={episode_length_s:0.2}"]


@pytest.fixture(scope="module")
def tiny_checkpoints(tmp_path_factory) -> dict[str, Path]:
    out = {}
    for policy in ("spike_a", "ann"):
        d = tmp_path_factory.mktemp(policy)
        args = ["train-policy", f"policy={policy}", *TINY_TRAIN, f"tracking.uri=sqlite:///{d / 'm.db'}",
                f"hydra.run.dir={d / 'run'}"]  # fmt: skip
        assert run_cli(args) == 0
        out[policy] = d / "run" / "checkpoints" / "last.pt"
    return out


def _metrics(uri: str) -> tuple[dict, str]:
    client = MlflowClient(uri)
    exp = client.get_experiment_by_name("spikevla-eval-go2")
    run = client.search_runs([exp.experiment_id])[0]
    return run.data.metrics, run.info.run_id


@pytest.mark.parametrize("policy", ["spike_a", "ann"])
def test_eval_contract_metrics_csv_video(policy, tiny_checkpoints, cli_overrides, mlflow_uri, tmp_path):
    args = ["eval", "go2", f"checkpoint={tiny_checkpoints[policy]}", *SHORT, "eval.video=true",
            "eval.video_format=gif", "eval.video_steps=4", "eval.video_size=[48,64]", *cli_overrides]  # fmt: skip
    assert run_cli(args) == 0
    m, run_id = _metrics(mlflow_uri)
    for key in CONTRACT:
        assert key in m, key
    assert m["max_episode_length"] == 10 and 0 < m["mean_episode_length"] <= 10
    assert 0 <= m["fall_rate"] <= 1 and m["energy_uj"] > 0 and m["mem_mb"] > 0
    rows = list(csv.DictReader((tmp_path / "run" / "episodes.csv").open()))
    assert [r["policy"] for r in rows] == ["trained"] * 2 + ["standing"] * 2
    assert (tmp_path / "run" / "episode.gif").stat().st_size > 0
    names = {a.path for a in MlflowClient(mlflow_uri).list_artifacts(run_id)}
    assert {"episodes.csv", "videos"} <= names


def test_navila_commands_use_the_vocabulary(tiny_checkpoints, cli_overrides, mlflow_uri):
    args = [
        "eval",
        "go2",
        f"checkpoint={tiny_checkpoints['ann']}",
        *SHORT,
        "eval.commands=navila",
        "eval.video=false",
    ]
    assert run_cli([*args, *cli_overrides]) == 0
    m, _ = _metrics(mlflow_uri)
    # standing still under NaVILA commands: mean error is at most the largest command magnitude
    assert 0 < m["standing_lin_vel_error"] <= 0.5 + 0.1 and m["standing_ang_vel_error"] <= 0.53 + 0.1


def test_actor_energy_counts_operations_and_prices_them_by_the_preset(
    tiny_checkpoints, cli_overrides, mlflow_uri, tmp_path
):
    """Operation counts do not depend on the price list; energy = MACs * E_MAC + ACs * E_AC of the chosen preset
    (read from conf/energy/, so a stage that ignored `energy=` or hard-coded 4.6 pJ fails). That Spike-A is
    cheaper than its ANN is a claim about the trained actor (slow test on the shipped checkpoints)."""
    got = {}
    for policy, preset in [("ann", "paper"), ("spike_a", "paper"), ("spike_a", "int8_45nm")]:
        over = [f"hydra.run.dir={tmp_path / policy / preset}" if o.startswith("hydra.run.dir") else o
                for o in cli_overrides]  # fmt: skip
        args = ["eval", "go2", f"checkpoint={tiny_checkpoints[policy]}", *SHORT, "eval.video=false",
                f"energy={preset}", *over]  # fmt: skip
        assert run_cli(args) == 0
        client = MlflowClient(mlflow_uri)
        exp = client.get_experiment_by_name("spikevla-eval-go2")
        got[policy, preset] = client.search_runs(
            [exp.experiment_id], order_by=["attributes.start_time DESC"]
        )[0].data.metrics
    price = {
        p: yaml.safe_load((REPO / "conf" / "energy" / f"{p}.yaml").read_text())
        for p in ("paper", "int8_45nm")
    }
    meta = torch.load(tiny_checkpoints["spike_a"], weights_only=True)["infos"]["spikevla"]
    d = 48 + clock_dim(meta["env"])  # observation dims: the paper's 48 + the gait clock's (sin, cos) when on
    ann = got["ann", "paper"]
    assert ann["energy/macs"] == d * 16 + 16 * 16 + 16 * 12 and ann["energy/acs"] == 0  # d->16->16->12 MLP
    assert ann["energy_uj"] == pytest.approx(ann["energy/macs"] * price["paper"]["e_mac_pj"] * 1e-6, rel=1e-9)
    a, b = got["spike_a", "paper"], got["spike_a", "int8_45nm"]
    assert (a["energy/macs"], a["energy/acs"]) == (b["energy/macs"], b["energy/acs"])  # counts ignore prices
    # binary spikes: at most one AC per synapse and step after the dense encoder (T=3, 5d->16->16->120, then the
    # grouped decoder 120->12 with one AC per output spike)
    # dense MACs: 5d receptive fields + 5d lambda scalings (lam=auto != 1) + the membrane readout's 12*10
    assert (a["energy/encoder_macs"], a["energy/readout_macs"]) == (2 * d * 5, 12 * 10)
    assert a["energy/macs"] == 2 * d * 5 + 12 * 10
    # ACs: encoder accumulates (T*240) + resets (<= one per step and neuron), SOPs (<= fan-out of every input
    # neuron at every step) + a bias add per output and step, the readout's time mean and bias adds
    sops = 3 * (5 * d * 16 + 16 * 16 + 16 * 120)
    assert 0 < a["energy/acs"] <= 3 * 5 * d * 2 + sops + 3 * (16 + 16 + 120) + 2 * 120 + 12
    for m, p in [(a, "paper"), (b, "int8_45nm")]:
        expect = (m["energy/macs"] * price[p]["e_mac_pj"] + m["energy/acs"] * price[p]["e_ac_pj"]) * 1e-6
        assert m["energy_uj"] == pytest.approx(expect, rel=1e-9)
    assert b["energy_uj"] < a["energy_uj"]


def test_zero_action_policy_reproduces_the_standing_reference(
    tiny_checkpoints, cli_overrides, mlflow_uri, tmp_path
):
    ckpt = torch.load(tiny_checkpoints["ann"], weights_only=True)
    sd = ckpt["actor_state_dict"]
    last = max(k for k in sd if k.startswith("mlp.") and k.endswith(".weight"))
    sd[last].zero_()
    sd[
        last.replace("weight", "bias")
    ].zero_()  # the action mean is 0 = hold the home pose, like the reference
    zero = tmp_path / "zero.pt"
    torch.save(ckpt, zero)
    assert run_cli(["eval", "go2", f"checkpoint={zero}", *SHORT, "eval.video=false", *cli_overrides]) == 0
    m, _ = _metrics(mlflow_uri)
    assert m["lin_vel_error"] == pytest.approx(m["standing_lin_vel_error"], abs=1e-9)
    assert m["ang_vel_error"] == pytest.approx(m["standing_ang_vel_error"], abs=1e-9)


def test_bad_checkpoints_are_one_line_errors(tiny_checkpoints, cli_overrides, tmp_path, capsys):
    junk = tmp_path / "junk.pt"
    junk.write_text("hello")
    plain = tmp_path / "plain.pt"
    torch.save({"weights": torch.zeros(2)}, plain)
    wrong = tmp_path / "wrong.pt"
    ckpt = torch.load(tiny_checkpoints["spike_a"], weights_only=True)
    ckpt["actor_state_dict"] = {k: v for k, v in ckpt["actor_state_dict"].items() if "fcs.0" not in k}
    torch.save(ckpt, wrong)
    for path, match in [(junk, "not a loadable"), (plain, "not a spikevla policy"), (wrong, "do not match"),
                        (tmp_path / "missing.pt", "not found")]:  # fmt: skip
        assert run_cli(["eval", "go2", f"checkpoint={path}", *SHORT, "eval.video=false", *cli_overrides]) == 2
        err = capsys.readouterr().err
        assert match in err.strip().splitlines()[-1] and "Traceback" not in err
    bad = ["eval", "go2", f"checkpoint={tiny_checkpoints['ann']}", "eval.commands=zigzag", *cli_overrides]
    assert run_cli(bad) == 2


@pytest.mark.slow
@pytest.mark.parametrize("policy", ["spike_a", "ann"])
def test_shipped_checkpoints_meet_the_issue_targets(policy, cli_overrides, mlflow_uri):
    path = REPO / "data" / "checkpoints" / f"{policy}_go2_flat.pt"
    assert path.is_file() and path.stat().st_size <= 5 * 2**20
    args = ["eval", "go2", f"checkpoint={path}", "eval.episodes=16", "eval.video=false", *cli_overrides]
    assert run_cli(args) == 0
    m, _ = _metrics(mlflow_uri)
    assert m["mean_episode_length"] >= 0.95 * m["max_episode_length"]
    assert (
        m["lin_vel_error"] < m["standing_lin_vel_error"] and m["ang_vel_error"] < m["standing_ang_vel_error"]
    )
    if policy == "spike_a":
        assert m["lin_vel_error"] <= 0.35 and m["ang_vel_error"] <= 0.35
        assert m["energy_uj"] < 24064 * 4.6e-6  # the same-size ANN actor: 24,064 MACs


def test_shipped_spike_a_meets_the_targets_on_a_short_case(cli_overrides, mlflow_uri):
    """Fast counterpart of the slow headline test: the shipped Spike-A on 2 envs x 2 s tracks its commands
    within 0.35 and spends less than the dense MACs of the shipped same-size ANN (48->128->128->12), counted
    from that checkpoint's weight shapes and priced from conf/energy/paper.yaml (not a constant here)."""
    args = ["eval", "go2", f"checkpoint={REPO / 'data' / 'checkpoints' / 'spike_a_go2_flat.pt'}", "eval.episodes=2",
            "eval.num_envs=2", "eval.video=false", "eval.env_overrides={episode_length_s:2.0}", *cli_overrides]  # fmt: skip
    assert run_cli(args) == 0
    m, _ = _metrics(mlflow_uri)
    assert m["lin_vel_error"] <= 0.35 and m["ang_vel_error"] <= 0.35
    assert m["lin_vel_error"] < m["standing_lin_vel_error"] and m["fall_rate"] == 0
    ann = torch.load(REPO / "data" / "checkpoints" / "ann_go2_flat.pt", weights_only=True)["actor_state_dict"]
    macs = sum(w.numel() for k, w in ann.items() if k.endswith("weight") and w.dim() == 2)
    e_mac_pj = yaml.safe_load((REPO / "conf" / "energy" / "paper.yaml").read_text())["e_mac_pj"]
    assert macs == 48 * 128 + 128 * 128 + 128 * 12 and m["energy_uj"] < macs * e_mac_pj * 1e-6
