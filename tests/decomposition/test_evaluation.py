"""The task cases run end to end on the graph `make run` builds, with each method set."""

from __future__ import annotations

import asyncio

import neo4j

from services.cli.decompose import DEFAULT_CASES
from services.core.settings import Settings
from services.decomposition.evaluation import Report, evaluate, load_cases
from services.decomposition.semantic import MethodSet
from services.decomposition.semantic_index import semantic_index
from services.graph.client import GraphClient


def test_cases_cover_every_required_path() -> None:
    cases = load_cases(DEFAULT_CASES)
    covered = {c for case in cases for c in case.covers}
    required = {"rule", "semantic", "maxprob", "nothing_found", "conflict_fused", "conflict_unfusable", "all_unknown"}
    assert required | {"fallback", "mixed_resources", "unseen_wording"} <= covered


def _evaluate(settings: Settings, method_set: MethodSet) -> Report:
    async def run() -> Report:
        client = GraphClient(settings)
        try:
            index = semantic_index(client)
            return await evaluate(client, load_cases(DEFAULT_CASES), settings, index, method_set=method_set)
        finally:
            await client.close()

    return asyncio.run(run())


def _best_four_arm_reaching_configuration(driver: neo4j.Driver) -> str:
    """What Find_configuration should pick for the paper's example on this graph: the
    4-arm configuration of a reaching case with the highest recorded success, of the cases
    measured on its contested targets or on targets not recorded (the committed
    spread-target policy's case does not count)."""
    records, _, _ = driver.execute_query(
        "MATCH (:Task {id: 'task:multi_robot_reaching'})-[:HAS_CASE]->(k:Case)-[:HAS_CONFIGURATION]->(c) "
        "WHERE c.n_agents = 4 AND coalesce(k.target_distribution, 'contested') = 'contested' "
        "RETURN c.id AS id ORDER BY k.success_rate DESC, c.id LIMIT 1"
    )
    return str(records[0]["id"])


def test_evaluation_on_the_make_run_graph(seeded: Settings, sync_driver: neo4j.Driver) -> None:
    full = _evaluate(seeded, "rules+semantic+maxprob")
    by_name = {r.name: r for r in full.results}
    paper = by_name["paper example (section 4)"]
    assert paper.false_negatives == 0 and paper.false_positives == 0
    assert paper.configuration == _best_four_arm_reaching_configuration(sync_driver)
    assert full.summaries["all"].status_accuracy == 1.0
    assert {"rule", "semantic"} <= set(full.summaries["all"].methods_seen)
    rules = _evaluate(seeded, "rules")
    assert set(rules.summaries["all"].methods_seen) == {"rule"}
    assert [r.name for r in rules.results] == [r.name for r in full.results]
