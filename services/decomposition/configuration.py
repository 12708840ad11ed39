"""Find_configuration (Algorithm 1, line 29): the configuration of one sub-task.

"Search the configuration of the specific sub-task on the IKG, based on the semantic
pathway established by the nodes of Object entity and edges of Environment and
Requirement" (section 3.1.2). Two queries per request:

- ``find_configuration``: every Configuration a sub-task reaches through its own cases
  (HAS_CASE -> HAS_CONFIGURATION, or HAS_CONFIGURATION / SOLVED_BY directly) or through a
  case of the task context it belongs to, with the case's recorded success;
- ``pathway``: what the context and its Object entities point at over ENVIRONMENT and
  REQUIREMENT (the layout, the observation radius, the target region, the resources).

A candidate that uses another resource model than the request's is dropped (the IKG's
"model conflict" constraint), and so is the evidence of a case measured on another target
distribution than the request's (a success on spread targets says nothing of contested
ones); the others are ranked by :func:`fit`.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from services.decomposition.models import CandidateConfig, GraphRef, PathStep
from services.graph.client import GraphClient

MAX_CANDIDATES = 500
SCOPE_FACTOR = {"own": 1.0, "context": 0.9}
UNKNOWN_SUCCESS = 0.5


@dataclass
class Pathway:
    """Facts the ENVIRONMENT / REQUIREMENT pathway gives, each with the node it came from."""

    layout: tuple[str, dict[str, Any]] | None = None
    observation: tuple[str, float] | None = None
    target_region: tuple[str, dict[str, Any]] | None = None
    workspace: tuple[str, dict[str, Any]] | None = None
    required: dict[str, int] = field(default_factory=dict)
    nodes: list[GraphRef] = field(default_factory=list)


def _targets_region(row: dict[str, Any], props: dict[str, Any]) -> bool:
    """A region where targets are drawn: an Object entity's space, or one named for targets."""
    return row.get("source_label") == "ObjectEntity" or "target" in str(props.get("name", "")).lower()


def fit(n_agents: int | None, wanted: int, success: float | None, scope: str) -> float:
    """Agent-count fit x recorded case success x (own case 1.0, context case 0.9)."""
    agents = 1.0 if n_agents is None else 1.0 / (1.0 + abs(n_agents - wanted))
    return round(agents * (UNKNOWN_SUCCESS if success is None else success) * SCOPE_FACTOR.get(scope, 0.8), 6)


def _path(nodes: list[dict[str, Any]], types: list[str]) -> list[PathStep]:
    steps = []
    for i, n in enumerate(nodes):
        ref = GraphRef(id=str(n["id"]), label=str(n["label"]), name=str(n["name"]))
        steps.append(PathStep(node=ref, via=None if i == 0 else types[i - 1]))
    return steps


async def candidate_configurations(
    client: GraphClient, task_ids: list[str], context_ids: list[str]
) -> dict[str, list[dict[str, Any]]]:
    """All candidate rows per sub-task id (one query for the whole sub-task set)."""
    if not task_ids:
        return {}
    rows = await client.read_named(
        "decomposition/find_configuration", task_ids=task_ids, context_ids=context_ids, limit=MAX_CANDIDATES
    )
    out: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for row in rows:
        out[str(row["task"])].append(row)
    return out


def find_configuration(
    subtask_id: str,
    rows: list[dict[str, Any]],
    *,
    resource_id: str | None,
    n_agents: int,
    distribution: str | None = None,
) -> CandidateConfig | None:
    """Find_configuration(sub-task): the best-fitting candidate, or None."""
    best: CandidateConfig | None = None
    for row in rows:
        used = [str(r) for r in row.get("resources") or []]
        if resource_id is not None and used and resource_id not in used:
            continue  # a configuration of another robot model: the IKG's model conflict
        measured_on = row.get("case_distribution")
        if distribution is not None and measured_on is not None and measured_on != distribution:
            continue  # a success measured on other targets does not transfer
        props = dict(row["properties"])
        n = props.get("n_agents")
        score = fit(None if n is None else int(n), n_agents, row.get("success_rate"), str(row["scope"]))
        if best is not None and (score, -len(row["nodes"])) <= (best.fit, -len(best.path)):
            continue
        best = CandidateConfig(
            node=GraphRef(id=str(row["id"]), label="Configuration", name=str(row["name"])),
            subtasks=[subtask_id],
            properties={k: v for k, v in props.items() if k not in ("pagerank", "community")},
            n_agents=None if n is None else int(n),
            success_rate=row.get("success_rate"),
            fit=score,
            pagerank=props.get("pagerank"),
            community=props.get("community"),
            path=_path(row["nodes"], row["types"]),
        )
    return best


