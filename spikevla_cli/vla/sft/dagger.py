"""DAgger for the SFT data (``data.dagger``): a trained VLA drives the rollout, the oracle labels every state.

Behaviour cloning on oracle paths never shows the model the states its own mistakes lead to (facing a wall
after a forward move too many, a wrong doorway), so in closed loop it drifts and cannot recover. A DAgger
round (Ross et al., 2011; VLN-CE's DAgger, Krantz et al. 2020) rolls out the current model: at each decision
point the model's action is executed with probability ``beta``, the oracle's otherwise, and the oracle's
action at the visited state is the label. A round is one ``spikevla finetune`` run with
``data.dagger.policy=<previous vla/>`` and ``model.init=<previous vla/>``: the policy's rollouts are cached
beside the oracle data (their cache key holds the policy's fingerprint) and training continues from its
weights.

:class:`DaggerPolicy` pickles as its path and loads the model lazily, so each render worker loads its own copy.
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import TYPE_CHECKING

import torch

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.actions import NavAction, parse_action
from spikevla_cli.vla.frames import visual_tokens
from spikevla_cli.vla.prompt import build_ids, history_indices

if TYPE_CHECKING:
    from spikevla_cli.vln.dataset import VLNEpisode

_PEEK = 1 << 22  # bytes hashed per weights file: enough to tell checkpoints apart, cheap at full scale


def fingerprint(path: str | Path) -> str:
    """A short id of a VLA directory's contents (vla.json + every weights file's size and first 4 MiB)."""
    root = Path(path)
    h = hashlib.sha256()
    files = [root / "vla.json"] + sorted(root.rglob("*.safetensors"))
    for f in files:
        if not f.is_file():
            raise SpikevlaError(f"data.dagger.policy={path}: missing {f.relative_to(root)}")
        h.update(f.relative_to(root).as_posix().encode())
        h.update(str(f.stat().st_size).encode())
        with open(f, "rb") as fh:
            h.update(fh.read(_PEEK))
    return h.hexdigest()[:16]


class DaggerPolicy:
    """``policy(seen, episode) -> NavAction``: the VLA's greedy answer for the frames seen so far.

    ``seen``: the episode's ``(S, S, 3)`` uint8 frames at the model's image size (the SFT cache's frames), the
    last one current; a rollout appends to one list, so a new list object starts a new episode. Frame tokens
    are cached per episode, as the closed-loop agent does.
    """

    def __init__(self, path: str | Path, frames: int, image_size: int):
        self.path, self.frames, self.image_size = str(path), int(frames), int(image_size)
        self._vla = self._black = None
        self._seen, self._tokens, self._ids = None, {}, None

    def __getstate__(self) -> dict:  # a worker loads its own model
        return {"path": self.path, "frames": self.frames, "image_size": self.image_size}

    def __setstate__(self, state: dict) -> None:
        self.__init__(**state)

    def _load(self):
        from spikevla_cli.vla.model import NavilaVLA

        vla = NavilaVLA.from_pretrained(self.path, key="data.dagger.policy")
        if (vla.meta.frames, vla.meta.image_size) != (self.frames, self.image_size):
            raise SpikevlaError(
                f"data.dagger.policy={self.path}: its frames={vla.meta.frames}, image_size={vla.meta.image_size} "
                f"differ from model.frames={self.frames}, model.image_size={self.image_size}"
            )
        self._vla = vla
        s = self.image_size
        with torch.no_grad():
            black = vla.encode_frames(torch.zeros(1, s, s, 3, dtype=torch.uint8))[0]
        self._black = lambda: black

    @torch.no_grad()
    def __call__(self, seen: list, episode: VLNEpisode) -> NavAction:
        if self._vla is None:
            self._load()
        vla = self._vla
        if seen is not self._seen:  # a new rollout (holding the list keeps its identity unique)
            self._seen, self._tokens = seen, {}
            self._ids = build_ids(vla.tokenizer, vla.meta.prompt, episode.instruction_text, self.frames)
        cur = len(seen) - 1
        idx = history_indices(cur, self.frames) + [cur]
        visual, _ = visual_tokens(idx, seen, self._tokens, vla.encode_frames, self._black)
        return parse_action(vla.answer(self._ids, visual))
