"""The tiny generated benchmark of tests/vln, for the agents that learn from a split."""

from tests.vln.conftest import tiny_bench  # noqa: F401 - re-exported fixture
