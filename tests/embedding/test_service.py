"""Embeddings trained from the real Neo4j, written back, indexed, searched, refreshed."""

from __future__ import annotations

from typing import Any

import neo4j
import numpy as np
import pytest

from services.embedding import (
    EmbeddingConfig,
    NewNode,
    NoEmbeddingModel,
    Source,
    UnknownRelation,
    current_model,
    embed_new,
    embed_text,
    maxprob_search,
    node_vectors,
    refresh,
    semantic_similarity,
    status,
    store,
    trained_model,
    translation_search,
)
from services.embedding.features import hashed_text, node_text
from services.graph.client import GraphClient
from services.ingest.models import IngestBatch
from services.ingest.writer import ingest
from services.nodes.service import NodeNotFound
from tests.conftest import wipe
from tests.embedding.conftest import FAST, Trained, run, seed_and_train, with_client


def call(trained: Trained, work: Any) -> Any:
    return run(with_client(trained.settings, work))


def test_no_model_is_a_clear_error(sync_driver: neo4j.Driver, neo4j_settings: Any) -> None:
    wipe(sync_driver, neo4j_settings.neo4j_database)
    with pytest.raises(NoEmbeddingModel, match="ikg embed train"):
        run(with_client(neo4j_settings, current_model))


def test_embeddings_written_indexed_and_model_recorded(trained_seed: Trained, sync_driver: neo4j.Driver) -> None:
    model = trained_seed.model
    records, _, _ = sync_driver.execute_query(
        "MATCH (n:IkgNode) WHERE NOT n:EmbeddingModel "
        "RETURN count(n) AS n, count(n.embedding) AS embedded, collect(DISTINCT n.embedding_version) AS versions, "
        "collect(size(n.embedding))[0] AS dim"
    )
    row = records[0]
    assert row["n"] == model.n_nodes == row["embedded"] and row["versions"] == [model.version]
    assert row["dim"] == model.dim == FAST.dim
    indexes, _, _ = sync_driver.execute_query("SHOW VECTOR INDEXES YIELD name, state, labelsOrTypes")
    by_name = {r["name"]: r for r in indexes}
    assert by_name["ikg_task_vector"]["state"] == "ONLINE" and by_name["ikg_task_vector"]["labelsOrTypes"] == ["Task"]
    props, _, _ = sync_driver.execute_query("MATCH (m:EmbeddingModel) RETURN properties(m) AS p")
    assert len(props) == 1
    p = props[0]["p"]
    assert p["status"] == "ready" and len(p["snapshot_hash"]) == 64 and p["train_seconds"] > 0
    assert "HAS_PROPERTY" in p["relation_types"]
    current = call(trained_seed, current_model)
    assert current.version == model.version and current.params["seed"] == FAST.seed
    assert p["sha256"] == current.sha256 and p["artifact_uri"] == f"sha256:{current.sha256}"
    trained = call(trained_seed, lambda c: trained_model(c, current))
    assert trained.relation_vector("HAS_PROPERTY").shape == (FAST.dim,)
    assert (trained_seed.settings.embedding_dir / f"{current.sha256}.pt").is_file()
    st = call(trained_seed, status)
    assert st.stale_nodes == 0
    # The text blocks are written with the embeddings, in the model's feature space.
    assert current.text_dim == trained.features.text_dim == FAST.text_buckets
    texts, _, _ = sync_driver.execute_query(
        "MATCH (n:Task {id: 'task:unscrew'}) RETURN properties(n) AS p, n.text_embedding AS block"
    )
    expected = hashed_text(node_text(texts[0]["p"]), buckets=FAST.text_buckets, ngram=FAST.ngram)
    assert np.allclose(texts[0]["block"], expected, atol=1e-6)
    assert by_name["ikg_task_text_vector"]["state"] == "ONLINE"


