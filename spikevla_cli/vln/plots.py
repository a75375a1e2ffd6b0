"""Top-down trajectory plots (house walls, furniture, reference vs agent path) and episode videos."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from spikevla_cli.vln.embedded.house import House

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure


def plot_episode(ax: Axes, house: House | None, rec: dict, success_distance: float = 3.0) -> None:
    """Draw one episode record (JSONL format) into a matplotlib axis, plan frame (u = x, v = -z)."""
    import matplotlib.patches as mpatches

    if house is not None:
        for o in house.obstacles:
            if o.shape == "box":
                (cu, cv), (hu, hv) = o.center, o.size[:2]
                patch = mpatches.Rectangle((cu - hu, cv - hv), 2 * hu, 2 * hv, color=o.rgb, lw=0)
            else:
                patch = mpatches.Circle(o.center, o.size[0], color=o.rgb, lw=0)
            ax.add_patch(patch)
        for r in house.rooms:
            ax.text((r.bounds[0] + r.bounds[2]) / 2, (r.bounds[1] + r.bounds[3]) / 2, r.kind, fontsize=5,
                    ha="center", va="center", color="0.4")  # fmt: skip
    ref = np.asarray(rec.get("reference_locations") or np.zeros((0, 3)), dtype=float).reshape(-1, 3)
    path = np.asarray(rec["agent_path"], dtype=float).reshape(-1, 3)
    if len(ref):
        ax.plot(ref[:, 0], -ref[:, 2], "-", color="tab:green", lw=2.5, alpha=0.6, label="reference")
        ax.add_patch(
            mpatches.Circle((ref[-1, 0], -ref[-1, 2]), success_distance, fill=False, ls="--", color="g")
        )
    ax.plot(path[:, 0], -path[:, 2], "-", color="tab:blue", lw=1.2, label="agent")
    ax.plot(path[0, 0], -path[0, 2], "o", color="k", ms=3)
    ok = "success" if float(rec["success"]) else "fail"
    ax.set_title(
        f"ep {rec['episode_id']} {ok} ne={float(rec['ne']):.2f} ndtw={float(rec['ndtw']):.2f}", fontsize=6
    )
    ax.set_aspect("equal")
    ax.axis("off")


def trajectory_figure(records: list[dict], houses: dict[str, House | None], cols: int = 4) -> Figure:
    """Grid of top-down plots; ``houses`` maps scene_id -> House (None: path only)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = max(1, len(records))
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3 * cols, 3 * rows), squeeze=False)
    for ax in axes.ravel():
        ax.axis("off")
    for ax, rec in zip(axes.ravel(), records, strict=False):
        plot_episode(ax, houses.get(rec["scene_id"]), rec)
    axes[0, 0].legend(fontsize=5, loc="lower left")
    fig.tight_layout()
    return fig


def write_video(frames: list[np.ndarray], path: str | Path, fps: int = 8) -> Path:
    """MP4 (imageio-ffmpeg) of ``(H, W, 3)`` uint8 frames; falls back to GIF if ffmpeg is unavailable."""
    import imageio.v2 as imageio

    path = Path(path)
    try:
        imageio.mimwrite(path, frames, fps=fps, macro_block_size=1)
    except Exception:  # noqa: BLE001 - missing ffmpeg binary: keep the artifact, in a format without it
        path = path.with_suffix(".gif")
        imageio.mimwrite(path, frames, duration=1.0 / fps)
    return path
