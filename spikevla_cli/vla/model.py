"""The NaVILA-style VLA: HF ``SiglipVisionModel`` -> NaVILA's ``mlp_downsample`` projector -> ``LlamaForCausalLM``.

A checkpoint directory (``save_pretrained``/``from_pretrained``, safetensors, no remote code)::

    vla.json                 frames, image size, prompt, vision layer, projector sizes
    vision/                  SiglipVisionModel.save_pretrained
    projector.safetensors    MlpDownsampleProjector weights
    llm/                     LlamaForCausalLM.save_pretrained (LoRA merged)
    tokenizer/               the tokenizer (trained here at the embedded default, the LLM's own at full scale)

Shapes: frames ``(N, 3, S, S)`` uint8 -> vision patches ``(N, g*g, C)`` -> projector tokens ``(N, T, D)`` with
``T = ceil(g/2)**2`` (so400m at 384 px: g = 27, padded to 28, T = 196, NaVILA) -> spliced into the LLM input
at the prompt's ``<image>`` sentinels.
"""

from __future__ import annotations

import contextlib
import functools
import json
import math
from collections.abc import Iterator
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import torch
import torch.nn.functional as F
from torch import nn

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.frames import preprocess
from spikevla_cli.vla.prompt import IGNORE, IMAGE_ID, NAVILA_PROMPT, answer_ids

if TYPE_CHECKING:
    from transformers import PreTrainedTokenizerBase


@dataclass
class VLAMeta:
    """What ``vla.json`` holds besides the sub-models' own configs."""

    frames: int = 8  # history + current (NaVILA num_video_frames)
    image_size: int = 64
    prompt: str = NAVILA_PROMPT
    select_layer: int = -1  # vision hidden state fed to the projector (NaVILA: -2)
    vision_hidden: int = 256
    llm_hidden: int = 256
    max_new_tokens: int = 16  # greedy decoding budget for one answer


@contextlib.contextmanager
def _no_progress_bar() -> Iterator[None]:
    from transformers.utils import logging as hf_logging

    was = hf_logging.is_progress_bar_enabled()
    hf_logging.disable_progress_bar()
    try:
        yield
    finally:
        if was:
            hf_logging.enable_progress_bar()


def _check_meta(meta: VLAMeta, where: str) -> None:
    """Types and ranges of ``vla.json`` (a file is data: a wrong field is a one-line error, not a crash later)."""
    for name in ("frames", "image_size", "vision_hidden", "llm_hidden", "max_new_tokens"):
        v = getattr(meta, name)
        if isinstance(v, bool) or not isinstance(v, int) or v < 1:
            raise SpikevlaError(f"{where} {name}={v!r}: expected a positive integer")
    if isinstance(meta.select_layer, bool) or not isinstance(meta.select_layer, int):
        raise SpikevlaError(f"{where} select_layer={meta.select_layer!r}: expected an integer")
    p = meta.prompt
    if not isinstance(p, str) or p.count("<image>") != 1 or "{history}" not in p or "{instruction}" not in p:
        raise SpikevlaError(f"{where} prompt: needs {{history}}, one <image> and {{instruction}}")


