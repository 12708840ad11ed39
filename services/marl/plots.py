"""Learning-curve PNGs (team success and collision rate against steps and wall time)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def plot_learning_curves(curves: Mapping[str, Sequence[Mapping[str, float]]], path: Path, *, title: str = "") -> Path:
    """One line per run: rolling training success (at the curriculum tolerance)."""
    fig, axes = plt.subplots(1, 3, figsize=(15, 4))
    for label, rows in curves.items():
        if not rows:
            continue
        steps = [r["timesteps"] for r in rows]
        wall = [r["wall_s"] / 60.0 for r in rows]
        axes[0].plot(steps, [r["success_rate"] for r in rows], label=label)
        axes[1].plot(wall, [r["success_rate"] for r in rows], label=label)
        axes[2].plot(steps, [100 * r["tolerance"] for r in rows], label=f"{label} tol (cm)")
        axes[2].plot(steps, [r["collision_rate"] for r in rows], "--", label=f"{label} coll.")
    axes[0].set_xlabel("agent transitions")
    axes[0].set_ylabel("team success (rolling, train tol.)")
    axes[1].set_xlabel("wall clock (min)")
    axes[1].set_ylabel("team success")
    axes[2].set_xlabel("agent transitions")
    axes[2].set_ylabel("tolerance (cm) / collision rate")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
