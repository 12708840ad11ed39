"""Open-vocabulary candidates, rules and proposals (no MiniLM: the typer is left out, so
every phrase no rule types is a proposal)."""

from __future__ import annotations

from pathlib import Path

import pytest

from services.extraction import units
from services.extraction.builder import plan_batch
from services.extraction.models import TextDocument
from services.extraction.open_vocab import EXTRACTOR, candidates, lexicon
from services.extraction.pipeline import TermMatcher, extract_doc, load_nlp
from services.ontology import get_ontology


def _phrases(text: str) -> tuple[list[str], list[str]]:
    doc = load_nlp("")(text)
    phrases, verbs = [], []
    for sentence in doc.sents:
        found = candidates(sentence)
        phrases += [doc[a:b].text for a, b in found.phrases]
        verbs += [doc[v.start : v.end].text for v in found.verbs]
    return phrases, verbs


def test_determiners_prepositions_and_verbs_end_a_phrase_hyphens_do_not() -> None:
    phrases, verbs = _phrases("The robot deburrs the gear housing with a carbide burr.")
    assert phrases == ["robot", "gear housing", "carbide burr"] and verbs == ["deburrs"]
    phrases, verbs = _phrases("Preheat the sheet-metal blank in the lift-and-locate unit.")
    assert phrases == ["sheet-metal blank", "lift-and-locate unit"] and verbs == ["Preheat"]
    phrases, verbs = _phrases("The pad is changed at station 2, and axis 6 turns.")
    assert "changed" in verbs and "station 2" in phrases and "axis 6" in phrases


def test_numbers_and_units_are_not_part_of_a_phrase() -> None:
    phrases, _ = _phrases("Set the welding current to 180 A and the wire feed speed to 8 m/min.")
    assert phrases == ["welding current", "wire feed speed"]


def test_within_a_distance_is_a_constraint_with_its_largest_distance(extract_open: object) -> None:
    ex = extract_open("An operator comes within 0.85 m of the torch.")  # type: ignore[operator]
    constraint = [m for m in ex.mentions if m.label == "Constraint"]
    assert [m.text for m in constraint] == ["within 0.85 m"]
    attrs = [a for a in ex.attributes if a.property == "max_distance_m"]
    assert [(ex.mentions[a.mention].text, a.value) for a in attrs] == [("within 0.85 m", 0.85)]


def test_a_phrase_before_a_quantity_is_a_process_parameter(extract_open: object) -> None:
    ex = extract_open("The tightening torque is 12 N·m and the gas flow rate is 15 l/min.")  # type: ignore[operator]
    factors = {m.text: i for i, m in enumerate(ex.mentions) if m.label == "EnvironmentFactor"}
    assert set(factors) == {"tightening torque", "gas flow rate"}
    values = {ex.mentions[a.mention].text: a.value for a in ex.attributes}
    assert abs(values["tightening torque"] - 12.0) < 1e-9 and abs(values["gas flow rate"] - 0.00025) < 1e-12


def test_a_known_head_gives_its_label_to_the_longer_phrase(extract_open: object) -> None:
    ex = extract_open("The layer gripper picks a carton. A worn cable is replaced.")  # type: ignore[operator]
    labels = {m.text: (m.label, m.extractor) for m in ex.mentions}
    assert labels["layer gripper"] == ("Component", EXTRACTOR) and "gripper" not in labels
    assert labels["cable"][0] == "ObjectEntity"  # "worn" only describes it


def test_an_untyped_phrase_is_a_proposal_never_a_mention(extract_open: object) -> None:
    ex = extract_open("The quill moves the spline.")  # type: ignore[operator]
    assert "quill" in {p.text for p in ex.term_proposals}
    assert "quill" not in {m.text for m in ex.mentions}


