"""``ikg extract eval``: precision, recall and F1 of entities, relations and attributes on
the annotated corpus (each set reported separately: the development and held-out halves
and the frozen open-vocabulary set), and the accuracy of entity resolution on a gold set
of name variants.

Matching is per document and per entity: a predicted entity (the mentions of one label
and canonical name) matches a gold entity of the same label if one of its surfaces is
one of the gold surfaces (case-insensitive). A relation matches when its type is equal
and both endpoints match; an attribute when entity and property match and the value is
within 0.1 % of the gold value. Attribute accuracy is the share of gold attributes
extracted with entity, property and value right.
"""

from __future__ import annotations

import hashlib
import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from services.core.settings import REPO_ROOT
from services.extraction.models import DocumentExtraction, TextDocument
from services.extraction.open_vocab import EXTRACTOR as OPEN_VOCAB_EXTRACTOR
from services.extraction.open_vocab import LabelTyper, default_typer
from services.extraction.pipeline import TermMatcher, extract_documents, load_nlp
from services.extraction.resolution import KnownEntity, ResolutionIndex
from services.extraction.terms import build_corpus, surface_key
from services.ontology import get_ontology

CORPUS_DIR = REPO_ROOT / "tests" / "data" / "extraction"
HALVES = ("dev", "heldout", "open_vocab_dev", "open_vocab")
"""The annotated sets, in report order. ``open_vocab`` was written before the
open-vocabulary extraction and is frozen (:func:`set_digest`); ``open_vocab_dev`` is the
open-vocabulary development set, written to tune that extraction on (never the frozen one)."""
VALUE_TOLERANCE = 1e-3
"""An extracted value matches a gold value within this relative tolerance (0.1 %)."""
SEED_DIR = REPO_ROOT / "schema" / "seed"


@dataclass
class Score:
    tp: int = 0
    fp: int = 0
    fn: int = 0
    misses: list[str] = field(default_factory=list)
    spurious: list[str] = field(default_factory=list)

    @property
    def precision(self) -> float:
        return self.tp / (self.tp + self.fp) if self.tp + self.fp else 0.0

    @property
    def recall(self) -> float:
        return self.tp / (self.tp + self.fn) if self.tp + self.fn else 0.0

    @property
    def f1(self) -> float:
        p, r = self.precision, self.recall
        return 2 * p * r / (p + r) if p + r else 0.0

    def as_dict(self) -> dict[str, Any]:
        return {
            "precision": round(self.precision, 4),
            "recall": round(self.recall, 4),
            "f1": round(self.f1, 4),
            "tp": self.tp,
            "fp": self.fp,
            "fn": self.fn,
        }


def load_half(name: str, corpus_dir: Path = CORPUS_DIR) -> list[dict[str, Any]]:
    data = yaml.safe_load((corpus_dir / f"{name}.yaml").read_text(encoding="utf-8"))
    docs: list[dict[str, Any]] = data["documents"]
    return docs


def set_digest(name: str, corpus_dir: Path = CORPUS_DIR) -> str:
    """sha256 of a set's documents as annotated (canonical JSON of the parsed YAML): any
    change to a text or an annotation changes it; comments do not."""
    docs = load_half(name, corpus_dir)
    return hashlib.sha256(json.dumps(docs, sort_keys=True, ensure_ascii=False).encode("utf-8")).hexdigest()


def _alts(surface: Any) -> set[str]:
    return {surface_key(s) for s in str(surface).split("|")}


@dataclass
class _PredEntity:
    label: str
    surfaces: set[str]


def _predicted(ex: DocumentExtraction) -> tuple[list[_PredEntity], dict[int, int]]:
    groups: dict[tuple[str, str], int] = {}
    entities: list[_PredEntity] = []
    of_mention: dict[int, int] = {}
    for i, m in enumerate(ex.mentions):
        key = (m.label, m.node_id or m.name.lower())
        if key not in groups:
            groups[key] = len(entities)
            entities.append(_PredEntity(m.label, set()))
        entities[groups[key]].surfaces.add(surface_key(m.text))
        of_mention[i] = groups[key]
    return entities, of_mention


def _match_entities(gold: list[list[Any]], pred: list[_PredEntity], score: Score, doc_id: str) -> None:
    used: set[int] = set()
    for label, surface in gold:
        alts = _alts(surface)
        hit = next((j for j, p in enumerate(pred) if j not in used and p.label == label and p.surfaces & alts), None)
        if hit is None:
            score.fn += 1
            score.misses.append(f"{doc_id}: {label} {surface}")
        else:
            used.add(hit)
            score.tp += 1
    for j, p in enumerate(pred):
        if j not in used:
            score.fp += 1
            score.spurious.append(f"{doc_id}: {p.label} {sorted(p.surfaces)}")


def _score_relations(
    gold: list[list[Any]], ex: DocumentExtraction, pred: list[_PredEntity], of: dict[int, int], score: Score
) -> None:
    predicted = {(of[r.source], r.type, of[r.target]) for r in ex.relations}
    matched: set[tuple[int, str, int]] = set()
    for src, rel_type, dst in gold:
        s_alts, d_alts = _alts(src), _alts(dst)
        hit = next(
            (
                p
                for p in predicted
                if p not in matched
                and p[1] == rel_type
                and pred[p[0]].surfaces & s_alts
                and pred[p[2]].surfaces & d_alts
            ),
            None,
        )
        if hit is None:
            score.fn += 1
            score.misses.append(f"{ex.document_id}: {src} {rel_type} {dst}")
        else:
            matched.add(hit)
            score.tp += 1
    for p in sorted(predicted - matched):
        score.fp += 1
        score.spurious.append(f"{ex.document_id}: {sorted(pred[p[0]].surfaces)} {p[1]} {sorted(pred[p[2]].surfaces)}")


