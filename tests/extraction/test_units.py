"""pint normalisation: SI values and the units the ontology's property names carry."""

from __future__ import annotations

import pytest

from services.extraction import units


def test_to_si_and_property_units() -> None:
    assert units.to_si(40, "degC") == units.SIValue(pytest.approx(313.15), "kelvin")  # type: ignore[arg-type]
    assert units.to_si(850, "mm").value == pytest.approx(0.85)
    assert units.to_si(180, "deg/s").value == pytest.approx(3.14159265)
    assert units.property_unit("max_speed_deg_s") == "deg/s"
    assert units.property_unit("reach_mm") == "mm" and units.property_unit("radius_m") == "m"
    assert units.property_unit("dof") is None


def test_convert_refuses_a_wrong_dimension() -> None:
    assert units.convert(0.85, "m", "mm") == pytest.approx(850.0)
    assert units.convert(5, "kg", "mm") is None
    assert units.same_dimension("deg/s", "rad/s") and not units.same_dimension("kg", "m")


@pytest.mark.parametrize(("surface", "unit"), [("°C", "degC"), ("° C", "degC"), ("°/s", "deg/s"), ("MM", "mm")])
def test_surface_spellings(surface: str, unit: str) -> None:
    assert units.pint_unit(surface) == unit
