"""The relation rules are data (``services/extraction/data/relation_rules.yaml``): loaded
and validated once, with an error that names the bad rule and field."""

from __future__ import annotations

from pathlib import Path

import pytest

from services.extraction.relations import RULES, RULES_FILE, RelationRulesInvalid, load_rules


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "rules.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_the_shipped_rules_load_in_their_priority_order() -> None:
    assert load_rules(RULES_FILE) == RULES
    assert RULES[0].type == "PRECEDES" and RULES[0].triggers[0] == "before"
    adjacency = [rule for rule in RULES if not rule.triggers]
    assert adjacency and all(rule.confidence == 0.7 for rule in adjacency)


@pytest.mark.parametrize(
    ("rule", "message"),
    [
        ("{type: PRECEDES, left: [Task], right: [Task], max_gap: -1}", "rule 2 (PRECEDES): max_gap"),
        ("{type: PRECEDES, left: [Task], right: [Task], max_gap: 3, gap: 4}", "rule 2 (PRECEDES): gap"),
        ("{type: PRECEDES, left: [Task], right: [Task], triggers: [on], max_gap: 3}", "rule 2 (PRECEDES): triggers.0"),
        ("{type: PRECEDES, left: [], right: [Task], max_gap: 3}", "rule 2 (PRECEDES): left"),
        ("{type: PRECEDES, left: [Task], right: [Task]}", "rule 2 (PRECEDES): max_gap: Field required"),
        ("{type: PRECEDES, left: [Task], right: [Task], max_gap: 3, confidence: 1.5}", "confidence"),
        ("{type: FOLLOWS, left: [Task], right: [Task], max_gap: 3}", "rule 2 (FOLLOWS): type 'FOLLOWS'"),
        ("{type: PRECEDES, left: [Tsk], right: [Task], max_gap: 3}", "label 'Tsk' is not in the ontology"),
        ("{type: PRECEDES, left: [Task], right: [Task], max_gap: 3, breaks_ok: [x]}", "breaks_ok 'x'"),
    ],
)
def test_a_bad_rule_is_named_with_its_field(tmp_path: Path, rule: str, message: str) -> None:
    path = _write(tmp_path, f"rules:\n  - {{type: PRECEDES, left: [Task], right: [Task], max_gap: 14}}\n  - {rule}\n")
    with pytest.raises(RelationRulesInvalid, match="rules.yaml") as caught:
        load_rules(path)
    assert message in str(caught.value)


@pytest.mark.parametrize("text", ["rules: []\n", "terms: []\n", "- a\n"])
def test_a_file_without_rules_is_rejected(tmp_path: Path, text: str) -> None:
    with pytest.raises(RelationRulesInvalid, match="non-empty list under `rules`"):
        load_rules(_write(tmp_path, text))
