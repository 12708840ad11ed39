"""docs/configuration.md names every IKG_* setting, in a table generated from Settings."""

from __future__ import annotations

from services.core import settings_docs
from services.core.settings import Settings


def test_configuration_page_is_current() -> None:
    text = settings_docs.PAGE.read_text(encoding="utf-8")
    assert settings_docs.updated(text) == text, "run: .venv/bin/python -m services.core.settings_docs"


def test_every_setting_is_in_the_table_with_a_description() -> None:
    table = settings_docs.render()
    for name, field in Settings.model_fields.items():
        assert f"`IKG_{name.upper()}`" in table
        assert field.description, f"Settings.{name} needs a docstring"