def test_translation_search_via_index_matches_brute_force(trained_seed: Trained) -> None:
    async def both(client: GraphClient) -> tuple[Any, Any]:
        src = Source(node_id="component:tool:nutrunner")
        a = await translation_search(client, source=src, relation="HAS_PROPERTY", target_label="Task", top_k=5)
        b = await translation_search(
            client, source=src, relation="HAS_PROPERTY", target_label="Task", top_k=5, exact=True
        )
        return a, b

    indexed, exact = call(trained_seed, both)
    assert indexed.method == "translation" and indexed.version == trained_seed.model.version
    assert [h.id for h in indexed.hits] == [h.id for h in exact.hits]
    assert all(h.id.startswith("task:") for h in exact.hits)
    # The trained link (nutrunner HAS_PROPERTY unscrew) is the argmin of ||h + e_r - t||.
    assert exact.hits[0].id == "task:unscrew"
    distances = [h.distance for h in exact.hits]
    assert distances == sorted(distances)  # type: ignore[type-var]
    for h_idx, h_exact in zip(indexed.hits, exact.hits, strict=True):
        assert h_idx.score == pytest.approx(h_exact.score, abs=1e-6)  # index candidates are rescored exactly


def test_maxprob_scores_in_unit_interval_against_threshold(trained_seed: Trained) -> None:
    async def search(client: GraphClient, threshold: float) -> Any:
        return await maxprob_search(
            client, source=Source(node_id="task:unscrew"), target_label="Task", top_k=4, threshold=threshold
        )

    low = call(trained_seed, lambda c: search(c, -1.0))
    high = call(trained_seed, lambda c: search(c, 1.0 + 1e-9))
    assert low.method == "cosine" and low.matched is True and high.matched is False
    assert "task:unscrew" not in [h.id for h in low.hits]
    scores = [h.score for h in low.hits]
    assert all(0.0 <= s <= 1.0 for s in scores) and scores == sorted(scores, reverse=True)
    # lambda is on the raw cosine (the scale of /v1/decompose), not on the score.
    best = low.hits[0].cosine
    assert best == pytest.approx(2 * low.hits[0].score - 1)
    assert call(trained_seed, lambda c: search(c, best)).matched is True
    assert call(trained_seed, lambda c: search(c, best + 1e-6)).matched is False


def test_semantic_similarity_is_the_cosine_of_stored_embeddings(trained_seed: Trained) -> None:
    async def work(client: GraphClient) -> tuple[float, Any]:
        sim = await semantic_similarity(client, "task:unscrew", "task:cut_cables")
        vectors, computed = await node_vectors(
            client, ["task:unscrew", "task:cut_cables"], model=await current_model(client)
        )
        return sim, (vectors, computed)

    sim, (vectors, computed) = call(trained_seed, work)
    a, b = vectors["task:unscrew"], vectors["task:cut_cables"]
    assert sim == pytest.approx(float(a @ b / np.linalg.norm(a) / np.linalg.norm(b)), abs=1e-6)
    assert computed == set()
    assert call(trained_seed, lambda c: semantic_similarity(c, "task:unscrew", "task:unscrew")) == pytest.approx(1.0)
    with pytest.raises(NodeNotFound):
        call(trained_seed, lambda c: semantic_similarity(c, "task:unscrew", "task:nope"))


def test_errors_for_unknown_relation_and_label(trained_seed: Trained) -> None:
    src = Source(node_id="task:unscrew")
    with pytest.raises(UnknownRelation):
        call(
            trained_seed, lambda c: translation_search(c, source=src, relation="PRODUCED", target_label="Task", top_k=1)
        )
    with pytest.raises(ValueError, match="not in the ontology"):
        call(trained_seed, lambda c: maxprob_search(c, source=src, target_label="Nope", top_k=1, threshold=0.5))


def test_inductive_embedding_of_an_existing_node_equals_its_stored_one(trained_seed: Trained) -> None:
    """The neighbourhood encoder reproduces the full-graph GCN output from Neo4j."""

    async def work(client: GraphClient) -> tuple[np.ndarray, np.ndarray]:
        model = await current_model(client)
        stored = await store.node_embeddings(client, ["component:ur5:gripper"], version=model.version)
        from services.embedding.inductive import embed_around

        computed, _ = await embed_around(client, model, centers=["component:ur5:gripper"])
        return np.asarray(stored["component:ur5:gripper"]["embedding"]), computed["component:ur5:gripper"]

    stored, computed = call(trained_seed, work)
    assert np.allclose(stored, computed, atol=1e-5)


