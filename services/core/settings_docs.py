"""The configuration table of docs/configuration.md, generated from the Settings class (one source).

``python -m services.core.settings_docs`` rewrites the block between
``<!-- settings -->`` and ``<!-- /settings -->`` in docs/configuration.md; ``--check``
exits 1 if the page is stale (tests/core/test_settings_docs.py runs the check).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

from pydantic import SecretStr

from services.core.settings import REPO_ROOT, Settings

PAGE = REPO_ROOT / "docs" / "configuration.md"
START, END = "<!-- settings -->", "<!-- /settings -->"


def _default(value: Any) -> str:
    if value is None or isinstance(value, SecretStr):
        return "(unset)"
    if isinstance(value, Path):
        try:
            return f"`{value.relative_to(REPO_ROOT)}`"
        except ValueError:
            return f"`{value}`"
    if value == "":
        return "(empty)"
    return f"`{value}`"


def render() -> str:
    rows = ["| Variable | Default | Meaning |", "|---|---|---|"]
    for name, field in Settings.model_fields.items():
        description = " ".join((field.description or "").split()).replace("``", "`").replace("|", "\\|")
        rows.append(f"| `IKG_{name.upper()}` | {_default(field.default)} | {description} |")
    return "\n".join(rows)


def updated(text: str) -> str:
    head, start, rest = text.partition(START)
    _, end, tail = rest.partition(END)
    if not start or not end:
        raise ValueError(f"{PAGE.name} has no {START} ... {END} block")
    return f"{head}{START}\n{render()}\n{END}{tail}"


def main(argv: list[str]) -> int:
    text = PAGE.read_text(encoding="utf-8")
    new = updated(text)
    if "--check" in argv:
        if new != text:
            print(f"{PAGE.relative_to(REPO_ROOT)} is stale; run python -m services.core.settings_docs", file=sys.stderr)
            return 1
        return 0
    PAGE.write_text(new, encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
