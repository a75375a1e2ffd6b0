"""Baseline agents: VLN-CE random-agent probabilities, determinism per episode, forward-then-stop, the oracle
and the noisy oracle."""

from __future__ import annotations

import numpy as np
import pytest
from omegaconf import OmegaConf

from spikevla_cli.agents import build_agent
from spikevla_cli.agents.baselines import ForwardAgent, NoisyOracleAgent, OracleAgent, RandomAgent
from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.dataset import parse_episode


def _ep(i: int):
    return parse_episode({"episode_id": i, "scene_id": "s", "start_position": [0, 0, 0],
                          "start_rotation": [0, 0, 0, 1], "goals": [{"position": [1, 0, 0]}],
                          "instruction": {"instruction_text": "x"}}, "mem")  # fmt: skip


def test_random_agent_matches_vlnce_probabilities_and_is_reproducible() -> None:
    agent = RandomAgent(seed=0)
    agent.reset(_ep(1))
    acts = np.array([agent.act({}) for _ in range(20000)])
    freq = np.bincount(acts, minlength=4) / len(acts)
    assert freq == pytest.approx([0.02, 0.68, 0.15, 0.15], abs=0.012)
    agent.reset(_ep(5))
    a = [agent.act({}) for _ in range(50)]
    agent.reset(_ep(6))
    agent.reset(_ep(5))
    assert [agent.act({}) for _ in range(50)] == a
    with pytest.raises(SpikevlaError, match="agent.probs"):
        RandomAgent(probs=[0.5, 0.5, 0.5, 0.5])


def test_forward_agent_and_oracle() -> None:
    f = ForwardAgent(forward_steps=3)
    f.reset(_ep(1))
    assert [f.act({}) for _ in range(5)] == [1, 1, 1, 0, 0]
    o = OracleAgent()
    o.reset(_ep(1))
    assert o.act({"shortest_path_sensor": 2}) == 2
    with pytest.raises(SpikevlaError, match="shortest_path_sensor"):
        o.act({"rgb": None})


def test_build_agent_from_config() -> None:
    cfg = OmegaConf.create({"name": "forward", "_target_": "spikevla_cli.agents.baselines.ForwardAgent",
                            "forward_steps": 5})  # fmt: skip
    assert build_agent(cfg).forward_steps == 5
    with pytest.raises(SpikevlaError, match="agent._target_=nope.Missing"):
        build_agent(OmegaConf.create({"_target_": "nope.Missing"}))
    with pytest.raises(SpikevlaError, match="bad agent arguments"):
        build_agent(OmegaConf.create({**cfg, "speed": 3}))


CONF = [[6, 10, 3, 1], [3, 226, 53, 46], [2, 23, 42, 6], [1, 32, 16, 42]]


def _taken(agent, oracle_action: int, n: int) -> np.ndarray:
    return np.array([agent.act({"shortest_path_sensor": oracle_action}) for _ in range(n)])


def test_noisy_oracle_errs_at_its_rate_along_the_confusion_rows() -> None:
    exact = NoisyOracleAgent(CONF, error_rate=0.0)
    exact.reset(_ep(1))
    assert (_taken(exact, 2, 500) == 2).all()
    always = NoisyOracleAgent(CONF, error_rate=1.0, seed=4)
    always.reset(_ep(1))
    got = _taken(always, 1, 20000)
    assert (got != 1).all()  # a mistake is never the oracle's own action
    row = np.array([3, 0, 53, 46]) / 102  # row FORWARD without its diagonal
    assert np.bincount(got, minlength=4) / len(got) == pytest.approx(row, abs=0.012)
    own = NoisyOracleAgent(CONF, error_rate=None)  # each row's own error rate
    assert own.error == pytest.approx([14 / 20, 102 / 328, 31 / 73, 49 / 91])
    own.reset(_ep(2))
    assert (_taken(own, 3, 20000) != 3).mean() == pytest.approx(49 / 91, abs=0.012)
    half = NoisyOracleAgent(CONF, error_rate=0.5, seed=1)
    half.reset(_ep(5))
    a = _taken(half, 0, 50).tolist()
    half.reset(_ep(6))
    half.reset(_ep(5))
    assert _taken(half, 0, 50).tolist() == a  # per-episode stream: resumed runs reproduce


def test_noisy_oracle_refuses_bad_confusions() -> None:
    with pytest.raises(SpikevlaError, match="agent.confusion=.*4x4"):
        NoisyOracleAgent([[1, 2], [3, 4]])
    with pytest.raises(SpikevlaError, match="agent.confusion=.*non-negative"):
        NoisyOracleAgent([[1, -1, 0, 0]] + CONF[1:])
    with pytest.raises(SpikevlaError, match="agent.error_rate=1.5"):
        NoisyOracleAgent(CONF, error_rate=1.5)
    perfect_stop = [[20, 0, 0, 0]] + CONF[1:]
    # a diagonal-only row is fine when it cannot err, but not when every row must
    assert NoisyOracleAgent(perfect_stop).error[0] == 0.0
    with pytest.raises(SpikevlaError, match="cannot err"):
        NoisyOracleAgent(perfect_stop, error_rate=0.1)
