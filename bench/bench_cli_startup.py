"""Start-up of the ``ikg`` CLI: ``ikg --help`` against the interpreter alone and against
importing every command module (what the CLI did before its commands were loaded lazily).

Each variant runs ``--repeats`` times, interleaved, as a fresh process with the
environment of this machine kind (``PYTHONDONTWRITEBYTECODE=1``: only the bytecode that
``uv sync --compile-bytecode`` wrote is used). Wall time depends on how busy the cores
are; CPU time (user + system of the child) much less, so both are recorded.

    .venv/bin/python bench/bench_cli_startup.py [--repeats 15] [--update-results]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from services.core.results import add_output_options, output_path

REPO_ROOT = Path(__file__).resolve().parents[1]
IKG = str(Path(sys.executable).with_name("ikg"))
NAME = "cli_startup"
EVERY_COMMAND_MODULE = "import " + ", ".join(
    f"services.cli.{m}" for m in ("serve", "graph_commands", "worker", "extraction", "neo4j", "decompose", "sim",
                                 "embed", "marl")
)  # fmt: skip
VARIANTS: dict[str, list[str]] = {
    "ikg --help": [IKG, "--help"],
    "python -c pass (interpreter alone)": [sys.executable, "-c", "pass"],
    "import every command module (eager CLI)": [sys.executable, "-c", EVERY_COMMAND_MODULE],
}


def _once(command: list[str]) -> tuple[float, float]:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(command, cwd=REPO_ROOT, env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"},
                   stdout=subprocess.DEVNULL, check=True)  # fmt: skip
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def run(repeats: int) -> dict[str, Any]:
    samples: dict[str, dict[str, list[float]]] = {name: {"wall_s": [], "cpu_s": []} for name in VARIANTS}
    load_start = os.getloadavg()
    for _ in range(repeats):
        for name, command in VARIANTS.items():
            wall, cpu = _once(command)
            samples[name]["wall_s"].append(wall)
            samples[name]["cpu_s"].append(cpu)
    summary = {
        name: {key: round(statistics.median(values), 4) for key, values in s.items()} for name, s in samples.items()
    }
    return {
        "command": f"python bench/bench_cli_startup.py --repeats {repeats}",
        "repeats": repeats,
        "median": summary,
        "samples": samples,
        "target_s": 1.0,
        "loadavg_at_start": [round(x, 2) for x in load_start],
        "loadavg_at_end": [round(x, 2) for x in os.getloadavg()],
        "nproc": os.cpu_count(),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=15)
    add_output_options(parser, NAME)
    args = parser.parse_args(argv)
    result = run(args.repeats)
    path = output_path(args, NAME)
    path.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    for name, values in result["median"].items():
        print(f"{name:45s} wall {values['wall_s']:.3f} s   cpu {values['cpu_s']:.3f} s")
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
