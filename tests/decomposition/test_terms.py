"""The graph vocabulary: stems, whole and partial phrase matches, counts in text."""

from __future__ import annotations

from services.decomposition.terms import Lexicon, count_in_text, stem, tokens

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
