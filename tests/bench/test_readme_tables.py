"""The result tables of the README and docs/ are generated from bench/results/*.json and must not drift."""

from __future__ import annotations

import importlib.util
from collections import Counter
from pathlib import Path
from types import ModuleType

ROOT = Path(__file__).resolve().parents[2]


def _module() -> ModuleType:
    spec = importlib.util.spec_from_file_location("readme_tables", ROOT / "bench" / "readme_tables.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_page_is_current() -> None:
    module = _module()
    assert module.stale_pages() == [], "run `python bench/readme_tables.py` and commit the pages"


def test_every_renderer_has_exactly_one_block() -> None:
    module = _module()
    blocks = Counter(name for page in module.pages() for name in module.block_names(page.read_text(encoding="utf-8")))
    renderers = {p.stem for p in (ROOT / "bench" / "tables").glob("*.py")} - {"__init__", "common", "marl_common"}
    assert {name for name, n in blocks.items() if n != 1} == set()
    assert set(blocks) == renderers


def test_a_block_is_replaced_by_its_renderer(tmp_path: Path) -> None:
    module = _module()
    text = "a\n<!-- table:demo -->\nold\n<!-- /table:demo -->\nb\n"
    renderer = ROOT / "bench" / "tables" / "demo.py"
    assert not renderer.exists()
    renderer.write_text("def render(results_dir):\n    return '| x |\\n'\n", encoding="utf-8")
    try:
        assert module.render_tables(text, tmp_path) == "a\n<!-- table:demo -->\n| x |\n<!-- /table:demo -->\nb\n"
    finally:
        renderer.unlink()
