"""Divide_component (Algorithm 1, line 3): a task becomes a set of components.

"Divides the complex manufacturing tasks into corresponding components set by its
ontology, schema, and systematic structure" (section 3.1.2). Here:

- each named resource is resolved to a Resource node (exact name, alias, or the best
  partial match of its words) and contributes its Components (HAS_COMPONENT, CAN_USE);
- each named object, and every Object entity the description names, is a component (an
  object the graph does not know stays a text-only component: the semantic steps and
  Find_maxprob_task handle it);
- Tasks the description names are components too (their own sub-task, found by rule);
- the top-level Tasks the request resembles form the *context* that the structural
  condition of Task_search_rule uses. They are scored by the named nodes they point at.
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

from services.decomposition.models import (
    Component,
    GraphRef,
    KnownTask,
    ResolvedResource,
    TaskRequest,
)
from services.decomposition.terms import Lexicon, Mention, count_in_text
from services.graph.client import GraphClient

MAX_COMPONENTS_PER_RESOURCE = 64
MENTION_LABELS = {"ObjectEntity", "Task", "TaskSpace", "EnvironmentFactor", "Constraint", "TaskFunction"}
TASK_MENTION_MIN = 0.45
"""A Task or Object entity the description names by at least half its specificity
(scattered words score 0.9 of their coverage) is a component; rule search keeps a Task
only inside the task context."""
CONTEXT_SHARE = 0.75
"""Context tasks score at least this share of the best one (or are named in full)."""
SIMULATABLE_KINDS = {"robot"}
SUBTASK_EVIDENCE = frozenset({"HAS_SUBTASK"})
"""A context Task reached only through its sub-tasks (and the resources) is where those
sub-tasks belong, not what the request is an instance of."""


@dataclass
class Division:
    """What Divide_component hands to the search steps."""

    resources: list[ResolvedResource]
    resource_specs: dict[str, dict[str, object]]
    components: list[Component]
    context: list[KnownTask]
    mentions: list[Mention]
    unresolved_resources: list[str] = field(default_factory=list)
    context_subtasks: frozenset[str] | None = None
    """Sub-tasks of the context tasks (None: no context, any Task is admitted)."""

    @property
    def context_ids(self) -> list[str]:
        return [k.node.id for k in self.context]

    def agents(self) -> tuple[ResolvedResource | None, int]:
        """The simulatable resource and how many of it the task names."""
        robots = [r for r in self.resources if r.simulatable]
        if not robots:
            return None, 0
        return robots[0], sum(r.count for r in robots if r.node and robots[0].node and r.node.id == robots[0].node.id)


def _ref(entry_id: str, label: str, name: str) -> GraphRef:
    return GraphRef(id=entry_id, label=label, name=name)


def resolve_resource(lexicon: Lexicon, name: str) -> tuple[GraphRef | None, str]:
    """A Resource by exact name, alias, or the best partial match of the name's words."""
    exact = lexicon.lookup(name, {"Resource"})
    if exact:
        entry = sorted(exact, key=lambda m: (m.entry.phrase != tuple(m.words), m.entry.id))[0].entry
        kind = "exact" if entry.name.strip().lower() == name.strip().lower() else "alias"
        return _ref(entry.id, entry.label, entry.name), kind
    partial = [m for m in lexicon.mentions(name, {"Resource"}) if m.score >= 0.5]
    if partial:
        entry = partial[0].entry
        return _ref(entry.id, entry.label, entry.name), "fuzzy"
    return None, "none"


def simulatable(spec: dict[str, object]) -> bool:
    """The simulator models 6-joint robot arms whose joint range and speed the graph gives."""
    return (
        spec.get("kind") in SIMULATABLE_KINDS
        and spec.get("dof") == 6
        and spec.get("joint_range_deg") is not None
        and spec.get("max_speed_deg_s") is not None
    )


async def divide_component(client: GraphClient, task: TaskRequest, lexicon: Lexicon) -> Division:
    """Divide_component(MT): components, resources and the task context of a request."""
    resolved: list[tuple[int, GraphRef | None, str]] = [
        (i, *resolve_resource(lexicon, r.name)) for i, r in enumerate(task.resources)
    ]
    ids = sorted({ref.id for _, ref, _ in resolved if ref is not None})
    text = f"{task.name}. {task.description}"
    mentions = lexicon.mentions(text, MENTION_LABELS)
    # Both queries only need what the lexicon resolved: they run concurrently.
    (specs, components), (context, subtasks) = await asyncio.gather(
        _resources(client, ids), task_context(client, ids, mentions, lexicon, text)
    )
    said = count_in_text(task.description)
    resources = [
        ResolvedResource(
            name=task.resources[i].name,
            count=task.resources[i].count or said or 1,
            node=ref,
            match=match,  # type: ignore[arg-type]
            simulatable=ref is not None and simulatable(specs.get(ref.id, {})),
        )
        for i, ref, match in resolved
    ]
    components += _object_components(task, lexicon, mentions)
    components += [
        Component(
            key=m.entry.id,
            kind="mention",
            text=" ".join(m.words),
            node=_ref(m.entry.id, m.entry.label, m.entry.name),
            source="description",
        )
        for m in mentions
        if m.entry.label == "Task" and m.score >= TASK_MENTION_MIN and m.entry.level != "task"
    ]
    return Division(
        resources=resources,
        resource_specs=specs,
        components=_dedupe(components),
        context=context,
        mentions=mentions,
        unresolved_resources=[r.name for r in resources if r.node is None],
        context_subtasks=subtasks,
    )


