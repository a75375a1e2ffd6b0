"""SpikeVLA wiring (vla/spiking/convert.py, vla/evaluate/meter.py): settings errors, Spike-V + Spike-L conversion of the VLA,
the module ablation, INT4 baselines, energy by module, saving/reloading and the conversion cache."""

from __future__ import annotations

import re

import numpy as np
import pytest
import torch

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.evaluate.compare import first_logits
from spikevla_cli.vla.evaluate.meter import VLAMeter
from spikevla_cli.vla.prompt import build_ids
from spikevla_cli.vla.spiking import convert as sp

SHIPPED = "data/checkpoints/vla_embedded"


def samples(vla, n: int = 3, seed: int = 0) -> list[dict]:
    """Prompts with random frames (the conversion's input format; real ones: calibration_samples)."""
    g = torch.Generator().manual_seed(seed)
    s, f = vla.meta.image_size, vla.meta.frames
    texts = ["Walk out of the bedroom and stop next to the purple lamp.", "Turn left, walk into the kitchen."]
    return [{"frames": torch.randint(0, 256, (f, s, s, 3), generator=g, dtype=torch.uint8),
             "ids": build_ids(vla.tokenizer, vla.meta.prompt, texts[i % 2], f), "episode": i}
            for i in range(n)]  # fmt: skip


def convert(vla, n: int = 3, **kw):
    return sp.convert_vla(vla, sp.settings(**kw), samples(vla, n))


@pytest.fixture(scope="module")
def shipped():
    from spikevla_cli.vla.model import NavilaVLA
    from spikevla_cli.vln.benchmark import resolve_path

    return NavilaVLA.from_pretrained(resolve_path(SHIPPED))


@pytest.mark.parametrize(
    ("kw", "message"),
    [
        (
            {"spiking": True, "modules": ["vision", "lm"]},
            r"agent.modules=\['vision', 'lm'\]: unknown module lm",
        ),
        ({"quant": "int5"}, "agent.quant=int5: expected one of int4_rtn, int4_gptq"),
        (
            {"spiking": True, "quant": "int4_rtn"},
            "agent.quant=int4_rtn: cannot be combined with agent.spiking",
        ),
        (
            {"spiking": True, "timesteps": 12},
            "agent.timesteps=12: not divisible by agent.spike_l.merge_window=8",
        ),
        (
            {"spiking": True, "timesteps": 8, "spike_l": {"timesteps": 16}},
            "agent.spike_l.timesteps=16: set agent",
        ),
        ({"spiking": True, "spike_l": {"salient_fraction": 1.5}}, "agent.spike_l.salient_fraction=1.5"),
        ({"spiking": True, "spike_v": {"percentile": 0}}, "agent.spike_v.percentile=0"),
        ({"spiking": True, "spike_v": {"levels": 3}}, "agent.spike_v.levels=3: unknown key"),
        ({"spiking": True, "modules": []}, r"agent.modules=\[\]: name at least one"),
        ({"calibration": {"episodes": 0}}, "agent.calibration.episodes=0"),
    ],
)
def test_bad_settings_are_one_line_errors_naming_the_key(kw: dict, message: str) -> None:
    with pytest.raises(SpikevlaError, match=message):
        sp.settings(**kw)


def test_modules_llm_leaves_the_tower_dense_and_vision_leaves_the_llm(tiny_vla) -> None:
    import copy

    from spikevla_cli.snn.spike_l.linear import SpikeLinear

    ann = copy.deepcopy(tiny_vla)
    frames = samples(tiny_vla, 1)[0]["frames"]
    w_o = convert(copy.deepcopy(tiny_vla), spiking=True, modules=["llm"])
    assert type(w_o.vision) is type(ann.vision)  # the same dense SiglipVisionModel, identical tokens
    assert torch.equal(w_o.encode_frames(frames), ann.encode_frames(frames))
    assert any(isinstance(m, SpikeLinear) for m in w_o.llm.modules())
    w_o_l = convert(copy.deepcopy(tiny_vla), spiking=True, modules=["vision"])
    assert isinstance(w_o_l.vision, sp.SpikingTower) and not hasattr(w_o_l.llm, "spike_l_config")
    for a, b in zip(w_o_l.llm.parameters(), ann.llm.parameters(), strict=True):
        assert torch.equal(a, b)


