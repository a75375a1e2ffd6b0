"""A saved spiking model's JSON is data: only allow-listed architecture classes are imported and built."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.models.vision import build_tiny
from spikevla_cli.snn import io as snn_io
from spikevla_cli.snn.converter import ConversionConfig, convert

CFG = dict(
    hidden_size=32,
    intermediate_size=64,
    num_hidden_layers=1,
    num_attention_heads=2,
    image_size=16,
    patch_size=8,
)
CALLED: list[str] = []


class Trap:
    config_class = None

    def __init__(self, *args, **kwargs) -> None:
        CALLED.append("Trap")


@pytest.fixture(scope="module")
def saved(tmp_path_factory) -> Path:
    model = build_tiny(CFG, "siglip", 0)
    snn = convert(model, [torch.rand(2, 3, 16, 16) * 2 - 1], ConversionConfig(timesteps=2), progress=False)
    return snn_io.save(snn, tmp_path_factory.mktemp("snn") / "m", ann=model)


def _with_meta(saved: Path, tmp_path: Path, edit) -> Path:
    out = tmp_path / "m"
    out.mkdir()
    (out / snn_io.WEIGHTS).write_bytes((saved / snn_io.WEIGHTS).read_bytes())
    meta = json.loads((saved / snn_io.META).read_text())
    edit(meta)
    (out / snn_io.META).write_text(json.dumps(meta) if isinstance(meta, dict) else meta)
    return out


@pytest.mark.parametrize("cls", [f"{__name__}:Trap", "builtins:print", "os:system", "transformers:AutoModel"])
def test_json_cannot_name_a_class_outside_the_allow_list(saved, tmp_path, cls, capsys) -> None:
    CALLED.clear()
    path = _with_meta(saved, tmp_path, lambda m: m["architecture"].update({"class": cls}))
    with pytest.raises(SpikevlaError, match="is not an allowed model class"):
        snn_io.load(path)
    assert CALLED == [] and capsys.readouterr().out == ""


def test_the_families_the_converter_builds_are_allowed() -> None:
    for family in ("siglip", "siglip2", "vit"):
        cls = type(build_tiny(CFG, family, 0))
        assert f"{cls.__module__}:{cls.__qualname__}" in snn_io.ARCHITECTURES, family


def test_corrupt_json_and_settings_are_one_line_errors(saved, tmp_path) -> None:
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / snn_io.WEIGHTS).write_bytes((saved / snn_io.WEIGHTS).read_bytes())
    (bad / snn_io.META).write_text('{"format": 1, "conver')
    with pytest.raises(SpikevlaError, match="is not valid JSON"):
        snn_io.load(bad)
    path = _with_meta(saved, tmp_path, lambda m: m["conversion"].update(percentile=500))
    with pytest.raises(SpikevlaError, match="percentile=500"):
        snn_io.load(path)
