"""train/command_dependence: 0 for a policy that ignores its command, the exact RMS change for one that copies it."""

from __future__ import annotations

import torch
from tensordict import TensorDict

from spikevla_cli.envs import go2_constants as C
from spikevla_cli.envs.ppo_runner import command_dependence

RANGES = {"lin_vel_x": [-1.0, 1.0], "lin_vel_y": [-0.5, 0.5], "ang_vel_z": [-1.0, 1.0]}
SL = C.OBS_SLICES["command"]


def _obs(n: int = 64) -> TensorDict:
    g = torch.Generator().manual_seed(3)
    return TensorDict(
        {"actor": torch.randn(n, 48, generator=g), "critic": torch.randn(n, 51, generator=g)},
        batch_size=[n],
    )


def test_ignores_command_scores_zero() -> None:
    w = torch.randn(48, 12)
    w[SL] = 0.0  # the command rows do not reach the action

    def policy(td: TensorDict) -> torch.Tensor:
        return td["actor"] @ w

    assert command_dependence(policy, _obs(), RANGES, torch.Generator().manual_seed(0)) == 0.0


def test_copies_command_gives_rms_of_the_two_draws() -> None:
    obs = _obs()

    def policy(td: TensorDict) -> torch.Tensor:  # the 3 command entries, repeated to 12 actions
        return td["actor"][:, SL].repeat(1, 4)

    got = command_dependence(policy, obs, RANGES, torch.Generator().manual_seed(0))
    g = torch.Generator().manual_seed(0)  # the same two uniform draws, by hand
    lo, hi = torch.tensor([-1.0, -0.5, -1.0]), torch.tensor([1.0, 0.5, 1.0])
    a, b = (lo + (hi - lo) * torch.rand(64, 3, generator=g) for _ in range(2))
    assert abs(got - float(torch.sqrt(torch.mean((a - b) ** 2)))) < 1e-6
    assert torch.equal(obs["actor"], _obs()["actor"])  # the batch itself is not modified
