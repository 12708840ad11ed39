"""The batch pass refuses what the ontology's ``owned`` section reserves for the service,
naming each item, while still reporting every other problem of the batch."""

from __future__ import annotations

from typing import Any

from services.ingest.models import IngestBatch
from services.ingest.validation import validate_batch, validate_references
from services.ontology import get_ontology

FORGED: dict[str, Any] = {
    "nodes": [
        {"id": "policy:forged", "label": "Policy", "properties": {"name": "forged", "success_rate": 1.0}},
        {"id": "job:forged", "label": "Job", "properties": {"name": "forged", "status": "queued"}},
        {"id": "model:forged", "label": "EmbeddingModel", "properties": {"name": "m", "status": "ready"}},
        {
            "id": "configuration:c",
            "label": "Configuration",
            "properties": {"name": "c", "n_agents": 4, "config_hash": "f" * 64, "fused_into": "x", "horizon": "long"},
        },
        {"id": "task:t", "label": "Task", "properties": {"name": "t", "pagerank": 0.9, "embedding": [0.1, 0.2]}},
    ],
    "edges": [
        {"source": "task:t", "target": "policy:forged", "type": "SOLVED_BY"},
        {"source": "policy:forged", "target": "configuration:c", "type": "TRAINED_WITH"},
        {"source": "configuration:c", "target": "task:t", "type": "SIMILAR_TO", "properties": {"fused": True}},
        {"source": "task:t", "target": "configuration:c", "type": "HAS_CONFIGURATION"},
        {"source": "task:t", "target": "policy:elsewhere", "type": "SOLVED_BY"},
    ],
}


def test_every_owned_item_is_named_and_other_problems_still_listed() -> None:
    ontology = get_ontology()
    prepared, violations = validate_batch(IngestBatch.model_validate(FORGED), ontology)
    found = [(v.path, v.type) for v in violations]
    assert found == [
        ("nodes[0].label", "service_owned"),
        ("nodes[1].label", "service_owned"),
        ("nodes[2].label", "service_owned"),
        ("nodes[3].properties.config_hash", "service_owned"),
        ("nodes[3].properties.fused_into", "service_owned"),
        ("nodes[3].properties.horizon", "int_type"),  # the rest of the node is still checked
        ("nodes[4].properties.pagerank", "service_owned"),
        ("nodes[4].properties.embedding", "service_owned"),
        ("edges[0].target", "service_owned"),
        ("edges[1].type", "service_owned"),
        ("edges[2].properties.fused", "service_owned"),
    ]
    messages = {v.path: v.message for v in violations}
    assert "Policy nodes are managed by the service" in messages["nodes[0].label"]
    assert messages["nodes[3].properties.config_hash"].startswith("Configuration.config_hash is managed")
    assert "TRAINED_WITH relationships are managed" in messages["edges[1].type"]
    # Nothing owned is left to write.
    assert set(prepared.node_rows) <= {"Task", "Configuration"} and not any(prepared.node_rows.values())
    assert [r["target"] for r in prepared.edge_rows["HAS_CONFIGURATION"]] == ["configuration:c"]


def test_an_edge_to_an_existing_owned_node_is_refused() -> None:
    ontology = get_ontology()
    batch = IngestBatch.model_validate(
        {
            "nodes": [{"id": "task:t", "label": "Task", "properties": {"name": "t"}}],
            "edges": [
                {"source": "task:t", "target": "policy:p", "type": "SOLVED_BY"},
                {"source": "task:t", "target": "configuration:c", "type": "SOLVED_BY"},
            ],
        }
    )
    prepared, violations = validate_batch(batch, ontology)
    assert violations == []
    existing = {"policy:p": "Policy", "configuration:c": "Configuration"}
    refused = validate_references(batch, ontology, prepared, existing)
    assert [(v.path, v.type) for v in refused] == [("edges[0].target", "service_owned")]


def test_a_batch_without_owned_items_passes_unchanged() -> None:
    batch = IngestBatch.model_validate(
        {"nodes": [{"id": "configuration:c", "label": "Configuration", "properties": {"name": "c", "n_agents": 4}}]}
    )
    prepared, violations = validate_batch(batch, get_ontology())
    assert violations == []
    assert prepared.node_rows["Configuration"] == [{"id": "configuration:c", "props": {"name": "c", "n_agents": 4}}]
