"""Config flattening respects MLflow's limits; git provenance is read."""

from __future__ import annotations

import subprocess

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


def test_git_state_reads_commit_and_dirty_flag(tmp_path) -> None:
    def git(*args: str) -> str:
        res = subprocess.run(["git", "-C", str(tmp_path), *args], capture_output=True, text=True, check=True)
        return res.stdout.strip()

    git("init", "-q")
    (tmp_path / "f.txt").write_text("a")
    git("add", "f.txt")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "x")
    head = git("rev-parse", "HEAD")
    assert git_state(tmp_path) == {"git.commit": head, "git.dirty": "false", "mlflow.source.git.commit": head}
    (tmp_path / "f.txt").write_text("b")  # a tracked file changed
    assert git_state(tmp_path)["git.dirty"] == "true"
    (tmp_path / "f.txt").write_text("a")
    (tmp_path / "new.txt").write_text("untracked files do not make a checkout dirty")
    assert git_state(tmp_path)["git.dirty"] == "false"
