"""Task_search_rule (Algorithm 1, line 7): precise and fuzzy rule search.

"Query the node by setting the condition, including the structural condition and feature
condition. Such as treating the Object entity node as the component, and then searching
the corresponding tasks based on the Has_property edge" (section 3.1.2).

- precise: the component's node ``-HAS_PROPERTY-> (:Task)`` through the rule engine
  (:mod:`services.query`), i.e. one compiled, parameterised Cypher statement; the
  structural condition of the task context keeps only tasks that are sub-tasks of it;
- a component that *is* a Task (the description names it) is its own sub-task;
- fuzzy: a text-only component is matched to the Object entities whose names or aliases
  share most of its words, and their HAS_PROPERTY tasks are taken with that score.
"""

from __future__ import annotations

import asyncio
from dataclasses import dataclass

from services.decomposition.models import Component, GraphRef, PathStep, SubTask
from services.decomposition.terms import Lexicon
from services.graph.client import GraphClient
from services.query.models import Hop, NodePattern, RuleQuery
from services.query.service import run_rule_query

MAX_TASKS_PER_COMPONENT = 50


@dataclass(frozen=True)
class RuleScope:
    """The structural condition: allowed task ids (``None``: any Task)."""

    allowed: frozenset[str] | None

    def admits(self, task_id: str) -> bool:
        return self.allowed is None or task_id in self.allowed


def has_property_query(node_id: str) -> RuleQuery:
    """(component {id}) -HAS_PROPERTY-> (:Task): the rule of section 3.1.2."""
    return RuleQuery(
        start=NodePattern(id=node_id),
        hops=[Hop(types=["HAS_PROPERTY"], direction="out", node=NodePattern(label="Task"))],
        limit=MAX_TASKS_PER_COMPONENT,
    )


async def _precise(client: GraphClient, component: Component, start: GraphRef, score: float) -> list[SubTask]:
    result = await run_rule_query(client, has_property_query(start.id))
    out = []
    for match in result.matches:
        task = match.nodes[-1]
        name = str(task.properties.get("name", task.id))
        path = [PathStep(node=start), PathStep(node=GraphRef(id=task.id, label="Task", name=name), via="HAS_PROPERTY")]
        if component.node is None:
            path.insert(0, PathStep(node=GraphRef(id=component.key, label="Text", name=component.text)))
            path[1] = PathStep(node=start, via="NAME_MATCH")
        out.append(SubTask(component=component.key, task=path[-1].node, method="rule", score=score, path=path))
    return out


async def task_search_rule(
    client: GraphClient, component: Component, scope: RuleScope, lexicon: Lexicon
) -> list[SubTask]:
    """Task_search_rule(comp): the tasks rules find for one component (empty: none)."""
    if component.node is not None and component.node.label == "Task":
        if not scope.admits(component.node.id):
            return []
        return [
            SubTask(
                component=component.key,
                task=component.node,
                method="rule",
                score=1.0,
                path=[PathStep(node=component.node)],
            )
        ]
    if component.node is not None:
        found = await _precise(client, component, component.node, 1.0)
    else:
        found = []
        for m in lexicon.mentions(component.text, {"ObjectEntity", "Component"}):
            if m.score >= 0.5:
                ref = GraphRef(id=m.entry.id, label=m.entry.label, name=m.entry.name)
                found += await _precise(client, component, ref, m.score)
    return _best_per_task([s for s in found if scope.admits(s.task.id)])


def _best_per_task(found: list[SubTask]) -> list[SubTask]:
    best: dict[str, SubTask] = {}
    for s in found:
        if s.task.id not in best or s.score > best[s.task.id].score:
            best[s.task.id] = s
    return sorted(best.values(), key=lambda s: (-s.score, s.task.id))


def resource_rule_query(resource_id: str, depth: int) -> RuleQuery:
    """(resource {id}) -HAS_COMPONENT|CAN_USE-> (:Component) [-HAS_COMPONENT-> (:Component)]
    -HAS_PROPERTY-> (:Task): the same rule for every component of a resource at once."""
    hops = [Hop(types=["HAS_COMPONENT", "CAN_USE"], direction="out", node=NodePattern(label="Component"))]
    if depth == 2:
        hops.append(Hop(types=["HAS_COMPONENT"], direction="out", node=NodePattern(label="Component")))
    hops.append(Hop(types=["HAS_PROPERTY"], direction="out", node=NodePattern(label="Task")))
    return RuleQuery(start=NodePattern(id=resource_id), hops=hops, limit=MAX_BATCH_ROWS)


MAX_BATCH_ROWS = 1000


async def task_search_rule_resources(
    client: GraphClient, components: list[Component], scope: RuleScope
) -> dict[str, list[SubTask]]:
    """Task_search_rule for every resource component in a few queries instead of one each.

    Gives exactly what :func:`task_search_rule` gives per component (same rule, same
    paths); components of a resource whose answer hit the row limit are left out, so the
    caller asks for them one by one."""
    wanted: dict[str, dict[str, Component]] = {}
    for c in components:
        if c.kind == "resource_component" and c.node is not None:
            wanted.setdefault(c.source, {})[c.node.id] = c
    jobs = [(r, d) for r in sorted(wanted) for d in (1, 2)]
    results = await asyncio.gather(*(run_rule_query(client, resource_rule_query(r, d)) for r, d in jobs))
    found: dict[str, list[SubTask]] = {}
    truncated: set[str] = set()
    for (resource, _), result in zip(jobs, results, strict=True):
        if result.count >= MAX_BATCH_ROWS:
            truncated.add(resource)
        for comp in wanted[resource].values():
            found.setdefault(comp.key, [])
        for match in result.matches:
            comp_node, task = match.nodes[-2], match.nodes[-1]
            component = wanted[resource].get(comp_node.id)
            if component is None or component.node is None:
                continue
            ref = GraphRef(id=task.id, label="Task", name=str(task.properties.get("name", task.id)))
            path = [PathStep(node=component.node), PathStep(node=ref, via="HAS_PROPERTY")]
            found[component.key].append(SubTask(component=component.key, task=ref, method="rule", score=1.0, path=path))
    out = {}
    for resource, comps in wanted.items():
        if resource in truncated:
            continue
        for comp in comps.values():
            out[comp.key] = _best_per_task([s for s in found[comp.key] if scope.admits(s.task.id)])
    return out