def configurations_for(
    rows: dict[str, list[dict[str, Any]]],
    *,
    subtasks: list[str],
    named: list[str],
    instances: frozenset[str],
    resource_id: str | None,
    n_agents: int,
    distribution: str | None = None,
) -> list[CandidateConfig]:
    """Find_configuration over the sub-task set (``distribution``: the request's target
    distribution), most specific evidence first:

    1. the sub-tasks the request names (not only its resources' components carry them),
       through their own cases and the cases of the context tasks it is an instance of;
       a context case competes with a sub-task's own cases only when the context task is
       of the sub-task's kind (a reaching case for "reach"; not a disassembly case for
       "pick battery module", whose own case is the more specific record);
    2. else every sub-task, through the cases of those context tasks;
    3. else every sub-task, through any case it reaches.

    A component-only sub-task says what the robot *can* do, not what the task asks: the
    gripper's "hold" case (hold and weld) is no evidence for a reaching task."""

    def of_instance(row: dict[str, Any]) -> bool:
        return row.get("via") is not None and str(row["via"]) in instances

    def named_evidence(tid: str) -> list[dict[str, Any]]:
        own = [r for r in rows.get(tid, []) if r.get("via") is None]
        context = [r for r in rows.get(tid, []) if of_instance(r)]
        return own + [r for r in context if not own or r.get("via_kind") == r.get("kind")]

    def search(ids: list[str], usable: Callable[[str], list[dict[str, Any]]]) -> list[CandidateConfig]:
        out = []
        for tid in ids:
            found = find_configuration(
                tid, usable(tid), resource_id=resource_id, n_agents=n_agents, distribution=distribution
            )
            if found is not None:
                out.append(found)
        return out

    return (
        search(named, named_evidence)
        or search(subtasks, lambda tid: [r for r in rows.get(tid, []) if of_instance(r)])
        or search(subtasks, lambda tid: rows.get(tid, []))
    )


async def pathway(client: GraphClient, ids: list[str]) -> Pathway:
    """The ENVIRONMENT / REQUIREMENT pathway of the context tasks (first source wins)."""
    out = Pathway()
    if not ids:
        return out
    rows = await client.read_named("decomposition/pathway", ids=ids)
    rank = {tid: i for i, tid in enumerate(ids)}
    rows.sort(key=lambda r: (rank.get(str(r["source"]), len(ids)), str(r["id"])))
    for row in rows:
        props, label, node_id = dict(row["properties"]), str(row["label"]), str(row["id"])
        out.nodes.append(GraphRef(id=node_id, label=label, name=str(props.get("name"))))
        if label == "EnvironmentFactor" and props.get("kind") == "layout" and out.layout is None:
            out.layout = (node_id, props)
        elif label == "TaskSpace":
            observes = "observ" in str(props.get("name", "")).lower() or bool(props.get("compact"))
            if props.get("radius_m") is not None and observes and out.observation is None:
                out.observation = (node_id, float(props["radius_m"]))
            elif props.get("bounds_min_m") and _targets_region(row, props) and out.target_region is None:
                out.target_region = (node_id, props)
            elif props.get("bounds_min_m") and props.get("compact") and out.workspace is None:
                out.workspace = (node_id, props)
        elif label == "Resource" and row.get("quantity") is not None:
            out.required.setdefault(node_id, int(row["quantity"]))
    return out
