"""The graph vocabulary: stems, whole and partial phrase matches, counts in text."""

from __future__ import annotations

import asyncio

from services.core.settings import Settings
from services.decomposition.terms import Lexicon, LexiconCache, count_in_text, read_lexicon_rows, stem, tokens
from services.graph.client import GraphClient

ROWS = [
    {
        "id": "task:reach",
        "label": "Task",
        "name": "Reach",
        "aliases": ["reaching", "reach target pose"],
        "level": "subtask",
    },
    {"id": "object:target_pose", "label": "ObjectEntity", "name": "Target pose", "aliases": ["goal"], "level": None},
    {"id": "task:avoid", "label": "Task", "name": "Avoid collision", "aliases": None, "level": "subtask"},
    {"id": "resource:ur5", "label": "Resource", "name": "UR5", "aliases": ["UR-5"], "level": None},
]


def test_stems_fold_plurals_and_verb_forms() -> None:
    assert stem("goals") == stem("goal") == "goal"
    assert stem("reaching") == stem("reaches") == stem("reach") == "reach"
    assert stem("hitting") == stem("hit")
    assert tokens("4 UR5 robots reach their goals") == ["ur5", "robot", "reach", "goal"]


def test_whole_phrases_and_partial_matches() -> None:
    lex = Lexicon.from_rows(ROWS)
    found = {m.entry.id: m.score for m in lex.mentions("three arms reach their goals without collisions")}
    assert found["task:reach"] == 1.0
    assert found["object:target_pose"] == 1.0
    assert 0.4 < found["task:avoid"] < 1.0  # "collision" alone covers half of "avoid collision"
    assert "resource:ur5" not in found
    assert [m.entry.id for m in lex.lookup("UR-5", {"Resource"})] == ["resource:ur5"]
    assert lex.lookup("UR-5", {"Task"}) == []


def test_counts_in_words_or_digits() -> None:
    assert count_in_text("three UR5 arms") == 3
    assert count_in_text("4 UR5 robots") == 4
    assert count_in_text("robots reach") is None


def test_a_common_word_alone_names_no_phrase_and_a_longer_phrase_claims_its_words() -> None:
    rows = ROWS + [
        {"id": "task:pan", "label": "Task", "name": "Pan", "aliases": ["turn the arm"], "level": "subtask"},
        {"id": "task:pick", "label": "Task", "name": "Pick", "aliases": None, "level": "subtask"},
        {"id": "task:pick_module", "label": "Task", "name": "Pick battery module", "aliases": None, "level": "subtask"},
        {"id": "object:module", "label": "ObjectEntity", "name": "Battery module", "aliases": None, "level": None},
    ]
    rows += [
        {"id": f"x{i}", "label": "Component", "name": f"part {i}", "description": "an arm link", "level": None}
        for i in range(6)
    ]
    lex = Lexicon.from_rows(rows)
    assert lex.weight("arm") < lex.weight("turn")
    assert "task:pan" not in {m.entry.id for m in lex.mentions("two arms weld a seam")}
    assert "task:pan" in {m.entry.id for m in lex.mentions("they turn the arm")}
    found = {m.entry.id for m in lex.mentions("two robots pick battery modules")}
    assert {"task:pick_module", "object:module"} <= found and "task:pick" not in found
    assert "task:pick" in {m.entry.id for m in lex.mentions("pick battery modules, then pick a part")}


def test_describes_scores_a_top_level_task_by_its_own_words() -> None:
    rows = [
        {"id": "task:weld", "label": "Task", "name": "Weld a held part", "level": "task",
         "description": "a second robot guides the welding torch along the seam"},
        {"id": "task:paint", "label": "Task", "name": "Spray painting", "level": "task",
         "description": "robots spray paint a panel"},
    ]  # fmt: skip
    lex = Lexicon.from_rows(rows)
    scores = lex.describes("two arms: one grips a bracket, the other runs a torch", ["task:weld", "task:paint"])
    assert scores["task:weld"] > 0 and scores["task:paint"] == 0


def test_the_lexicon_is_read_page_by_page_and_one_build_serves_concurrent_requests(seeded: Settings) -> None:
    """Pages of 7 nodes give exactly the rows of one big page, and requests that arrive
    together while no lexicon exists wait for the same build."""

    async def run() -> None:
        whole = GraphClient(seeded)
        paged = GraphClient(seeded.model_copy(update={"decomposition_page_size": 7}))
        try:
            rows = await read_lexicon_rows(whole)
            assert len(rows) > 7 * 3 and await read_lexicon_rows(paged) == rows
            cache = LexiconCache()
            first, second = await asyncio.gather(cache.get(paged, 60), cache.get(paged, 60))
            assert first is second and {e.id for e in first.entries} == {str(r["id"]) for r in rows}
            assert await cache.get(paged, 60) is first  # fresh: from memory, no read
        finally:
            await whole.close()
            await paged.close()

    asyncio.run(run())
