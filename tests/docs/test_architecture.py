"""docs/architecture.md maps every equation and every line of the paper's algorithms to a
function, and every function it names exists in the file it links."""

from __future__ import annotations

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PAGE = ROOT / "docs" / "architecture.md"
TEXT = PAGE.read_text(encoding="utf-8")
# [`name`](../path.py) or [`Class.method`](../path.py)
_CODE_LINK = re.compile(r"\[`([A-Za-z_][\w.]*)`\]\(([^)#]+\.py)\)")


def _defined(path: Path) -> set[str]:
    """Top-level functions, classes and assignments, and ``Class.method`` of a module."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    names: set[str] = set()
    for node in tree.body:
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            names.add(node.name)
        elif isinstance(node, ast.ClassDef):
            names.add(node.name)
            names |= {
                f"{node.name}.{item.name}"
                for item in node.body
                if isinstance(item, ast.FunctionDef | ast.AsyncFunctionDef)
            }
        elif isinstance(node, ast.Assign | ast.AnnAssign):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            names |= {t.id for t in targets if isinstance(t, ast.Name)}
    return names


def _section(title: str) -> str:
    start = TEXT.index(f"## {title}")
    end = TEXT.find("\n## ", start + 1)
    return TEXT[start : end if end != -1 else None]


def _lines_named(text: str) -> set[int]:
    covered: set[int] = set()
    for first, last in re.findall(r"\b[Ll]ines? (\d+)(?:[–-](\d+))?", text):
        covered |= set(range(int(first), int(last or first) + 1))
    return covered


def test_every_named_function_exists_where_the_page_links() -> None:
    links = _CODE_LINK.findall(TEXT)
    assert len(links) > 50
    missing = []
    for name, target in links:
        path = (PAGE.parent / target).resolve()
        if name not in _defined(path):
            missing.append(f"{name} in {path.relative_to(ROOT)}")
    assert missing == []


def test_every_equation_is_mapped() -> None:
    mapped = {int(n) for n in re.findall(r"\*\*Eqs?\. (\d+)", TEXT)}
    mapped |= {n for a, b in re.findall(r"\*\*Eq\. (\d+)[–-](\d+)", TEXT) for n in range(int(a), int(b) + 1)}
    assert mapped >= set(range(1, 14))


def test_every_line_of_both_algorithms_is_mapped() -> None:
    algorithm_1 = _section("Section 3.1.2")
    algorithm_2 = _section("Section 3.2")
    assert _lines_named(algorithm_1) >= set(range(1, 42))
    assert _lines_named(algorithm_2) >= set(range(1, 21))
    assert "Reuse" in algorithm_1 and "packaging" in _section("Section 3.3").lower()


def test_the_diagram_shows_the_worker_job_and_policy_layer() -> None:
    diagram = _section("The service layers")
    for part in ("Redis", "worker", "Job node", "run_job", "ArtifactStore", "reconciler", "Policy"):
        assert part in diagram
