"""A config dataclass is the one source of its fields: default, docstring and range.

Ranges are written into the field's annotation with ``annotated_types``
(``n_arms: Annotated[int, Interval(ge=1, le=30)] = 4``). Everything else reads them
from there:

* :func:`check_fields`, called by the dataclass's ``__post_init__``, so no instance
  outside its ranges exists, however it was built (Python, CLI, a recorded JSON);
* :func:`request_model`, the pydantic model of the fields a request may set, with the
  same defaults, descriptions, ranges and choices (and so the OpenAPI schema and every
  422), and with JSON Schema's types (:func:`strict`): what the schema refuses, the
  request refuses;
* the CLI (``services.cli.dataclass_options``), which shows and enforces the range.
"""

from __future__ import annotations

import ast
import dataclasses
import inspect
import textwrap
import types
import typing
from collections.abc import Iterable
from functools import cache
from typing import Annotated, Any

from annotated_types import BaseMetadata, GroupedMetadata, Interval
from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    PlainSerializer,
    StrictBool,
    StrictFloat,
    StrictInt,
    StrictStr,
    TypeAdapter,
    ValidationError,
    create_model,
)
from pydantic_core import PydanticCustomError

CROSS_FIELD = "cross_field"
"""Violation type of a rule between fields (``target_min_radius`` below ``target_max_radius``,
one yaw per base, ...): the one kind of 422 a request valid against the schema can get
from a config, since JSON Schema states each field's type, choices and range but no rule
between two fields."""

_STRICT: dict[Any, Any] = {bool: StrictBool, int: StrictInt, float: StrictFloat, str: StrictStr}
"""JSON Schema's scalar types: ``integer`` takes no ``true`` and no ``"5"`` (and a JSON
``5.0`` reaches a route as ``5``, ``services.api.json_body``), ``number`` takes an integer
but no boolean or string, ``boolean`` only ``true``/``false``, ``string`` only a string."""


class FieldRangeError(ValueError):
    """Fields outside their declared ranges; ``violations`` has one ``(field, message)`` each."""

    def __init__(self, cls: type, violations: list[tuple[str, str]]) -> None:
        self.violations = violations
        listed = "; ".join(f"{name}: {message}" for name, message in violations)
        super().__init__(f"{cls.__name__}: {listed}")


@cache
def field_docs(cls: type) -> dict[str, str]:
    """Field name -> the string literal written under it in the class body."""
    tree = ast.parse(textwrap.dedent(inspect.getsource(cls)))
    body = tree.body[0].body  # type: ignore[attr-defined]
    docs: dict[str, str] = {}
    for node, nxt in zip(body, body[1:], strict=False):
        if (
            isinstance(node, ast.AnnAssign)
            and isinstance(node.target, ast.Name)
            and isinstance(nxt, ast.Expr)
            and isinstance(nxt.value, ast.Constant)
            and isinstance(nxt.value.value, str)
        ):
            docs[node.target.id] = " ".join(nxt.value.value.split())
    return docs


@cache
def field_annotations(cls: type) -> dict[str, Any]:
    """Field name -> its annotation with the range metadata kept (``Annotated[...]``)."""
    return typing.get_type_hints(cls, include_extras=True)


@cache
def _adapter(cls: type, name: str) -> TypeAdapter[Any]:
    return TypeAdapter(field_annotations(cls)[name])


def _constraints(annotation: Any) -> Iterable[Any]:
    if typing.get_origin(annotation) in (typing.Union, types.UnionType):  # ``X | None``
        for arg in typing.get_args(annotation):
            yield from _constraints(arg)
        return
    for meta in getattr(annotation, "__metadata__", ()):
        if isinstance(meta, GroupedMetadata):
            yield from meta
        elif isinstance(meta, BaseMetadata):
            yield meta


def interval(cls: type, name: str) -> Interval:
    """The numeric range of a field (open ends are ``None``), e.g. for a CLI ``min``/``max``."""
    out: dict[str, Any] = {}
    for meta in _constraints(field_annotations(cls)[name]):
        for bound in ("gt", "ge", "lt", "le"):
            if getattr(meta, bound, None) is not None:
                out[bound] = getattr(meta, bound)
    return Interval(**out)