def test_units_for_speeds_and_flows() -> None:
    for surface, unit, target, value in (
        ("°/s", "deg/s", "deg/s", 1.0),
        ("deg/s", "deg/s", "deg/s", 1.0),
        ("rpm", "revolution/minute", "rad/s", 0.10471975),
        ("l/min", "liter/minute", "m**3/s", 1.6666667e-05),
    ):
        assert units.pint_unit(surface) == unit
        converted = units.convert(1.0, unit, target)
        assert converted is not None and abs(converted - value) <= 1e-6 * value


def test_an_open_vocabulary_entity_is_proposed_never_merged(matcher: TermMatcher) -> None:
    """A new term equal to a stored name is not merged silently: the decision is a proposal."""
    nlp = load_nlp("")
    ex = extract_doc(nlp("The operator stays within 0.85 m of the cell."), "d", matcher, typer="rules")
    known = [{"id": "constraint:w", "label": "Constraint", "properties": {"name": "within 0.85 m"}}]
    plan = plan_batch(
        [TextDocument(id="d", text="x")],
        [ex],
        known,
        get_ontology(),
        merge_threshold=0.9,
        proposal_threshold=0.75,
        conflict_policy="flag",
    )
    assert plan.merges == [] and [p.candidate for p in plan.proposals] == ["constraint:w"]


def test_verbs_inside_a_run_of_words_split_it() -> None:
    """No determiner after the verb: a third-person form between a subject and a bare
    object, or a base form after a plural subject."""
    phrases, verbs = _phrases("The drill bit bores holes into the composite skin.")
    assert phrases == ["drill bit", "holes", "composite skin"] and verbs == ["bores"]
    phrases, verbs = _phrases("Two locating pins align the housing.")
    assert phrases == ["locating pins", "housing"] and verbs == ["align"]


def test_a_verb_before_a_value_states_a_spec_and_is_neither_phrase_nor_task() -> None:
    phrases, verbs = _phrases("Joint 2 swivels at up to 250 °/s and covers ±145°.")
    assert phrases == ["Joint 2"] and verbs == []
    phrases, verbs = _phrases("The noise level exceeds 70 dB.")
    assert phrases == ["noise level"] and verbs == []


def test_a_listed_verb_before_a_value_is_no_task(extract: object) -> None:
    ex = extract("The wrist rotates at up to 360 °/s. The gripper rotates the part.")  # type: ignore[operator]
    assert [m.text for m in ex.mentions if m.label == "Task"] == ["rotates"]
    assert ex.mentions[[m.label for m in ex.mentions].index("Task")].start > 40


def test_a_joint_speed_goes_to_the_one_joint_named_in_its_sentence(extract: object) -> None:
    ex = extract("The UR5 has six rotating joints. Its wrist 3 turns at up to 360 °/s.")  # type: ignore[operator]
    speeds = [(ex.mentions[a.mention].text, a.value) for a in ex.attributes if a.property == "max_speed_deg_s"]
    assert speeds == [("wrist 3", 360.0)]
    ex = extract("The UR5 has six rotating joints with a speed of 180 °/s.")  # type: ignore[operator]
    speeds = [(ex.mentions[a.mention].text, a.value) for a in ex.attributes if a.property == "max_speed_deg_s"]
    assert speeds == [("UR5", 180.0)]


def test_a_known_term_before_the_head_only_modifies_it(extract_open: object) -> None:
    """ "steel sheet" is a sheet, to be typed as a whole (proposed here, with no MiniLM);
    a known head still decides ("wrist flange" is a flange)."""
    ex = extract_open("The press bends the steel sheet. The wrist flange carries a clamp.")  # type: ignore[operator]
    assert "steel sheet" in {p.text for p in ex.term_proposals}
    assert {m.text: m.label for m in ex.mentions}.get("wrist flange") == "Component"


def test_yaml_booleans_in_the_lexicon_are_refused(tmp_path: Path) -> None:
    path = tmp_path / "lexicon.yaml"
    path.write_text("prepositions: [of, on, off]\n", encoding="utf-8")
    with pytest.raises(ValueError, match="prepositions"):
        lexicon.__wrapped__(path)