def test_spiking_llm_logits_approach_the_anns_as_t_grows(tiny_vla) -> None:
    import copy

    probe = samples(tiny_vla, 4, seed=3)[3]
    ref = first_logits(tiny_vla, probe)
    errs = []
    for t in (
        4,
        16,
        64,
    ):  # L = 4 fine steps per merged step, every channel salient: T' = 1, 4, 16 merged steps
        snn = convert(copy.deepcopy(tiny_vla), spiking=True, modules=["llm"], timesteps=t,
                      spike_l={"merge_window": 4, "salient_fraction": 1.0, "weight_bits": None})  # fmt: skip
        errs.append(float((first_logits(snn, probe) - ref).pow(2).mean() / ref.pow(2).mean()))
    assert errs[0] > errs[1] > errs[2] and errs[2] < errs[0] / 4


def test_spike_l_spends_less_language_energy_than_the_ann_and_logs_every_part(shipped) -> None:
    import copy

    smp = samples(shipped, 2)
    snn = sp.convert_vla(copy.deepcopy(shipped), sp.settings(spiking=True, modules=["llm"]), smp)
    meters = [VLAMeter(shipped), VLAMeter(snn)]
    for m in meters:
        m.answer(smp[1]["ids"], m.encode(smp[1]["frames"]))
    ann, spk = (m.energy() for m in meters)
    assert spk["energy/language_j"] < ann["energy/language_j"]  # the paper's claim for Spike-L (tab:vlt)
    assert spk["energy/vision_j"] == ann["energy/vision_j"] > 0  # w/o V: the same dense tower
    assert spk["ace"] < ann["ace"]  # ACE falls with the energy: SOPs weigh 16 x 1 bits, MACs 16 x 8
    for e in (ann, spk):
        parts = e["energy/vision_j"] + e["energy/projector_j"] + e["energy/language_j"]
        assert e["energy_j"] == pytest.approx(parts) and e["energy/projector_j"] > 0
    assert (
        set(meters[1].rates()) == {"firing_rate/language"}
        and 0 < meters[1].rates()["firing_rate/language"] <= 1
    )
    assert meters[1].mem_mb() < meters[0].mem_mb()  # W4 spiking Linears


@pytest.mark.parametrize("method", ["int4_rtn", "int4_gptq"])
def test_int4_agents_have_at_most_16_levels_per_group(tiny_vla, method: str) -> None:
    import copy

    from spikevla_cli.snn.spike_l import find_blocks
    from spikevla_cli.snn.spike_l.gptq import group_size_for

    q = convert(copy.deepcopy(tiny_vla), quant=method)
    lins = [m for b in find_blocks(q.llm) for m in b.modules() if isinstance(m, torch.nn.Linear)]
    assert lins
    for lin in lins:
        w = lin.weight.detach()
        g = group_size_for(w.shape[1], 128) or w.shape[1]
        groups = w.reshape(w.shape[0], -1, g)
        assert (
            max(
                len(torch.unique(groups[r, k]))
                for r in range(groups.shape[0])
                for k in range(groups.shape[1])
            )
            <= 16
        )
    assert VLAMeter(q).mem_mb() < VLAMeter(tiny_vla).mem_mb()


