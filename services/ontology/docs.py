"""Renders the ontology as a Markdown page (docs/ontology.md and the OpenAPI description)."""

from __future__ import annotations

from collections.abc import Iterable

from services.ontology.model import Ontology, PropertySpec


def _prop_row(spec: PropertySpec) -> str:
    enum = " \\| ".join(spec.enum) if spec.enum else ""
    kind = spec.type + (f" ({enum})" if enum else "") + _range(spec)
    required = "yes" if spec.required else ""
    owned = "service" if spec.owned else ""
    return f"| `{spec.name}` | {kind} | {required} | {owned} | {spec.description} |"


def _range(spec: PropertySpec) -> str:
    """The admissible interval in interval notation, e.g. ``[0, 50]`` or ``(0, 0.5]``."""
    if spec.minimum is not None:
        low = f"[{spec.minimum:g}"
    elif spec.exclusive_minimum is not None:
        low = f"({spec.exclusive_minimum:g}"
    elif spec.maximum is not None:
        low = "(-inf"
    else:
        return ""
    high = f"{spec.maximum:g}]" if spec.maximum is not None else "inf)"
    return f" {low}, {high}"


def _props_table(specs: dict[str, PropertySpec]) -> list[str]:
    return [
        "| property | type | required | written by | meaning |",
        "|---|---|---|---|---|",
        *map(_prop_row, specs.values()),
        "",
    ]


def _codes(names: Iterable[str]) -> str:
    return ", ".join(f"`{n}`" for n in sorted(names)) or "none"


def render_owned(ontology: Ontology) -> list[str]:
    """The ``owned`` section: what no ingest path may set (the service's own state)."""
    every_label = frozenset.intersection(*(spec.owned_properties for spec in ontology.labels.values()))
    lines = [
        "## Service-managed knowledge",
        "",
        "The service owns these, and writes them through its own code (training, seeding, the",
        "embedding and analytics refreshes). Every ingest path (`POST /v1/ingest`, `/v1/ingest/csv`",
        "with spec sheets, `/v1/ingest/text` and its dry run, `ikg seed`) refuses them with a 422",
        "that names each one (violation type `service_owned`), and writes nothing. Reads return them.",
        "",
        f"- Labels (every property, and every relationship touching such a node): {_codes(ontology.owned_labels)}",
        f"- Properties of every node: {_codes(every_label)}",
    ]
    for label in ontology.labels.values():
        extra = label.owned_properties - every_label
        if extra and not label.owned:
            lines.append(f"- Properties of {label.name}: {_codes(extra)}")
    lines.append(f"- Relationship types: {_codes(ontology.owned_relationships)}")
    for rel in ontology.relationships.values():
        if rel.owned_properties and not rel.owned:
            lines.append(f"- Properties of {rel.name}: {_codes(rel.owned_properties)}")
    return [*lines, ""]


def render_markdown(ontology: Ontology) -> str:
    lines = [
        "# IKG ontology",
        "",
        f"Generated from `schema/ontology.yaml` (version {ontology.version}) by `ikg ontology docs`.",
        "Every node has a string `id`, unique across the graph, and carries the label `IkgNode` as well.",
        "",
        *render_owned(ontology),
        "## Node labels",
        "",
    ]
    for label in ontology.labels.values():
        owned = ["Managed by the service: no ingest may create or change these nodes.", ""] if label.owned else []
        lines += [f"### {label.name}", "", label.description, "", *owned, *_props_table(label.properties)]
    lines += ["## Relationship types", ""]
    for rel in ontology.relationships.values():
        owned = ["Managed by the service: no ingest may create these relationships.", ""] if rel.owned else []
        lines += [
            f"### {rel.name}",
            "",
            rel.description,
            "",
            f"From: {', '.join(sorted(rel.from_labels))}  ",
            f"To: {', '.join(sorted(rel.to_labels))}",
            "",
            *owned,
            *_props_table(rel.properties),
        ]
    return "\n".join(lines)
