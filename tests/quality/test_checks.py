"""Each kind of defect is found by its check (pure functions over graph rows)."""

from __future__ import annotations

from typing import Any

from services.ontology import get_ontology
from services.quality.checks import consistency, dangling, orphans, run_checks, uniqueness, validity


def node(id_: str, label: str, degree: int = 1, **props: Any) -> dict[str, Any]:
    return {"id": id_, "labels": [label], "properties": {"id": id_, **props}, "degree": degree}


def edge(src: str, rel: str, dst: str, sl: str, dl: str, *, ikg: bool = True) -> dict[str, Any]:
    return {
        "source": src,
        "target": dst,
        "type": rel,
        "properties": {},
        "source_labels": [sl],
        "target_labels": [dl],
        "source_is_ikg": True,
        "target_is_ikg": ikg,
    }


def test_uniqueness_finds_duplicate_candidates() -> None:
    nodes = [
        node("r:1", "Resource", name="UR5"),
        node("r:2", "Resource", name="UR-5"),
        node("r:3", "Resource", name="UR10"),
    ]
    issues = uniqueness(nodes, threshold=0.75, merge_threshold=0.9, embedding_property="embedding")
    assert [i.nodes for i in issues] == [["r:1", "r:2"]]


def test_validity_finds_ontology_violations() -> None:
    nodes = [
        node("r:1", "Resource", name="UR5", dof="six"),
        node("t:1", "Task", name="Pick", colour="red"),
        {"id": "x", "labels": ["Resource", "Task"], "properties": {"name": "x"}, "degree": 1},
    ]
    edges = [edge("t:1", "HAS_COMPONENT", "r:1", "Task", "Resource"), edge("t:1", "LIKES", "r:1", "Task", "Resource")]
    kinds = sorted(i.kind for i in validity(nodes, edges, get_ontology(), frozenset()))
    assert kinds == [
        "bad_labels",
        "endpoint_not_allowed",
        "property_violation",
        "property_violation",
        "unknown_relationship",
    ]


def test_consistency_finds_conflicts() -> None:
    nodes = [
        node("r:1", "Resource", name="UR5", model="UR5 CB3", payload_kg=5.0),
        node("r:2", "Resource", name="UR5 arm", model="UR5 CB3", payload_kg=3.0),
        node("e:1", "EnvironmentFactor", name="temperature below 10 C", kind="temperature", value_max=283.15),
        node("e:2", "EnvironmentFactor", name="temperature above 30 C", kind="temperature", value_min=303.15),
        node("e:3", "EnvironmentFactor", name="bad range", value_min=5.0, value_max=1.0),
        node("t:1", "Task", name="Unscrew"),
        node("t:2", "Task", name="Lift"),
    ]
    edges = [
        edge("t:1", "REQUIREMENT", "e:1", "Task", "EnvironmentFactor"),
        edge("t:1", "REQUIREMENT", "e:2", "Task", "EnvironmentFactor"),
        edge("t:1", "PRECEDES", "t:2", "Task", "Task"),
        edge("t:2", "PRECEDES", "t:1", "Task", "Task"),
    ]
    by_kind = {i.kind: i for i in consistency(nodes, edges)}
    assert set(by_kind) == {"conflicting_values", "inverted_range", "contradictory_requirements", "precedence_cycle"}
    assert by_kind["conflicting_values"].details["values"] == {"r:1": 5.0, "r:2": 3.0}
    assert consistency(nodes[:1] + nodes[5:], []) == []


def test_dangling_and_orphans() -> None:
    assert [i.kind for i in dangling([edge("t:1", "HAS_CASE", "ghost", "Task", "", ikg=False)])] == [
        "dangling_relationship"
    ]
    assert [i.nodes for i in orphans([node("a", "Task", degree=0), node("b", "Task")])] == [["a"]]


def test_clean_graph_has_no_issue_and_a_readable_summary() -> None:
    nodes = [node("r:1", "Resource", name="UR5"), node("c:1", "Component", name="gripper")]
    edges = [edge("r:1", "HAS_COMPONENT", "c:1", "Resource", "Component")]
    report = run_checks(nodes, edges, get_ontology(), proposal_threshold=0.75, merge_threshold=0.9)
    assert report.issues == [] and set(report.summary.values()) == {0}
    assert report.text.startswith("IKG quality: 2 nodes, 1 relationships, 0 issue(s)")