def test_bare_text_finds_the_object_it_names(trained_seed: Trained) -> None:
    async def work(client: GraphClient) -> Any:
        vec = await embed_text(client, "battery module", label="ObjectEntity")
        assert vec.shape == (FAST.dim,)
        return await maxprob_search(
            client,
            source=Source(text="battery module", label="ObjectEntity"),
            target_label="ObjectEntity",
            top_k=3,
            threshold=0.5,
        )

    result = call(trained_seed, work)
    assert result.source_inductive and result.hits[0].id == "object:battery_module"


def test_bare_text_is_ranked_on_text_blocks_by_default(trained_seed: Trained) -> None:
    """IKG_SEMANTIC_TEXT_FEATURES=text (the default): a text source of Find_maxprob_task is
    compared on the text blocks, through the text vector index as by brute force, with the
    cosine of the hashed features themselves; =embedding ranks on the trained embeddings."""
    text = "battery module"

    async def search(client: GraphClient, exact: bool) -> Any:
        return await maxprob_search(
            client, source=Source(text=text), target_label="ObjectEntity", top_k=5, threshold=0.2, exact=exact
        )

    indexed, exact = call(trained_seed, lambda c: search(c, False)), call(trained_seed, lambda c: search(c, True))
    assert indexed.features == exact.features == "text" and indexed.source_inductive
    assert [h.id for h in indexed.hits] == [h.id for h in exact.hits]
    assert indexed.hits[0].id == "object:battery_module" and indexed.matched

    async def expected_cosine(client: GraphClient) -> float:
        rows = await store.nodes_by_id(client, ["object:battery_module"])
        a = hashed_text(text, buckets=FAST.text_buckets, ngram=FAST.ngram)
        b = hashed_text(rows["object:battery_module"][0].text, buckets=FAST.text_buckets, ngram=FAST.ngram)
        return float(a @ b)

    assert indexed.hits[0].cosine == pytest.approx(call(trained_seed, expected_cosine), abs=1e-5)
    # A node source is never compared on text.
    by_node = call(
        trained_seed,
        lambda c: maxprob_search(
            c, source=Source(node_id="task:unscrew"), target_label="Task", top_k=3, threshold=0.2
        ),
    )
    assert by_node.features == "embedding"
    on_embeddings = trained_seed.settings.model_copy(update={"semantic_text_features": "embedding"})
    learned = run(with_client(on_embeddings, lambda c: search(c, True)))
    assert learned.features == "embedding"
    assert [h.cosine for h in learned.hits] != pytest.approx([h.cosine for h in exact.hits], abs=1e-3)
    # A text with no word has no direction: nothing is similar to it.
    empty = call(
        trained_seed,
        lambda c: maxprob_search(c, source=Source(text="!!"), target_label="Task", top_k=3, threshold=0.2),
    )
    assert empty.hits == [] and empty.matched is False


def test_model_without_text_features_ranks_bare_text_on_embeddings(
    sync_driver: neo4j.Driver, neo4j_settings: Any, tmp_path: Any
) -> None:
    settings = neo4j_settings.model_copy(update={"var_dir": tmp_path})
    model = seed_and_train(sync_driver, settings, EmbeddingConfig(seed=0, use_text=False, epochs=5))
    assert model.text_dim == 0
    result = run(
        with_client(
            settings,
            lambda c: maxprob_search(c, source=Source(text="battery"), target_label="Task", top_k=3, threshold=0.2),
        )
    )
    assert result.features == "embedding" and result.hits
    records, _, _ = sync_driver.execute_query("MATCH (n:IkgNode) RETURN count(n.text_embedding) AS blocks")
    assert records[0]["blocks"] == 0


