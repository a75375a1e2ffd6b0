"""``data=vlnce``: SFT on frames rendered from R2R-CE/RxR-CE, in NaVILA's annotation schema (lazy loading).

``<data.root>/<data.train_file>`` is a JSON list of records ``{"video_id": str, "q": instruction,
"a": "The next action is ...", "frames": [image paths relative to data.root, oldest first, last = current]}``
(NaVILA's ``LazyVLNCEDataset`` fields). Images are read when a sample is drawn and resized to
``model.image_size``; history frames are sampled exactly as at the embedded default.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import torch

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.actions import NavAction, parse_action
from spikevla_cli.vla.frames import resize_uint8
from spikevla_cli.vla.model import NavilaVLA
from spikevla_cli.vla.prompt import IGNORE, answer_ids, build_ids, history_indices, mirror_text


def load_annotations(root: str | Path | None, name: str, limit: int | None = None) -> list[dict]:
    """Validated records of ``<root>/<name>`` (one-line errors name the file and the record)."""
    if not root:
        raise SpikevlaError("data.root=null: data=vlnce needs the folder of annotations + rendered frames")
    path = Path(str(root)).expanduser() / str(name)
    if not path.is_file():
        raise SpikevlaError(f"data.root={root}: {name} not found")
    where = f"data.root={root}: {name}"
    try:
        recs = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise SpikevlaError(f"{where} is malformed JSON ({e})") from None
    if not isinstance(recs, list) or not recs:
        raise SpikevlaError(f"{where}: expected a non-empty list of records")
    for i, r in enumerate(recs):
        if not isinstance(r, dict) or not {"q", "a", "frames"} <= set(r) or not r["frames"]:
            raise SpikevlaError(f"{where}: record {i} lacks q/a/frames")
        if not isinstance(r["frames"], list) or not all(isinstance(f, str) for f in r["frames"]):
            raise SpikevlaError(f"{where}: record {i} frames must be a list of image paths")
        if not parse_action(str(r["a"])).valid:
            raise SpikevlaError(f"{where}: record {i} answer {r['a']!r} is not an action sentence")
    return recs if limit is None else recs[: int(limit)]


class VLNCEDataset(torch.utils.data.Dataset):
    """Records of :func:`load_records`; duplication and mirroring as :class:`~spikevla_cli.vla.sft.dataset.SFTDataset`."""

    def __init__(
        self, records: list[dict], root: str | Path, vla: NavilaVLA, stop_duplicates: int = 1,
        turn_duplicates: int = 1, mirror: bool = False,
    ) -> None:  # fmt: skip
        self.root, self.vla = Path(str(root)).expanduser(), vla
        idx = list(range(len(records)))
        kinds = [parse_action(str(r["a"])).kind for r in records]
        stops = [i for i in idx if kinds[i] == "stop"]
        turns = [i for i in idx if kinds[i] in ("left", "right")]
        idx += stops * max(0, int(stop_duplicates) - 1) + turns * max(0, int(turn_duplicates) - 1)
        self.index = [(i, False) for i in idx] + ([(i, True) for i in idx] if mirror else [])
        self.records = records

    def __len__(self) -> int:
        return len(self.index)

    def _action(self, i: int) -> NavAction:
        j, m = self.index[i]
        act = parse_action(str(self.records[j]["a"]))
        return act.mirrored() if m else act

    def kind_counts(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for i in range(len(self.index)):
            k = self._action(i).kind
            out[k] = out.get(k, 0) + 1
        return out

    def _image(self, rel: str) -> np.ndarray:
        from PIL import Image

        p = (self.root / rel).resolve()
        if not p.is_relative_to(self.root.resolve()):  # a file is data: its paths stay inside data.root
            raise SpikevlaError(f"data.root={self.root}: frame {rel} resolves outside the data root")
        try:
            img = np.array(Image.open(p).convert("RGB"))  # writable: torch wraps it without a copy
        except OSError as e:
            raise SpikevlaError(f"data.root={self.root}: cannot read frame {rel} ({e})") from None
        return resize_uint8(img, self.vla.meta.image_size).numpy()

    def __getitem__(self, i: int) -> dict:
        j, m = self.index[i]
        r = self.records[j]
        meta, size = self.vla.meta, self.vla.meta.image_size
        cur = len(r["frames"]) - 1
        idx = history_indices(cur, meta.frames) + [cur]
        pix = np.zeros((len(idx), size, size, 3), np.uint8)
        for k, j in enumerate(idx):
            if j >= 0:
                pix[k] = self._image(r["frames"][j])
        if m:
            pix = np.ascontiguousarray(pix[:, :, ::-1])  # (frames, H, W, C): flip W
        text = mirror_text(str(r["q"])) if m else str(r["q"])
        prompt = self.vla.expand(build_ids(self.vla.tokenizer, meta.prompt, text, meta.frames))
        act = self._action(i)
        ans = answer_ids(self.vla.tokenizer, act.text())
        return {"input_ids": prompt + ans, "labels": [IGNORE] * len(prompt) + ans,
                "pixel_values": torch.from_numpy(pix), "kind": act.action_id}  # fmt: skip
