"""agent=blind_prior: learns goal statistics from train, ignores the instruction, walks to its guess and stops."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest

from spikevla_cli.agents.blind_prior import BlindPriorAgent, GoalPrior
from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.dataset import load_r2r
from spikevla_cli.vln.embedded.house import House
from spikevla_cli.vln.embedded.sim import DiscreteSim, SimConfig, resolve_scene
from spikevla_cli.vln.evaluator import evaluate
from spikevla_cli.vln.frames import to_plan


def test_prior_counts_what_the_train_split_holds(tiny_bench: Path) -> None:
    eps, _ = load_r2r(tiny_bench, "train")
    houses = {e.scene_id: House.load(resolve_scene(tiny_bench / "scenes", e.scene_id)[1]) for e in eps}
    p = GoalPrior(eps, houses, at_furniture=1.3)
    kinds = [houses[e.scene_id].room_at(*to_plan(e.goal_position)).kind for e in eps]
    assert sum(p.rooms.values()) == len(eps) and p.rooms[kinds[0]] == kinds.count(kinds[0])
    d = int(eps[0].info["geodesic_distance"])
    assert p.weight(kinds[0], None, d + 0.5, False) > p.weight(kinds[0], None, 40.0, False)


def test_never_reads_the_instruction_and_stops_at_its_guess(tiny_bench: Path, tmp_path: Path) -> None:
    eps, _ = load_r2r(tiny_bench, "val_unseen")
    with pytest.raises(SpikevlaError, match="agent=blind_prior: prepare"):
        BlindPriorAgent().reset(eps[0])
    agent = BlindPriorAgent()
    agent.prepare(tiny_bench, tiny_bench / "scenes")
    sim = DiscreteSim(tiny_bench / "scenes", SimConfig(render=False))
    recs, _ = evaluate(sim, agent, eps, tmp_path / "a.jsonl", progress=False)
    scrambled = copy.deepcopy(eps)
    for e in scrambled:  # another instruction entirely: the same actions
        e.instruction = {"instruction_text": "turn around and stop", "instruction_tokens": [0] * 200}
    again, _ = evaluate(sim, agent, scrambled, tmp_path / "b.jsonl", progress=False)
    assert [r["actions"] for r in recs] == [r["actions"] for r in again]
    for e, r in zip(eps, recs, strict=True):
        assert r["actions"][-1] == 0 and len(r["actions"]) < 500
        graph = sim.load_scene(e.scene_id).graph
        assert graph.geodesic(to_plan(r["agent_path"][-1]), agent.choose(e)) < 0.5  # stopped at its own guess
