"""Vision towers and image sets for Spike-V: tiny build, presets, offline loading, errors, preprocessing."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch
from omegaconf import OmegaConf
from PIL import Image

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.models import images
from spikevla_cli.models.vision import (
    build_tiny,
    build_vision_model,
    image_size_of,
    load_pretrained,
    model_inputs,
)

CONF = Path(__file__).resolve().parents[2] / "conf"


def test_default_tiny_tower_is_a_siglip_vision_model_with_pooling_head() -> None:
    cfg = OmegaConf.load(CONF / "model" / "tiny_siglip.yaml")
    model = build_vision_model(cfg, seed=0)
    assert type(model).__name__ == "SiglipVisionModel" and model.config.vision_use_head
    size = image_size_of(model)
    out = model(**model_inputs(model, torch.zeros(2, 3, size, size)))
    assert out.last_hidden_state.shape == (2, (size // 8) ** 2, cfg.config.hidden_size)
    assert out.pooler_output.shape == (2, cfg.config.hidden_size)
    again = build_vision_model(cfg, seed=0)  # seeded: identical weights
    assert all(torch.equal(a, b) for a, b in zip(model.parameters(), again.parameters(), strict=True))


@pytest.mark.parametrize(
    ("preset", "hf_id"),
    [
        ("siglip2_so400m", "google/siglip2-so400m-patch14-384"),
        ("siglip_so400m_patch14_384", "google/siglip-so400m-patch14-384"),
    ],
)
def test_full_scale_presets_name_their_checkpoints(preset: str, hf_id: str) -> None:
    cfg = OmegaConf.load(CONF / "model" / f"{preset}.yaml")
    assert cfg.name_or_path == hf_id and cfg.dtype in ("fp32", "bf16")


def test_local_checkpoint_loads_offline_in_bf16(tmp_path: Path) -> None:
    tiny = build_tiny(dict(hidden_size=16, intermediate_size=32, num_hidden_layers=1, num_attention_heads=2,
                           image_size=16, patch_size=8))  # fmt: skip
    tiny.save_pretrained(tmp_path / "ckpt")
    model = load_pretrained(str(tmp_path / "ckpt"), dtype="bf16", local_files_only=True)
    assert type(model).__name__ == "SiglipVisionModel" and next(model.parameters()).dtype == torch.bfloat16
    assert torch.equal(model.embeddings.patch_embedding.weight.float(),
                       tiny.embeddings.patch_embedding.weight.bfloat16().float())  # fmt: skip


@pytest.mark.parametrize("bad", ["/no/such/siglip", "./missing-ckpt", "a/b/c"])
def test_missing_model_path_is_a_one_line_error(bad: str) -> None:
    with pytest.raises(SpikevlaError, match=r"^model\.name_or_path=") as err:
        load_pretrained(bad)
    assert "\n" not in str(err.value)


def test_dir_without_config_is_rejected(tmp_path: Path) -> None:
    with pytest.raises(SpikevlaError, match="no config.json"):
        load_pretrained(str(tmp_path))


def test_naflex_siglip2_inputs_are_patch_rows() -> None:
    m = build_tiny(dict(hidden_size=16, intermediate_size=32, num_hidden_layers=1, num_attention_heads=2,
                        num_patches=16, patch_size=8), family="siglip2")  # fmt: skip
    assert image_size_of(m) == 32
    x = torch.rand(2, 3, 32, 32)
    inputs = model_inputs(m, x)
    assert (
        inputs["pixel_values"].shape == (2, 16, 3 * 64) and inputs["spatial_shapes"].tolist() == [[4, 4]] * 2
    )
    # first patch row = the top-left 8x8 block in (row, col, channel) order
    assert torch.equal(inputs["pixel_values"][0, 0], x[0, :, :8, :8].permute(1, 2, 0).reshape(-1))
    assert m(**inputs).last_hidden_state.shape == (2, 16, 16)


def test_embedded_photos_are_real_disjoint_and_siglip_normalised() -> None:
    cfg = OmegaConf.load(CONF / "data" / "embedded.yaml")
    assert not set(cfg.calibration_photos) & set(cfg.eval_photos)
    cal = images.embedded_split(cfg.calibration_photos, 12, 32, cfg.crop_scale, 0, "calibration.num_images")
    ev = images.embedded_split(cfg.eval_photos, 8, 32, cfg.crop_scale, 1, "data.num_eval_images")
    assert cal.shape == (12, 3, 32, 32) and ev.shape == (8, 3, 32, 32)
    assert cal.min() >= -1 and cal.max() <= 1 and cal.std() > 0.2  # photographs, not constants or noise
    # natural images: neighbouring pixels correlate strongly (noise would give ~0)
    corr = torch.corrcoef(torch.stack([cal[..., :-1].flatten(), cal[..., 1:].flatten()]))[0, 1]
    assert corr > 0.8
    with pytest.raises(SpikevlaError, match="unknown scikit-image image"):
        images.embedded_split(["no_such_photo"], 2, 32, 0.8, 0, "data.eval_photos")


def test_folder_loader_splits_disjointly_and_rejects_empty_or_non_image_folders(tmp_path: Path) -> None:
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(SpikevlaError, match=r"^data\.root=.*no image files"):
        images.folder_split(empty, 2, 2, 16, 0)
    (empty / "notes.txt").write_text("not an image")
    with pytest.raises(SpikevlaError, match="no image files"):
        images.folder_split(empty, 2, 2, 16, 0)
    with pytest.raises(SpikevlaError, match="no such directory"):
        images.folder_split(tmp_path / "missing", 2, 2, 16, 0)
    root = tmp_path / "val"
    rng = np.random.default_rng(0)
    for cls in ("n01", "n02"):
        (root / cls).mkdir(parents=True)
        for i in range(3):
            arr = (rng.random((20, 24, 3)) * 255).astype(np.uint8) + i
            Image.fromarray(arr).save(root / cls / f"{i}.png")
    cal, ev = images.folder_split(root, 4, 2, 16, 0)
    assert cal.shape == (4, 3, 16, 16) and ev.shape == (2, 3, 16, 16)
    flat = torch.cat([cal, ev]).flatten(1)
    assert torch.unique(flat, dim=0).shape[0] == 6  # six distinct files, no overlap
    with pytest.raises(SpikevlaError, match="fewer than"):
        images.folder_split(root, 5, 2, 16, 0)
