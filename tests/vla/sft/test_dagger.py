"""DAgger: the policy answers as the closed-loop agent would, rollouts execute it and keep the oracle's labels."""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np
import pytest
import torch

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.actions import parse_action
from spikevla_cli.vla.prompt import build_ids, history_indices
from spikevla_cli.vla.sft.cache import build_cache, load_shards, oracle_action, rollout
from spikevla_cli.vla.sft.dagger import DaggerPolicy, fingerprint
from spikevla_cli.vln.dataset import load_r2r
from spikevla_cli.vln.embedded.sim import DiscreteSim, SimConfig

DATA = Path(__file__).resolve().parents[3] / "data" / "vln" / "embedded"


@pytest.fixture(scope="module")
def episode():
    return load_r2r(DATA, "train")[0][0]


def _frames(n: int, size: int = 32) -> list[np.ndarray]:
    g = np.random.default_rng(1)
    return [g.integers(0, 256, (size, size, 3), dtype=np.uint8) for _ in range(n)]


def test_policy_answers_what_the_model_decodes_and_caches_frame_tokens(tiny_vla, tiny_ckpt, episode) -> None:
    policy = DaggerPolicy(tiny_ckpt, frames=4, image_size=32)
    frames, seen, got = _frames(6), [], []
    for f in frames:  # a rollout appends to one list
        seen.append(f)
        got.append(policy(seen, episode))
    ids = build_ids(tiny_vla.tokenizer, tiny_vla.meta.prompt, episode.instruction_text, 4)
    black = tiny_vla.encode_frames(torch.zeros(1, 32, 32, 3, dtype=torch.uint8))[0]
    with torch.no_grad():
        for k, action in enumerate(got):
            idx = history_indices(k, 4) + [k]
            vis = torch.stack([tiny_vla.encode_frames(torch.from_numpy(seen[i])[None])[0] if i >= 0 else black
                               for i in idx])  # fmt: skip
            assert action == parse_action(tiny_vla.answer(ids, vis))
    assert sorted(policy._tokens) == list(range(len(seen)))  # each frame encoded once
    clone = pickle.loads(pickle.dumps(policy))  # a render worker's copy: the path, no model
    assert clone._vla is None and clone(seen, episode) == got[-1]


def test_policy_rejects_a_checkpoint_of_other_frames_or_size(tiny_ckpt, episode) -> None:
    with pytest.raises(SpikevlaError, match=r"^data\.dagger\.policy=.*frames=4.*model\.frames=8"):
        DaggerPolicy(tiny_ckpt, frames=8, image_size=32)(_frames(1), episode)


def test_fingerprint_follows_the_weights(tiny_vla, tmp_path: Path) -> None:
    a = tiny_vla.save_pretrained(tmp_path / "a")
    assert fingerprint(a) == fingerprint(tiny_vla.save_pretrained(tmp_path / "b"))
    with torch.no_grad():
        tiny_vla.projector.fc2.bias.add_(1.0)
    assert fingerprint(tiny_vla.save_pretrained(tmp_path / "c")) != fingerprint(a)
    (a / "vla.json").unlink()
    with pytest.raises(SpikevlaError, match=r"^data\.dagger\.policy=.*missing vla\.json"):
        fingerprint(a)


def test_dagger_rollout_executes_the_policy_and_labels_with_the_oracle(tiny_ckpt, episode, tmp_path) -> None:
    """beta = 1: every move is the model's; each label is the oracle's action at the state actually visited."""
    sim = DiscreteSim(DATA / "scenes", SimConfig(width=48, height=48, shortest_path_sensor=True))
    policy = DaggerPolicy(tiny_ckpt, frames=4, image_size=32)
    frames, samples = rollout(sim, episode, 32, 4, noise=1.0, rng=np.random.default_rng(0), max_steps=8,
                              policy=policy)  # fmt: skip
    # replay the model's moves from the start and ask the oracle at each decision point
    replayed = DaggerPolicy(tiny_ckpt, frames=4, image_size=32)
    sim.reset(episode)
    for k, (idx, label) in enumerate(samples):
        assert label == oracle_action(sim)
        act = replayed(list(frames[: idx[-1] + 1]), episode)
        if act.kind == "stop":
            assert k == len(samples) - 1
            break
        for prim in act.primitives:
            sim.step(prim)
    spec = {"image_size": 32, "frames": 4, "noise": [1.0], "seed": 0, "max_steps": 8, "dagger": "test"}
    dirs = build_cache([episode], lambda: sim, tmp_path, spec, 1, False, policy)  # closes the simulator
    _, smp = load_shards(dirs, 32)
    assert [int(k) for k in smp["kind"]] == [lab.action_id for _, lab in samples]  # the same rollout, cached


