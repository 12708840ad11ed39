"""Task_search_rule: precise HAS_PROPERTY rules, the context condition, the batch form."""

from __future__ import annotations

import asyncio

from services.core.settings import Settings
from services.decomposition.divide import divide_component
from services.decomposition.models import PAPER_EXAMPLE, Component, GraphRef, TaskRequest
from services.decomposition.rule_search import RuleScope, task_search_rule, task_search_rule_resources
from services.decomposition.terms import lexicon_cache
from services.graph.client import GraphClient


def test_batch_gives_what_one_query_per_component_gives(seeded: Settings) -> None:
    async def run() -> None:
        client = GraphClient(seeded)
        try:
            lexicon = await lexicon_cache(client).get(client, 0)
            task = TaskRequest.model_validate(
                {**PAPER_EXAMPLE, "resources": [{"name": "UR5"}, {"name": "tool changer rack"}]}
            )
            division = await divide_component(client, task, lexicon)
            for scope in (RuleScope(None), RuleScope(division.context_subtasks)):
                batch = await task_search_rule_resources(client, division.components, scope)
                resource_components = [c for c in division.components if c.kind == "resource_component"]
                assert set(batch) == {c.key for c in resource_components}
                for c in resource_components:
                    assert batch[c.key] == await task_search_rule(client, c, scope, lexicon)
            wrist = next(c for c in division.components if c.key == "component:ur5:wrist_3")
            everything = await task_search_rule(client, wrist, RuleScope(None), lexicon)
            in_context = await task_search_rule(client, wrist, RuleScope(division.context_subtasks), lexicon)
            assert {s.task.id for s in everything} == {"task:rotate", "task:unscrew"}
            assert {s.task.id for s in in_context} == {"task:rotate"}  # unscrew is battery work
            fuzzy = Component(key="request.objects[0]", kind="object", text="workpieces", node=None, source="x")
            found = await task_search_rule(client, fuzzy, RuleScope(None), lexicon)
            assert {s.task.id for s in found} == {"task:pick", "task:move"}
            assert found[0].path[0].node == GraphRef(id="request.objects[0]", label="Text", name="workpieces")
        finally:
            await client.close()

    asyncio.run(run())
