"""NER from the term corpus, disambiguation, relations and attributes on the blank pipeline."""

from __future__ import annotations

from typing import Any

import pytest
from spacy.tokens import Doc

from services.extraction.pipeline import ModelNotInstalled, TermMatcher, extract_doc, load_nlp
from services.extraction.relations import extract_relations
from services.extraction.terms import build_corpus
from services.ontology import get_ontology
from tests.extraction.conftest import triples


def test_blank_pipeline_is_the_default_and_a_missing_model_is_an_error() -> None:
    nlp = load_nlp("")
    assert nlp.lang == "en" and "sentencizer" in nlp.pipe_names
    with pytest.raises(ModelNotInstalled):
        load_nlp("no_such_pipeline_installed")


def test_entities_are_typed_by_ikg_label(extract: Any) -> None:
    ex = extract("The UR-5 has a gripper. The gripper picks the battery module in the cell.")
    found = {(m.text, m.label, m.name) for m in ex.mentions}
    assert ("UR-5", "Resource", "UR5") in found
    assert ("gripper", "Component", "gripper") in found
    assert ("picks", "Task", "Pick") in found
    assert ("battery module", "ObjectEntity", "battery module") in found
    for m in ex.mentions:
        assert (
            ex.mentions
            and "The UR-5 has a gripper. The gripper picks the battery module in the cell."[m.start : m.end] == m.text
        )
        assert 0 < m.confidence <= 1 and m.extractor


def test_one_surface_with_two_meanings_is_disambiguated_by_context(extract: Any) -> None:
    robot = extract("The base of the UR5 is bolted to the table.")
    chemical = extract("Neutralise the acid spill with a base solution.")
    assert [m.label for m in robot.mentions if m.text == "base"] == ["Component"]
    assert [m.label for m in chemical.mentions if m.text == "base"] == ["ObjectEntity"]
    cell = extract("Two robots share the cell.")
    battery = extract("Each battery module holds twelve pouch cells and one cell is damaged.")
    assert {m.label for m in cell.mentions if m.text == "cell"} == {"TaskSpace"}
    assert {m.label for m in battery.mentions if m.text == "cell"} == {"ObjectEntity"}


def test_reach_the_spec_is_not_reach_the_task(extract: Any) -> None:
    assert not [m for m in extract("A reach of 850 mm.").mentions if m.label == "Task"]
    assert [m.name for m in extract("Each robot reaches its target pose.").mentions if m.label == "Task"] == ["Reach"]


def test_relations_follow_the_issue_examples(extract: Any) -> None:
    ex = extract("The gripper picks the battery cell. Unscrewing the cover requires a temperature below 40 °C.")
    assert ("gripper", "HAS_PROPERTY", "picks") in triples(ex)
    assert ("picks", "OPERATES_ON", "battery cell") in triples(ex)
    assert ("Unscrewing", "REQUIREMENT", "temperature") in triples(ex)
    seq = extract("The nutrunner unscrews the screws before the gripper removes the cover.")
    assert ("unscrews", "PRECEDES", "removes") in triples(seq)
    assert ("nutrunner", "HAS_PROPERTY", "unscrews") in triples(seq)


def test_every_relation_is_allowed_by_the_ontology(extract: Any) -> None:
    ontology = get_ontology()
    text = (
        "The UR5 is equipped with a camera and a gripper. The camera locates the parts, then the gripper picks "
        "each part and places it on the pallet. Picking requires a vision system and a lighting of 500 lux."
    )
    ex = extract(text)
    assert ex.relations
    for r in ex.relations:
        assert ontology.relationship(r.type).allows(ex.mentions[r.source].label, ex.mentions[r.target].label)
        assert r.start <= ex.mentions[r.source].start < r.end or r.trigger in ("then",)


@pytest.mark.parametrize(
    ("text", "prop", "value"),
    [
        ("The UR5 has a payload of 5 kg.", "payload_kg", 5.0),
        ("UR5 reach: 0.85 m.", "reach_mm", 850.0),
        ("The UR5 repeatability is ±0.1 mm.", "repeatability_mm", 0.1),
        ("The UR5 joints turn at 180°/s.", "max_speed_deg_s", 180.0),
        ("The UR5 weighs 18.4 kg.", "weight_kg", 18.4),
        ("The UR5 has six rotating joints.", "dof", 6.0),
    ],
)
def test_attributes_are_normalised(extract: Any, text: str, prop: str, value: float) -> None:
    attrs = {(a.property, round(a.value, 6)) for a in extract(text).attributes}
    assert (prop, value) in attrs


def test_environment_ranges_are_si(extract: Any) -> None:
    ex = extract("Operating temperature: 5 to 50 °C.")
    values = {a.property: a.value for a in ex.attributes}
    assert values == {"value_min": pytest.approx(278.15), "value_max": pytest.approx(323.15)}
    assert {a.unit_si for a in ex.attributes} == {"kelvin"}


def test_dependency_patterns_are_used_when_a_parse_exists(matcher: TermMatcher) -> None:
    """A hand-built parse stands in for a trained parser (no model download in tests)."""
    nlp = load_nlp("")
    words = ["the", "gripper", "carefully", "picks", "up", "the", "battery", "module"]
    doc = Doc(
        nlp.vocab,
        words=words,
        heads=[1, 3, 3, 3, 3, 7, 7, 3],
        deps=["det", "nsubj", "advmod", "ROOT", "prt", "det", "compound", "dobj"],
        sent_starts=[True] + [False] * 7,
    )
    ex = extract_doc(doc, "d", matcher)
    dep = {(ex.mentions[r.source].text, r.type, ex.mentions[r.target].text, r.extractor) for r in ex.relations}
    assert ("gripper", "HAS_PROPERTY", "picks up", "dependency-patterns/1") in dep
    assert ("picks up", "OPERATES_ON", "battery module", "dependency-patterns/1") in dep
    assert extract_relations(doc, []) == []


def test_graph_names_join_the_term_corpus() -> None:
    rows = [{"id": "resource:rb7", "label": "Resource", "name": "Robo Seven", "aliases": ["RB-7"]}]
    nlp = load_nlp("")
    m = TermMatcher.build(nlp, build_corpus(get_ontology(), rows))
    ex = extract_doc(nlp("The rb-7 lifts the cover."), "d", m)
    assert [(x.label, x.node_id) for x in ex.mentions if x.text == "rb-7"] == [("Resource", "resource:rb7")]


def test_the_term_matcher_is_reused_while_graph_names_are_unchanged() -> None:
    from services.extraction.pipeline import matcher_for

    nlp = load_nlp("")
    rows = [{"id": "resource:rb7", "label": "Resource", "name": "Robo Seven", "aliases": ["RB-7"], "description": ""}]
    first = matcher_for(nlp, get_ontology(), rows)
    assert matcher_for(nlp, get_ontology(), [dict(r) for r in rows]) is first
    renamed = [{**rows[0], "aliases": ["RB-7", "R7"]}]
    assert matcher_for(nlp, get_ontology(), renamed) is not first
