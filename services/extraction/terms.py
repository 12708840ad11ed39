"""The domain term corpus: the keyword corpus of the paper's knowledge extraction
(section 3.1.1, Figure 3). Three sources, merged into one surface -> senses map:

1. a curated manufacturing term list (``data/terms.yaml``),
2. the ontology's vocabulary (``kind`` enums and the examples in ``kind`` descriptions),
3. the names and aliases of nodes already in the graph (they carry their node id, so a
   mention of a known name resolves to that node).

A surface with several senses (``base`` the robot part, ``base`` the chemical) keeps
them all; :mod:`services.extraction.pipeline` picks one per mention from context cues.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

from services.core.patterns import linear
from services.ontology import Ontology

CURATED_TERMS = Path(__file__).with_name("data") / "terms.yaml"
STOPWORDS = frozenset(
    "a an the and or of to in on for with by from at is are be as it its this that these those into "
    "which when while each per than then also can may must will not no".split()
)
_WORD = re.compile(r"[a-z0-9]+")
_QUANTITY_NAME = linear(r"\d\s?(°|%|[a-zA-Z]{1,3}\b)")  # graph names came from clients


def surface_key(text: str) -> str:
    """Case- and spacing-insensitive key of a surface form."""
    return " ".join(text.lower().split())


def content_words(text: str, limit: int = 40) -> frozenset[str]:
    """Lower-case words of 3+ letters that are not stop words: context cues of a sense."""
    words = [w for w in _WORD.findall(text.lower()) if len(w) >= 3 and w not in STOPWORDS]
    return frozenset(words[:limit])


@dataclass(frozen=True)
class TermSense:
    """One meaning of a surface form: the IKG label and canonical name it stands for."""

    label: str
    name: str
    origin: str
    """``curated``, ``ontology`` or ``graph``."""
    kind: str | None = None
    node_id: str | None = None
    """Set for senses that come from a node already in the graph."""
    cues: frozenset[str] = frozenset()
    cue_required: bool = False
    """The surface is a term only when a cue is present (``reach`` the task vs. reach the spec)."""
    generic: bool = False
    """A class word ("robot") rather than a named thing: attributes and relations prefer named ones."""


@dataclass
class TermCorpus:
    senses: dict[str, list[TermSense]] = field(default_factory=dict)
    surfaces: dict[str, str] = field(default_factory=dict)
    """surface key -> the surface as first written (for the matcher patterns)."""

    def add(self, surface: str, sense: TermSense) -> None:
        key = surface_key(surface)
        if not key:
            return
        existing = self.senses.setdefault(key, [])
        self.surfaces.setdefault(key, surface)
        for i, other in enumerate(existing):
            if other.label == sense.label:
                # A known node beats a generic term of the same label (it carries an id) but
                # keeps the term's cues, so "reach" the spec is still not "Reach" the task.
                if sense.node_id and not other.node_id:
                    existing[i] = replace(sense, cues=sense.cues | other.cues, cue_required=other.cue_required)
                elif other.node_id and not sense.node_id and sense.cues:
                    existing[i] = replace(other, cues=other.cues | sense.cues, cue_required=sense.cue_required)
                return
        existing.append(sense)

    def __len__(self) -> int:
        return len(self.senses)


def _curated_entries(path: Path) -> list[dict[str, Any]]:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    entries: list[dict[str, Any]] = data["terms"]
    return entries


@lru_cache(maxsize=4)
def _curated(path: Path) -> tuple[tuple[str, TermSense], ...]:
    out: list[tuple[str, TermSense]] = []
    for entry in _curated_entries(path):
        sense = TermSense(
            label=entry["label"],
            name=entry["name"],
            origin="curated",
            kind=entry.get("kind"),
            cues=frozenset(c.lower() for c in entry.get("cues", [])),
            cue_required=bool(entry.get("cue_required", False)),
            generic=bool(entry.get("generic", False)),
        )
        for surface in [entry["name"], *entry.get("variants", [])]:
            out.append((surface, sense))
    return tuple(out)


def ontology_terms(ontology: Ontology) -> Iterable[tuple[str, TermSense]]:
    """``kind`` enum values and the comma-separated examples in ``kind`` descriptions."""
    for label, spec in ontology.labels.items():
        kind = spec.properties.get("kind")
        if kind is None or spec.owned:  # a Job's kind ("training") names no knowledge to extract
            continue
        values = list(kind.enum or ())
        if kind.description:
            examples = kind.description.split("e.g.", 1)[-1]
            values += [v.strip(" .") for v in examples.split(",")]
        for value in values:
            value = value.removeprefix("e.g.").strip()
            if not value or "." in value or value in ("other",) or len(value) < 3:
                continue
            surface = value.replace("_", " ")
            yield surface, TermSense(label=label, name=surface, origin="ontology", kind=value)


def graph_terms(rows: Iterable[dict[str, Any]]) -> Iterable[tuple[str, TermSense]]:
    """Rows ``{id, label, name, aliases, description}`` of nodes already in the graph."""
    for row in rows:
        name = row.get("name")
        if not name or not row.get("label"):
            continue
        cues = content_words(f"{name} {row.get('description') or ''}")
        sense = TermSense(label=row["label"], name=name, origin="graph", node_id=row["id"], cues=cues)
        for surface in [name, *(row.get("aliases") or [])]:
            # "temperature below 40 °C" names a value: the attribute extractor reads those.
            if not _QUANTITY_NAME.search(surface):
                yield surface, sense


def build_corpus(
    ontology: Ontology,
    graph_rows: Iterable[dict[str, Any]] = (),
    curated_path: Path = CURATED_TERMS,
) -> TermCorpus:
    """Graph names first (they carry ids), then the curated list, then the ontology vocabulary."""
    corpus = TermCorpus()
    for surface, sense in graph_terms(graph_rows):
        corpus.add(surface, sense)
    for surface, sense in _curated(curated_path):
        corpus.add(surface, sense)
    for surface, sense in ontology_terms(ontology):
        corpus.add(surface, sense)
    return corpus
