"""The spaCy pipeline of the knowledge extraction (section 3.1.1, Figure 3).

Named entities come from the domain term corpus through a PhraseMatcher (token-level,
case-insensitive), one pattern per surface form; overlapping matches keep the longest.
A surface with several senses is disambiguated by the words around it. With no model
installed the pipeline is spaCy's blank English plus a sentencizer; a trained pipeline
named by ``IKG_EXTRACTION_SPACY_MODEL`` is used when it is installed (never downloaded),
and then relations also come from its dependency parse. Either way the tokenizer is
wrapped so its work stays linear in the text (:mod:`services.extraction.tokenizer`).
"""

from __future__ import annotations

import hashlib
import json
import threading
from bisect import bisect_right
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import spacy
from spacy.language import Language
from spacy.matcher import PhraseMatcher
from spacy.tokens import Doc, Span
from spacy.util import filter_spans

from services.extraction.attributes import extract_attributes
from services.extraction.errors import ModelNotInstalled
from services.extraction.models import Attribute, DocumentExtraction, Mention, TermProposal, TextDocument
from services.extraction.open_vocab import LabelTyper, MentionIndex, open_vocabulary
from services.extraction.relations import extract_relations
from services.extraction.terms import TermCorpus, TermSense, build_corpus
from services.extraction.tokenizer import BoundedTokenizer
from services.ontology import Ontology

EXTRACTOR = "spacy-rules/1"
CONTEXT_WINDOW = 12
"""Tokens either side of a mention, within its sentence, whose words are cues for disambiguation."""


@lru_cache(maxsize=2)
def load_nlp(model: str = "") -> Language:
    """Blank English (no download) unless ``model`` names an installed pipeline."""
    if model:
        try:
            nlp = spacy.load(model, exclude=["ner"])
        except OSError as exc:
            raise ModelNotInstalled(
                f"spaCy pipeline {model!r} is not installed; install its package or unset IKG_EXTRACTION_SPACY_MODEL"
            ) from exc
    else:
        nlp = spacy.blank("en")
    nlp.tokenizer = BoundedTokenizer(nlp.vocab, nlp.tokenizer)
    if not (nlp.has_pipe("parser") or nlp.has_pipe("senter") or nlp.has_pipe("sentencizer")):
        nlp.add_pipe("sentencizer")
    return nlp


@dataclass
class TermMatcher:
    """A PhraseMatcher over every surface of a :class:`TermCorpus`."""

    corpus: TermCorpus
    matcher: PhraseMatcher

    @classmethod
    def build(cls, nlp: Language, corpus: TermCorpus) -> TermMatcher:
        matcher = PhraseMatcher(nlp.vocab, attr="LOWER")
        keys = list(corpus.surfaces)
        patterns = [nlp.make_doc(corpus.surfaces[k]) for k in keys]
        for key, pattern in zip(keys, patterns, strict=True):
            matcher.add(key, [pattern])
        return cls(corpus, matcher)

    def spans(self, doc: Doc) -> list[Span]:
        found = [Span(doc, start, end, label=key) for key, start, end in self.matcher(doc)]
        return filter_spans(found)


_MATCHERS: dict[tuple[int, str], TermMatcher] = {}
_MATCHERS_LOCK = threading.Lock()
MATCHER_CACHE_SIZE = 4


def matcher_for(nlp: Language, ontology: Ontology, graph_rows: list[dict[str, Any]]) -> TermMatcher:
    """The term matcher for this pipeline and these graph names, reused while the graph's
    names, aliases and descriptions are unchanged (building one for 100k names takes
    seconds; hashing them takes milliseconds)."""
    digest = hashlib.sha256(
        json.dumps(
            [[r["id"], r["label"], r.get("name"), r.get("aliases"), r.get("description")] for r in graph_rows],
            sort_keys=True,
            default=str,
        ).encode()
    ).hexdigest()
    key = (id(nlp), digest)
    with _MATCHERS_LOCK:
        cached = _MATCHERS.get(key)
    if cached is not None:
        return cached
    matcher = TermMatcher.build(nlp, build_corpus(ontology, graph_rows))
    with _MATCHERS_LOCK:
        if len(_MATCHERS) >= MATCHER_CACHE_SIZE:
            _MATCHERS.pop(next(iter(_MATCHERS)))
        _MATCHERS[key] = matcher
    return matcher


class SentenceBounds:
    """Token bounds of the sentence around any token, by binary search (``Span.sent``
    walks the sentence token by token, which made a long sentence quadratic)."""

    def __init__(self, doc: Doc) -> None:
        bounds = [(s.start, s.end) for s in doc.sents]
        self.starts = [start for start, _ in bounds]
        self.bounds = bounds or [(0, len(doc))]

    def of(self, token: int) -> tuple[int, int]:
        return self.bounds[max(0, bisect_right(self.starts, token) - 1)]


def choose_sense(
    senses: list[TermSense], span: Span, sentences: SentenceBounds | None = None
) -> tuple[TermSense | None, float]:
    """Entity disambiguation: the sense whose cues occur most around the mention.

    One sense without cues is taken as is; a sense that needs a cue is dropped without
    one; among several senses, cue overlap decides and ties go to the first listed."""
    if len(senses) == 1 and not senses[0].cues:
        return senses[0], 0.9  # nothing to disambiguate: the words around it are not read
    doc = span.doc
    start, end = (sentences or SentenceBounds(doc)).of(span.start)
    lo = max(start, span.start - CONTEXT_WINDOW)
    hi = min(end, span.end + CONTEXT_WINDOW)
    context = {t.lower_ for t in doc[lo:hi]} - {t.lower_ for t in span}
    scored = [(len(s.cues & context), i, s) for i, s in enumerate(senses)]
    scored = [(hits, i, s) for hits, i, s in scored if hits or not s.cue_required]
    if not scored:
        return None, 0.0
    if len(scored) == 1:
        hits, _, sense = scored[0]
        return sense, 0.9 if hits or not sense.cues else 0.8
    scored.sort(key=lambda item: (-item[0], item[1]))
    best_hits, _, best = scored[0]
    runner_up = scored[1][0]
    return best, 0.85 if best_hits > runner_up else 0.6


