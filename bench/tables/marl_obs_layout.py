"""Docs table: the observation layout, from the one table the env and baselines use.

The rows are the default layout; the optional blocks (``n_neighbour_arms``,
``right_of_way``) follow, shown for three neighbour-arm slots when the defaults leave
them out.
"""

from __future__ import annotations

from pathlib import Path

from services.sim.config import EnvConfig
from services.sim.observation import layout_table

SHOWN_ARM_SLOTS = 3


def render(results_dir: Path) -> str:
    cfg = EnvConfig()
    rows = layout_table(cfg.n_neighbour_points, cfg.n_neighbour_arms, cfg.right_of_way)
    lines = ["| slice | name | content |", "|---|---|---|"]
    lines += [f"| {r['start']}:{r['stop']} | `{r['name']}` | {r['doc']} |" for r in rows]
    shown = {str(r["name"]) for r in rows}
    full = layout_table(cfg.n_neighbour_points, max(cfg.n_neighbour_arms, SHOWN_ARM_SLOTS), right_of_way=True)
    extra = [r for r in full if r["name"] not in shown]
    text = "\n".join(lines) + "\n"
    if extra:
        text += (
            f"\nOptional blocks, inserted before `neighbours` (shown with `--n-neighbour-arms {SHOWN_ARM_SLOTS}"
            " --right-of-way`): "
            + "; ".join(f"`{r['name']}` ({int(r['stop']) - int(r['start'])} numbers): {r['doc']}" for r in extra)  # type: ignore[call-overload]
            + ".\n"
        )
    return text
