"""A config dataclass is the one source of each field's default, docstring and range."""

from __future__ import annotations

import dataclasses
import typing

import pytest
from pydantic import ValidationError
from typer.testing import CliRunner

from services.cli.marl import app
from services.core.dataclass_fields import FieldRangeError, field_docs, interval, request_model
from services.marl.config import EvalConfig, TrainConfig
from services.sim.config import EnvConfig

CONFIGS = (EnvConfig, TrainConfig, EvalConfig)


def _numeric(cls: type) -> list[str]:
    hints = typing.get_type_hints(cls)
    out = []
    for f in dataclasses.fields(cls):
        hint = hints[f.name]
        args = [a for a in typing.get_args(hint) if a is not type(None)] if typing.get_origin(hint) is not tuple else []
        if (args or [hint])[0] in (int, float):
            out.append(f.name)
    return out


@pytest.mark.parametrize("cls", CONFIGS)
def test_every_numeric_field_has_a_range_and_a_docstring(cls: type) -> None:
    docs = field_docs(cls)
    for name in _numeric(cls):
        iv = interval(cls, name)
        assert (iv.ge, iv.gt) != (None, None) and (iv.le, iv.lt) != (None, None), f"{cls.__name__}.{name}"
        assert docs.get(name), f"{cls.__name__}.{name} has no docstring"


def test_n_arms_is_1_to_30() -> None:
    iv = interval(EnvConfig, "n_arms")
    assert (iv.ge, iv.le) == (1, 30)
    for bad in (0, 31, 2_000_000):
        with pytest.raises(FieldRangeError, match="n_arms"):
            EnvConfig(n_arms=bad)


def test_construction_lists_every_violation() -> None:
    with pytest.raises(FieldRangeError) as caught:
        TrainConfig(batch_size=0, buffer_size=10**12, gradient_steps=10**6, net_arch=(10**6,))
    names = {name for name, _ in caught.value.violations}
    assert {"buffer_size", "batch_size", "gradient_steps", "net_arch.0"} <= names
    with pytest.raises(ValueError, match="target_max_radius"):
        EnvConfig(target_min_radius=0.8)


def test_request_model_has_the_dataclass_defaults_and_ranges() -> None:
    model = request_model(EnvConfig, name="EnvProbe", exclude={"extra"})
    assert model().model_dump()["horizon"] == EnvConfig().horizon
    assert model.model_fields["tolerance"].description == field_docs(EnvConfig)["tolerance"]
    with pytest.raises(ValidationError) as caught:
        model(n_arms=31, tolerance=0.0, surprise=1)
    assert {e["loc"] for e in caught.value.errors()} == {("n_arms",), ("tolerance",), ("surprise",)}
    schema = model.model_json_schema()["properties"]["n_arms"]
    assert (schema["minimum"], schema["maximum"]) == (1, 30)


def test_cli_enforces_the_ranges() -> None:
    wide = {"COLUMNS": "200"}
    result = CliRunner().invoke(app, ["train", "--arms", "31"], env=wide)
    assert result.exit_code == 2 and "--arms" in result.output and "30" in result.output
    result = CliRunner().invoke(app, ["train", "--tolerance", "0"], env=wide)
    assert result.exit_code == 2 and "tolerance" in result.output
