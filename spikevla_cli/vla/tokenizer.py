"""Tokenizers: the checkpoint's own at full scale; at the embedded default a BPE trained here.

The embedded tokenizer is a ``tokenizers`` BPE trained on the training instructions, the prompt and every
action sentence, wrapped as a ``PreTrainedTokenizerFast`` and saved with the checkpoint (``tokenizer/``).
Its pre-tokenizer does not split at spaces (``Metaspace(split=False)``), so merges may span words up to
``max_token_length`` characters: the fixed prompt and the templated instructions compress to a few tokens
each, which keeps sequences short on a CPU. Nothing is downloaded.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING

from spikevla_cli.errors import SpikevlaError

if TYPE_CHECKING:
    from transformers import PreTrainedTokenizerBase, PreTrainedTokenizerFast

SPECIALS = {"bos_token": "<s>", "eos_token": "</s>", "pad_token": "<pad>", "unk_token": "<unk>"}


def train_tokenizer(
    texts: Iterable[str], vocab_size: int = 2048, max_token_length: int = 16
) -> PreTrainedTokenizerFast:
    """A BPE ``PreTrainedTokenizerFast`` trained on ``texts`` (deterministic for the same texts)."""
    from tokenizers import Tokenizer, models, pre_tokenizers, trainers
    from transformers import PreTrainedTokenizerFast

    tok = Tokenizer(models.BPE(unk_token=SPECIALS["unk_token"]))
    tok.pre_tokenizer = pre_tokenizers.Metaspace(prepend_scheme="always", split=False)
    tok.decoder = _space_decoder()
    trainer = trainers.BpeTrainer(
        vocab_size=int(vocab_size),
        special_tokens=list(SPECIALS.values()),
        max_token_length=int(max_token_length),
        show_progress=False,
    )
    tok.train_from_iterator(list(texts), trainer=trainer)
    return PreTrainedTokenizerFast(tokenizer_object=tok, **SPECIALS)


def _space_decoder():
    """``▁`` -> space in every token. tokenizers' Metaspace decoder drops *every* ``▁`` of the first token (not
    only the leading one), so with multi-word tokens "▁The▁next▁action▁is▁" + "stop." decoded to
    "Thenextactionisstop.", which the action parser cannot read. Here: replace, join, strip the one leading
    space of the whole text (Strip alone would strip every token's)."""
    from tokenizers import decoders

    return decoders.Sequence([decoders.Replace("▁", " "), decoders.Fuse(), decoders.Strip(" ", 1, 0)])


def repair_decoder(tok: PreTrainedTokenizerBase) -> PreTrainedTokenizerBase:
    """Give a tokenizer saved with the Metaspace(split=False) decoder (checkpoints before 2026-12-17) the
    space-preserving one; any other tokenizer is returned unchanged."""
    backend = getattr(tok, "backend_tokenizer", None)
    dec = None if backend is None else backend.decoder
    if dec is not None and type(dec).__name__ == "Metaspace" and not getattr(dec, "split", True):
        backend.decoder = _space_decoder()
    return tok


def load_tokenizer(path: str | Path, key: str = "agent.checkpoint") -> PreTrainedTokenizerBase:
    """A saved tokenizer directory or HF id (``AutoTokenizer``); a missing one is a one-line error."""
    from transformers import AutoTokenizer

    try:
        tok = AutoTokenizer.from_pretrained(str(path))
    except (OSError, ValueError) as e:
        raise SpikevlaError(f"{key}={path}: cannot load a tokenizer ({str(e).splitlines()[0]})") from None
    if tok.pad_token_id is None:  # Llama-3 has no pad token: pad with EOS (masked out anyway)
        tok.pad_token = tok.eos_token
    return repair_decoder(tok)
