"""``agent=vla``: the fine-tuned VLA in closed loop (discrete VLN-CE actions or, in legged mode, the Go2).

Per step: the new RGB frame is resized and appended to the episode's history. When no primitive is queued the
VLA is queried with NaVILA's layout (7 linspace-sampled history frames + the current one, then the prompt);
frame tokens come from a per-episode cache, so each frame goes through the vision tower at most once
(``vision_calls_per_step <= 1``). The answer is parsed into a :class:`~spikevla_cli.vla.actions.NavAction`
whose primitives are queued and drained without re-querying (NaVILA's evaluator). Unparseable answers take
the parser's deterministic fallback and are counted in ``invalid_actions``. ``agent.spiking=true`` evaluates
SpikeVLA (Spike-V tower and/or Spike-L LLM, ``agent.modules``), ``agent.quant`` the INT4 baselines
(vla/spiking/convert.py). Energy per episode by module, ANN and spiking alike: vla/evaluate/meter.py.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import torch

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.actions import STOP, parse_action
from spikevla_cli.vla.frames import visual_tokens
from spikevla_cli.vla.prompt import build_ids, history_indices

if TYPE_CHECKING:
    from spikevla_cli.vla.actions import NavAction
    from spikevla_cli.vln.dataset import VLNEpisode

log = logging.getLogger(__name__)


class VLAAgent:
    """Closed-loop VLA agent. ``instructions='shuffled'``: each episode gets another episode's instruction
    (the one ``len(split) // 2`` places further in the split), the ablation that shows the text is read."""

    name = "vla"

    def __init__(self, checkpoint: str, device: str = "cpu", spiking: bool = False, instructions: str = "own",
                 split: str = "val_unseen", torch_threads: int | None = 1, e_mac_pj: float | None = None,
                 e_ac_pj: float | None = None, mac_bits: Sequence[int] | None = None,
                 ac_bits: Sequence[int] | None = None, modules: Sequence[str] = ("vision", "llm"), timesteps: int = 16,
                 spike_l: Mapping | None = None, spike_v: Mapping | None = None, quant: str | None = None,
                 calibration: Mapping | None = None, cache_dir: str | None = None,
                 stop_bias: float = 0.0) -> None:  # fmt: skip
        from spikevla_cli.runtime import resolve_device
        from spikevla_cli.vla.evaluate.meter import VLAMeter
        from spikevla_cli.vla.spiking import convert as sp

        settings = sp.settings(spiking, modules, timesteps, spike_l, spike_v, quant, calibration)
        if instructions not in ("own", "shuffled"):
            raise SpikevlaError(f"agent.instructions={instructions}: choose own or shuffled")
        if not checkpoint:
            raise SpikevlaError("agent.checkpoint=null: give a VLA directory written by spikevla finetune")
        if torch_threads:
            torch.set_num_threads(int(torch_threads))
        from spikevla_cli.vln.benchmark import resolve_path  # cwd first, then the project root

        path = resolve_path(str(checkpoint))
        if not Path(path).is_dir():
            raise SpikevlaError(f"agent.checkpoint={checkpoint}: no such directory")
        if (Path(path) / sp.META).is_file():  # a `spikevla convert target=vla` output: load it as converted
            self.vla = sp.load_converted(path, resolve_device(device), expect=settings)
        else:  # the ANN, its INT4 baseline, or SpikeVLA converted at start-up (or loaded from the cache)
            self.vla = sp.prepare(Path(path), settings, resolve_device(device), cache_dir, split)
        self.settings = settings
        self.stop_bias = float(stop_bias)
        self.meta, self.mode, self.split = self.vla.meta, instructions, str(split)
        self.meter = VLAMeter(self.vla, e_mac_pj, e_ac_pj, mac_bits, ac_bits)
        self.mem_mb = self.meter.mem_mb()
        self._swap: dict[str, str] = {}
        self._black = None
        self.totals = {"vision_calls": 0, "steps": 0, "queries": 0}

    def prepare(self, data_dir: str | Path, scenes_dir: str | Path) -> None:
        """Called by the eval stage: the instruction pool of ``split`` for ``instructions='shuffled'``."""
        if self.mode != "shuffled":
            return
        from spikevla_cli.vln.dataset import load_r2r

        eps, _ = load_r2r(data_dir, self.split)
        n = len(eps)
        if n < 2:
            raise SpikevlaError(f"agent.instructions=shuffled: split {self.split} has fewer than 2 episodes")
        self._swap = {e.episode_id: eps[(i + n // 2) % n].instruction_text for i, e in enumerate(eps)}

    # ---- episode ----------------------------------------------------------------------------------------
    def reset(self, episode: VLNEpisode) -> None:
        text = episode.instruction_text
        if self.mode == "shuffled":
            if episode.episode_id not in self._swap:
                raise SpikevlaError(
                    f"agent.instructions=shuffled: episode {episode.episode_id} not in {self.split}"
                )
            text = self._swap[episode.episode_id]
        self.ids = build_ids(self.vla.tokenizer, self.meta.prompt, text, self.meta.frames)
        self.frames: list[torch.Tensor] = []
        self.tokens: dict[int, torch.Tensor] = {}
        self.queue: list[int] = []
        self.stats = {"invalid_actions": 0, "vision_calls": 0, "steps": 0, "queries": 0}
        self.meter.reset()
        self.last_text = ""

    def act(self, observations: dict) -> int:
        from spikevla_cli.vla.frames import resize_uint8

        if "rgb" not in observations:
            raise SpikevlaError("agent=vla: the backend gives no rgb observation (set backend.render=true)")
        self.frames.append(resize_uint8(observations["rgb"], self.meta.image_size))
        self.stats["steps"] += 1
        if not self.queue:
            action = self._query()
            self.queue = list(action.primitives)
        return self.queue.pop(0) if self.queue else STOP

    def _query(self) -> NavAction:
        cur = len(self.frames) - 1
        idx = history_indices(cur, self.meta.frames) + [cur]
        with torch.no_grad():  # in closed loop one tower call per query: only the current frame is new
            visual, calls = visual_tokens(
                idx, self.frames, self.tokens, self.meter.encode, self._black_tokens
            )
        self.stats["vision_calls"] += calls
        text = self.meter.answer(self.ids, visual, self.stop_bias)
        self.stats["queries"] += 1
        action = parse_action(text)
        self.last_text = text
        if not action.valid:
            self.stats["invalid_actions"] += 1
        return action

    def _black_tokens(self) -> torch.Tensor:
        """Tokens of the black padding frame (encoded once, not metered: it is a constant)."""
        if self._black is None:
            s = self.meta.image_size
            self._black = self.vla.encode_frames(torch.zeros(1, s, s, 3, dtype=torch.uint8))[0]
        return self._black

    # ---- energy -----------------------------------------------------------------------------------------
    def episode_energy_j(self) -> float:
        """Inference energy of the episode so far (vision + projector + language; see vla/evaluate/meter.py)."""
        return self.meter.energy()["energy_j"]

    def episode_stats(self) -> dict:
        """Per-episode record fields: ``invalid_actions``, ``vision_calls_per_step``, ``vla_queries``,
        ``energy/{vision,projector,language}_j``, ``ace``, ``firing_rate/{vision,language}`` (spiking modules) and
        ``mem_mb`` (the model as evaluated)."""
        steps = max(1, self.stats["steps"])
        e = self.meter.energy()
        return {"invalid_actions": float(self.stats["invalid_actions"]),
                "vision_calls_per_step": self.stats["vision_calls"] / steps,
                "vla_queries": float(self.stats["queries"]),
                **{k: v for k, v in e.items() if k != "energy_j"}, **self.meter.rates(),
                "mem_mb": self.mem_mb}  # fmt: skip


def llm_macs(llm: torch.nn.Module, tokens: int, past: int = 0) -> int:
    """Dense MACs of a Llama forward over ``tokens`` new positions after ``past`` cached ones, logits for the last.

    Every ``nn.Linear`` of the decoder (q/k/v/o, gate/up/down) per new token, attention ``q k^T`` and ``a v``
    (``2 * layers * tokens * (past + tokens) * hidden``, SDPA counted unmasked as torch's FlopCounter does) and the
    LM head once. Equal to :func:`spikevla_cli.energy.dense_macs` of the same call (tests/vla/evaluate/test_agent.py).
    """
    base = llm.get_base_model() if hasattr(llm, "get_base_model") else llm
    linear = sum(
        m.in_features * m.out_features for m in base.model.modules() if isinstance(m, torch.nn.Linear)
    )
    c = base.config
    attn = (
        2
        * c.num_hidden_layers
        * tokens
        * (past + tokens)
        * c.num_attention_heads
        * (c.hidden_size // c.num_attention_heads)
    )
    return tokens * linear + attn + base.lm_head.in_features * base.lm_head.out_features
