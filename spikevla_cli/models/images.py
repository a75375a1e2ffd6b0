"""Calibration and evaluation images for Spike-V: bundled real photographs, or an ImageNet-style folder.

Embedded set: photographs shipped inside scikit-image (no download; ``skimage.data``), each cut into a few
deterministic square crops. Calibration and evaluation use *disjoint photographs* (not just disjoint
crops), so the thresholds never see the images the MSE is measured on. Folder set: every image file under
``data.root`` (class sub-folders as in ImageNet's train/val, or flat), shuffled with the seed, the first
``calibration.num_images`` for calibration and the next ``data.num_eval_images`` for evaluation.

Preprocessing follows SigLIP's image processor: resize to the tower's resolution (bicubic), rescale by 1/255,
normalise with mean = std = 0.5 per channel, giving values in [-1, 1]. Shape: (N, 3, S, S) float32.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import torch
from PIL import Image

from spikevla_cli.errors import SpikevlaError

IMAGE_SUFFIXES = {".jpg", ".jpeg", ".png", ".bmp", ".webp", ".tif", ".tiff", ".ppm", ".jfif"}
SIGLIP_MEAN = SIGLIP_STD = (0.5, 0.5, 0.5)  # transformers SiglipImageProcessor defaults (IMAGENET_STANDARD_*)


def preprocess(images: Sequence[Image.Image], size: int) -> torch.Tensor:
    """SigLIP preprocessing of PIL images -> (N, 3, size, size) float32 in [-1, 1]."""
    arrays = []
    for im in images:
        im = im.convert("RGB").resize((size, size), Image.Resampling.BICUBIC)
        arrays.append(np.asarray(im, dtype=np.float32) / 255.0)
    x = torch.from_numpy(np.stack(arrays)).permute(0, 3, 1, 2)
    mean = torch.tensor(SIGLIP_MEAN).view(1, 3, 1, 1)
    std = torch.tensor(SIGLIP_STD).view(1, 3, 1, 1)
    return ((x - mean) / std).contiguous()


def skimage_photo(name: str) -> Image.Image:
    """One photograph bundled with scikit-image (grayscale ones become RGB)."""
    from skimage import data

    fn = getattr(data, name, None)
    if fn is None:
        raise SpikevlaError(f"data.calibration_photos/eval_photos: unknown scikit-image image {name!r}")
    arr = fn()
    arr = arr[0] if isinstance(arr, tuple) else arr
    if arr.dtype != np.uint8:
        arr = (255 * (arr - arr.min()) / max(float(arr.max() - arr.min()), 1e-12)).astype(np.uint8)
    if arr.ndim == 2:
        arr = np.stack([arr] * 3, axis=-1)
    return Image.fromarray(arr[..., :3])


def square_crops(image: Image.Image, count: int, scale: float, rng: np.random.Generator) -> list[Image.Image]:
    """The centre square plus ``count - 1`` random squares of side ``scale`` x the short side."""
    w, h = image.size
    side = max(1, int(min(w, h) * scale))
    crops = [image.crop(((w - side) // 2, (h - side) // 2, (w + side) // 2, (h + side) // 2))]
    for _ in range(count - 1):
        x0, y0 = int(rng.integers(0, w - side + 1)), int(rng.integers(0, h - side + 1))
        crops.append(image.crop((x0, y0, x0 + side, y0 + side)))
    return crops


def embedded_split(
    photos: Sequence[str], num_images: int, size: int, crop_scale: float, seed: int, key: str
) -> torch.Tensor:
    """``num_images`` crops spread evenly over the named photographs, preprocessed; (num_images, 3, S, S)."""
    if num_images <= 0:
        raise SpikevlaError(f"{key}={num_images}: need at least one image")
    if not photos:
        raise SpikevlaError(f"{key}: no photographs listed")
    rng = np.random.default_rng(seed)
    per_photo = -(-num_images // len(photos))  # ceil
    crops: list[Image.Image] = []
    for name in photos:
        crops += square_crops(skimage_photo(name), per_photo, crop_scale, rng)
    # Interleave photos so a prefix of the set still covers many of them.
    order = [i * per_photo + j for j in range(per_photo) for i in range(len(photos))]
    return preprocess([crops[i] for i in order[:num_images]], size)


def list_images(root: str | Path) -> list[Path]:
    """All image files under ``root`` (recursive, sorted); SpikevlaError when none."""
    root = Path(root).expanduser()
    if not root.is_dir():
        raise SpikevlaError(f"data.root={root}: no such directory")
    files = sorted(p for p in root.rglob("*") if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES)
    if not files:
        raise SpikevlaError(f"data.root={root}: no image files found ({', '.join(sorted(IMAGE_SUFFIXES))})")
    return files


def folder_split(
    root: str | Path, num_calibration: int, num_eval: int, size: int, seed: int
) -> tuple[torch.Tensor, torch.Tensor]:
    """Disjoint calibration/evaluation tensors from an image folder (seeded shuffle, then two slices)."""
    files = list_images(root)
    if num_calibration <= 0:
        raise SpikevlaError(f"calibration.num_images={num_calibration}: need at least one image")
    if num_eval <= 0:
        raise SpikevlaError(f"data.num_eval_images={num_eval}: need at least one image")
    if num_calibration + num_eval > len(files):
        raise SpikevlaError(
            f"data.root={root}: {len(files)} images, fewer than calibration.num_images + data.num_eval_images "
            f"= {num_calibration + num_eval}"
        )
    order = np.random.default_rng(seed).permutation(len(files))
    pick = [files[i] for i in order[: num_calibration + num_eval]]

    def load(paths: list[Path]) -> torch.Tensor:
        images = []
        for p in paths:
            try:
                with Image.open(p) as im:
                    images.append(im.convert("RGB"))
            except OSError as e:
                raise SpikevlaError(f"data.root={root}: cannot read image {p} ({e})") from None
        return preprocess(images, size)

    return load(pick[:num_calibration]), load(pick[num_calibration:])
