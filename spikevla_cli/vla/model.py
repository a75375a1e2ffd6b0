"""The NaVILA-style VLA: HF ``SiglipVisionModel`` -> NaVILA's ``mlp_downsample`` projector -> ``LlamaForCausalLM``.

Shapes: frames ``(N, 3, S, S)`` uint8 -> vision patches ``(N, g*g, C)`` -> projector tokens ``(N, T, D)`` with
``T = ceil(g/2)**2`` (so400m at 384 px: g = 27, padded to 28, T = 196, NaVILA) -> spliced into the LLM input
at the prompt's ``<image>`` sentinels. The checkpoint directory's layout and its checks: ``vla/checkpoint.py``.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import TYPE_CHECKING, Any

import torch
import torch.nn.functional as F
from torch import nn

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla import checkpoint
from spikevla_cli.vla.checkpoint import VLAMeta
from spikevla_cli.vla.frames import preprocess
from spikevla_cli.vla.projector import tokens_per_frame
from spikevla_cli.vla.prompt import IGNORE, IMAGE_ID, answer_ids

if TYPE_CHECKING:
    from transformers import PreTrainedTokenizerBase


class NavilaVLA(nn.Module):
    """Vision tower + projector + causal LM + tokenizer. ``forward`` is the SFT loss; ``answer`` decodes."""

    main_input_name = "input_ids"

    def __init__(
        self,
        vision: nn.Module,
        projector: nn.Module,
        llm: nn.Module,
        tokenizer: PreTrainedTokenizerBase,
        meta: VLAMeta,
    ):
        super().__init__()
        self.vision, self.projector, self.llm = vision, projector, llm
        self.tokenizer, self.meta = tokenizer, meta
        self.tokens_per_frame = tokens_per_frame(meta.image_size, vision.config.patch_size)
        size = vision.config.image_size
        if int(size) != int(meta.image_size):
            raise SpikevlaError(
                f"model.image_size={meta.image_size}: the vision tower takes {size} px frames"
            )
        n_emb = llm.get_input_embeddings().num_embeddings
        if len(tokenizer) > n_emb:
            raise SpikevlaError(f"tokenizer has {len(tokenizer)} tokens but the LLM embeds only {n_emb}")

    @property
    def device(self) -> torch.device:
        return next(self.parameters()).device

    # ---- parts ------------------------------------------------------------------------------------------
    def encode_frames(self, frames: torch.Tensor) -> torch.Tensor:
        """uint8 frames ``(N, H, W, 3)`` -> visual tokens ``(N, T, D)`` (one vision call for all N)."""
        dtype = next(self.vision.parameters()).dtype
        x = preprocess(frames.to(self.device), self.meta.image_size).to(dtype)
        out = self.vision(pixel_values=x, output_hidden_states=self.meta.select_layer != -1)
        feats = (
            out.last_hidden_state
            if self.meta.select_layer == -1
            else out.hidden_states[self.meta.select_layer]
        )
        return self.projector(feats.to(next(self.projector.parameters()).dtype))

    def embed(self, input_ids: torch.Tensor, visual: torch.Tensor) -> torch.Tensor:
        """Token embeddings with every :data:`IMAGE_ID` position replaced, in row-major order, by ``visual``.

        ``input_ids (B, L)`` holds ``F * T`` sentinel positions per row; ``visual (B * F, T, D)``.
        """
        mask = input_ids == IMAGE_ID
        emb = self.llm.get_input_embeddings()(input_ids.clamp(min=0))
        if int(mask.sum()) != visual.shape[0] * visual.shape[1]:
            raise SpikevlaError(
                f"prompt has {int(mask.sum())} image positions but {visual.shape[0]} frames x "
                f"{visual.shape[1]} tokens were given"
            )
        emb = emb.clone()
        emb[mask] = visual.reshape(-1, visual.shape[-1]).to(emb.dtype)
        return emb

    def _base_llm(self):
        return self.llm.get_base_model() if hasattr(self.llm, "get_base_model") else self.llm

    def forward(
        self,
        input_ids: torch.Tensor,
        attention_mask: torch.Tensor,
        pixel_values: torch.Tensor,
        labels: torch.Tensor | None = None,
        kind: torch.Tensor | None = None,
        **_,
    ) -> dict:
        """SFT step: the cross-entropy of the answer tokens only (the LM head runs only where labels are set).

        ``pixel_values (B, F, S, S, 3)`` uint8, ``input_ids/labels (B, L)`` with expanded sentinels, ``kind (B,)``.
        Returns ``loss`` and ``logits (B, 2)`` = [answer exactly right (0/1), action kind] for the eval metrics.
        """
        b, f = pixel_values.shape[:2]
        visual = self.encode_frames(pixel_values.reshape(b * f, *pixel_values.shape[2:]))
        base = self._base_llm()
        hidden = base.model(inputs_embeds=self.embed(input_ids, visual), attention_mask=attention_mask)[0]
        if labels is None:
            return {"logits": base.lm_head(hidden)}
        target = labels[:, 1:]
        sel = target != IGNORE
        logits = base.lm_head(hidden[:, :-1][sel]).float()
        loss = F.cross_entropy(logits, target[sel])
        with torch.no_grad():
            wrong = torch.zeros(b, device=logits.device)
            rows = sel.nonzero()[:, 0]
            wrong.index_add_(0, rows, (logits.argmax(-1) != target[sel]).float())
            k = kind.float() if kind is not None else torch.full((b,), -1.0, device=logits.device)
            stats = torch.stack([(wrong == 0).float(), k.to(logits.device)], dim=1)
        return {"loss": loss, "logits": stats}

    def expand(self, ids: list[int]) -> list[int]:
        """Each :data:`IMAGE_ID` repeated ``tokens_per_frame`` times (the LLM's actual positions)."""
        out: list[int] = []
        for i in ids:
            out.extend([IMAGE_ID] * self.tokens_per_frame if i == IMAGE_ID else [i])
        return out

    @functools.cached_property
    def stop_branch(self) -> tuple[list[int], int]:
        """:func:`stop_branch` of this model's tokenizer (tokenized on first use)."""
        return stop_branch(self.tokenizer)

    @torch.no_grad()
    def answer(self, ids: list[int], visual: torch.Tensor, stop_bias: float = 0.0) -> str:
        """Greedy decoding (NaVILA: temperature 0) of the answer for prompt ``ids`` and ``visual (F, T, D)``.

        ``stop_bias`` is added to the logit of the stop answer's token at the position where the stop sentence
        leaves every other action sentence (:func:`stop_branch`), and only when the answer decoded so far is
        the stop sentence's prefix: < 0 makes the model stop less often, 0 is plain greedy decoding.
        """
        import inspect

        x = torch.tensor([self.expand(ids)], device=self.device)
        emb = self.embed(x, visual)
        # transformers >= 5.2 names the KV cache `cache` (before: `past_key_values`)
        key = "cache" if "cache" in inspect.signature(self.llm.forward).parameters else "past_key_values"
        # a Spike-L LLM takes the visual-token mask (each token's salient channel set); decoded tokens are text
        extra = {"modality_mask": x == IMAGE_ID} if hasattr(self.llm, "spike_l_config") else {}
        out = self.llm(inputs_embeds=emb, use_cache=True, logits_to_keep=1, **extra)
        eos, new = self.tokenizer.eos_token_id, []
        prefix, stop_tok = self.stop_branch if stop_bias else ([], -1)
        for _ in range(self.meta.max_new_tokens):
            logits = out.logits[0, -1]
            if stop_bias and new == prefix:
                logits = logits.clone()
                logits[stop_tok] += stop_bias
            nxt = int(logits.argmax())
            if nxt == eos:
                break
            new.append(nxt)
            step = torch.tensor([[nxt]], device=self.device)
            kv = out.cache if key == "cache" else out.past_key_values
            out = self.llm(input_ids=step, use_cache=True, logits_to_keep=1, **{key: kv})
        return self.tokenizer.decode(new, skip_special_tokens=True)

    # ---- gradient checkpointing (called by HF Trainer) -----------------------------------------------------
    def activation_checkpointing_enable(
        self, activation_checkpointing_kwargs: dict[str, Any] | None = None, **kw
    ) -> None:
        kwargs = activation_checkpointing_kwargs or {"use_reentrant": False}
        for m in (self.vision, self.llm):
            if hasattr(m, "activation_checkpointing_enable"):
                m.activation_checkpointing_enable(activation_checkpointing_kwargs=kwargs, **kw)
            else:  # transformers < 5.2
                m.gradient_checkpointing_enable(gradient_checkpointing_kwargs=kwargs)

    gradient_checkpointing_enable = activation_checkpointing_enable

    # ---- persistence --------------------------------------------------------------------------------------
    def save_pretrained(self, out_dir: str | Path, llm_dtype: torch.dtype | None = None) -> Path:
        """Write the checkpoint directory (:func:`spikevla_cli.vla.checkpoint.save`; LoRA merged first)."""
        return checkpoint.save(self, out_dir, llm_dtype)

    @classmethod
    def from_pretrained(
        cls, path: str | Path, device: str | torch.device = "cpu", dtype: torch.dtype = torch.float32,
        key: str = "agent.checkpoint",
    ) -> NavilaVLA:  # fmt: skip
        """Load a checkpoint directory (:func:`spikevla_cli.vla.checkpoint.load`); bad files are one-line errors."""
        return checkpoint.load(cls, path, device, dtype, key)


def stop_branch(tokenizer: PreTrainedTokenizerBase) -> tuple[list[int], int]:
    """(prefix, token): the answer tokens the stop sentence shares with other action sentences, and its first
    token that no other action sentence has at that position (where greedy decoding chooses to stop).

    Embedded tokenizer: every action sentence is one token, so the prefix is empty; Llama's: "The next action
    is" is shared and " stop" is the token.
    """
    from spikevla_cli.vla.actions import ALL_ACTIONS

    sentences = [answer_ids(tokenizer, a.text())[:-1] for a in ALL_ACTIONS]
    stop, others = sentences[0], sentences[1:]
    for i, tok in enumerate(stop):
        if not any(o[: i + 1] == stop[: i + 1] for o in others):
            return stop[:i], tok
    raise SpikevlaError("tokenizer: the stop answer is a prefix of another action sentence")