async def _resources(client: GraphClient, resource_ids: list[str]) -> tuple[dict[str, dict[str, Any]], list[Component]]:
    """The resources' specifications and their components, in one query."""
    if not resource_ids:
        return {}, []
    rows = await client.read_named(
        "decomposition/resource_components", ids=resource_ids, limit=MAX_COMPONENTS_PER_RESOURCE
    )
    specs = {str(row["id"]): {k: v for k, v in row.items() if k != "components"} for row in rows}
    components = [
        Component(
            key=str(c["id"]),
            kind="resource_component",
            text=str(c["name"]),
            node=GraphRef(id=str(c["id"]), label="Component", name=str(c["name"])),
            source=str(row["id"]),
        )
        for row in rows
        for c in sorted(row["components"], key=lambda c: str(c["id"]))
    ]
    return specs, components


def _object_components(task: TaskRequest, lexicon: Lexicon, mentions: list[Mention]) -> list[Component]:
    out: list[Component] = []
    for i, text in enumerate(task.objects):
        exact = lexicon.lookup(text, {"ObjectEntity"})
        partial = [m for m in lexicon.mentions(text, {"ObjectEntity"}) if m.score >= 0.5]
        hits = exact or partial
        node = _ref(hits[0].entry.id, hits[0].entry.label, hits[0].entry.name) if hits else None
        out.append(
            Component(key=f"request.objects[{i}]", kind="object", text=text, node=node, source=f"request.objects[{i}]")
        )
    for m in mentions:
        if m.entry.label == "ObjectEntity" and m.score >= TASK_MENTION_MIN:
            out.append(
                Component(
                    key=m.entry.id,
                    kind="object",
                    text=" ".join(m.words),
                    node=_ref(m.entry.id, m.entry.label, m.entry.name),
                    source="description",
                )
            )
    return out


def _dedupe(components: list[Component]) -> list[Component]:
    """One component per graph node (the first source wins); text-only ones all stay."""
    seen: set[str] = set()
    out = []
    for c in components:
        key = c.node.id if c.node is not None else c.key
        if key in seen:
            continue
        seen.add(key)
        out.append(c)
    return out


@dataclass(frozen=True)
class ContextCandidate:
    """A top-level Task the request points at, with what the choice of context needs."""

    task: KnownTask
    named: bool
    """Named in full (its name or an alias, all words in order)."""
    subtasks: frozenset[str]


def choose_context(
    ranked: list[ContextCandidate], described: Callable[[list[str]], dict[str, float]]
) -> list[ContextCandidate]:
    """The context among the ranked candidates (best first):

    - the Tasks the request is an instance of, when there are any (a Task reached only
      through shared sub-tasks is where they belong, not what is asked);
    - of those, every one scoring at least ``CONTEXT_SHARE`` of the best, and every one
      named in full;
    - when that leaves several and none is an instance (only resources and shared
      sub-tasks point at them), the one whose own text the description's words describe
      best (``described``: id -> TF-IDF cosine), if any shares a word. A few shared words
      choose where the sub-tasks belong; they do not make the request an instance of it."""
    pool = [c for c in ranked if c.task.instance] or ranked
    if not pool:
        return []
    top = pool[0].task.score
    chosen = [c for c in pool if c.task.score >= CONTEXT_SHARE * top or c.named]
    if len(chosen) > 1 and not any(c.task.instance for c in chosen):
        scores = described([c.task.node.id for c in chosen])
        best = max(scores.values(), default=0.0)
        winners = [c for c in chosen if best > 0 and scores.get(c.task.node.id) == best]
        if len(winners) == 1:
            task = winners[0].task
            evidence = sorted([*task.evidence, f"DESCRIBED {best:.3f}"])
            return [replace(winners[0], task=task.model_copy(update={"evidence": evidence}))]
    return chosen


async def task_context(
    client: GraphClient, resource_ids: list[str], mentions: list[Mention], lexicon: Lexicon, text: str
) -> tuple[list[KnownTask], frozenset[str] | None]:
    """Top-level Tasks pointing at what the request names (:func:`choose_context`), best
    first, and the union of their sub-tasks (None when there is no context)."""
    anchors: dict[str, float] = dict.fromkeys(resource_ids, 1.0)
    for m in mentions:
        anchors[m.entry.id] = max(anchors.get(m.entry.id, 0.0), m.score)
    if not anchors:
        return [], None
    rows = await client.read_named(
        "decomposition/task_context", anchors=[{"id": k, "weight": v} for k, v in anchors.items()]
    )
    ranked = []
    for row in rows:
        weights = {str(e["anchor"]): float(e["weight"]) for e in row["evidence"]}
        task = KnownTask(
            node=GraphRef(id=str(row["id"]), label="Task", name=str(row["name"])),
            score=round(sum(weights.values()), 3),
            evidence=sorted(f"{e['rel']} {e['anchor']}" for e in row["evidence"]),
            instance=any(e["rel"] not in SUBTASK_EVIDENCE and e["anchor"] not in resource_ids for e in row["evidence"]),
        )
        named = any(e["rel"] == "NAMED" and float(e["weight"]) >= 1.0 for e in row["evidence"])
        ranked.append(ContextCandidate(task, named, frozenset(str(s) for s in row["subtasks"])))
    ranked.sort(key=lambda c: (-c.task.score, c.task.node.id))
    # The words a mention already explains are evidence through it, not again as description.
    explained = {w for m in mentions for w in m.words}
    chosen = choose_context(ranked, lambda ids: lexicon.describes(text, ids, ignore=explained))
    if not chosen:
        return [], None
    return [c.task for c in chosen], frozenset(s for c in chosen for s in c.subtasks)