def test_convert_saves_reloads_and_answers_identically(tiny_vla, tmp_path) -> None:
    import copy

    src = tiny_vla.save_pretrained(tmp_path / "ann")
    s = sp.settings(spiking=True, timesteps=8, spike_l={"merge_window": 4})
    smp = samples(tiny_vla, 3)
    snn = sp.convert_vla(copy.deepcopy(tiny_vla), s, smp)
    out = sp.save_converted(snn, s, src, tmp_path / "spike_vla")
    again = sp.load_converted(out)
    assert isinstance(again.vision, sp.SpikingTower) and hasattr(again.llm, "spike_l_config")
    probe = smp[2]
    # bit-equal only because from_pretrained gives unaligned tensors their own aligned copy (_own_aligned)
    assert torch.equal(first_logits(again, probe), first_logits(snn, probe))
    visual = [v.encode_frames(probe["frames"]) for v in (snn, again)]
    assert torch.equal(*visual)
    assert snn.answer(probe["ids"], visual[0]) == again.answer(probe["ids"], visual[1])
    # a run must say what it loads: its params label the report row
    assert isinstance(sp.load_converted(out, expect=s).vision, sp.SpikingTower)
    wrong = {
        "agent.spiking=true 'agent.modules=[vision,llm]' agent.timesteps=8": sp.settings(spiking=False),
        "converted with timesteps=8, this run sets agent.timesteps=16": sp.settings(
            spiking=True, timesteps=16, spike_l={"merge_window": 4}
        ),
        "spike_l.merge_window=4, but this run sets agent.spike_l.merge_window=8": sp.settings(
            spiking=True, timesteps=8
        ),
    }
    for message, settings in wrong.items():
        with pytest.raises(SpikevlaError, match=re.escape(message)):
            sp.load_converted(out, expect=settings)


def test_prepare_caches_the_conversion_by_checkpoint_and_settings(tiny_vla, tmp_path, monkeypatch) -> None:
    src = tiny_vla.save_pretrained(tmp_path / "ann")
    calls = []
    monkeypatch.setattr(
        sp, "calibration_samples", lambda vla, cal, split=None: calls.append(1) or samples(vla, 2)
    )
    s = sp.settings(spiking=True, modules=["llm"], timesteps=8, spike_l={"merge_window": 4})
    first = sp.prepare(src, s, "cpu", str(tmp_path / "cache"))
    second = sp.prepare(src, s, "cpu", str(tmp_path / "cache"))
    assert len(calls) == 1  # the second start-up loaded the cached conversion
    probe = samples(tiny_vla, 1, seed=9)[0]
    assert torch.equal(first_logits(first, probe), first_logits(second, probe))
    sp.prepare(src, sp.settings(spiking=True, modules=["llm"], timesteps=16), "cpu", str(tmp_path / "cache"))
    assert len(calls) == 2  # other settings: another cache entry


def test_spiking_agent_runs_closed_loop_steps_and_logs_energy_by_module(tiny_ckpt, monkeypatch) -> None:
    from spikevla_cli.vla.evaluate.agent import VLAAgent
    from tests.vla.evaluate.test_agent import _episode, _obs

    monkeypatch.setattr(sp, "calibration_samples", lambda vla, cal, split=None: samples(vla, 2))
    agent = VLAAgent(str(tiny_ckpt), spiking=True, cache_dir=None)
    assert isinstance(agent.vla.vision, sp.SpikingTower)
    agent.reset(_episode(1, "Go to the kitchen."))
    rng = np.random.default_rng(0)
    assert all(agent.act(_obs(rng)) in (0, 1, 2, 3) for _ in range(3))
    st = agent.episode_stats()
    assert {"energy/vision_j", "energy/projector_j", "energy/language_j", "firing_rate/vision",
            "firing_rate/language", "mem_mb"} <= set(st)  # fmt: skip
    parts = st["energy/vision_j"] + st["energy/projector_j"] + st["energy/language_j"]
    assert parts > 0 and agent.episode_energy_j() == pytest.approx(parts)


def test_calibration_uses_train_episodes_never_the_evaluated_split(tiny_vla) -> None:
    with pytest.raises(SpikevlaError, match="agent.calibration.split=val_unseen: must differ"):
        sp.calibration_samples(tiny_vla, {"split": "val_unseen"}, "val_unseen")
    out = sp.calibration_samples(
        tiny_vla, {"episodes": 1, "samples_per_episode": 2, "image_px": 32}, "val_unseen"
    )
    s, f = tiny_vla.meta.image_size, tiny_vla.meta.frames
    assert len(out) == 2 and out[0]["frames"].shape == (f, s, s, 3) and out[0]["frames"].dtype == torch.uint8
    assert out[0]["ids"] == out[1]["ids"] and not torch.equal(out[0]["frames"], out[1]["frames"])
