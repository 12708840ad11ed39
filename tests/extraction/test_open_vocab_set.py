"""The annotated sets themselves (no extraction): valid against the ontology, surfaces
taken from their text, and the open-vocabulary set frozen and really out of vocabulary."""

from __future__ import annotations

from typing import Any

import pytest

from services.extraction.evaluation import HALVES, load_half, set_digest
from services.extraction.pipeline import load_nlp
from services.extraction.terms import build_corpus, surface_key
from services.ontology import get_ontology

OPEN_VOCAB_SHA256 = "f7114c082c6ca7ace81903e5484729cb746e7ff73eea4907f340b18b23711f75"
"""The open-vocabulary set as frozen before any rule was written for it. Changing a text
or an annotation changes this digest: do it only to correct an annotation error, never to
fit the extractor, and say so in the commit."""


def test_the_open_vocabulary_set_is_frozen() -> None:
    assert set_digest("open_vocab") == OPEN_VOCAB_SHA256


def test_the_open_vocabulary_set_has_at_least_100_sentences() -> None:
    nlp = load_nlp("")
    docs = load_half("open_vocab")
    assert sum(len(list(nlp(d["text"]).sents)) for d in docs) >= 100
    assert len(docs) >= 50


def test_most_open_vocabulary_entities_are_not_in_the_term_corpus() -> None:
    """The set tests what no gazetteer lists: at least 70 % of its gold entities have no
    surface in the term corpus (curated terms plus the ontology's vocabulary)."""
    corpus = build_corpus(get_ontology())
    gold = [surface for d in load_half("open_vocab") for _, surface in d["entities"]]
    unknown = [s for s in gold if not any(surface_key(a) in corpus.senses for a in s.split("|"))]
    assert len(unknown) / len(gold) >= 0.7


def _keys(surface: str) -> list[str]:
    return [surface_key(a) for a in surface.split("|")]


@pytest.mark.parametrize("name", HALVES)
def test_annotations_are_valid_against_the_ontology(name: str) -> None:
    """Every gold surface occurs in its text; labels, relation endpoints and attribute
    properties are those of schema/ontology.yaml."""
    ontology = get_ontology()
    problems: list[str] = []
    docs: list[dict[str, Any]] = load_half(name)
    assert len({d["id"] for d in docs}) == len(docs)
    for doc in docs:
        text = surface_key(doc["text"])
        labels: dict[str, str] = {}
        for label, surface in doc["entities"]:
            if label not in ontology.labels:
                problems.append(f"{doc['id']}: unknown label {label}")
            for key in _keys(surface):
                if key not in text:
                    problems.append(f"{doc['id']}: {key!r} is not in the text")
                labels[key] = label
        for source, rel_type, target in doc.get("relations") or []:
            spec = ontology.relationships[rel_type]
            ends = [labels.get(surface_key(source)), labels.get(surface_key(target))]
            if ends[0] not in spec.from_labels or ends[1] not in spec.to_labels:
                problems.append(f"{doc['id']}: {source} {rel_type} {target} joins {ends}")
        for surface, prop, _ in doc.get("attributes") or []:
            label = labels.get(surface_key(surface))
            if label is None or prop not in ontology.labels[label].properties:
                problems.append(f"{doc['id']}: {surface}.{prop} on {label}")
    assert problems == []
