"""Pydantic models built from the ontology, one per label and per relationship type.

Validation collects *every* violation with its JSON path, so a client can fix a
whole batch in one round trip (the API answers 422 and writes nothing).
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from typing import Annotated, Any, Literal, NotRequired

from pydantic import BaseModel, ConfigDict, Field, Strict, TypeAdapter, ValidationError, create_model
from typing_extensions import TypedDict

from services.core.limits import MAX_LIST_ITEMS, MAX_STRING_CHARS
from services.ontology.model import Ontology, PropertySpec, get_ontology
from services.ontology.violations import Loc, Violation, ViolationError, null_value, unknown_property

__all__ = [
    "Violation",
    "ViolationError",
    "element_type",
    "label_model",
    "python_type",
    "relationship_model",
    "validate_properties",
    "validate_properties_many",
]

INT64_MIN = -(2**63)
INT64_MAX = 2**63 - 1
# Neo4j stores 64-bit integers and finite doubles only: anything else is refused here,
# before a driver or database error could turn it into a 5xx.
StrictFloat = Annotated[float, Strict(), Field(allow_inf_nan=False)]  # accepts 5 and 5.0, rejects "5", true, NaN
StrictStr = Annotated[str, Strict(), Field(max_length=MAX_STRING_CHARS)]
StrictInt = Annotated[int, Strict(), Field(ge=INT64_MIN, le=INT64_MAX)]
StrictBool = Annotated[bool, Strict()]

_BASE_TYPES: dict[str, Any] = {
    "string": StrictStr,
    "integer": StrictInt,
    "float": StrictFloat,
    "boolean": StrictBool,
    "string_list": Annotated[list[StrictStr], Field(max_length=MAX_LIST_ITEMS)],
    "float_list": Annotated[list[StrictFloat], Field(max_length=MAX_LIST_ITEMS)],
}


_ELEMENT_TYPES: dict[str, Any] = {"string_list": StrictStr, "float_list": StrictFloat}


def element_type(spec: PropertySpec) -> Any:
    """The type of one item of a list property (``contains`` compares against it)."""
    return _ELEMENT_TYPES[spec.type]


def python_type(spec: PropertySpec) -> Any:
    if spec.enum:
        return Literal[spec.enum]
    base = _BASE_TYPES[spec.type]
    if spec.minimum is None and spec.exclusive_minimum is None and spec.maximum is None:
        return base
    # The ontology's range: a stored value outside it could not be used (a Configuration's
    # weights must build a marl_spec), so it is refused at ingest, before anything is written.
    return Annotated[base, Field(ge=spec.minimum, gt=spec.exclusive_minimum, le=spec.maximum)]


class _PropertiesBase(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _build_model(model_name: str, specs: dict[str, PropertySpec]) -> type[BaseModel]:
    fields: dict[str, Any] = {}
    for name, spec in specs.items():
        annotation = python_type(spec)
        if spec.required:
            fields[name] = (annotation, Field(description=spec.description))
        else:
            # Not nullable (Neo4j cannot store null): absent means "not set", so the JSON
            # schema says exactly what is accepted.
            fields[name] = (annotation, Field(default=None, description=spec.description))
    return create_model(model_name, __base__=_PropertiesBase, **fields)


@lru_cache(maxsize=4)
def _models(ontology: Ontology) -> tuple[dict[str, type[BaseModel]], dict[str, type[BaseModel]]]:
    labels = {n: _build_model(f"{n}Properties", s.properties) for n, s in ontology.labels.items()}
    rels = {
        n: _build_model(f"{n.title().replace('_', '')}EdgeProperties", s.properties)
        for n, s in ontology.relationships.items()
    }
    return labels, rels


def _list_adapter(model_name: str, specs: dict[str, PropertySpec]) -> TypeAdapter[list[dict[str, Any]]]:
    """The same fields as :func:`_build_model` as a ``TypedDict``: a list of them validates
    in one call inside pydantic-core and comes back as plain dicts with absent keys absent
    (what ``model_dump(exclude_none=True)`` gives), with no Python work per item."""
    fields = {name: python_type(s) if s.required else NotRequired[python_type(s)] for name, s in specs.items()}
    make_typed_dict: Any = TypedDict  # built at run time from the ontology
    typed = make_typed_dict(model_name, fields)
    typed.__pydantic_config__ = ConfigDict(extra="forbid")
    adapter: TypeAdapter[list[dict[str, Any]]] = TypeAdapter(list[typed])  # type: ignore[valid-type]
    return adapter


@lru_cache(maxsize=4)
def _list_adapters(
    ontology: Ontology,
) -> dict[type[BaseModel], TypeAdapter[list[dict[str, Any]]]]:
    labels, rels = _models(ontology)
    adapters = {labels[n]: _list_adapter(f"{n}Row", s.properties) for n, s in ontology.labels.items()}
    adapters.update({rels[n]: _list_adapter(f"{n}Row", s.properties) for n, s in ontology.relationships.items()})
    return adapters


def warm_validators(ontology: Ontology) -> None:
    """Build every label's and type's validators now (about a second of CPU) rather than in
    the first ingest request; the API calls it in a thread at start-up."""
    _list_adapters(ontology)


def label_model(label: str, ontology: Ontology | None = None) -> type[BaseModel]:
    return _models(ontology or get_ontology())[0][label]


def relationship_model(rel_type: str, ontology: Ontology | None = None) -> type[BaseModel]:
    return _models(ontology or get_ontology())[1][rel_type]


def validate_properties(
    model: type[BaseModel], properties: dict[str, Any], loc: Loc
) -> tuple[dict[str, Any], list[Violation]]:
    """Validate and normalise (ints given for floats become floats). Nulls are refused:
    Neo4j cannot store them, and silently dropping a value would hide a client bug."""
    violations = [null_value((*loc, key)) for key, value in properties.items() if value is None]
    try:
        parsed = model.model_validate({k: v for k, v in properties.items() if v is not None})
    except ValidationError as exc:
        owner = model.__name__.removesuffix("Properties")
        for v in pydantic_violations(exc, loc):
            if v.type == "extra_forbidden":
                v = unknown_property(tuple(v.loc), str(v.loc[-1]), owner, model.model_fields)
            violations.append(v)
        return {}, violations
    if violations:
        return {}, violations
    return parsed.model_dump(exclude_none=True), []


def validate_properties_many(
    model: type[BaseModel], items: Sequence[dict[str, Any]], locs: Sequence[Loc], ontology: Ontology
) -> list[tuple[dict[str, Any], list[Violation]]]:
    """:func:`validate_properties` of many property maps of one label or type, with the
    same results. A valid list is checked in one pydantic-core call (the ingest of 50k
    items spent most of its validation time in per-item Python calls); if any item
    fails, every item goes through :func:`validate_properties`, so the violations and
    their messages are exactly those of the per-item path."""
    adapter = _list_adapters(ontology).get(model)
    if adapter is not None:
        try:
            return [(row, []) for row in adapter.validate_python(items)]
        except ValidationError:
            pass
    return [validate_properties(model, props, loc) for props, loc in zip(items, locs, strict=True)]


def pydantic_violations(exc: ValidationError, loc: Loc = ()) -> list[Violation]:
    """Pydantic's errors as violations under ``loc`` (its types and messages pass through)."""
    return [
        Violation((*loc, *error["loc"]), str(error["msg"]), str(error["type"]))
        for error in exc.errors(include_url=False)
    ]
