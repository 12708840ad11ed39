"""Quantities with units, normalised to SI with pint (attribute extraction, section 3.1.1).

The ontology's numeric properties carry their unit in the name (``payload_kg``,
``reach_mm``, ``max_speed_deg_s``, ``radius_m``); a value is parsed once, converted to
SI, and from SI to whatever unit the target property names. A unit whose dimension
does not fit the property (``5 kg`` for ``reach_mm``) is refused, not coerced.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

# Surface spellings seen in manufacturing text -> pint unit expressions.
UNIT_ALIASES: dict[str, str] = {
    "°c": "degC",
    "° c": "degC",
    "ºc": "degC",
    "degc": "degC",
    "deg c": "degC",
    "celsius": "degC",
    "°f": "degF",
    "k": "kelvin",
    "°/s": "deg/s",
    "° / s": "deg/s",
    "deg/s": "deg/s",
    "degrees/s": "deg/s",
    "degrees per second": "deg/s",
    "°/sec": "deg/s",
    "rad/s": "rad/s",
    "°": "deg",
    "º": "deg",
    "deg": "deg",
    "degree": "deg",
    "degrees": "deg",
    "rad": "rad",
    "kg": "kg",
    "g": "g",
    "t": "tonne",
    "lb": "lb",
    "lbs": "lb",
    "mm": "mm",
    "cm": "cm",
    "m": "m",
    "µm": "um",
    "μm": "um",
    "um": "um",
    "mm/s": "mm/s",
    "m/s": "m/s",
    "m/min": "m/min",
    "mm/min": "mm/min",
    "l/min": "liter/minute",
    "rpm": "revolution/minute",
    "pa": "Pa",
    "kpa": "kPa",
    "mpa": "MPa",
    "khz": "kHz",
    "n·m": "N*m",
    "n m": "N*m",
    "nm": "N*m",
    "n.m": "N*m",
    "n": "N",
    "kn": "kN",
    "v": "V",
    "kv": "kV",
    "mv": "mV",
    "a": "A",
    "w": "W",
    "kw": "kW",
    "kwh": "kWh",
    "%": "percent",
    "hz": "Hz",
    "s": "s",
    "min": "min",
    "h": "hour",
    "bar": "bar",
    "db": "dimensionless",
}

# Property-name suffix -> unit the property is stored in.
SUFFIX_UNITS: tuple[tuple[str, str], ...] = (
    ("_deg_s", "deg/s"),
    ("_kg", "kg"),
    ("_mm", "mm"),
    ("_m", "m"),
    ("_deg", "deg"),
)

# Python regex alternation of the unit spellings, longest first so "mm/s" wins over "mm".
UNIT_PATTERN = "|".join(
    re.escape(u).replace(r"\ ", r"\s?") for u in sorted(UNIT_ALIASES, key=len, reverse=True) if u != "db"
)


@lru_cache(maxsize=1)
def registry() -> Any:
    """One registry per process (building one takes ~0.3 s; pint is imported on first use)."""
    import pint

    return pint.UnitRegistry(autoconvert_offset_to_baseunit=True)


@dataclass(frozen=True)
class SIValue:
    """A quantity in SI base units, with the unit written out (``kilogram``, ``kelvin``)."""

    value: float
    unit: str


def pint_unit(surface: str) -> str | None:
    """The pint expression for a unit as written in text, or ``None`` if unknown."""
    key = re.sub(r"\s+", " ", surface.strip().lower())
    return UNIT_ALIASES.get(key)


OFFSET_UNITS = frozenset({"degC", "degF"})
"""Units whose conversion is affine, not a factor: always converted by pint itself."""


@lru_cache(maxsize=1024)
def _si_factor(unit: str) -> tuple[float, str]:
    quantity = registry().Quantity(1.0, unit).to_base_units()
    return float(quantity.magnitude), str(quantity.units)


@lru_cache(maxsize=1024)
def _factor(unit: str, target: str) -> float:
    return float(registry().Quantity(1.0, unit).to(target).magnitude)


def to_si(value: float, unit: str) -> SIValue:
    """``to_si(40, "degC") == SIValue(313.15, "kelvin")``; ``unit`` is a pint expression.

    Multiplicative units use a cached pint factor (parsing a unit costs ~0.5 ms)."""
    if unit in OFFSET_UNITS:
        quantity = registry().Quantity(value, unit).to_base_units()
        return SIValue(float(quantity.magnitude), str(quantity.units))
    factor, base = _si_factor(unit)
    return SIValue(value * factor, base)


def property_unit(prop: str) -> str | None:
    """The unit a property stores its value in, from its name (``reach_mm`` -> ``mm``)."""
    for suffix, unit in SUFFIX_UNITS:
        if prop.endswith(suffix):
            return unit
    return None


def convert(value: float, unit: str, target: str) -> float | None:
    """``value`` ``unit`` in ``target`` units, or ``None`` when the dimensions differ."""
    if not same_dimension(unit, target):
        return None
    if unit in OFFSET_UNITS or target in OFFSET_UNITS:
        return float(registry().Quantity(value, unit).to(target).magnitude)
    return value * _factor(unit, target)


@lru_cache(maxsize=1024)
def same_dimension(unit: str, target: str) -> bool:
    ureg = registry()
    return bool(ureg.Quantity(1, unit).dimensionality == ureg.Quantity(1, target).dimensionality)