def test_a_premature_stop_is_labelled_and_the_rollout_goes_on(episode) -> None:
    """A policy that always stops: ended at once by default; with continue_after_stop every stop is a premature
    one (labelled with the oracle's action), the oracle's action is executed, and the rollout is the oracle's."""
    from spikevla_cli.vla.actions import NavAction

    sim = DiscreteSim(DATA / "scenes", SimConfig(width=48, height=48, shortest_path_sensor=True))

    def always_stop(seen, ep) -> NavAction:
        return NavAction("stop", 0)

    _, ended = rollout(sim, episode, 32, 4, noise=1.0, rng=np.random.default_rng(0), policy=always_stop)
    assert len(ended) == 1 and ended[0][1].kind != "stop"
    frames, went_on = rollout(sim, episode, 32, 4, noise=1.0, rng=np.random.default_rng(0), policy=always_stop,
                              continue_after_stop=True)  # fmt: skip
    # noise 0 with a policy: the policy is never asked, every move is the oracle's (the simulator's oracle path)
    clean = rollout(sim, episode, 32, 4, noise=0.0, rng=np.random.default_rng(0), policy=always_stop)[1]
    assert [lab for _, lab in went_on] == [lab for _, lab in clean]  # the oracle's own path, label for label
    assert went_on[-1][1].kind == "stop" and len(went_on) > 1 and len(frames) == went_on[-1][0][-1] + 1


def test_a_list_of_policies_aggregates_every_rounds_rollouts(tiny_vla, tiny_ckpt, tmp_path) -> None:
    """data.dagger.policy=[round 0, round 1]: one job per policy and episode group, each under its own
    fingerprint (so an earlier round's cached rollouts keep their key); one path is the single-round case."""
    from types import SimpleNamespace

    from omegaconf import OmegaConf

    from spikevla_cli.vla.sft.corpus import _dagger_jobs, dagger_policies

    other = tiny_vla
    with torch.no_grad():
        other.projector.fc1.weight.add_(1.0)  # another round's weights
    second = other.save_pretrained(tmp_path / "r1")
    eps, _ = load_r2r(DATA, "train")
    groups = SimpleNamespace(groups=[(DATA, eps[:2]), (tmp_path, eps[2:4])])

    def jobs(policy):
        cfg = OmegaConf.create(
            {
                "model": {"frames": 4, "image_size": 32},
                "data": {
                    "dagger": {
                        "policy": policy,
                        "episodes": 3,
                        "beta": 1.0,
                        "max_steps": 8,
                        "continue_after_stop": True,
                    }
                },
            }
        )
        return _dagger_jobs(cfg, groups)

    one, both = jobs(str(tiny_ckpt)), jobs([str(tiny_ckpt), str(second)])
    assert [len(j[1]) for j in one] == [2, 1]  # the first 3 train episodes, across the groups
    assert [len(j[1]) for j in both] == [2, 1, 2, 1]
    keys = [j[2]["dagger_policy"] for j in both]
    assert keys == [fingerprint(tiny_ckpt)] * 2 + [fingerprint(second)] * 2 and keys[0] != keys[2]
    assert [j[2] for j in one] == [j[2] for j in both[:2]]  # round 0's rollouts: the same cache key as before
    assert (
        dagger_policies(None) == []
        and dagger_policies("a") == ["a"]
        and dagger_policies(["a", "b"]) == ["a", "b"]
    )
