"""agent=vla: per-frame token cache (<= 1 vision call per step), queued primitives, invalid answers, errors."""

from __future__ import annotations

import numpy as np
import pytest

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.evaluate.agent import VLAAgent
from spikevla_cli.vln.dataset import VLNEpisode


def _episode(i: int, text: str) -> VLNEpisode:
    return VLNEpisode(str(i), str(i), "embedded/h/h.xml", [0, 0, 0], [0, 0, 0, 1], [{"position": [1, 0, 1]}],
                      {"instruction_text": text}, [])  # fmt: skip


def _obs(rng) -> dict:
    return {"rgb": rng.integers(0, 255, (40, 40, 3), dtype=np.uint8)}


def test_closed_loop_encodes_each_frame_once_and_drains_the_queue(tiny_ckpt, monkeypatch) -> None:
    agent = VLAAgent(str(tiny_ckpt))
    answers = iter(["The next action is move forward 75 cm.", "gibberish", "The next action is turn left 30 degrees.",
                    "The next action is stop."])  # fmt: skip
    monkeypatch.setattr(agent.vla, "answer", lambda ids, visual, stop_bias=0.0: next(answers))
    agent.reset(_episode(1, "Walk out of the bedroom."))
    rng = np.random.default_rng(0)
    acts = [agent.act(_obs(rng)) for _ in range(7)]
    assert acts == [
        1,
        1,
        1,
        1,
        2,
        2,
        0,
    ]  # 75 cm = 3 queued FORWARDs, fallback FORWARD, 30 deg = 2 LEFTs, STOP
    st = agent.episode_stats()
    assert agent.stats["queries"] == 4 and st["invalid_actions"] == 1.0
    # queries at frames 0, 3, 4, 6 need frames {0} | {0,1,2,3} | {0,1,2,4} | {0,1,3,6} (linspace history, F=4):
    # each goes through the tower once, cached afterwards -> 6 tower passes in 7 steps
    assert agent.stats["vision_calls"] == len(agent.tokens) == 6
    assert st["vision_calls_per_step"] == pytest.approx(6 / 7)
    assert agent.episode_energy_j() > 0
    assert (
        st["energy/vision_j"] > 0 and st["energy/projector_j"] > 0 and st["energy/language_j"] == 0.0
    )  # stub answers
    # ACE prices the same MACs as the energy (ANN: no SOPs): paper preset 4.6 pJ and 16 x 8 bits per MAC
    assert st["ace"] == pytest.approx(agent.episode_energy_j() / 4.6e-12 * 16 * 8, rel=1e-9)


def test_real_decoding_always_yields_an_action(tiny_ckpt) -> None:
    agent = VLAAgent(str(tiny_ckpt))
    agent.reset(_episode(1, "Go to the kitchen."))
    rng = np.random.default_rng(1)
    for _ in range(5):
        assert agent.act(_obs(rng)) in (0, 1, 2, 3)
    assert agent.episode_stats()["vision_calls_per_step"] <= 1.0


def test_shuffled_instructions_use_another_episodes_text(tiny_ckpt, tmp_path) -> None:
    from spikevla_cli.vln.dataset import write_r2r

    eps = [_episode(i, f"instruction number {i}") for i in range(4)]
    write_r2r(tmp_path, "val_unseen", eps, [])
    agent = VLAAgent(str(tiny_ckpt), instructions="shuffled", split="val_unseen")
    agent.prepare(tmp_path, tmp_path / "scenes")
    agent.reset(eps[0])
    text = agent.vla.tokenizer.decode([i for i in agent.ids if i >= 0], skip_special_tokens=True)
    assert "number 2" in text.replace("▁", " ") and "number 0" not in text.replace("▁", " ")


def test_bad_agent_configs(tiny_ckpt, tmp_path) -> None:
    with pytest.raises(SpikevlaError, match="agent.quant=int5: expected one of"):
        VLAAgent(str(tiny_ckpt), quant="int5")
    with pytest.raises(SpikevlaError, match="agent.checkpoint=.*no such directory"):
        VLAAgent(str(tmp_path / "missing"))
    with pytest.raises(SpikevlaError, match="missing vla.json"):
        VLAAgent(str(tmp_path))
    with pytest.raises(SpikevlaError, match="agent.instructions=mine"):
        VLAAgent(str(tiny_ckpt), instructions="mine")


def test_llm_macs_formula_equals_the_flop_counter(tiny_vla) -> None:
    import torch

    from spikevla_cli.energy import dense_macs
    from spikevla_cli.vla.evaluate.agent import llm_macs

    llm = tiny_vla.llm
    x = torch.randint(0, 50, (1, 23))
    assert llm_macs(llm, 23) == dense_macs(lambda t: llm(input_ids=t, logits_to_keep=1), x)
