"""Config flattening respects MLflow's limits; git provenance is read."""

from __future__ import annotations

from spikevla_cli.tracking.params import MAX_PARAM_VALUE, chunks, flatten, git_state


def test_flatten_nested_lists_and_empty() -> None:
    flat = flatten({"a": {"b": 1, "c": [1, 2]}, "d": {}, "e": None})
    assert flat == {"a.b": "1", "a.c": "[1, 2]", "d": "{}", "e": "None"}


def test_long_values_are_truncated_to_mlflow_limit() -> None:
    flat = flatten({"k": "x" * 10_000})
    assert len(flat["k"]) == MAX_PARAM_VALUE and flat["k"].endswith("...")


def test_chunks_cover_everything_in_order() -> None:
    parts = list(chunks(list(range(250)), 100))
    assert [len(p) for p in parts] == [100, 100, 50] and sum(parts, []) == list(range(250))


def test_git_state_has_commit_and_dirty_flag() -> None:
    state = git_state()
    assert set(state) >= {"git.commit", "git.dirty"}
    assert state["git.dirty"] in ("true", "false", "unknown")
