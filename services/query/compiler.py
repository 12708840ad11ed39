"""Compiles a :class:`RuleQuery` into one parameterised Cypher statement.

This is the single place that assembles Cypher. Labels, relationship types and
property names come only from the ontology allow-list (and are back-quoted);
operators come from a fixed table; every value is a ``$parameter`` after being
type-checked against the property's declared type. Anything else is a violation.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from pydantic import TypeAdapter, ValidationError

from services.ontology import Ontology, PropertySpec
from services.ontology.model import BASE_LABEL
from services.ontology.validation import element_type, pydantic_violations, python_type
from services.ontology.violations import (
    RULE_QUERY_INVALID,
    Loc,
    Violation,
    ViolationError,
    VType,
    unknown_label,
    unknown_property,
    unknown_type,
)
from services.query.models import Condition, NodePattern, RuleQuery

_COMPARE = {"=": "=", "!=": "<>", "<": "<", "<=": "<=", ">": ">", ">=": ">="}
_ORDERED_TYPES = {"string", "integer", "float"}
_LIST_TYPES = {"string_list", "float_list"}
_ARROWS = {"out": ("-", "->"), "in": ("<-", "-"), "both": ("-", "-")}


@dataclass
class CompiledQuery:
    cypher: str
    parameters: dict[str, Any] = field(default_factory=dict)


@dataclass
class _Builder:
    ontology: Ontology
    violations: list[Violation] = field(default_factory=list)
    params: dict[str, Any] = field(default_factory=dict)
    where: list[str] = field(default_factory=list)

    def param(self, value: Any) -> str:
        name = f"p{len(self.params)}"
        self.params[name] = value
        return f"${name}"

    def node(self, pattern: NodePattern, var: str, loc: Loc) -> str:
        label = pattern.label
        specs: dict[str, PropertySpec]
        if label is None:
            # Without a label only the properties every label shares can be typed.
            any_label = next(iter(self.ontology.labels.values()))
            specs = {k: v for k, v in any_label.properties.items() if _is_common(self.ontology, k)}
            text = f"({var}:{BASE_LABEL})"
        elif label not in self.ontology.labels:
            self.violations.append(unknown_label((*loc, "label"), label, self.ontology.labels))
            return f"({var})"
        else:
            specs = self.ontology.label(label).properties
            text = f"({var}:{BASE_LABEL}:`{label}`)"
        if pattern.id is not None:
            self.where.append(f"{var}.id = {self.param(pattern.id)}")
        self.conditions(pattern.where, specs, var, (*loc, "where"), label or BASE_LABEL)
        return text

    def conditions(
        self, conditions: list[Condition], specs: dict[str, PropertySpec], var: str, loc: Loc, owner: str
    ) -> None:
        for i, cond in enumerate(conditions):
            spec = specs.get(cond.property)
            here = (*loc, i)
            if spec is None:
                self.violations.append(unknown_property((*here, "property"), cond.property, owner, specs))
                continue
            clause = self.condition(cond, spec, var, here)
            if clause:
                self.where.append(clause)

    def condition(self, cond: Condition, spec: PropertySpec, var: str, path: Loc) -> str | None:
        ref = f"{var}.`{spec.name}`"
        is_list = spec.type in _LIST_TYPES
        element = element_type(spec) if is_list else python_type(spec)
        if cond.op in ("=", "!="):
            value = self.check(python_type(spec), cond.value, path)
            return None if value is _BAD else f"{ref} {_COMPARE[cond.op]} {self.param(value)}"
        if cond.op in ("<", "<=", ">", ">="):
            if spec.type not in _ORDERED_TYPES:
                return self.bad_op(cond, spec, path)
            value = self.check(element, cond.value, path)
            return None if value is _BAD else f"{ref} {_COMPARE[cond.op]} {self.param(value)}"
        if cond.op == "in":
            if is_list:
                return self.bad_op(cond, spec, path)
            value = self.check(list[element], cond.value, path)  # type: ignore[valid-type]
            return None if value is _BAD else f"{ref} IN {self.param(value)}"
        if cond.op == "contains":
            if is_list:
                value = self.check(element, cond.value, path)
                return None if value is _BAD else f"{self.param(value)} IN {ref}"
            if spec.type != "string":
                return self.bad_op(cond, spec, path)
            value = self.check(str, cond.value, path)
            return None if value is _BAD else f"{ref} CONTAINS {self.param(value)}"
        # starts_with
        if spec.type != "string":
            return self.bad_op(cond, spec, path)
        value = self.check(str, cond.value, path)
        return None if value is _BAD else f"{ref} STARTS WITH {self.param(value)}"

    def check(self, annotation: Any, value: Any, path: Loc) -> Any:
        try:
            return TypeAdapter(annotation).validate_python(value, strict=True)
        except ValidationError as exc:
            self.violations.extend(pydantic_violations(exc, (*path, "value")))
            return _BAD

    def bad_op(self, cond: Condition, spec: PropertySpec, path: Loc) -> str | None:
        self.violations.append(
            Violation(
                (*path, "op"),
                f"operator {cond.op!r} does not apply to {spec.type} property {spec.name!r}",
                VType.BAD_OPERATOR,
            )
        )
        return None


_BAD = object()
VALUE_CHECKS = (
    "string_type",
    "int_type",
    "float_type",
    "bool_type",
    "list_type",
    "literal_error",
    "greater_than_equal",
    "less_than_equal",
)
"""Pydantic's error types a condition value can get when it is checked against the
property's type (strict; integers within 64 bits; enums as literals)."""