class MlpDownsampleProjector(nn.Module):
    """NaVILA's ``mlp_downsample``: pad the g x g patch grid to even, fold 2x2 patches into channels,
    LayerNorm(4C) -> Linear(4C, D) -> GELU -> Linear(D, D). ``(N, g*g, C) -> (N, ceil(g/2)**2, D)``."""

    def __init__(self, vision_hidden: int, llm_hidden: int):
        super().__init__()
        self.norm = nn.LayerNorm(4 * vision_hidden)
        self.fc1 = nn.Linear(4 * vision_hidden, llm_hidden)
        self.fc2 = nn.Linear(llm_hidden, llm_hidden)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        n, p, c = x.shape
        g = math.isqrt(p)
        if g * g != p:
            raise SpikevlaError(f"projector: {p} patches do not form a square grid")
        x = x.view(n, g, g, c)
        if g % 2:  # NaVILA pads 27 -> 28
            x = F.pad(x, (0, 0, 0, 1, 0, 1))
            g += 1
        x = x.view(n, g // 2, 2, g // 2, 2, c).permute(0, 1, 3, 2, 4, 5).reshape(n, (g // 2) ** 2, 4 * c)
        return self.fc2(F.gelu(self.fc1(self.norm(x))))


def _dtype_kw(dtype: torch.dtype) -> dict:
    import transformers

    # transformers 5 renamed from_pretrained's torch_dtype -> dtype
    return {"dtype" if int(transformers.__version__.split(".")[0]) >= 5 else "torch_dtype": dtype}


def tokens_per_frame(image_size: int, patch_size: int) -> int:
    """Projector tokens per frame (the patch conv floors: 384 px / 14 -> 27); raises below one patch."""
    g = image_size // patch_size
    if g < 1:
        raise SpikevlaError(f"model.image_size={image_size}: smaller than one {patch_size} px patch")
    return ((g + 1) // 2) ** 2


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
        """Write the checkpoint directory (LoRA adapters merged into the LLM first).

        ``llm_dtype`` (e.g. ``torch.float16``) stores the LLM's floating-point weights in that dtype, halving the
        largest file; the live model is not changed, and :meth:`from_pretrained` casts to its ``dtype`` on load.
        """
        from safetensors.torch import save_file

        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        llm = self.llm.merge_and_unload() if hasattr(self.llm, "merge_and_unload") else self.llm
        self.vision.save_pretrained(out / "vision")
        if llm_dtype is None:
            llm.save_pretrained(out / "llm")
        else:  # a cast state dict, one cast per storage so tied weights stay tied; config.json gets the dtype
            cast: dict[int, torch.Tensor] = {}
            sd = {}
            for k, v in llm.state_dict().items():
                if v.is_floating_point() and v.data_ptr() not in cast:
                    cast[v.data_ptr()] = v.to(llm_dtype)
                sd[k] = cast[v.data_ptr()] if v.is_floating_point() else v
            llm.save_pretrained(out / "llm", state_dict=sd)
            conf = out / "llm" / "config.json"  # HF writes the live model's dtype
            conf.write_text(json.dumps({**json.loads(conf.read_text()), "dtype": str(llm_dtype).split(".")[-1]},
                                       indent=2) + "\n")  # fmt: skip
        self.tokenizer.save_pretrained(out / "tokenizer")
        save_file(
            {k: v.contiguous() for k, v in self.projector.state_dict().items()}, out / "projector.safetensors"
        )
        (out / "vla.json").write_text(json.dumps(asdict(self.meta), indent=1))
        return out

    @classmethod
    def from_pretrained(
        cls, path: str | Path, device: str | torch.device = "cpu", dtype: torch.dtype = torch.float32,
        key: str = "agent.checkpoint",
    ) -> NavilaVLA:  # fmt: skip
        """Load a checkpoint directory written by :meth:`save_pretrained`; missing files are one-line errors."""
        from safetensors.torch import load_file
        from transformers import LlamaForCausalLM, SiglipVisionModel

        from spikevla_cli.vla.tokenizer import load_tokenizer

        root = Path(path).expanduser()
        need = ["vla.json", "projector.safetensors", "vision/config.json", "llm/config.json", "tokenizer"]
        for rel in need:
            if not (root / rel).exists():
                raise SpikevlaError(
                    f"{key}={path}: missing {rel} (not a VLA checkpoint from spikevla finetune)"
                )
        try:
            meta = VLAMeta(**json.loads((root / "vla.json").read_text()))
        except (TypeError, json.JSONDecodeError) as e:
            raise SpikevlaError(f"{key}={path}: vla.json is malformed ({e})") from None
        _check_meta(meta, f"{key}={path}: vla.json")
        kw = _dtype_kw(dtype)
        parts = {}
        for name, loader in (("vision", SiglipVisionModel), ("llm", LlamaForCausalLM)):
            try:
                with _no_progress_bar():  # a tiny local checkpoint: no "Loading weights" bar before an error
                    parts[name] = loader.from_pretrained(root / name, attn_implementation="sdpa", **kw)
            except Exception as e:  # noqa: BLE001 - a file is data: any parse failure is this one-line error
                why = str(e).splitlines()[0][:200] if str(e) else type(e).__name__
                raise SpikevlaError(f"{key}={path}: cannot load {name}/ ({why})") from None
        vision, llm = _own_aligned(parts["vision"]), _own_aligned(parts["llm"])
        proj = MlpDownsampleProjector(meta.vision_hidden, meta.llm_hidden)
        try:
            proj.load_state_dict(load_file(root / "projector.safetensors"))
        except RuntimeError as e:
            raise SpikevlaError(
                f"{key}={path}: projector.safetensors does not match vla.json ({str(e).splitlines()[0][:200]})"
            ) from None
        except Exception as e:  # noqa: BLE001 - safetensors raises its own SafetensorError for a damaged file
            raise SpikevlaError(f"{key}={path}: projector.safetensors is unreadable ({e})") from None
        if int(vision.config.image_size) != meta.image_size:
            raise SpikevlaError(
                f"{key}={path}: vla.json image_size={meta.image_size} but vision/ takes {vision.config.image_size} px"
            )
        n_layers = int(vision.config.num_hidden_layers)
        if not -(n_layers + 1) <= meta.select_layer <= n_layers:
            raise SpikevlaError(
                f"{key}={path}: vla.json select_layer={meta.select_layer} but vision/ has {n_layers} layers"
            )
        for part, module in (("vision", vision), ("projector", proj), ("llm", llm)):
            bad = next((n for n, w in module.state_dict().items() if not torch.isfinite(w).all()), None)
            if bad:
                raise SpikevlaError(f"{key}={path}: {part} weight {bad} is not finite (NaN or inf)")
        try:
            model = cls(vision, proj.to(dtype), llm, load_tokenizer(root / "tokenizer", key), meta)
        except SpikevlaError as e:  # tokenizer vs LLM, image size vs tower: name the checkpoint
            raise SpikevlaError(f"{key}={path}: {e}") from None
        return model.to(device).eval()


_ALIGN = 64  # bytes: torch's CPU allocator aligns every new tensor to this


def _own_aligned(module: nn.Module) -> nn.Module:
    """Give every CPU tensor of ``module`` that sits at an unaligned address its own aligned copy.

    ``from_pretrained`` can leave weights as views into the safetensors file's buffer at its byte offsets
    (33 of a tiny VLA's tensors were 8 or 56 bytes off). CPU matmul kernels take another summation order on
    unaligned operands, so a reloaded model's logits differed from the same weights in memory by 3e-8 (seen on an
    AMD EPYC): enough to flip a closed-loop argmax between runs of one checkpoint. Aligned tensors are untouched.
    """
    for t in [*module.parameters(), *module.buffers()]:
        if t.device.type == "cpu" and t.data_ptr() % _ALIGN:
            t.data = t.data.clone()
    return module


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
