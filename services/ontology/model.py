"""Typed view of ``schema/ontology.yaml``.

The ontology is data so that validation, the Cypher allow-lists, the DDL and the
docs page can never drift apart: they are all derived from this one object.

Its ``owned`` section says which labels, properties and relationship types the service
manages itself (jobs, policies, embedding models, hashes, analytics): they are flagged
``owned`` on the specs here, and no ingest path may set them.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from functools import cached_property, lru_cache
from pathlib import Path
from typing import Any, Literal, cast

import yaml

from services.core.settings import REPO_ROOT

PropertyType = Literal["string", "integer", "float", "boolean", "string_list", "float_list"]
PROPERTY_TYPES: frozenset[str] = frozenset(["string", "integer", "float", "boolean", "string_list", "float_list"])
DEFAULT_ONTOLOGY_PATH = REPO_ROOT / "schema" / "ontology.yaml"
# Every IKG node also carries this label, so that an id is unique across the whole
# graph and an edge can find its endpoints through one index.
BASE_LABEL = "IkgNode"


@dataclass(frozen=True)
class PropertySpec:
    name: str
    type: PropertyType
    required: bool = False
    description: str = ""
    enum: tuple[str, ...] | None = None
    minimum: float | None = None
    """Smallest admissible value (inclusive) of a number property."""
    exclusive_minimum: float | None = None
    """The value a number property must exceed."""
    maximum: float | None = None
    """Largest admissible value (inclusive) of a number property."""
    owned: bool = False
    """Written only by the service; no ingest path may set it."""


@dataclass(frozen=True)
class LabelSpec:
    name: str
    description: str
    properties: dict[str, PropertySpec]
    owned: bool = False
    """The service creates and writes every node of this label (and every edge touching one)."""

    @cached_property
    def owned_properties(self) -> frozenset[str]:
        """Properties of this label that only the service writes (all of them if the label is owned)."""
        return frozenset(name for name, spec in self.properties.items() if spec.owned)


@dataclass(frozen=True)
class RelationshipSpec:
    name: str
    description: str
    from_labels: frozenset[str]
    to_labels: frozenset[str]
    properties: dict[str, PropertySpec]
    owned: bool = False
    """Only the service creates relationships of this type."""

    @cached_property
    def owned_properties(self) -> frozenset[str]:
        return frozenset(name for name, spec in self.properties.items() if spec.owned)

    def allows(self, source_label: str, target_label: str) -> bool:
        return source_label in self.from_labels and target_label in self.to_labels


@dataclass(frozen=True, eq=False)
class Ontology:
    """Compared and hashed by identity: it is loaded once and used as a cache key."""

    version: int
    labels: dict[str, LabelSpec]
    relationships: dict[str, RelationshipSpec]
    path: Path = field(default=DEFAULT_ONTOLOGY_PATH)

    def label(self, name: str) -> LabelSpec:
        """The label spec; KeyError if the label is not in the allow-list."""
        return self.labels[name]

    def relationship(self, name: str) -> RelationshipSpec:
        return self.relationships[name]

    def require_label(self, name: str) -> str:
        """Return ``name`` if allow-listed; raise ValueError otherwise (Cypher safety)."""
        if name not in self.labels:
            raise ValueError(f"label {name!r} is not in the ontology")
        return name

    def require_relationship(self, name: str) -> str:
        if name not in self.relationships:
            raise ValueError(f"relationship type {name!r} is not in the ontology")
        return name

    @cached_property
    def owned_labels(self) -> frozenset[str]:
        return frozenset(name for name, spec in self.labels.items() if spec.owned)

    @cached_property
    def owned_relationships(self) -> frozenset[str]:
        return frozenset(name for name, spec in self.relationships.items() if spec.owned)


def _parse_property(name: str, raw: dict[str, Any], where: str) -> PropertySpec:
    ptype = raw.get("type")
    if ptype not in PROPERTY_TYPES:
        raise ValueError(f"{where}.{name}: unknown property type {ptype!r}")
    if name == "id" or not name.isidentifier() or name.startswith("_"):
        raise ValueError(f"{where}.{name}: reserved or invalid property name")
    enum = raw.get("enum")
    bounds = {key: None if raw.get(key) is None else float(raw[key]) for key in _BOUNDS}
    if any(v is not None for v in bounds.values()) and ptype not in ("integer", "float"):
        raise ValueError(f"{where}.{name}: {', '.join(_BOUNDS)} apply to integer and float properties only")
    return PropertySpec(
        name=name,
        type=cast(PropertyType, ptype),
        required=bool(raw.get("required", False)),
        description=str(raw.get("description", "")),
        enum=tuple(str(v) for v in enum) if enum else None,
        minimum=bounds["minimum"],
        exclusive_minimum=bounds["exclusive_minimum"],
        maximum=bounds["maximum"],
    )


_BOUNDS = ("minimum", "exclusive_minimum", "maximum")


def _parse_properties(raw: dict[str, Any] | None, where: str) -> dict[str, PropertySpec]:
    return {name: _parse_property(name, spec, where) for name, spec in (raw or {}).items()}


@dataclass(frozen=True)
class _Owned:
    """The ``owned`` section of the file, checked against the labels and types it names."""

    labels: frozenset[str]
    node_properties: frozenset[str]
    label_properties: dict[str, frozenset[str]]
    relationships: frozenset[str]
    relationship_properties: dict[str, frozenset[str]]


def _names(raw: Any, where: str) -> frozenset[str]:
    if raw is None:
        return frozenset()
    if not isinstance(raw, list) or not all(isinstance(x, str) for x in raw):
        raise ValueError(f"{where}: expected a list of names")
    return frozenset(raw)


def _parse_owned(raw: dict[str, Any] | None) -> _Owned:
    raw = raw or {}
    unknown = sorted(set(raw) - {f.name for f in fields(_Owned)})
    if unknown:
        raise ValueError(f"owned: unknown keys {unknown}")
    return _Owned(
        labels=_names(raw.get("labels"), "owned.labels"),
        node_properties=_names(raw.get("node_properties"), "owned.node_properties"),
        label_properties={
            k: _names(v, f"owned.label_properties.{k}") for k, v in (raw.get("label_properties") or {}).items()
        },
        relationships=_names(raw.get("relationships"), "owned.relationships"),
        relationship_properties={
            k: _names(v, f"owned.relationship_properties.{k}")
            for k, v in (raw.get("relationship_properties") or {}).items()
        },
    )


def _mark_owned(
    specs: dict[str, PropertySpec], owned: frozenset[str], where: str, *, everything: bool = False
) -> dict[str, PropertySpec]:
    missing = sorted(owned - specs.keys())
    if missing:
        raise ValueError(f"{where}: owned properties {missing} are not declared")
    return {n: replace(s, owned=True) if everything or n in owned else s for n, s in specs.items()}


def _check_known(names: Any, known: dict[str, Any], where: str) -> None:
    unknown = sorted(set(names) - known.keys())
    if unknown:
        raise ValueError(f"{where}: unknown {unknown}")


def load_ontology(path: Path = DEFAULT_ONTOLOGY_PATH) -> Ontology:
    """Parse and check the ontology file. Errors name the offending entry."""
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    owned = _parse_owned(data.get("owned"))
    common_node = _parse_properties(data.get("common_node_properties"), "common_node_properties")
    common_node = _mark_owned(common_node, owned.node_properties, "owned.node_properties")
    common_edge = _parse_properties(data.get("common_edge_properties"), "common_edge_properties")
    _check_known(owned.labels | owned.label_properties.keys(), data["labels"], "owned labels")
    _check_known(owned.relationships | owned.relationship_properties.keys(), data["relationships"], "owned types")
    labels: dict[str, LabelSpec] = {}
    for name, raw in data["labels"].items():
        if not name.isidentifier() or name == BASE_LABEL:
            raise ValueError(f"labels.{name}: invalid label name")
        own = _parse_properties(raw.get("properties"), f"labels.{name}")
        props = _mark_owned(
            {**common_node, **own},
            owned.label_properties.get(name, frozenset()),
            f"owned.label_properties.{name}",
            everything=name in owned.labels,
        )
        labels[name] = LabelSpec(name, str(raw.get("description", "")), props, owned=name in owned.labels)
    relationships: dict[str, RelationshipSpec] = {}
    for name, raw in data["relationships"].items():
        if not name.isidentifier() or not name.isupper():
            raise ValueError(f"relationships.{name}: types are UPPER_SNAKE_CASE identifiers")
        ends = {"from": frozenset(raw["from"]), "to": frozenset(raw["to"])}
        for end, allowed in ends.items():
            unknown = sorted(allowed - labels.keys())
            if unknown:
                raise ValueError(f"relationships.{name}.{end}: unknown labels {unknown}")
        own = _parse_properties(raw.get("properties"), f"relationships.{name}")
        relationships[name] = RelationshipSpec(
            name=name,
            description=str(raw.get("description", "")),
            from_labels=ends["from"],
            to_labels=ends["to"],
            properties=_mark_owned(
                {**common_edge, **own},
                owned.relationship_properties.get(name, frozenset()),
                f"owned.relationship_properties.{name}",
                everything=name in owned.relationships,
            ),
            owned=name in owned.relationships,
        )
    return Ontology(int(data["version"]), labels, relationships, path)


@lru_cache(maxsize=1)
def get_ontology() -> Ontology:
    return load_ontology()