def _is_common(ontology: Ontology, prop: str) -> bool:
    return all(prop in spec.properties for spec in ontology.labels.values())


def compile_rule_query(query: RuleQuery, ontology: Ontology) -> CompiledQuery:
    """Raise :class:`ViolationError` with every violation, or return Cypher + parameters."""
    b = _Builder(ontology)
    parts = [b.node(query.start, "n0", ("start",))]
    labels = [query.start.label]
    for i, hop in enumerate(query.hops, start=1):
        path: Loc = ("hops", i - 1)
        for j, t in enumerate(hop.types):
            if t not in ontology.relationships:
                b.violations.append(unknown_type((*path, "types", j), t, ontology.relationships))
        types = [t for t in hop.types if t in ontology.relationships]
        left, right = _ARROWS[hop.direction]
        type_text = (":" + "|".join(f"`{t}`" for t in types)) if types else ""
        edge_specs = _edge_specs(ontology, types)
        b.conditions(hop.where, edge_specs, f"r{i}", (*path, "where"), "|".join(types) or "any relationship")
        node_text = b.node(hop.node, f"n{i}", (*path, "node"))
        _check_endpoints(b, ontology, types, hop.direction, labels[-1], hop.node.label, path)
        labels.append(hop.node.label)
        parts.append(f"{left}[r{i}{type_text}]{right}{node_text}")
    if b.violations:
        raise ViolationError(b.violations, title=RULE_QUERY_INVALID)
    variables = ", ".join(f"n{i}" for i in range(len(query.hops) + 1))
    lines = ["MATCH " + "".join(parts)]
    if b.where:
        lines.append("WHERE " + "\n  AND ".join(b.where))
    lines.append(
        f"RETURN [x IN [{variables}] | {{id: x.id, "
        f"label: [l IN labels(x) WHERE l <> '{BASE_LABEL}'][0], properties: properties(x)}}] AS nodes"
    )
    lines.append(f"LIMIT {b.param(query.limit)}")
    return CompiledQuery("\n".join(lines), b.params)


def _edge_specs(ontology: Ontology, types: list[str]) -> dict[str, PropertySpec]:
    """Edge properties every chosen type declares (all types when none are chosen)."""
    chosen = [ontology.relationship(t) for t in types] or list(ontology.relationships.values())
    common = set.intersection(*(set(spec.properties) for spec in chosen))
    return {name: chosen[0].properties[name] for name in sorted(common)}


def _check_endpoints(
    b: _Builder,
    ontology: Ontology,
    types: list[str],
    direction: str,
    left_label: str | None,
    right_label: str | None,
    path: Loc,
) -> None:
    """A structural condition no ontology edge can satisfy is a mistake worth reporting."""
    if not types or left_label is None or right_label is None:
        return
    if left_label not in ontology.labels or right_label not in ontology.labels:
        return

    def possible(rel: str) -> bool:
        spec = ontology.relationship(rel)
        forward = spec.allows(left_label, right_label)
        backward = spec.allows(right_label, left_label)
        return {"out": forward, "in": backward, "both": forward or backward}[direction]

    if not any(possible(t) for t in types):
        b.violations.append(
            Violation(
                (*path, "types"),
                f"no edge of {types} connects {left_label} to {right_label} in direction {direction!r}",
                VType.IMPOSSIBLE_PATH,
            )
        )
