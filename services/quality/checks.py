"""Quality checks over a snapshot of the graph (section 3.1.1: "IKG requires a quality
check, which guarantees the uniqueness, consistency, validity, and free-of-conflict of
the stored knowledge"). Pure functions of the node and edge rows, so every check is
testable on its own; :func:`quality_report` reads the rows from Neo4j.

- uniqueness: duplicate candidates (entity resolution between stored nodes); below the
  merge threshold these are the merge proposals of text ingestion.
- validity: ontology violations in stored data (labels, properties, endpoint labels).
- consistency: contradictory values for one entity or model (two payloads for one robot
  model), inverted ranges, requirements of one task that cannot both hold, and
  precedence cycles (constraints that contradict each other).
- dangling / orphan: relationships to non-IKG nodes, and nodes with no relationship.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable, Sequence
from typing import Any, Literal

from pydantic import BaseModel, Field

from services.extraction.builder import known_entity
from services.extraction.resolution import ResolutionIndex, compact
from services.ontology import Ontology
from services.ontology.validation import label_model, relationship_model, validate_properties

Check = Literal["uniqueness", "validity", "consistency", "dangling", "orphan"]
CHECKS: tuple[Check, ...] = ("uniqueness", "validity", "consistency", "dangling", "orphan")
_SKIP_COMPARE = frozenset(
    {"name", "aliases", "description", "source", "provenance_documents", "provenance_spans", "extractor", "confidence"}
)


class Issue(BaseModel):
    check: Check
    kind: str = Field(description="e.g. duplicate_candidate, property_violation, conflicting_values, orphan_node.")
    severity: Literal["info", "warning", "error"]
    message: str
    nodes: list[str] = Field(default_factory=list)
    details: dict[str, Any] = Field(default_factory=dict)


class QualityReport(BaseModel):
    nodes: int
    edges: int
    summary: dict[str, int] = Field(description="Issues per check.")
    issues: list[Issue]
    text: str = Field(description="A readable summary.")


def uniqueness(
    nodes: list[dict[str, Any]], *, threshold: float, merge_threshold: float, embedding_property: str
) -> list[Issue]:
    index = ResolutionIndex.build(
        e for n in nodes if (e := known_entity({**n, "label": _label(n)}, embedding_property)) is not None
    )
    out = []
    for a, b, cand in index.duplicate_pairs(threshold):
        out.append(
            Issue(
                check="uniqueness",
                kind="duplicate_candidate",
                severity="warning" if cand.score >= merge_threshold else "info",
                message=f"{a.label} {a.names[0]!r} ({a.id}) and {b.names[0]!r} ({b.id}) may be one entity "
                f"(score {cand.score:.2f})",
                nodes=[a.id, b.id],
                details={"score": cand.score, "reasons": cand.reasons, "proposal": cand.score < merge_threshold},
            )
        )
    return out


def _label(node: dict[str, Any]) -> str | None:
    labels = node.get("labels") or []
    return labels[0] if len(labels) == 1 else None


def _ignored(key: str, ignore: frozenset[str]) -> bool:
    """Service-managed properties outside the ontology: the embedding and its ``embedding_*`` bookkeeping."""
    return key in ignore or any(key.startswith(f"{prefix}_") for prefix in ignore)


def validity(
    nodes: list[dict[str, Any]], edges: list[dict[str, Any]], ontology: Ontology, ignore: frozenset[str]
) -> list[Issue]:
    out = []
    for n in nodes:
        labels = [lbl for lbl in n.get("labels") or [] if lbl in ontology.labels]
        others = [lbl for lbl in n.get("labels") or [] if lbl not in ontology.labels]
        if len(labels) != 1 or others:
            out.append(
                Issue(
                    check="validity",
                    kind="bad_labels",
                    severity="error",
                    message=f"node {n['id']!r} has labels {n.get('labels')}; expected exactly one ontology label",
                    nodes=[n["id"]],
                )
            )
            continue
        props = {k: v for k, v in (n.get("properties") or {}).items() if k != "id" and not _ignored(k, ignore)}
        _, violations = validate_properties(label_model(labels[0], ontology), props, (str(n["id"]), "properties"))
        out += [
            Issue(
                check="validity",
                kind="property_violation",
                severity="error",
                message=f"{v.path}: {v.message}",
                nodes=[n["id"]],
                details={"path": v.path, "type": v.type},
            )
            for v in violations
        ]
    for e in edges:
        if not (e["source_is_ikg"] and e["target_is_ikg"]):
            continue  # reported by dangling()
        spec = ontology.relationships.get(e["type"])
        ends = [e["source"], e["target"]]
        if spec is None:
            out.append(
                Issue(
                    check="validity",
                    kind="unknown_relationship",
                    severity="error",
                    message=f"{e['source']} -[{e['type']}]-> {e['target']}: not an ontology relationship type",
                    nodes=ends,
                )
            )
            continue
        src, dst = (e["source_labels"] or [None])[0], (e["target_labels"] or [None])[0]
        if src is None or dst is None or not spec.allows(src, dst):
            out.append(
                Issue(
                    check="validity",
                    kind="endpoint_not_allowed",
                    severity="error",
                    message=f"{e['type']} does not allow {src} -> {dst} ({e['source']} -> {e['target']})",
                    nodes=ends,
                )
            )
        props = {k: v for k, v in (e.get("properties") or {}).items() if not _ignored(k, ignore)}
        _, violations = validate_properties(
            relationship_model(e["type"], ontology), props, (str(e["type"]), "properties")
        )
        out += [
            Issue(
                check="validity",
                kind="property_violation",
                severity="error",
                message=f"{e['source']} -[{v.path}]-> {e['target']}: {v.message}",
                nodes=ends,
                details={"path": v.path, "type": v.type},
            )
            for v in violations
        ]
    return out


def _same_entity_groups(nodes: list[dict[str, Any]]) -> dict[tuple[str, str], list[dict[str, Any]]]:
    """Nodes that describe one entity or model: one label and the same ``model`` (or name)."""
    groups: dict[tuple[str, str], list[dict[str, Any]]] = defaultdict(list)
    for n in nodes:
        label = _label(n)
        props = n.get("properties") or {}
        key = props.get("model") or props.get("name")
        if label and isinstance(key, str) and compact(key):
            groups[(label, compact(key))].append(n)
    return groups


def _interval(props: dict[str, Any]) -> tuple[float, float] | None:
    if "value" in props:
        v = float(props["value"])
        return v, v
    if "value_min" in props or "value_max" in props:
        return float(props.get("value_min", float("-inf"))), float(props.get("value_max", float("inf")))
    return None


def consistency(nodes: list[dict[str, Any]], edges: list[dict[str, Any]]) -> list[Issue]:
    out = []
    for (label, key), group in sorted(_same_entity_groups(nodes).items()):
        if len(group) < 2:
            continue
        values: dict[str, dict[str, Any]] = defaultdict(dict)
        for n in group:
            for prop, value in (n.get("properties") or {}).items():
                if prop not in _SKIP_COMPARE and prop != "id" and isinstance(value, int | float | str | bool):
                    values[prop][n["id"]] = value
        for prop, by_node in sorted(values.items()):
            if len(by_node) > 1 and len({repr(v) for v in by_node.values()}) > 1:
                out.append(
                    Issue(
                        check="consistency",
                        kind="conflicting_values",
                        severity="error",
                        message=f"{label} {key!r}: {prop} differs: "
                        + ", ".join(f"{i}={v!r}" for i, v in sorted(by_node.items())),
                        nodes=sorted(by_node),
                        details={"property": prop, "values": by_node},
                    )
                )
    by_id = {n["id"]: n for n in nodes}
    for n in nodes:
        props = n.get("properties") or {}
        if "value_min" in props and "value_max" in props and float(props["value_min"]) > float(props["value_max"]):
            out.append(
                Issue(
                    check="consistency",
                    kind="inverted_range",
                    severity="error",
                    message=f"{n['id']}: value_min {props['value_min']} > value_max {props['value_max']}",
                    nodes=[n["id"]],
                )
            )
    out += _contradictory_requirements(edges, by_id)
    out += _precedence_cycles(edges)
    return out


def _contradictory_requirements(edges: list[dict[str, Any]], by_id: dict[str, dict[str, Any]]) -> list[Issue]:
    """Two environment requirements of one task, of one kind, with disjoint admissible ranges."""
    needs: dict[str, list[str]] = defaultdict(list)
    for e in edges:
        if e["type"] in ("REQUIREMENT", "ENVIRONMENT") and "EnvironmentFactor" in (e["target_labels"] or []):
            needs[e["source"]].append(e["target"])
    out = []
    for task, factors in sorted(needs.items()):
        ranged = [
            (f, by_id[f]["properties"].get("kind"), iv)
            for f in sorted(set(factors))
            if f in by_id and (iv := _interval(by_id[f].get("properties") or {})) is not None
        ]
        for i, (fa, ka, (lo_a, hi_a)) in enumerate(ranged):
            for fb, kb, (lo_b, hi_b) in ranged[i + 1 :]:
                if ka is not None and ka == kb and (hi_a < lo_b or hi_b < lo_a):
                    out.append(
                        Issue(
                            check="consistency",
                            kind="contradictory_requirements",
                            severity="error",
                            message=f"{task} requires {fa} [{lo_a}, {hi_a}] and {fb} [{lo_b}, {hi_b}]: "
                            f"no {ka} satisfies both",
                            nodes=[task, fa, fb],
                        )
                    )
    return out


def _precedence_cycles(edges: list[dict[str, Any]]) -> list[Issue]:
    """PRECEDES must be acyclic: "a before b" and "b before a" cannot both hold."""
    succ: dict[str, list[str]] = defaultdict(list)
    for e in edges:
        if e["type"] == "PRECEDES":
            succ[e["source"]].append(e["target"])
    colour: dict[str, int] = {}
    cycles: list[list[str]] = []

    def visit(start: str) -> None:
        stack: list[tuple[str, Iterable[str]]] = [(start, iter(sorted(succ.get(start, []))))]
        path = [start]
        colour[start] = 1
        while stack:
            node, children = stack[-1]
            child = next(iter(children), None)  # type: ignore[call-overload]
            if child is None:
                stack.pop()
                path.pop()
                colour[node] = 2
                continue
            if colour.get(child) == 1:
                cycles.append(path[path.index(child) :] + [child])
            elif child not in colour:
                colour[child] = 1
                path.append(child)
                stack.append((child, iter(sorted(succ.get(child, [])))))

    for node in sorted(succ):
        if node not in colour:
            visit(node)
    return [
        Issue(
            check="consistency",
            kind="precedence_cycle",
            severity="error",
            message="PRECEDES cycle: " + " -> ".join(cycle),
            nodes=sorted(set(cycle)),
        )
        for cycle in cycles
    ]


def dangling(edges: list[dict[str, Any]]) -> list[Issue]:
    return [
        Issue(
            check="dangling",
            kind="dangling_relationship",
            severity="error",
            message=f"{e['source']} -[{e['type']}]-> {e['target']}: an endpoint is not an IKG node",
            nodes=[x for x, ikg in ((e["source"], e["source_is_ikg"]), (e["target"], e["target_is_ikg"])) if ikg and x],
            details={"source_is_ikg": e["source_is_ikg"], "target_is_ikg": e["target_is_ikg"]},
        )
        for e in edges
        if not (e["source_is_ikg"] and e["target_is_ikg"])
    ]


def orphans(nodes: list[dict[str, Any]]) -> list[Issue]:
    return [
        Issue(
            check="orphan",
            kind="orphan_node",
            severity="info",
            message=f"{n['id']} ({_label(n)}) has no relationship",
            nodes=[n["id"]],
        )
        for n in nodes
        if int(n.get("degree", 0)) == 0
    ]


def run_checks(
    nodes: list[dict[str, Any]],
    edges: list[dict[str, Any]],
    ontology: Ontology,
    *,
    proposal_threshold: float,
    merge_threshold: float,
    embedding_property: str = "embedding",
) -> QualityReport:
    ignore = frozenset({embedding_property})
    issues = [
        *uniqueness(
            nodes, threshold=proposal_threshold, merge_threshold=merge_threshold, embedding_property=embedding_property
        ),
        *validity(nodes, edges, ontology, ignore),
        *consistency(nodes, edges),
        *dangling(edges),
        *orphans(nodes),
    ]
    summary: dict[str, int] = {check: sum(1 for i in issues if i.check == check) for check in CHECKS}
    return QualityReport(
        nodes=len(nodes),
        edges=len(edges),
        summary=summary,
        issues=issues,
        text=summary_text(len(nodes), len(edges), issues, summary),
    )


def narrowed(report: QualityReport, checks: Sequence[str]) -> QualityReport:
    """The report of only ``checks``: their issues, their counts and the text about them."""
    wanted = tuple(check for check in CHECKS if check in checks)
    issues = [issue for issue in report.issues if issue.check in wanted]
    summary: dict[str, int] = {check: report.summary[check] for check in wanted}
    text = summary_text(report.nodes, report.edges, issues, summary, checks=wanted)
    return report.model_copy(update={"issues": issues, "summary": summary, "text": text})


def summary_text(
    n_nodes: int, n_edges: int, issues: list[Issue], summary: dict[str, int], *, checks: Sequence[str] = CHECKS
) -> str:
    lines = [f"IKG quality: {n_nodes} nodes, {n_edges} relationships, {len(issues)} issue(s)"]
    for check in checks:
        kinds: dict[str, int] = defaultdict(int)
        for issue in issues:
            if issue.check == check:
                kinds[issue.kind] += 1
        detail = ", ".join(f"{k} {v}" for k, v in sorted(kinds.items())) or "ok"
        lines.append(f"  {check:<12} {summary[check]:>5}  {detail}")
    return "\n".join(lines)
