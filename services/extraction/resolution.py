"""Entity resolution and the string side of disambiguation (section 3.1.1, Figure 3).

Entity resolution maps different names of one thing ("UR5", "UR-5", "Universal Robots
UR5 arm") to one node. A candidate must have a compatible type (the same IKG label);
its score blends rapidfuzz string similarity over the name and every alias, embedding
cosine similarity when both sides have embeddings, and context overlap with the node's
description. Model numbers must agree ("UR5" is never "UR10", "wrist 1" never "wrist 3").

Candidates come from a blocking index (exact compact key + rare-token postings), so one
look-up touches a bounded number of names and resolving N names against a graph of M
costs about O(N) look-ups instead of O(N x M) comparisons (see bench_extraction.py).
"""

from __future__ import annotations

import math
import re
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from itertools import islice

from rapidfuzz import fuzz

from services.extraction.terms import content_words

GENERIC_TOKENS = frozenset(
    {"the", "a", "an", "arm", "robot", "robotic", "cobot", "collaborative", "industrial", "unit"}
)
_TOKEN = re.compile(r"[a-z0-9]+")
_DIGITS = re.compile(r"\d+")
PREFIX = 4
"""Characters of a token that form its blocking prefix ("ur10e" and "ur10" share "ur10")."""
_HYPHENATED = re.compile(r"(?<=[a-z0-9])[-./](?=[a-z0-9])")


def tokens(name: str) -> list[str]:
    """Lower-case tokens; "UR-5" and "UR5" give the same token, generic words are dropped."""
    text = _HYPHENATED.sub("", name.lower())
    found = _TOKEN.findall(text)
    kept = [t for t in found if t not in GENERIC_TOKENS]
    return kept or found


def compact(name: str) -> str:
    return "".join(tokens(name))


def _numbers_agree(a: list[str], b: list[str]) -> bool:
    """Tokens with digits (model numbers, joint indices) of the shorter name occur in the other."""
    da = {d for t in a for d in _DIGITS.findall(t)}
    db = {d for t in b for d in _DIGITS.findall(t)}
    return da <= db or db <= da


def string_similarity(a: str, b: str) -> float:
    """In [0, 1]: 1 for the same compact form; 0 when model numbers disagree."""
    ta, tb = tokens(a), tokens(b)
    if not ta or not tb or not _numbers_agree(ta, tb):
        return 0.0
    ca, cb = "".join(ta), "".join(tb)
    if ca == cb:
        return 1.0
    joined_a, joined_b = " ".join(ta), " ".join(tb)
    blend = 0.5 * fuzz.token_set_ratio(joined_a, joined_b) + 0.5 * fuzz.token_sort_ratio(joined_a, joined_b)
    return max(blend, fuzz.ratio(ca, cb)) / 100.0


def cosine(a: Sequence[float], b: Sequence[float]) -> float:
    dot = sum(x * y for x, y in zip(a, b, strict=False))
    na = math.sqrt(sum(x * x for x in a))
    nb = math.sqrt(sum(y * y for y in b))
    return dot / (na * nb) if na and nb else 0.0


@dataclass(frozen=True)
class KnownEntity:
    id: str
    label: str
    names: tuple[str, ...]
    """Name first, then aliases."""
    description: str = ""
    embedding: tuple[float, ...] | None = None


@dataclass(frozen=True)
class Candidate:
    entity: KnownEntity
    score: float
    reasons: dict[str, float]


@dataclass
class ResolutionIndex:
    """Blocking index over names and aliases."""

    max_block: int = 100
    """Postings longer than this (common words) are used only if nothing rarer matched,
    and then only their first ``max_block`` entries: the cost of one look-up is bounded."""
    max_candidates: int = 100
    embedding_weight: float = 0.3
    context_weight: float = 0.1
    entities: list[KnownEntity] = field(default_factory=list)
    _by_compact: dict[str, set[int]] = field(default_factory=lambda: defaultdict(set))
    _by_token: dict[str, set[int]] = field(default_factory=lambda: defaultdict(set))
    _by_prefix: dict[str, set[int]] = field(default_factory=lambda: defaultdict(set))

    @classmethod
    def build(cls, entities: Iterable[KnownEntity], **kwargs: int | float) -> ResolutionIndex:
        index = cls(**kwargs)  # type: ignore[arg-type]
        for entity in entities:
            index.add(entity)
        return index

    def add(self, entity: KnownEntity) -> int:
        i = len(self.entities)
        self.entities.append(entity)
        for name in entity.names:
            toks = tokens(name)
            self._by_compact["".join(toks)].add(i)
            for t in toks:
                self._by_token[t].add(i)
                self._by_prefix[t[:PREFIX]].add(i)
        return i

    def _block(self, name: str) -> set[int]:
        toks = tokens(name)
        found = set(self._by_compact.get("".join(toks), ()))
        postings = sorted((self._by_token.get(t, set()) for t in set(toks)), key=len)
        postings += sorted((self._by_prefix.get(t[:PREFIX], set()) for t in set(toks)), key=len)
        for posting in postings:
            if len(found) >= self.max_candidates or (len(posting) > self.max_block and found):
                break
            found.update(posting if len(posting) <= self.max_block else islice(posting, self.max_block))
        return found

    def candidates(
        self,
        name: str,
        label: str | None,
        *,
        context: frozenset[str] = frozenset(),
        embedding: Sequence[float] | None = None,
        exclude: str | None = None,
        limit: int = 5,
    ) -> list[Candidate]:
        """Scored candidates of a compatible type, best first."""
        out = []
        for i in self._block(name):
            entity = self.entities[i]
            if entity.id == exclude or (label is not None and entity.label != label):
                continue
            out.append(self.score(name, entity, context=context, embedding=embedding))
        out = [c for c in out if c.score > 0]
        out.sort(key=lambda c: (-c.score, c.entity.id))
        return out[:limit]

    def score(
        self,
        name: str,
        entity: KnownEntity,
        *,
        context: frozenset[str] = frozenset(),
        embedding: Sequence[float] | None = None,
    ) -> Candidate:
        string = max(string_similarity(name, n) for n in entity.names)
        reasons = {"string": round(string, 4)}
        score = string
        if string > 0 and embedding is not None and entity.embedding is not None:
            emb = max(0.0, cosine(embedding, entity.embedding))
            reasons["embedding"] = round(emb, 4)
            score = (1 - self.embedding_weight) * score + self.embedding_weight * emb
        if string > 0 and context and entity.description:
            described = content_words(entity.description)
            overlap = len(context & described) / max(1, min(len(context), len(described)))
            reasons["context"] = round(overlap, 4)
            score = min(1.0, score + self.context_weight * overlap)
        return Candidate(entity, round(score, 4), reasons)

    def duplicate_pairs(self, threshold: float) -> list[tuple[KnownEntity, KnownEntity, Candidate]]:
        """Pairs of distinct entities of one label that score at least ``threshold``."""
        pairs = []
        for entity in self.entities:
            for cand in self.candidates(
                entity.names[0], entity.label, embedding=entity.embedding, exclude=entity.id, limit=10
            ):
                if cand.score >= threshold and entity.id < cand.entity.id:
                    pairs.append((entity, cand.entity, cand))
        return pairs