def _score_attributes(
    gold: list[list[Any]], ex: DocumentExtraction, pred: list[_PredEntity], of: dict[int, int], score: Score
) -> None:
    # Six significant digits, not six decimals: 0.000133333 m³/s (8 l/min) stays within
    # the 0.1 % tolerance instead of being cut to 0.000133.
    predicted = {(of[a.mention], a.property, float(f"{a.value:.6g}")) for a in ex.attributes}
    matched: set[tuple[int, str, float]] = set()
    for surface, prop, value in gold:
        alts = _alts(surface)
        hit = next(
            (
                p
                for p in predicted
                if p not in matched
                and p[1] == prop
                and pred[p[0]].surfaces & alts
                and abs(p[2] - float(value)) <= VALUE_TOLERANCE * abs(float(value)) + 1e-12
            ),
            None,
        )
        if hit is None:
            score.fn += 1
            score.misses.append(f"{ex.document_id}: {surface}.{prop}={value}")
        else:
            matched.add(hit)
            score.tp += 1
    for p in sorted(predicted - matched):
        score.fp += 1
        score.spurious.append(f"{ex.document_id}: {sorted(pred[p[0]].surfaces)}.{p[1]}={p[2]}")


def evaluate_half(docs: list[dict[str, Any]], model: str = "", typer: LabelTyper | None = None) -> dict[str, Any]:
    """``typer`` None: the term matcher alone; a typer adds the open-vocabulary mentions."""
    nlp = load_nlp(model)
    matcher = TermMatcher.build(nlp, build_corpus(get_ontology()))
    inputs = [TextDocument(id=d["id"], text=d["text"]) for d in docs]
    started = time.perf_counter()
    extractions = list(extract_documents(inputs, nlp, matcher, typer=typer))
    elapsed = time.perf_counter() - started
    entities, relations, attributes = Score(), Score(), Score()
    for doc, ex in zip(docs, extractions, strict=True):
        pred, of = _predicted(ex)
        _match_entities(doc.get("entities") or [], pred, entities, ex.document_id)
        _score_relations(doc.get("relations") or [], ex, pred, of, relations)
        _score_attributes(doc.get("attributes") or [], ex, pred, of, attributes)
    return {
        "documents": len(docs),
        "tokens": sum(ex.tokens for ex in extractions),
        "seconds": round(elapsed, 4),
        "entities": entities.as_dict(),
        "relations": relations.as_dict(),
        "attributes": attributes.as_dict(),
        "attribute_accuracy": round(attributes.tp / (attributes.tp + attributes.fn), 4)
        if attributes.tp + attributes.fn
        else 0.0,
        "errors": {
            "entities": {"missed": entities.misses, "spurious": entities.spurious},
            "relations": {"missed": relations.misses, "spurious": relations.spurious},
            "attributes": {"missed": attributes.misses, "spurious": attributes.spurious},
        },
    }


def seed_entities(seed_dir: Path = SEED_DIR) -> list[KnownEntity]:
    """The seed graph's nodes as resolution candidates (no database needed)."""
    seen: dict[str, KnownEntity] = {}
    for path in sorted(seed_dir.glob("*.yaml")):
        for node in yaml.safe_load(path.read_text(encoding="utf-8")).get("nodes", []):
            props = node.get("properties", {})
            seen[node["id"]] = KnownEntity(
                id=node["id"],
                label=node["label"],
                names=(props["name"], *props.get("aliases", [])),
                description=props.get("description", ""),
            )
    return list(seen.values())


def evaluate_resolution(
    variants_path: Path = CORPUS_DIR / "name_variants.yaml", *, merge_threshold: float = 0.9
) -> dict[str, Any]:
    """Accuracy: the top candidate at or above the merge threshold is the gold node (or none for null)."""
    index = ResolutionIndex.build(seed_entities())
    variants = yaml.safe_load(variants_path.read_text(encoding="utf-8"))["variants"]
    correct, wrong = 0, []
    for v in variants:
        best = next(iter(index.candidates(v["name"], v["label"])), None)
        got = best.entity.id if best is not None and best.score >= merge_threshold else None
        if got == v["expected"]:
            correct += 1
        else:
            wrong.append(f"{v['label']} {v['name']!r}: expected {v['expected']}, got {got}")
    return {
        "variants": len(variants),
        "correct": correct,
        "accuracy": round(correct / len(variants), 4) if variants else 0.0,
        "merge_threshold": merge_threshold,
        "errors": wrong,
    }


def evaluate(corpus_dir: Path = CORPUS_DIR, model: str = "", merge_threshold: float = 0.9) -> dict[str, Any]:
    """Every set with the term matcher alone (``halves``) and, when MiniLM is installed,
    again with open-vocabulary extraction (``open_vocabulary``), in the same run."""
    typer = default_typer()
    return {
        "pipeline": model or "blank:en",
        "halves": {half: evaluate_half(load_half(half, corpus_dir), model) for half in HALVES},
        "open_vocabulary": {
            "extractor": OPEN_VOCAB_EXTRACTOR,
            "accept_similarity": typer.threshold,
            "halves": {half: evaluate_half(load_half(half, corpus_dir), model, typer) for half in HALVES},
        }
        if typer is not None
        else None,
        "resolution": evaluate_resolution(corpus_dir / "name_variants.yaml", merge_threshold=merge_threshold),
    }
