"""data=vlnce records (NaVILA's q/a/frames over rendered frames): duplication and mirroring as the embedded set."""

from __future__ import annotations

import numpy as np
from PIL import Image

from spikevla_cli.vla.actions import KINDS
from spikevla_cli.vla.prompt import IGNORE
from spikevla_cli.vla.sft.vlnce import VLNCEDataset


def test_records_are_duplicated_and_mirrored(tiny_vla, tmp_path) -> None:
    img = np.zeros((32, 32, 3), np.uint8)
    img[:, :8] = 255  # a bright left edge
    Image.fromarray(img).save(tmp_path / "f0.png")
    records = [
        {
            "q": "Turn left at the lamp.",
            "a": "The next action is turn left 30 degrees.",
            "frames": ["f0.png"],
        },
        {"q": "Stop here.", "a": "The next action is stop.", "frames": ["f0.png"]},
    ]
    ds = VLNCEDataset(records, tmp_path, tiny_vla, stop_duplicates=2, turn_duplicates=3, mirror=True)
    assert ds.kind_counts() == {"left": 3, "right": 3, "stop": 4}
    plain, mirrored = ds[0], ds[len(ds) // 2]  # record 0 and its mirrored copy
    assert plain["kind"] == KINDS.index("left") and mirrored["kind"] == KINDS.index("right")
    assert (plain["pixel_values"][-1].numpy()[:, :8] == 255).all()
    assert (mirrored["pixel_values"][-1].numpy()[:, -8:] == 255).all()
    tok = tiny_vla.tokenizer
    answer = tok.decode([t for t in mirrored["labels"] if t != IGNORE], skip_special_tokens=True).strip()
    assert answer == "The next action is turn right 30 degrees."
    prompt = tok.decode([t for t in mirrored["input_ids"] if t >= 0], skip_special_tokens=True).lower()
    assert "turn right at the lamp" in prompt