def check_fields(instance: Any) -> None:
    """Raise :class:`FieldRangeError` listing every field of ``instance`` outside its range.

    The same ranges and validators as :func:`request_model` judge each value, so a request
    and a direct construction accept the same values; only the types are laxer here (a
    numpy integer for an ``int`` is fine in Python, not in a request)."""
    cls: type = type(instance)
    violations: list[tuple[str, str]] = []
    for f in dataclasses.fields(instance):
        if not f.init:
            continue
        try:
            _adapter(cls, f.name).validate_python(getattr(instance, f.name))
        except ValidationError as exc:
            for error in exc.errors():
                where = ".".join(str(p) for p in (f.name, *error["loc"]))
                violations.append((where, str(error["msg"])))
    if violations:
        raise FieldRangeError(cls, violations)


def strict(annotation: Any) -> Any:
    """``annotation`` with every scalar made strict (:data:`_STRICT`), through ``Annotated``
    (its ranges and validators kept), unions, tuples and lists; a nested config dataclass
    becomes its own strict model that builds the dataclass (:func:`_dataclass_model`).
    Containers stay lax on purpose: a JSON array is a tuple's only form."""
    if annotation in _STRICT:
        return _STRICT[annotation]
    origin, args = typing.get_origin(annotation), typing.get_args(annotation)
    if origin is Annotated:
        return Annotated[(strict(args[0]), *annotation.__metadata__)]
    if origin in (typing.Union, types.UnionType):
        return typing.Union[tuple(strict(a) for a in args)]  # noqa: UP007 (built from a tuple)
    if origin is tuple:
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple[strict(args[0]), ...]  # type: ignore[misc]
        return tuple[tuple(strict(a) for a in args)]  # type: ignore[misc]
    if origin is list:
        return list[strict(args[0])]  # type: ignore[misc]
    if isinstance(annotation, type) and dataclasses.is_dataclass(annotation):
        return _dataclass_model(annotation)
    return annotation


def cross_field_error(exc: ValueError) -> PydanticCustomError:
    """A broken rule between fields (a dataclass's ``__post_init__``) as a :data:`CROSS_FIELD` violation."""
    if isinstance(exc, ValidationError):
        rule = "; ".join(".".join(map(str, e["loc"])) + ": " + str(e["msg"]) for e in exc.errors())
    else:
        rule = str(exc)
    return PydanticCustomError(CROSS_FIELD, "{rule}", {"rule": rule})


def _as_dict(value: Any) -> dict[str, Any]:
    return dataclasses.asdict(value)


@cache
def _dataclass_model(cls: type) -> Any:
    """A nested config dataclass (``EnvConfig.layout``, ``TrainConfig.safety``) as a field:
    validated by its strict model, then built, so its ``__post_init__`` rules hold too (a
    broken one is a ``value_error`` at the field's path), and dumped as the dataclass."""
    model = request_model(cls, name=cls.__name__)

    def build(value: BaseModel) -> Any:
        try:
            return cls(**{name: getattr(value, name) for name in type(value).model_fields})
        except ValueError as exc:  # the fields are in range (validated above): a rule between them
            raise cross_field_error(exc) from exc

    return Annotated[model, AfterValidator(build), PlainSerializer(_as_dict)]


def request_model(cls: type, *, name: str, exclude: Iterable[str] = ()) -> type[BaseModel]:
    """A pydantic model of ``cls``'s fields minus ``exclude``: the dataclass's defaults,
    docstrings (as descriptions), ranges and choices, JSON Schema's types (:func:`strict`),
    unknown fields refused. Dump it with ``exclude_unset=True`` to get only what a client set."""
    skipped = set(exclude)
    docs = field_docs(cls)
    hints = field_annotations(cls)
    fields: dict[str, Any] = {}
    for f in dataclasses.fields(cls):
        if f.name in skipped or not f.init:
            continue
        if f.default is not dataclasses.MISSING:
            default: Any = Field(default=f.default, description=docs.get(f.name))
        elif f.default_factory is not dataclasses.MISSING:
            default = Field(default_factory=f.default_factory, description=docs.get(f.name))
        else:
            default = Field(description=docs.get(f.name))
        fields[f.name] = (strict(hints[f.name]), default)
    model: type[BaseModel] = create_model(  # type: ignore[call-overload]
        name,
        __config__=ConfigDict(extra="forbid", arbitrary_types_allowed=True),
        __doc__=(cls.__doc__ or "").strip().splitlines()[0] if cls.__doc__ else None,
        **fields,
    )
    return model