def test_new_node_after_ingest_is_embedded_then_refreshed(
    sync_driver: neo4j.Driver, neo4j_settings: Any, tmp_path: Any
) -> None:
    """The paper's new-object case: ingest an unseen object next to known tasks; it gets
    an embedding without retraining, and refresh writes it (and its neighbours) back."""
    settings = neo4j_settings.model_copy(update={"var_dir": tmp_path})
    model = seed_and_train(sync_driver, settings)
    batch = IngestBatch.model_validate(
        {
            "nodes": [
                {
                    "id": "object:new_bolt",
                    "label": "ObjectEntity",
                    "properties": {"name": "Hex cover screw M6", "kind": "screw", "mass_kg": 0.01},
                }
            ],
            "edges": [{"source": "object:new_bolt", "target": "task:unscrew", "type": "HAS_PROPERTY"}],
        }
    )

    async def work(client: GraphClient) -> Any:
        await ingest(client, batch)
        before = await status(client)
        vectors, computed = await node_vectors(client, ["object:new_bolt"], model=model)
        hypothetical = await embed_new(
            client,
            NewNode(
                label="ObjectEntity",
                properties={"name": "Hex cover screw M6", "kind": "screw", "mass_kg": 0.01},
                neighbor_ids=[],
            ),
        )
        result = await refresh(client, settings)
        after = await status(client)
        found = await translation_search(
            client, source=Source(node_id="object:new_bolt"), relation="HAS_PROPERTY", target_label="Task", top_k=3
        )
        stored = await store.node_embeddings(client, ["object:new_bolt"], version=model.version)
        return before, vectors, computed, hypothetical, result, after, found, stored

    before, vectors, computed, hypothetical, result, after, found, stored = run(with_client(settings, work))
    # The new node, and task:unscrew, whose neighbourhood (GCN input) gained an edge.
    assert before.stale_nodes == 2 and computed == {"object:new_bolt"}
    assert result.stale_before == 2 and result.refreshed >= 2
    assert after.stale_nodes == 0
    assert np.allclose(stored["object:new_bolt"]["embedding"], vectors["object:new_bolt"], atol=1e-5)
    assert not np.allclose(hypothetical, vectors["object:new_bolt"])  # its neighbour matters
    assert found.version == model.version and found.hits


def test_property_edit_and_edge_deletion_make_nodes_stale_until_refresh(
    sync_driver: neo4j.Driver, neo4j_settings: Any, tmp_path: Any
) -> None:
    """Changed features (an ingest that updates a property) and a changed neighbourhood
    (an edge deleted by any writer, here plain Cypher) both make the embedding stale."""
    settings = neo4j_settings.model_copy(update={"var_dir": tmp_path})
    seed_and_train(sync_driver, settings)
    records, _, _ = sync_driver.execute_query(
        "MATCH (a:Task)-[r]-(b:IkgNode) WHERE a.id <> 'task:unscrew' AND b.id <> 'task:unscrew' "
        "RETURN a.id AS a, b.id AS b, elementId(r) AS r ORDER BY a, b LIMIT 1"
    )
    a, b, rel = records[0]["a"], records[0]["b"], records[0]["r"]
    named, _, _ = sync_driver.execute_query("MATCH (t:Task {id: 'task:unscrew'}) RETURN t.name AS name")
    props = {"name": named[0]["name"], "description": "Loosen every cover screw"}
    edit = IngestBatch.model_validate({"nodes": [{"id": "task:unscrew", "label": "Task", "properties": props}]})

    async def work(client: GraphClient) -> Any:
        await ingest(client, edit)
        after_edit = await store.stale_ids(client, version=(await current_model(client)).version, page_size=100)
        await client.write(lambda tx: tx.run("MATCH ()-[r]-() WHERE elementId(r) = $r DELETE r", r=rel))
        after_delete = await store.stale_ids(client, version=(await current_model(client)).version, page_size=100)
        result = await refresh(client, settings)
        return after_edit, after_delete, result, await status(client)

    after_edit, after_delete, result, final = run(with_client(settings, work))
    assert after_edit == ["task:unscrew"]
    assert sorted(after_delete) == sorted(["task:unscrew", a, b])
    assert result.stale_before == 3 and final.stale_nodes == 0
    # The refresh rewrote the text block from the edited description.
    blocks, _, _ = sync_driver.execute_query(
        "MATCH (n:Task {id: 'task:unscrew'}) RETURN properties(n) AS p, n.text_embedding AS block"
    )
    assert "Loosen every cover screw" in node_text(blocks[0]["p"])
    expected = hashed_text(node_text(blocks[0]["p"]), buckets=FAST.text_buckets, ngram=FAST.ngram)
    assert np.allclose(blocks[0]["block"], expected, atol=1e-6)
