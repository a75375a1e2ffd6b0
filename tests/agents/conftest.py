"""Fixtures of tests/vla (a tiny random VLA checkpoint) for the VLA agent tests."""

from tests.vla.conftest import tiny_ckpt, tiny_vla, tokenizer  # noqa: F401
