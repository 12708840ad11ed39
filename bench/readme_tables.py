"""Regenerates the README's result tables from ``bench/results/*.json``.

The README holds blocks delimited by ``<!-- table:NAME -->`` and ``<!-- /table:NAME -->``.
For each NAME, ``bench/tables/NAME.py`` defines ``render(results_dir: Path) -> str``,
which returns the Markdown (table rows plus the command that reproduces them) built
only from the JSON files the benchmarks wrote, so a README figure cannot drift from
its data.

    python bench/readme_tables.py           # rewrite README.md in place
    python bench/readme_tables.py --check   # exit 1 if README.md is out of date
"""

from __future__ import annotations

import argparse
import importlib.util
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
RESULTS = ROOT / "bench" / "results"
TABLES = ROOT / "bench" / "tables"
_BLOCK = re.compile(r"(<!-- table:(?P<name>[a-z0-9_]+) -->\n)(?P<body>.*?)(<!-- /table:(?P=name) -->)", re.DOTALL)


def _renderer(name: str):  # type: ignore[no-untyped-def]
    path = TABLES / f"{name}.py"
    if not path.is_file():
        raise SystemExit(f"README block 'table:{name}' has no renderer {path.relative_to(ROOT)}")
    spec = importlib.util.spec_from_file_location(f"bench_tables_{name}", path)
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.render


def render_readme(text: str, results_dir: Path = RESULTS) -> str:
    """The README text with every table block regenerated."""

    def replace(match: re.Match[str]) -> str:
        body = _renderer(match["name"])(results_dir).rstrip("\n") + "\n"
        return match.group(1) + body + match.group(4)

    return _BLOCK.sub(replace, text)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="only check; exit 1 if README.md is stale")
    args = parser.parse_args(argv)
    current = README.read_text(encoding="utf-8")
    fresh = render_readme(current)
    if args.check:
        if fresh != current:
            print("README.md tables are stale: run `python bench/readme_tables.py`", file=sys.stderr)
            return 1
        return 0
    README.write_text(fresh, encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
