"""Checkpoints are data: only allow-listed actor classes are built; metadata and weights are checked first."""

from __future__ import annotations

from pathlib import Path

import pytest
import torch
from hydra import compose, initialize_config_module
from hydra.core.global_hydra import GlobalHydra

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.models import policy_io

REPO = Path(__file__).resolve().parents[2]
SHIPPED = REPO / "data" / "checkpoints" / "ann_go2_flat.pt"
CALLED: list[str] = []


class Trap:
    """What a crafted checkpoint would like to run: records that it was constructed."""

    def __init__(self, *args, **kwargs) -> None:
        CALLED.append("Trap")


def _ckpt(**actor) -> dict:
    ckpt = torch.load(SHIPPED, weights_only=True)
    ckpt["infos"]["spikevla"]["actor"].update(actor)
    return ckpt


@pytest.mark.parametrize("name", [f"{__name__}:Trap", "builtins:print", "os:system", "MLPModel "])
def test_a_checkpoint_cannot_name_a_class_outside_the_allow_list(name: str, capsys) -> None:
    CALLED.clear()
    with pytest.raises(SpikevlaError, match="is not an allowed policy class") as err:
        policy_io.build_actor(_ckpt(class_name=name), env=None, where="checkpoint=x.pt")
    assert CALLED == [] and capsys.readouterr().out == ""  # nothing was imported or called
    assert str(err.value).startswith("checkpoint=x.pt: infos.spikevla.actor.class_name=")


def test_every_policy_config_names_an_allowed_class() -> None:
    for policy in ("spike_a", "ann"):
        GlobalHydra.instance().clear()
        with initialize_config_module("spikevla_cli.conf", version_base="1.3"):
            cfg = compose("train_policy", overrides=[f"policy={policy}"])
        cls = policy_io.actor_class(str(cfg.policy.class_name), "policy.class_name")
        assert policy_io.ACTOR_CLASSES[str(cfg.policy.class_name)] == policy_io.POLICY_ACTORS[policy]
        assert isinstance(cls, type)


@pytest.mark.parametrize(
    ("edit", "match"),
    [
        (lambda c, m: m.pop("env"), "infos.spikevla.env is missing"),
        (lambda c, m: m["policy"].update(name="gpt"), "infos.spikevla.policy.name=gpt"),
        (lambda c, m: m["policy"].update(name="spike_a"), "policy spike_a does not use actor class MLPModel"),
        (
            lambda c, m: next(iter(c["actor_state_dict"].values())).fill_(float("nan")),
            "holds NaN or inf weights",
        ),
        (lambda c, m: c["actor_state_dict"].update(x="not a tensor"), "actor_state_dict.x is not a tensor"),
    ],
)
def test_corrupt_metadata_or_weights_are_one_line_errors(edit, match: str) -> None:
    ckpt = torch.load(SHIPPED, weights_only=True)
    edit(ckpt, ckpt["infos"]["spikevla"])
    with pytest.raises(SpikevlaError, match=match):
        policy_io.check_checkpoint(ckpt, "checkpoint=x.pt")


def test_the_shipped_checkpoint_passes_and_errors_name_the_key(tmp_path: Path) -> None:
    assert (
        policy_io.check_checkpoint(torch.load(SHIPPED, weights_only=True), "checkpoint=x")["policy"]["name"]
        == "ann"
    )
    with pytest.raises(SpikevlaError, match=r"^train.teacher=.*nope.pt: file not found$"):
        policy_io.load_checkpoint(tmp_path / "nope.pt", "train.teacher")
    (tmp_path / "junk.pt").write_text("junk")
    with pytest.raises(SpikevlaError, match=r"^train.resume=.*junk.pt: not a loadable torch checkpoint"):
        policy_io.load_checkpoint(tmp_path / "junk.pt", "train.resume")
