"""SpikeVLA beside its ANN on the same held-out prompts (``spikevla convert target=vla``'s metrics).

Per prompt (frames + instruction of held-out *train* episodes, never the evaluated split): the next-token
logits at the answer's first position (relative MSE against the ANN's), whether the greedy answers agree, and
the energy of one query (tower + projector for the frames, LLM prefill + decoding) by vla/evaluate/meter.py.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import torch

from spikevla_cli.vla.evaluate.meter import VLAMeter

if TYPE_CHECKING:
    from spikevla_cli.vla.model import NavilaVLA


@torch.no_grad()
def first_logits(vla: NavilaVLA, sample: dict) -> torch.Tensor:
    """(V,) next-token logits after the prompt (the modality mask goes to a Spike-L LLM)."""
    from spikevla_cli.vla.prompt import IMAGE_ID

    x = torch.tensor([vla.expand(sample["ids"])], device=vla.device)
    emb = vla.embed(x, vla.encode_frames(sample["frames"]))
    extra = {"modality_mask": x == IMAGE_ID} if hasattr(vla.llm, "spike_l_config") else {}
    return vla.llm(inputs_embeds=emb, logits_to_keep=1, **extra).logits[0, -1].float()


def compare(
    ann: NavilaVLA,
    snn: NavilaVLA,
    samples: list[dict],
    e_mac_pj: float | None = None,
    e_ac_pj: float | None = None,
    mac_bits: Sequence[int] | None = None,
    ac_bits: Sequence[int] | None = None,
) -> dict[str, float]:
    """Mean over ``samples``: ``logit_rel_mse``, ``answer_agreement``, ``energy_j`` / ``ann_energy_j`` (and ``ace`` /
    ``ann_ace``) per query and per module, firing rates; plus ``mem_mb`` / ``ann_mem_mb``."""
    prices = (e_mac_pj, e_ac_pj, mac_bits, ac_bits)
    meters = {"ann": VLAMeter(ann, *prices), "snn": VLAMeter(snn, *prices)}
    mse, agree = [], []
    for s in samples:
        a, b = first_logits(ann, s), first_logits(snn, s)
        mse.append(float((a - b).pow(2).mean() / a.pow(2).mean().clamp_min(1e-12)))
        texts = [m.answer(s["ids"], m.encode(s["frames"])) for m in meters.values()]
        agree.append(float(texts[0] == texts[1]))
    n = max(len(samples), 1)
    out = {"logit_rel_mse": sum(mse) / n, "answer_agreement": sum(agree) / n, "prompts": float(len(samples))}
    for tag, m in meters.items():
        pre = "ann_" if tag == "ann" else ""
        out.update({f"{pre}{k}": v / n for k, v in m.energy().items()})
        out[f"{pre}mem_mb"] = m.mem_mb()
    out.update(meters["snn"].rates())
    return out
