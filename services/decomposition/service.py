"""Algorithm 1 end to end: ``decompose`` (lines 1-25) and ``configure`` (lines 26-41).

Each named step is its own function in its own module; this module only runs them in
the paper's order and collects the answer. Independent graph reads of one step run
concurrently on the driver's connection pool.
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable

from services.core.settings import Settings
from services.decomposition.analytics import EdgeList
from services.decomposition.configuration import candidate_configurations, configurations_for, pathway
from services.decomposition.conflict import ConflictContext, conflict
from services.decomposition.divide import Division, divide_component
from services.decomposition.fusion import fusion, rank
from services.decomposition.marl_spec import config_hash
from services.decomposition.models import (
    CandidateConfig,
    Component,
    ConfigureResult,
    ConflictReport,
    DecomposeResult,
    ResolvedThresholds,
    SubTask,
    TaskRequest,
    Unresolved,
)
from services.decomposition.reuse import choose_policy, stored_policies
from services.decomposition.rule_search import RuleScope, task_search_rule, task_search_rule_resources
from services.decomposition.semantic import SemanticIndex, find_maxprob_task, task_search_semantic
from services.decomposition.spec_builder import build_spec, target_distribution
from services.decomposition.terms import Lexicon, lexicon_cache
from services.graph.client import GraphClient
from services.ontology.validation import Violation
from services.ontology.violations import ViolationError, VType

NEIGHBOURHOOD_FANOUT = 50
NEIGHBOURHOOD_MAX_EDGES = 5_000


class NothingToSimulate(ValueError):
    """configure cannot build a MARL input: no resource the graph knows and can simulate."""

    RULES = ("unknown_resource", "not_simulatable", "no_resource")
    """Its violation types: they depend on the graph (and on the description's words)."""

    def __init__(self, violations: list[Violation], decomposition: DecomposeResult) -> None:
        super().__init__(f"{len(violations)} violation(s)")
        self.violations = violations
        self.decomposition = decomposition


async def _search(
    client: GraphClient,
    index: SemanticIndex,
    component: Component,
    scope: RuleScope,
    lexicon: Lexicon,
    th: ResolvedThresholds,
    precomputed: list[SubTask] | None = None,
) -> tuple[list[SubTask], Unresolved | None]:
    """Lines 5-24 for one component: rule (``precomputed`` if the batch gave it), else
    semantic, else max-probability."""
    found = precomputed if precomputed is not None else await task_search_rule(client, component, scope, lexicon)
    if found:
        return found, None
    candidates = None if scope.allowed is None else sorted(scope.allowed)
    semantic = await task_search_semantic(index, component, candidates, th.semantic_max_distance, th.lambda_maxprob)
    if semantic is not None:
        return [semantic], None
    best, why = await find_maxprob_task(index, component, candidates, th.lambda_maxprob)
    return ([best] if best else []), why


async def decompose_division(
    client: GraphClient, task: TaskRequest, settings: Settings, index: SemanticIndex
) -> tuple[DecomposeResult, Division]:
    th = ResolvedThresholds.resolve(settings, task.thresholds)
    lexicon = await lexicon_cache(client).get(client, settings.decomposition_cache_ttl_s)
    division = await divide_component(client, task, lexicon)
    scope = RuleScope(division.context_subtasks)
    # The resource components' rules run as one batch, concurrently with the other components.
    # A Task the description names outside the context is not part of this task: dropped.
    components = [
        c for c in division.components if not (c.kind == "mention" and c.node and not scope.admits(c.node.id))
    ]
    batched = [c for c in components if c.kind == "resource_component"]
    others = [c for c in components if c.kind != "resource_component"]
    batch, other_results, semantic_available = await asyncio.gather(
        task_search_rule_resources(client, batched, scope),
        asyncio.gather(*(_search(client, index, c, scope, lexicon, th) for c in others)),
        index.available(),
    )
    batched_results = await asyncio.gather(
        *(_search(client, index, c, scope, lexicon, th, batch.get(c.key)) for c in batched)
    )
    by_key = dict(zip([c.key for c in batched + others], list(batched_results) + list(other_results), strict=True))
    results = [by_key[c.key] for c in components]
    subtasks: list[SubTask] = []
    unresolved: list[Unresolved] = []
    for found, why in results:
        subtasks += found
        if why is not None:
            unresolved.append(why)
    result = DecomposeResult(
        task=task.name,
        thresholds=th,
        resources=division.resources,
        context=division.context,
        components=components,
        subtasks=subtasks,
        unresolved=unresolved,
        unresolved_resources=division.unresolved_resources,
        semantic_available=semantic_available,
    )
    return result, division


async def decompose(
    client: GraphClient, task: TaskRequest, settings: Settings, index: SemanticIndex
) -> DecomposeResult:
    """POST /v1/decompose: components, sub-tasks (with method, score, path), unresolved."""
    result, _ = await decompose_division(client, task, settings, index)
    return result


def _missing(result: DecomposeResult) -> list[Violation]:
    out = []
    for i, r in enumerate(result.resources):
        if r.node is None:
            out.append(
                Violation(
                    ("body", "resources", i, "name"), f"no Resource named {r.name!r} in the IKG", "unknown_resource"
                )
            )
        elif not r.simulatable:
            out.append(
                Violation(
                    ("body", "resources", i, "name"),
                    f"{r.node.id} is not a robot arm with 6 joints and known joint range and speed",
                    "not_simulatable",
                )
            )
    if not result.resources:
        out.append(Violation(("body", "resources"), "the task names no resource to act as agents", "no_resource"))
    return out


async def _neighbourhood(client: GraphClient, ids: list[str]) -> EdgeList:
    rows = await client.read_named(
        "decomposition/neighbourhood", ids=ids, fanout=NEIGHBOURHOOD_FANOUT, max_edges=NEIGHBOURHOOD_MAX_EDGES
    )
    return EdgeList.from_rows(rows, ids)


async def configure(
    client: GraphClient,
    task: TaskRequest,
    settings: Settings,
    index: SemanticIndex,
    *,
    available: Callable[[object], bool] = lambda _sha256: True,
) -> ConfigureResult:
    """POST /v1/configure: Algorithm 1 lines 26-41, the marl_spec and the reuse decision
    (``available``: whether the artifact of that sha256 is in the service's store)."""
    result, division = await decompose_division(client, task, settings, index)
    th = result.thresholds
    resource, n_agents = division.agents()
    if resource is None or resource.node is None:
        raise NothingToSimulate(_missing(result), result)
    _check_layout(task, n_agents)
    task_ids = list(dict.fromkeys(s.task.id for s in result.subtasks))
    path_ids = division.context_ids + task_ids
    rows, path, policies = await asyncio.gather(
        candidate_configurations(client, task_ids, division.context_ids),
        pathway(client, path_ids),
        stored_policies(client),
    )
    named = named_subtasks(result)
    found = configurations_for(
        rows,
        subtasks=task_ids,
        named=named,
        instances=frozenset(k.node.id for k in result.context if k.instance),
        resource_id=resource.node.id,
        n_agents=n_agents,
        distribution=target_distribution(task, path),
    )
    cfgs, conflicts = await _integrate(client, found, th, settings, index, frozenset(named))
    base = cfgs[0] if cfgs else None
    spec, defaults = build_spec(
        task=task,
        resource_id=resource.node.id,
        resource=division.resource_specs[resource.node.id],
        n_agents=n_agents,
        base=base,
        path=path,
    )
    reuse = await choose_policy(
        policies,
        spec,
        index=index,
        config_id=base.node.id if base else None,
        task_ids=frozenset(path_ids),
        thresholds=th,
        available=available,
    )
    return ConfigureResult(
        decomposition=result,
        configurations=cfgs,
        base=base.node if base else None,
        conflicts=conflicts,
        marl_spec=spec,
        defaults=defaults,
        fallback=not cfgs,
        reuse=reuse,
        training_needed=reuse.policy is None,
        config_hash=config_hash(spec),
    )


def _check_layout(task: TaskRequest, n_agents: int) -> None:
    """An explicit layout has one base per agent: a rule between the request's layout and
    its resources (their counts, or the description's), which the schema cannot state."""
    positions = task.layout.base_positions if task.layout is not None else None
    if positions and len(positions) != n_agents:
        message = f"{len(positions)} base positions for {n_agents} agents; give one per agent"
        raise ViolationError([Violation(("body", "layout", "base_positions"), message, VType.CROSS_FIELD)])


def named_subtasks(result: DecomposeResult) -> list[str]:
    """Sub-tasks found for what the request names (its objects, the Tasks and Object entities
    its description names), not only for its resources' components; in answer order."""
    kinds = {c.key: c.kind for c in result.components}
    return list(dict.fromkeys(s.task.id for s in result.subtasks if kinds.get(s.component) != "resource_component"))


def precedence(named: frozenset[str]) -> Callable[[CandidateConfig], tuple[int, float, str]]:
    """Sort key of the integrated set, best first: the configuration serving most of the
    named sub-tasks, then the best fit. The marl_spec is built on the first."""
    return lambda c: (-len(named.intersection(c.subtasks)), -c.fit, c.node.id)


async def _integrate(
    client: GraphClient,
    found: list[CandidateConfig],
    th: ResolvedThresholds,
    settings: Settings,
    index: SemanticIndex,
    named: frozenset[str],
) -> tuple[list[CandidateConfig], list[ConflictReport]]:
    """Lines 26-40: add each configuration, or fuse it with those it conflicts with."""
    merged: dict[str, CandidateConfig] = {}
    for c in found:  # one candidate per Configuration node, serving all its sub-tasks
        if c.node.id in merged:
            old = merged[c.node.id]
            merged[c.node.id] = old.model_copy(update={"subtasks": old.subtasks + c.subtasks})
        else:
            merged[c.node.id] = c
    order = precedence(named)
    candidates = sorted(merged.values(), key=order)
    if len(candidates) < 2:
        return candidates, []
    ids = [c.node.id for c in candidates]
    graph, recorded_rows = await asyncio.gather(
        _neighbourhood(client, ids), client.read_named("decomposition/recorded_conflicts", ids=ids)
    )
    recorded = {frozenset((str(r["a"]), str(r["b"]))) for r in recorded_rows}
    ctx = ConflictContext(graph.degree_weighted(), recorded, index, th.rho, th.str_d_scale)
    ranking = rank(candidates, graph, damping=th.damping, default_damping=settings.decomposition_damping)
    cfgs: list[CandidateConfig] = []
    reports: list[ConflictReport] = []
    for cfg in candidates:
        conflicted = await conflict(cfg, cfgs, ctx)
        if not conflicted:
            cfgs.append(cfg)
            continue
        fused, notes = fusion(cfg, conflicted, ranking, th.rho)
        reports += notes
        if fused is not None:
            gone = {c.other.node.id for c in conflicted}
            cfgs = [c for c in cfgs if c.node.id not in gone] + [fused]
    return sorted(cfgs, key=order), reports
