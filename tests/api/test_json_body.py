"""JSON bodies are read as JSON Schema reads them (services/api/json_body.py)."""

from __future__ import annotations

import json

import pytest

from services.api.json_body import loads


def test_an_integral_number_is_an_integer() -> None:
    assert loads('{"a": 5.0, "b": 5.5, "c": -0.0, "d": 1e3, "e": 7}') == {"a": 5, "b": 5.5, "c": 0, "d": 1000, "e": 7}
    assert isinstance(loads("5.0"), int) and isinstance(loads("5.5"), float)


@pytest.mark.parametrize("text", ["NaN", "[Infinity]", '{"x": -Infinity}', "1e400", "[-1e999]"])
def test_what_no_json_number_holds_is_malformed(text: str) -> None:
    with pytest.raises(json.JSONDecodeError):
        loads(text)
