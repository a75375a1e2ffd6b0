"""The embedded BPE tokenizer: multi-word tokens decode with their spaces, so every action sentence parses back."""

from __future__ import annotations

import pytest

from spikevla_cli.vla.actions import KINDS, NavAction, parse_action
from spikevla_cli.vla.tokenizer import load_tokenizer, repair_decoder, train_tokenizer

SENTENCES = [NavAction(k, r).text() for k in KINDS for r in ((0,) if k == "stop" else (1, 2, 3))]


@pytest.mark.parametrize("max_token_length", [24, 64])
def test_multi_word_tokens_decode_with_spaces_and_parse(max_token_length: int) -> None:
    tok = train_tokenizer(SENTENCES * 50, vocab_size=400, max_token_length=max_token_length)
    first = tok("The next action is stop.", add_special_tokens=False)["input_ids"]
    assert "▁" in tok.convert_ids_to_tokens(first)[0][1:]  # the first token spans words: the case that broke
    for text in SENTENCES:
        ids = tok(text, add_special_tokens=False)["input_ids"]
        decoded = tok.decode(ids, skip_special_tokens=True)
        assert decoded == text
        assert parse_action(decoded) == parse_action(text) and parse_action(decoded).valid


def test_tokenizer_saved_with_the_metaspace_decoder_is_repaired_on_load(tmp_path) -> None:
    from tokenizers import decoders

    tok = train_tokenizer(SENTENCES * 50, vocab_size=400, max_token_length=64)
    tok.backend_tokenizer.decoder = decoders.Metaspace(prepend_scheme="always", split=False)  # the old files
    ids = tok("The next action is stop.", add_special_tokens=False)["input_ids"]
    assert parse_action(tok.decode(ids, skip_special_tokens=True)).valid is False  # the bug: "...isstop."
    tok.save_pretrained(tmp_path)
    loaded = load_tokenizer(tmp_path)
    assert loaded.decode(ids, skip_special_tokens=True) == "The next action is stop."
    assert repair_decoder(loaded) is loaded
