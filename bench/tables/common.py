"""Small helpers the table renderers share."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any


def load(results_dir: Path, name: str) -> dict[str, Any]:
    """One results JSON by file name (``name.json``); a clear error if a benchmark never ran."""
    path = results_dir / f"{name}.json"
    if not path.is_file():
        raise SystemExit(f"missing {path}: run the benchmark that writes it")
    data: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    return data


def table(header: list[str], rows: list[list[str]]) -> str:
    """A Markdown table."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(cell.replace("|", "\\|") for cell in row) + " |" for row in rows]
    return "\n".join(lines) + "\n"
