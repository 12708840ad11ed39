"""A blank-English pipeline over the curated terms, shared by the extraction tests."""

from __future__ import annotations

from typing import Any

import pytest

from services.extraction.models import DocumentExtraction
from services.extraction.pipeline import TermMatcher, extract_doc, load_nlp
from services.extraction.terms import build_corpus
from services.ontology import get_ontology


@pytest.fixture(scope="session")
def matcher() -> TermMatcher:
    return TermMatcher.build(load_nlp(""), build_corpus(get_ontology()))


@pytest.fixture(scope="session")
def extract(matcher: TermMatcher) -> Any:
    nlp = load_nlp("")

    def run(text: str, doc_id: str = "d") -> DocumentExtraction:
        return extract_doc(nlp(text), doc_id, matcher)

    return run


def triples(ex: DocumentExtraction) -> set[tuple[str, str, str]]:
    return {(ex.mentions[r.source].text, r.type, ex.mentions[r.target].text) for r in ex.relations}


@pytest.fixture(scope="session")
def extract_open(matcher: TermMatcher) -> Any:
    """The pipeline with open-vocabulary rules but no MiniLM typer (proposals only)."""
    nlp = load_nlp("")

    def run(text: str, doc_id: str = "d") -> DocumentExtraction:
        return extract_doc(nlp(text), doc_id, matcher, typer="rules")

    return run
