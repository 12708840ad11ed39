"""What the bench scripts share: the repository's paths.

The scripts run as ``.venv/bin/python bench/<script>.py``: Python puts ``bench/`` first
on ``sys.path`` (so a script imports its siblings by name), and the project is installed
in the environment (``uv sync``, editable), so ``services``, ``workers`` and ``bench``
import from anywhere without a script touching ``sys.path``.
"""

from __future__ import annotations

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]
BENCH_DIR = REPO_ROOT / "bench"
