"""A config dataclass is the one source of each field's default, docstring and range."""

from __future__ import annotations

import dataclasses
import json
import typing
from typing import Any

import pytest
from fastapi import APIRouter, FastAPI
from fastapi.testclient import TestClient
from pydantic import ValidationError
from typer.testing import CliRunner

from services.api.json_body import JsonSchemaRoute
from services.api.problems import install_problem_handlers
from services.cli.marl import app
from services.core.dataclass_fields import CROSS_FIELD, FieldRangeError, field_docs, interval, request_model
from services.jobs.spec import TrainingSpec
from services.marl.config import ENT_COEF_PATTERN, Controller, EvalConfig, SafetyConfig, TrainConfig
from services.marl.registry import BASELINES
from services.sim.config import EnvConfig
from services.sim.scene import Coordinate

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


def _strict_app() -> TestClient:
    """The service's own JSON decoding and 422s around the generated request models."""
    app = FastAPI()
    install_problem_handlers(app, retry_after_s=1)
    router = APIRouter(route_class=JsonSchemaRoute)

    @router.post("/spec")
    async def spec(body: TrainingSpec) -> dict[str, Any]:
        return body.model_dump(mode="json", exclude_unset=True)

    app.include_router(router)
    return TestClient(app)


def _violations(response: Any) -> dict[str, str]:
    assert response.status_code == 422, response.text
    return {v["path"]: v["type"] for v in response.json()["violations"]}


@pytest.mark.parametrize(
    ("body", "path", "kind"),
    [
        ({"env": {"n_arms": True}}, "body.env.n_arms", "int_type"),
        ({"env": {"n_arms": "4"}}, "body.env.n_arms", "int_type"),
        ({"env": {"n_arms": 2.5}}, "body.env.n_arms", "int_type"),
        ({"evaluation": {"seed": False}}, "body.evaluation.seed", "int_type"),
        ({"env": {"layout_yaw_jitter": True}}, "body.env.layout_yaw_jitter", "float_type"),
        ({"env": {"layout_yaw_jitter": "0.5"}}, "body.env.layout_yaw_jitter", "float_type"),
        ({"env": {"right_of_way": 1}}, "body.env.right_of_way", "bool_type"),
        ({"env": {"action_mode": 1}}, "body.env.action_mode", "literal_error"),
        ({"train": {"ent_coef": 0}}, "body.train.ent_coef", "string_type"),
        ({"train": {"net_arch": [64, True]}}, "body.train.net_arch[1]", "int_type"),
        ({"train": {"safety": {"clearance": "0.1"}}}, "body.train.safety.clearance", "float_type"),
        ({"train": {"demo_controller": "nobody"}}, "body.train.demo_controller", "literal_error"),
        ({"train": {"ent_coef": "hot"}}, "body.train.ent_coef", "string_pattern_mismatch"),
    ],
)
def test_a_request_takes_json_schema_types_only(body: dict[str, Any], path: str, kind: str) -> None:
    assert _violations(_strict_app().post("/spec", json=body)).get(path) == kind


def test_a_nested_dataclass_is_strict_and_keeps_its_rules() -> None:
    client = _strict_app()
    layout = {"base_positions": [[0, 0, 0], [1, 0, True]], "base_yaws": [0, 0]}
    found = _violations(client.post("/spec", json={"env": {"n_arms": 2, "layout": layout}}))
    assert found == {"body.env.layout.base_positions[1][2]": "float_type"}
    layout = {"base_positions": [[0, 0, 0], [1, 0, 0]], "base_yaws": [0]}
    found = _violations(client.post("/spec", json={"env": {"n_arms": 2, "layout": layout}}))
    assert found == {"body.env.layout": CROSS_FIELD}  # LayoutSpec.__post_init__: one yaw per base
    layout = {"base_positions": [[0, 0, 0], [60, 0, 0]], "base_yaws": [0, 0]}
    assert "body.env.layout.base_positions[1][0]" in _violations(
        client.post("/spec", json={"env": {"n_arms": 2, "layout": layout}})
    )


def test_a_rule_between_fields_is_the_one_422_a_schema_valid_request_gets() -> None:
    """JSON Schema states each field's type, choices and range, not a rule between two."""
    client = _strict_app()
    found = _violations(client.post("/spec", json={"env": {"target_min_radius": 0.8, "target_max_radius": 0.5}}))
    assert found == {"body": CROSS_FIELD}
    found = _violations(client.post("/spec", json={"env": {"n_arms": 2, "min_arms": 3}}))
    assert found == {"body": CROSS_FIELD}


def test_what_json_schema_accepts_a_request_accepts() -> None:
    """An integer for a number, ``5.0`` for an integer (JSON Schema's reading), lists for tuples."""
    body = {
        "env": {"n_arms": 2, "w_group": 1, "layout_yaw_jitter": 0, "right_of_way": True},
        "train": {"net_arch": [64, 64], "learning_rate": 1, "safety": {"scales": [1, 0]}},
        "evaluation": {"seed": 7},
    }
    text = json.dumps(body).replace('"n_arms": 2,', '"n_arms": 2.0,')
    response = _strict_app().post("/spec", content=text, headers={"Content-Type": "application/json"})
    assert response.status_code == 200, response.text
    spec = TrainingSpec.model_validate(body)
    assert response.json()["env"]["n_arms"] == 2 and spec.env_config().w_group == 1.0
    assert TrainConfig(**spec.train_overrides()).safety == SafetyConfig(scales=(1.0, 0.0))
    assert TrainingSpec.model_validate_json(spec.model_dump_json()).config_hash() == spec.config_hash()


def test_the_schema_states_the_choices_and_ranges_the_dataclasses_hold() -> None:
    schemas = TrainingSpec.model_json_schema(ref_template="{model}")["$defs"]
    train = schemas["TrainFields"]["properties"]
    assert train["demo_controller"]["enum"] == list(typing.get_args(Controller))
    assert set(train["demo_controller"]["enum"]) == set(BASELINES)
    position = schemas["LayoutSpec"]["properties"]["base_positions"]["items"]["prefixItems"][0]
    (coordinate,) = Coordinate.__metadata__
    assert (position["minimum"], position["maximum"]) == (coordinate.ge, coordinate.le) == (-50.0, 50.0)
    assert schemas["LayoutSpec"]["additionalProperties"] is False
    assert train["ent_coef"]["pattern"] == ENT_COEF_PATTERN
    seed = schemas["EvalFields"]["properties"]["seed"]
    assert seed["type"] == "integer" and (seed["minimum"], seed["maximum"]) == (0, 2**32 - 1)
