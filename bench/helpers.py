"""What the bench scripts share: the repository's paths and the options, loading and
command line of a benchmark that evaluates one stored policy.

The scripts run as ``.venv/bin/python bench/<script>.py``: Python puts ``bench/`` first
on ``sys.path`` (so a script imports its siblings by name), and the project is installed
in the environment (``uv sync``, editable), so ``services``, ``workers`` and ``bench``
import from anywhere without a script touching ``sys.path``.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

REPO_ROOT = Path(__file__).resolve().parents[1]
BENCH_DIR = REPO_ROOT / "bench"


def policy_parser(doc: str, name: str) -> argparse.ArgumentParser:
    """The options of a benchmark that evaluates one stored policy: ``--policy``,
    ``--episodes`` (``EvalConfig``'s) and where the result ``name`` goes."""
    from services.core.results import add_output_options
    from services.marl.config import EvalConfig

    parser = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    parser.add_argument("--policy", type=Path, required=True)
    parser.add_argument("--episodes", type=int, default=EvalConfig.episodes)
    add_output_options(parser, name)
    return parser


def load_eval_policy(path: Path) -> tuple[Any, dict[str, Any]]:
    """The policy artifact at ``path`` (model, metadata), with the evaluation's torch threads."""
    from services.marl.artifact import load_policy_artifact
    from services.marl.evaluate import use_eval_threads

    use_eval_threads()  # as deployed
    return load_policy_artifact(path)


def policy_command(script: str, args: argparse.Namespace, *options: str) -> str:
    """The command line that reproduces a policy benchmark's result."""
    from services.core.results import output_flag

    head = [f"python bench/{script}", f"--policy {args.policy}", f"--episodes {args.episodes}"]
    return " ".join([*head, *options, output_flag(args)])
