"""The evaluation cases themselves (no Neo4j): enough of them, every seed Task and
Configuration covered, unseen wordings really unseen, and the held-out half frozen."""

from __future__ import annotations

import yaml

from services.cli.decompose import DEFAULT_CASES
from services.decomposition.evaluation import heldout_digest, load_cases
from services.decomposition.terms import tokens
from services.seed.default import default_seed_files

HELDOUT_SHA256 = "587fca78714e921c0558f25da7a0a12e144054f06250c8853f64b733cca3e553"
"""The held-out cases as frozen before the search was tuned: half of the 72 cases written
first (tune cases written later join the other side). Changing a held-out case (or which
cases are held out) changes this digest: do it only to correct a case, never to fit the
search, and say so in the commit."""
HELDOUT_CASES = 36


def _seed_names() -> dict[str, str]:
    names = {}
    for path in default_seed_files():
        for node in yaml.safe_load(path.read_text(encoding="utf-8"))["nodes"]:
            if node["label"] in ("Task", "Configuration"):
                names[node["id"]] = str(node["properties"]["name"])
    return names


def _expected_ids(case: object) -> set[str]:
    expect = case.expect  # type: ignore[attr-defined]
    return set(expect.subtasks) | set(expect.context or []) | {c for c in expect.configurations if c}


def test_the_held_out_half_is_frozen() -> None:
    cases = load_cases(DEFAULT_CASES)
    assert len(cases) >= 60
    assert sum(c.split == "heldout" for c in cases) == HELDOUT_CASES
    assert heldout_digest(DEFAULT_CASES) == HELDOUT_SHA256


def test_every_seed_task_and_configuration_is_expected_somewhere() -> None:
    cases = load_cases(DEFAULT_CASES)
    expected = set().union(*(_expected_ids(c) for c in cases))
    assert set(_seed_names()) - expected == set()
    heldout = set().union(*(_expected_ids(c) for c in cases if c.split == "heldout"))
    assert {i for i in _seed_names() if i.startswith("config:")} <= heldout


def test_unseen_wordings_share_no_content_word_with_what_they_should_find() -> None:
    """Besides the resources' own names, a case marked unseen_wording names none of the
    Tasks and Configurations it expects by a word of their names."""
    names = _seed_names()
    cases = [c for c in load_cases(DEFAULT_CASES) if "unseen_wording" in c.covers and "issue_wording" not in c.covers]
    assert len(cases) >= 40
    for case in cases:
        request = case.request
        resource_words = set(tokens(" ".join(r.name for r in request.resources)))
        words = set(tokens(f"{request.name} {request.description}")) - resource_words
        shared = {i: sorted(words & set(tokens(names[i]))) for i in _expected_ids(case) if i in names}
        assert {i: w for i, w in shared.items() if w} == {}, case.name
