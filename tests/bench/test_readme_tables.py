"""The README's result tables are generated from bench/results/*.json and must not drift."""

from __future__ import annotations

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _module():  # type: ignore[no-untyped-def]
    spec = importlib.util.spec_from_file_location("readme_tables", ROOT / "bench" / "readme_tables.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_readme_tables_are_current() -> None:
    module = _module()
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert module.render_readme(text) == text, "run `python bench/readme_tables.py` and commit README.md"


def test_a_block_is_replaced_by_its_renderer(tmp_path: Path) -> None:
    module = _module()
    text = "a\n<!-- table:demo -->\nold\n<!-- /table:demo -->\nb\n"
    renderer = ROOT / "bench" / "tables" / "demo.py"
    assert not renderer.exists()
    renderer.write_text("def render(results_dir):\n    return '| x |\\n'\n", encoding="utf-8")
    try:
        assert module.render_readme(text, tmp_path) == "a\n<!-- table:demo -->\n| x |\n<!-- /table:demo -->\nb\n"
    finally:
        renderer.unlink()
