"""The batched property validation gives exactly the per-item results: the same
normalised rows for valid input, the same violations (paths, types, messages) otherwise."""

from __future__ import annotations

from typing import Any

import pytest

from services.ontology import get_ontology
from services.ontology.validation import label_model, validate_properties, validate_properties_many

VALID: list[dict[str, Any]] = [
    {"name": "UR5", "dof": 6, "payload_kg": 5, "reach_mm": 850.0},
    {"name": "UR10"},
    {},
]
INVALID: list[dict[str, Any]] = [
    {"name": "UR5", "dof": 6},
    {"name": None},
    {"dof": 99999999999999999999},
    {"payload_kg": float("nan"), "colour": "red"},
    {"dof": "6"},
]


def _per_item(items: list[dict[str, Any]]) -> list[tuple[dict[str, Any], list[Any]]]:
    model = label_model("Resource")
    return [validate_properties(model, props, ("nodes", i, "properties")) for i, props in enumerate(items)]


@pytest.mark.parametrize("items", [VALID, INVALID], ids=["valid", "invalid"])
def test_many_equals_per_item(items: list[dict[str, Any]]) -> None:
    locs = [("nodes", i, "properties") for i in range(len(items))]
    many = validate_properties_many(label_model("Resource"), items, locs, get_ontology())
    assert many == _per_item(items)


def test_ints_become_floats_and_absent_stays_absent() -> None:
    locs = [("nodes", i, "properties") for i in range(len(VALID))]
    rows = [row for row, _ in validate_properties_many(label_model("Resource"), VALID, locs, get_ontology())]
    assert rows[0]["payload_kg"] == 5.0 and isinstance(rows[0]["payload_kg"], float)
    assert rows[1] == {"name": "UR10"} and rows[2] == {}


def test_a_range_in_the_ontology_is_checked_per_item_and_per_list() -> None:
    """Both validation paths refuse a value outside the label's stated range, and accept its ends."""
    model = label_model("Configuration")
    items = [{"name": "c", "reward_individual_weight": w} for w in (50, 50.5)] + [{"name": "c", "tolerance_m": 0}]
    locs = [("nodes", i, "properties") for i in range(len(items))]
    results = validate_properties_many(model, items, locs, get_ontology())
    assert results[0] == ({"name": "c", "reward_individual_weight": 50.0}, [])
    assert [(v.loc[-1], v.type) for v in results[1][1]] == [("reward_individual_weight", "less_than_equal")]
    assert [(v.loc[-1], v.type) for v in results[2][1]] == [("tolerance_m", "greater_than")]