VALUE_LEADS = (("of",), ("at",), ("at", "up", "to"))
"""Words between a verb or spec keyword and the value it states ("rotates at up to 300 °/s")."""


def _names_a_quantity(span: Span) -> bool:
    """ "reach 901 mm", "a reach of 850 mm": a spec keyword, not the task; "rotates at up
    to 300 °/s", "covers ±145°": a verb that states a spec, not an operation."""
    doc = span.doc
    nxt = doc[span.end : span.end + 4]

    def value(token: Any) -> bool:
        return bool(token.like_num or token.text.startswith("±"))

    if len(nxt) and value(nxt[0]):
        return True
    words = [t.lower_ for t in nxt]
    return any(
        tuple(words[: len(lead)]) == lead and len(nxt) > len(lead) and value(nxt[len(lead)]) for lead in VALUE_LEADS
    )


def _mention(span: Span, sense: TermSense, document_id: str, confidence: float) -> Mention:
    return Mention(
        document_id=document_id,
        start=span.start_char,
        end=span.end_char,
        text=span.text,
        label=sense.label,
        name=sense.name,
        kind=sense.kind,
        node_id=sense.node_id,
        generic=sense.generic,
        confidence=confidence,
        extractor=EXTRACTOR,
    )


def mentions_of(doc: Doc, document_id: str, matcher: TermMatcher) -> list[Mention]:
    """Term matches -> typed mentions. A sense that needs a cue is also accepted where the
    document already used it with one ("Reaching requires ..." after "reaches its target");
    a generic word right after a named resource belongs to it ("the UR10 robot arm": one mention, UR10)."""
    chosen: list[tuple[Span, TermSense | None, float]] = []
    sentences = SentenceBounds(doc)
    for span in matcher.spans(doc):
        senses = matcher.corpus.senses[span.label_]
        sense, confidence = choose_sense(senses, span, sentences)
        if sense is not None and sense.label == "Task" and _names_a_quantity(span):
            continue
        chosen.append((span, sense, confidence))
    accepted = {s.name for _, s, _ in chosen if s is not None}
    mentions: list[Mention] = []
    for span, sense, confidence in chosen:
        if sense is None:
            fallback = [s for s in matcher.corpus.senses[span.label_] if s.name in accepted]
            if not fallback or _names_a_quantity(span):
                continue
            sense, confidence = fallback[0], 0.7
        previous = mentions[-1] if mentions else None
        if (
            sense.generic
            and previous is not None
            and previous.label == sense.label
            and not previous.generic
            and doc.text[previous.end : span.start_char].strip() == ""
        ):
            continue  # the class word belongs to the name before it
        mentions.append(_mention(span, sense, document_id, confidence))
    return mentions


def _with_open_vocabulary(
    doc: Doc, document_id: str, known: list[Mention], typer: LabelTyper | None, corpus: TermCorpus
) -> tuple[list[Mention], list[Attribute], list[TermProposal]]:
    """Term-matcher mentions plus the open-vocabulary ones; a new phrase replaces the
    known terms inside it ("layer gripper" replaces "gripper")."""
    found = open_vocabulary(doc, document_id, known, typer, corpus)
    new = MentionIndex(found.mentions)
    kept = [m for m in known if not new.contains(m.start, m.end)]
    mentions = sorted([*kept, *found.mentions], key=lambda m: (m.start, -m.end))
    position = {id(m): i for i, m in enumerate(mentions)}
    attributes = [a.model_copy(update={"mention": position[id(found.mentions[i])]}) for i, a in found.attributes]
    return mentions, attributes, found.proposals


def extract_doc(
    doc: Doc, document_id: str, matcher: TermMatcher, typer: LabelTyper | str | None = None
) -> DocumentExtraction:
    """``typer``: ``None`` keeps only the term matcher's mentions; a :class:`LabelTyper`
    adds the open-vocabulary ones typed by MiniLM; ``"rules"`` adds those the rules type
    and proposes every other phrase (no model)."""
    mentions = mentions_of(doc, document_id, matcher)
    extra: list[Attribute] = []
    proposals: list[TermProposal] = []
    if typer is not None:
        chosen = typer if isinstance(typer, LabelTyper) else None
        mentions, extra, proposals = _with_open_vocabulary(doc, document_id, mentions, chosen, matcher.corpus)
    taken = MentionIndex(extra)  # "within 0.85 m" is read by the open-vocabulary rules alone
    attributes = [a for a in extract_attributes(doc, mentions) if not taken.covers(a.start)]
    return DocumentExtraction(
        document_id=document_id,
        mentions=mentions,
        term_proposals=proposals,
        relations=extract_relations(doc, mentions),
        attributes=sorted([*attributes, *extra], key=lambda a: a.start),
        tokens=len(doc),
    )


def extract_documents(
    documents: Iterable[TextDocument],
    nlp: Language,
    matcher: TermMatcher,
    batch_size: int = 32,
    typer: LabelTyper | str | None = None,
) -> Iterator[DocumentExtraction]:
    """Run the pipeline over documents with ``nlp.pipe`` (batched tokenisation)."""
    docs = list(documents)
    for doc, document in zip(nlp.pipe((d.text for d in docs), batch_size=batch_size), docs, strict=True):
        yield extract_doc(doc, document.id, matcher, typer)
