"""Regenerates the result tables of the README and of docs/*.md from ``bench/results/*.json``.

A page holds blocks delimited by ``<!-- table:NAME -->`` and ``<!-- /table:NAME -->``.
For each NAME, ``bench/tables/NAME.py`` defines ``render(results_dir: Path) -> str``,
which returns the Markdown (table rows plus the command that reproduces them) built
only from the JSON files the benchmarks wrote, so a documented figure cannot drift
from its data. Each renderer's block lives on exactly one page.

    python bench/readme_tables.py           # rewrite the pages in place
    python bench/readme_tables.py --check   # exit 1 if a page is out of date
"""

from __future__ import annotations

import argparse
import importlib.util
import re
import sys
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "bench" / "results"
TABLES = ROOT / "bench" / "tables"
_BLOCK = re.compile(r"(<!-- table:(?P<name>[a-z0-9_]+) -->\n)(?P<body>.*?)(<!-- /table:(?P=name) -->)", re.DOTALL)


def pages() -> list[Path]:
    """Every page that may hold a table block: the README and docs/*.md."""
    return [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def block_names(text: str) -> list[str]:
    """The table blocks of one page, in order."""
    return [match["name"] for match in _BLOCK.finditer(text)]


def _renderer(name: str) -> Callable[[Path], str]:
    path = TABLES / f"{name}.py"
    if not path.is_file():
        raise SystemExit(f"block 'table:{name}' has no renderer {path.relative_to(ROOT)}")
    spec = importlib.util.spec_from_file_location(f"bench_tables_{name}", path)
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    render: Callable[[Path], str] = module.render
    return render


def render_tables(text: str, results_dir: Path = RESULTS) -> str:
    """The page's text with every table block regenerated."""

    def replace(match: re.Match[str]) -> str:
        body = _renderer(match["name"])(results_dir).rstrip("\n") + "\n"
        return match.group(1) + body + match.group(4)

    return _BLOCK.sub(replace, text)


def stale_pages(results_dir: Path = RESULTS) -> list[Path]:
    """The pages whose tables differ from what the results give."""
    texts = {page: page.read_text(encoding="utf-8") for page in pages()}
    return [page for page, text in texts.items() if render_tables(text, results_dir) != text]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="only check; exit 1 if a page is stale")
    args = parser.parse_args(argv)
    if args.check:
        stale = stale_pages()
        for page in stale:
            print(f"{page.relative_to(ROOT)}: tables are stale; run `python bench/readme_tables.py`", file=sys.stderr)
        return 1 if stale else 0
    for page in pages():
        current = page.read_text(encoding="utf-8")
        fresh = render_tables(current)
        if fresh != current:
            page.write_text(fresh, encoding="utf-8")
            print(f"updated {page.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
