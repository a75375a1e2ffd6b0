"""Baseline agents: VLN-CE random-agent probabilities, determinism per episode, forward-then-stop, oracle."""

from __future__ import annotations

import numpy as np
import pytest
from omegaconf import OmegaConf

from spikevla_cli.agents import build_agent
from spikevla_cli.agents.baselines import ForwardAgent, OracleAgent, RandomAgent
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
