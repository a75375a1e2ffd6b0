"""Rules a plausible bug would break, each on a scripted 1-D corridor (goal at x = 10 m, geodesic = |10 - x|):
success needs STOP *at the end* within 3 m (not "ever within 3 m"), and resume keeps every complete record."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from spikevla_cli.vln.dataset import VLNEpisode
from spikevla_cli.vln.evaluator import evaluate, run_episode
from spikevla_cli.vln.metrics import EpisodeMeasures

GOAL = [10.0, 0.0, 0.0]
STOP, FORWARD, BACK = 0, 1, 2


class Corridor:
    """A VLN env on a line: FORWARD +1 m, BACK -1 m (the scripted agent's only moves), STOP stays."""

    def reset(self, episode: VLNEpisode) -> dict:
        self.x = float(episode.start_position[0])
        return {}

    def step(self, action: int) -> dict:
        self.x += {FORWARD: 1.0, BACK: -1.0}.get(action, 0.0)
        return {}

    @property
    def position(self) -> np.ndarray:
        return np.array([self.x, 0.0, 0.0])

    def geodesic_distance(self, position, goals) -> float:
        return abs(float(goals[0][0]) - float(position[0]))


class Script:
    """Plays a fixed action list; counts the episodes it was reset for."""

    def __init__(self, actions: list[int]) -> None:
        self.actions, self.resets = actions, []

    def reset(self, episode: VLNEpisode) -> None:
        self.resets.append(episode.episode_id)
        self.queue = list(self.actions)

    def act(self, observations: dict) -> int:
        return self.queue.pop(0) if self.queue else STOP


def _episode(i: int = 0) -> VLNEpisode:
    ref = [[float(x), 0.0, 0.0] for x in range(11)]
    return VLNEpisode(str(i), str(i), "corridor", [0.0, 0.0, 0.0], [0, 0, 0, 1], [{"position": GOAL, "radius": 3.0}],
                      {"instruction_text": "walk to the end"}, ref, gt_locations=ref)  # fmt: skip


def _measures(path: list[float], stop: bool) -> dict:
    m = EpisodeMeasures(lambda p: abs(10.0 - p[0]), [[float(x), 0, 0] for x in range(11)])
    m.reset(np.array([path[0], 0, 0]))
    for x in path[1:]:
        m.update(FORWARD, np.array([x, 0, 0]))
    if stop:
        m.update(STOP, np.array([path[-1], 0, 0]))
    return m.result()


def test_reaching_the_goal_walking_away_and_stopping_fails() -> None:
    r = _measures([0, 3, 6, 9, 6, 3], stop=True)  # within 1 m of the goal at x=9, stops 7 m away
    assert r["oracle_success"] == 1.0 and r["success"] == 0.0 and r["spl"] == 0.0 and r["sdtw"] == 0.0
    assert r["ne"] == 7.0


def test_stopping_near_the_goal_succeeds_and_the_radius_is_strict() -> None:
    assert _measures([0, 3, 6, 9], stop=True)["success"] == 1.0
    assert _measures([0, 3, 6, 9], stop=False)["success"] == 0.0  # never called STOP
    assert _measures([0, 3, 6, 7], stop=True)["success"] == 0.0  # exactly 3.0 m: VLN-CE's rule is d < 3
    near = _measures([0, 3, 6, 7.01], stop=True)
    assert near["success"] == 1.0 and near["spl"] == pytest.approx(10.0 / 10.0)  # d0 = 10, L = 7.01 < d0


def test_the_episode_loop_applies_the_same_rule() -> None:
    env, ep = Corridor(), _episode()
    away = run_episode(env, Script([FORWARD] * 9 + [BACK] * 7 + [STOP]), ep, 500, {})
    assert away["oracle_success"] == 1.0 and away["success"] == 0.0 and away["ne"] == 8.0
    there = run_episode(env, Script([FORWARD] * 9 + [STOP]), ep, 500, {})
    assert there["success"] == 1.0 and there["ne"] == 1.0 and there["steps"] == 10
    budget = run_episode(env, Script([FORWARD] * 9), ep, 5, {})  # out of steps before reaching it, no STOP
    assert budget["success"] == 0.0 and budget["steps"] == 5 and budget["ne"] == 5.0


@pytest.mark.parametrize("torn", [False, True], ids=["clean-end", "torn-line-after"])
def test_resume_keeps_the_last_complete_record(tmp_path: Path, torn: bool) -> None:
    """Deterministic: k complete lines (+ maybe a torn one); the rerun evaluates exactly the other episodes."""
    eps = [_episode(i) for i in range(5)]
    out = tmp_path / "episodes.jsonl"
    evaluate(Corridor(), Script([FORWARD] * 9 + [STOP]), eps[:3], out, progress=False)
    before = out.read_text().splitlines()
    if torn:
        with open(out, "a") as f:
            f.write('{"episode_id": "3", "ne": 1.')
    agent = Script([FORWARD] * 9 + [STOP])
    records, _ = evaluate(Corridor(), agent, eps, out, progress=False)
    assert agent.resets == ["3", "4"]  # the last complete line ("2") was reused, not re-run
    lines = out.read_text().splitlines()
    assert lines[:3] == before  # the complete records are untouched, byte for byte
    assert [json.loads(line)["episode_id"] for line in lines] == ["0", "1", "2", "3", "4"]
    assert [r["episode_id"] for r in records] == ["0", "1", "2", "3", "4"]
