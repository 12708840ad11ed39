"""README table: the observation layout, from the one table the env and baselines use."""

from __future__ import annotations

from pathlib import Path

from services.sim.config import EnvConfig
from services.sim.observation import layout_table


def render(results_dir: Path) -> str:
    rows = layout_table(EnvConfig().n_neighbour_points)
    lines = ["| slice | name | content |", "|---|---|---|"]
    lines += [f"| {r['start']}:{r['stop']} | `{r['name']}` | {r['doc']} |" for r in rows]
    return "\n".join(lines) + "\n"
