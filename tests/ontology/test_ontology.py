"""The ontology file: Table 1 of the paper is there, it is self-consistent, and the
docs page is generated from it."""

from __future__ import annotations

from pathlib import Path

import pytest

from services.core.settings import REPO_ROOT
from services.ontology import get_ontology, load_ontology
from services.ontology.docs import render_markdown

TABLE_1_LABELS = {"Task", "ObjectEntity", "EnvironmentFactor", "ObjectTemplate", "TaskFunction", "TaskSpace"}
LOOP_LABELS = {"Resource", "Component", "Configuration", "Constraint", "Case", "Policy", "Job"}
TABLE_1_TYPES = {"HAS_PROPERTY", "ATTRIBUTE", "REQUIREMENT", "ENVIRONMENT", "HAS_FUNCTION"}
STRUCTURAL = {"HAS_COMPONENT", "HAS_SUBTASK", "HAS_CONFIGURATION", "CONFLICTS_WITH", "SOLVED_BY"}


def test_paper_labels_and_types_present() -> None:
    ontology = get_ontology()
    assert TABLE_1_LABELS | LOOP_LABELS <= set(ontology.labels)
    assert TABLE_1_TYPES | STRUCTURAL <= set(ontology.relationships)
    assert ontology.relationship("HAS_PROPERTY").allows("Component", "Task")
    assert not ontology.relationship("HAS_PROPERTY").allows("Task", "Component")


def test_docs_page_is_in_sync() -> None:
    page = (REPO_ROOT / "docs" / "ontology.md").read_text(encoding="utf-8")
    assert page.strip() == render_markdown(get_ontology()).strip(), "run `ikg ontology docs`"


@pytest.mark.parametrize(
    ("fragment", "message"),
    [
        ("  Task:\n    description: x\n    properties:\n      size: {type: blob}\n", "unknown property type"),
        ("  Bad-Label:\n    description: x\n", "invalid label name"),
        ("  Task:\n    description: x\n    properties:\n      kind: {type: string, maximum: 3}\n", "integer and float"),
    ],
)
def test_bad_ontology_files_are_refused(tmp_path: Path, fragment: str, message: str) -> None:
    path = tmp_path / "ontology.yaml"
    path.write_text(f"version: 1\nlabels:\n{fragment}relationships: {{}}\n", encoding="utf-8")
    with pytest.raises(ValueError, match=message):
        load_ontology(path)


def test_relationship_endpoints_must_be_known_labels(tmp_path: Path) -> None:
    path = tmp_path / "ontology.yaml"
    path.write_text(
        "version: 1\nlabels:\n  Task: {description: t}\nrelationships:\n  DOES: {from: [Task], to: [Robot]}\n",
        encoding="utf-8",
    )
    with pytest.raises(ValueError, match="unknown labels"):
        load_ontology(path)


def test_the_service_owns_its_catalog() -> None:
    ontology = get_ontology()
    assert ontology.owned_labels == {"Job", "Policy", "EmbeddingModel"}
    assert all(spec.owned for spec in ontology.label("Policy").properties.values()), "every metric of a Policy"
    everywhere = {"pagerank", "community", "embedding", "embedding_version", "embedding_degree", "text_embedding"}
    for label in ontology.labels.values():
        assert everywhere <= label.owned_properties, label.name
    assert ontology.label("Configuration").owned_properties - everywhere == {"config_hash", "spec_json", "fused_into"}
    assert not ontology.label("Configuration").owned and not ontology.label("Configuration").properties["name"].owned
    assert ontology.owned_relationships == {"PRODUCED", "TRAINED_WITH", "FOR_TASK"}
    assert ontology.relationship("SIMILAR_TO").owned_properties == {"fused"}


@pytest.mark.parametrize(
    ("owned", "message"),
    [
        ("owned: {labels: [Robot]}\n", "unknown"),
        ("owned: {node_properties: [colour]}\n", "not declared"),
        ("owned: {label_properties: {Task: [colour]}}\n", "not declared"),
        ("owned: {relationships: [LIKES]}\n", "unknown"),
        ("owned: {everything: true}\n", "unknown keys"),
    ],
)
def test_the_owned_section_names_only_declared_things(tmp_path: Path, owned: str, message: str) -> None:
    path = tmp_path / "ontology.yaml"
    path.write_text(
        "version: 1\nlabels:\n  Task: {description: t}\nrelationships: {}\n" + owned,
        encoding="utf-8",
    )
    with pytest.raises(ValueError, match=message):
        load_ontology(path)
