"""Per-episode operation counts, energy, firing rates and memory of the VLA, by module (the same for ANN,
INT4 and SpikeVLA, so their rows compare).

Conventions (energy preset ``paper``: E_MAC for dense ops, E_AC for synaptic operations):
- vision: the ANN tower's MACs (torch FlopCounter: matmuls, convs, attention; E_ANN = E_MAC * FLOPs as the
  paper and ``spikevla convert`` count it), or the Spike-V tower's E_MAC * FLOPs_1 + E_AC * SOPs (layers >= 2);
- projector: always dense: its Linears (FlopCounter) + LayerNorm (2 per element) + GELU (1 per element);
- language: ANN / INT4 (W4A16 keeps the MACs): every block Linear, q k^T and attn v, RMSNorm, rotary, SiLU, the
  gate product, softmax and the LM head as MACs (spikevla_cli.snn.spike_l.stats); Spike-L: the spiking Linears'
  SOPs plus the same dense ops and the units' rescale/zero-point MACs.
Firing rates: vision = SOPs / (T * dense MACs) of the tower (Spike-V's AFR); language = nonzero multi-level
spike tokens / spike slots of the Spike-L units.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import torch

from spikevla_cli.energy import dense_macs, load_preset, memory_mb
from spikevla_cli.vla.spiking.convert import SpikingTower

if TYPE_CHECKING:
    from spikevla_cli.vla.model import NavilaVLA

KEYS = ("vision_macs", "vision_sops", "projector_macs", "language_macs", "language_sops", "language_events",
        "language_slots", "vision_all_sops", "vision_dense")  # fmt: skip


class VLAMeter:
    """Counts what the VLA's tower, projector and LLM do in one episode (``reset`` per episode).

    ``e_mac_pj`` / ``e_ac_pj``: picojoules per MAC / per synaptic operation; ``mac_bits`` / ``ac_bits``: the
    operand widths of ACE (PokeBNN: a MAC weighs i * j); None takes the ``paper`` preset's (conf/energy/paper.yaml).
    """

    def __init__(self, vla: NavilaVLA, e_mac_pj: float | None = None, e_ac_pj: float | None = None,
                 mac_bits: Sequence[int] | None = None, ac_bits: Sequence[int] | None = None) -> None:  # fmt: skip
        paper = load_preset("paper")
        e_mac_pj = paper.e_mac_pj if e_mac_pj is None else e_mac_pj
        e_ac_pj = paper.e_ac_pj if e_ac_pj is None else e_ac_pj
        mac_bits, ac_bits = mac_bits or paper.mac_bits, ac_bits or paper.ac_bits
        self.vla, self.e_mac, self.e_ac = vla, float(e_mac_pj) * 1e-12, float(e_ac_pj) * 1e-12
        self.ace_mac, self.ace_ac = int(mac_bits[0]) * int(mac_bits[1]), int(ac_bits[0]) * int(ac_bits[1])
        self._per_frame: tuple[float, float] | None = None
        self.reset()

    def reset(self) -> None:
        self.c = dict.fromkeys(KEYS, 0.0)

    @property
    def spiking_tower(self) -> bool:
        return isinstance(self.vla.vision, SpikingTower)

    @property
    def spiking_llm(self) -> bool:
        return hasattr(self.vla.llm, "spike_l_config")

    def per_frame(self) -> tuple[float, float]:
        """(ANN tower MACs, projector MACs incl. LayerNorm/GELU) of one frame, measured once."""
        if self._per_frame is None:
            from spikevla_cli.vla.frames import preprocess

            s, vla = self.vla.meta.image_size, self.vla
            px = preprocess(torch.zeros(1, s, s, 3, dtype=torch.uint8, device=vla.device), s)
            tower = vla.vision.snn.model if self.spiking_tower else vla.vision
            with torch.no_grad():
                feats = tower(pixel_values=px).last_hidden_state
            v = float(dense_macs(lambda x: tower(pixel_values=x), px)) if not self.spiking_tower else 0.0
            tokens, width = vla.tokens_per_frame, vla.projector.fc1.out_features
            p = float(dense_macs(vla.projector, feats)) + tokens * (2 * vla.projector.fc1.in_features + width)
            self._per_frame = (v, p)
        return self._per_frame

    def encode(self, frames: torch.Tensor) -> torch.Tensor:
        """``vla.encode_frames`` with the tower's and the projector's operations counted."""
        v, p = self.per_frame()
        n = frames.shape[0]
        if self.spiking_tower:
            before = dict(self.vla.vision.counts)
            out = self.vla.encode_frames(frames)
            now = self.vla.vision.counts
            self.c["vision_macs"] += now["first_macs"] - before["first_macs"]
            self.c["vision_sops"] += now["sops"] - before["sops"]
            self.c["vision_all_sops"] += now["all_sops"] - before["all_sops"]
            self.c["vision_dense"] += now["dense_macs"] - before["dense_macs"]
        else:
            out = self.vla.encode_frames(frames)
            self.c["vision_macs"] += n * v
        self.c["projector_macs"] += n * p
        return out

    def answer(self, ids: list[int], visual: torch.Tensor, stop_bias: float = 0.0) -> str:
        """``vla.answer`` with the LLM's operations counted (prefill and every decoded token)."""
        from spikevla_cli.snn.spike_l import counting, recording

        if self.spiking_llm:
            with recording(self.vla.llm) as rec:
                text = self.vla.answer(ids, visual, stop_bias)
            t = rec.totals()
            self.c["language_macs"] += t["macs"]
            self.c["language_sops"] += t["sops"]
            self.c["language_events"] += t["events"]
            self.c["language_slots"] += t["slots"]
            return text
        with counting(self.vla.llm) as cnt:
            text = self.vla.answer(ids, visual, stop_bias)
        self.c["language_macs"] += cnt["macs"]
        return text

    def energy(self) -> dict[str, float]:
        """``energy_j`` (total), ``energy/{vision,projector,language}_j`` and ``ace`` (MACs x ace_mac + SOPs x
        ace_ac, priced like the energy) of the episode so far."""
        c, m, a = self.c, self.e_mac, self.e_ac
        parts = {
            "energy/vision_j": c["vision_macs"] * m + c["vision_sops"] * a,
            "energy/projector_j": c["projector_macs"] * m,
            "energy/language_j": c["language_macs"] * m + c["language_sops"] * a,
        }
        macs = c["vision_macs"] + c["projector_macs"] + c["language_macs"]
        ace = macs * self.ace_mac + (c["vision_sops"] + c["language_sops"]) * self.ace_ac
        return {"energy_j": sum(parts.values()), **parts, "ace": ace}

    def rates(self) -> dict[str, float]:
        out = {}
        if self.spiking_tower and self.c["vision_dense"]:
            out["firing_rate/vision"] = self.c["vision_all_sops"] / (
                self.vla.vision.timesteps * self.c["vision_dense"]
            )
        if self.spiking_llm and self.c["language_slots"]:
            out["firing_rate/language"] = self.c["language_events"] / self.c["language_slots"]
        return out

    def mem_mb(self) -> float:
        """MiB of the model as evaluated: Spike-L / INT4 weights at their bits plus scales, the rest at its dtype."""
        from spikevla_cli.snn.spike_l import memory_mb as spike_l_mb
        from spikevla_cli.snn.spike_l.quant import int4_memory_mb

        vla = self.vla
        tower = memory_mb(vla.vision.snn.model if self.spiking_tower else vla.vision)
        if self.spiking_llm:
            llm = spike_l_mb(vla.llm)
        elif getattr(vla.llm, "int4_method", None) or getattr(vla, "quant", None):
            llm = int4_memory_mb(vla.llm)
        else:
            llm = memory_mb(vla.llm)
        return tower + memory_mb(vla.projector) + llm
