"""Save/load of a converted model: same outputs after reload, atomic writes, clear errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.models.vision import build_tiny
from spikevla_cli.snn import io as snn_io
from spikevla_cli.snn.converter import ConversionConfig, convert

CFG = dict(hidden_size=32, intermediate_size=64, num_hidden_layers=1, num_attention_heads=2, image_size=16)


@pytest.fixture(scope="module")
def converted():
    model = build_tiny({**CFG, "patch_size": 8}, "siglip", 0)
    x = torch.rand(2, 3, 16, 16) * 2 - 1
    snn = convert(model, [x], ConversionConfig(timesteps=3, granularity="per_channel"), progress=False)
    return model, snn, x


def test_roundtrip_gives_identical_outputs(converted, tmp_path: Path) -> None:
    model, snn, x = converted
    path = snn_io.save(snn, tmp_path / "snn", ann=model)
    meta = json.loads((path / snn_io.META).read_text())
    assert meta["conversion"]["timesteps"] == 3 and meta["architecture"]["class"].endswith(
        ":SiglipVisionModel"
    )
    back = snn_io.load(path)
    a, b = snn(pixel_values=x), back(pixel_values=x)
    assert torch.equal(a.last_hidden_state, b.last_hidden_state)
    assert torch.equal(a.pooler_output, b.pooler_output)


def test_failed_save_leaves_the_previous_model_and_no_partial_files(converted, tmp_path, monkeypatch) -> None:
    model, snn, _ = converted
    path = snn_io.save(snn, tmp_path / "snn", ann=model)
    before = (path / snn_io.WEIGHTS).read_bytes()

    def broken(*args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(snn_io, "save_file", broken)
    with pytest.raises(OSError):
        snn_io.save(snn, tmp_path / "snn", ann=model)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["snn"]  # no temporary leftovers
    assert (path / snn_io.WEIGHTS).read_bytes() == before


def test_load_of_a_non_model_dir_is_a_one_line_error(tmp_path: Path) -> None:
    with pytest.raises(SpikevlaError, match="not a saved spiking model"):
        snn_io.load(tmp_path)
