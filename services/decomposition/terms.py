"""The graph's own vocabulary: every node's name and aliases, as stemmed term phrases.

Divide_component and the fuzzy half of Task_search_rule match a task's words against
this vocabulary, never against fixed example sentences, so a paraphrase works as long
as its words (or their stems) name something the graph knows. Read from the graph page
by page and kept in memory; :class:`LexiconCache` builds it for the first request and
rebuilds it in the background once it is older than ``decomposition_cache_ttl_s``.
"""

from __future__ import annotations

import asyncio
import logging
import math
import re
import time
from collections import defaultdict
from dataclasses import dataclass, field

from services.graph.client import GraphClient

log = logging.getLogger(__name__)

_WORD = re.compile(r"[a-z0-9]+")
STOPWORDS = frozenset(
    "a an the and or of to in on at by for with without from into onto their its his her our your "
    "is are be been being do does each other another one's own all any some this that these those "
    "it they them we you he she as than then so such via per while must can should will would "
    "perform performs performing corresponding".split()
)
WORDS_FOR_NUMBERS = {
    "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10,
}  # fmt: skip
PARTIAL_MIN_COVERAGE = 0.5
"""A partial match must cover at least this share of its phrase, each word weighted by how
specific it is in the graph (its inverse document frequency over every node's name,
aliases and description): "arm" alone does not name "turn the arm", "traction" alone
names "traction battery"."""
SCATTERED = 0.9
"""Score factor of a partial match (a whole phrase in order scores 1)."""
PARTIAL_MAX_DF = 50
"""A word that occurs in more phrases than this is too common to carry a partial match."""


def stem(word: str) -> str:
    """A tiny suffix stripper: enough for plurals and -ing/-ed forms of the graph's verbs."""
    w = word
    for suffix, repl in (("ies", "y"), ("sses", "ss"), ("ing", ""), ("ed", ""), ("es", ""), ("s", "")):
        if w.endswith(suffix) and len(w) - len(suffix) >= 3 and not (suffix == "s" and w.endswith(("ss", "us", "is"))):
            w = w[: -len(suffix)] + repl
            break
    if len(w) > 3 and w.endswith("e"):
        w = w[:-1]
    if len(w) > 3 and w[-1] == w[-2] and w[-1] not in "aeiouls":
        w = w[:-1]  # hitting -> hitt -> hit
    return w


def tokens(text: str) -> list[str]:
    """Content words of ``text``, lower-cased and stemmed; stop-words and bare numbers dropped."""
    return [stem(w) for w in _WORD.findall(text.lower()) if w not in STOPWORDS and not w.isdigit()]


@dataclass(frozen=True)
class Entry:
    id: str
    label: str
    name: str
    level: str | None
    phrase: tuple[str, ...]


@dataclass(frozen=True)
class Mention:
    """A node of the graph named (fully or partly) in a piece of text."""

    entry: Entry
    score: float
    """1.0 for the whole phrase in order; the covered share of its words otherwise."""
    words: tuple[str, ...]


@dataclass
class Lexicon:
    entries: list[Entry] = field(default_factory=list)
    by_phrase: dict[tuple[str, ...], list[Entry]] = field(default_factory=dict)
    by_word: dict[str, list[Entry]] = field(default_factory=dict)
    built_at: float = 0.0
    max_phrase: int = 1
    idf: dict[str, float] = field(default_factory=dict)
    """ln(N / (1 + df)) of each word over the N nodes' names, aliases and descriptions."""
    documents: dict[str, frozenset[str]] = field(default_factory=dict)
    """The words of each top-level Task's name, aliases and description."""

    @classmethod
    def from_rows(cls, rows: list[dict[str, object]]) -> Lexicon:
        lex = cls(built_at=time.monotonic())
        phrases: dict[tuple[str, ...], list[Entry]] = defaultdict(list)
        words: dict[str, list[Entry]] = defaultdict(list)
        df: dict[str, int] = defaultdict(int)
        for row in rows:
            names = [str(row["name"])] + [str(a) for a in (row.get("aliases") or [])]  # type: ignore[attr-defined]
            document = frozenset(tokens(" ".join([*names, str(row.get("description") or "")])))
            for word in document:
                df[word] += 1
            if row.get("label") == "Task" and row.get("level") == "task":
                lex.documents[str(row["id"])] = document
            seen: set[tuple[str, ...]] = set()
            for name in names:
                phrase = tuple(tokens(name))
                if not phrase or phrase in seen:
                    continue
                seen.add(phrase)
                level = row.get("level")
                entry = Entry(
                    str(row["id"]), str(row["label"]), str(row["name"]), None if level is None else str(level), phrase
                )
                lex.entries.append(entry)
                phrases[phrase].append(entry)
                for word in set(phrase):
                    words[word].append(entry)
        lex.by_phrase = dict(phrases)
        lex.by_word = dict(words)
        lex.max_phrase = max((len(p) for p in phrases), default=1)
        lex.idf = {w: math.log(len(rows) / (1 + n)) for w, n in df.items()}
        return lex

    def weight(self, word: str) -> float:
        """How specific a word is (its idf; a word no node uses counts as the rarest)."""
        return max(self.idf.get(word, math.log(max(len(self.entries), 2))), 0.05)

    def coverage(self, phrase: tuple[str, ...], present: set[str]) -> float:
        """Share of the phrase's specificity that the present words cover."""
        unique = set(phrase)
        return sum(self.weight(w) for w in unique & present) / sum(self.weight(w) for w in unique)

    def describes(
        self, text: str, ids: list[str], *, ignore: set[str] | frozenset[str] = frozenset()
    ) -> dict[str, float]:
        """How well the words of ``text`` (but ``ignore``) describe each top-level Task: the
        cosine of their idf-weighted word sets (the fuzzy rule over a Task's own text)."""
        words = set(tokens(text)) - WORDS_FOR_NUMBERS.keys() - ignore  # a count says nothing about the task
        norm = math.sqrt(sum(self.weight(w) ** 2 for w in words))
        out = {}
        for node_id in ids:
            document = self.documents.get(node_id, frozenset())
            dnorm = math.sqrt(sum(self.weight(w) ** 2 for w in document))
            shared = sum(self.weight(w) ** 2 for w in words & document)
            out[node_id] = round(shared / (norm * dnorm), 4) if norm and dnorm else 0.0
        return out

    def lookup(self, text: str, labels: set[str] | None = None) -> list[Mention]:
        """Nodes named exactly by ``text`` (all its words, in order); labels filter."""
        phrase = tuple(tokens(text))
        return [Mention(e, 1.0, phrase) for e in self.by_phrase.get(phrase, []) if labels is None or e.label in labels]

    def mentions(self, text: str, labels: set[str] | None = None, *, partial: bool = True) -> list[Mention]:
        """Every node the text names: whole phrases first, longest first, then (if ``partial``)
        phrases whose words present cover at least half of their specificity (:meth:`coverage`).
        Words a longer whole phrase of one label claims name nothing shorter of that label
        ("pick battery modules" is Pick battery module, not also Pick). One mention per node,
        best score kept."""
        words = tokens(text)
        best: dict[str, Mention] = {}
        claimed: dict[str, set[int]] = defaultdict(set)

        def keep(m: Mention) -> None:
            if labels is not None and m.entry.label not in labels:
                return
            old = best.get(m.entry.id)
            if old is None or m.score > old.score:
                best[m.entry.id] = m

        for n in range(min(self.max_phrase, len(words)), 0, -1):
            for i in range(len(words) - n + 1):
                gram = tuple(words[i : i + n])
                span = set(range(i, i + n))
                for entry in self.by_phrase.get(gram, []):
                    if span <= claimed[entry.label] and entry.id not in best:
                        continue
                    keep(Mention(entry, 1.0, gram))
                for entry in self.by_phrase.get(gram, []):
                    claimed[entry.label] |= span
        if partial:
            for word in set(words):
                hits = self.by_word.get(word, [])
                if len(hits) > PARTIAL_MAX_DF:
                    continue
                for entry in hits:
                    free = {w for i, w in enumerate(words) if i not in claimed[entry.label]}
                    if word not in free:
                        continue
                    covered = tuple(w for w in entry.phrase if w in free)
                    coverage = self.coverage(entry.phrase, free)
                    if coverage >= PARTIAL_MIN_COVERAGE:  # all words but not in order: a little less
                        keep(Mention(entry, round(coverage * SCATTERED, 3), covered))
        return sorted(best.values(), key=lambda m: (-m.score, m.entry.id))


def count_in_text(text: str) -> int | None:
    """The first agent count written in the text ("4 UR5 robots", "three arms"), if any."""
    for word in _WORD.findall(text.lower()):
        if word.isdigit() and 0 < int(word) <= 100:
            return int(word)
        if word in WORDS_FOR_NUMBERS:
            return WORDS_FOR_NUMBERS[word]
    return None


async def read_lexicon_rows(client: GraphClient) -> list[dict[str, object]]:
    """Every named node, keyset-paginated by id: a 100k-node graph takes about 10 s to read
    on a loaded machine, more than one read's timeout, while each page fits it easily."""
    rows: list[dict[str, object]] = []
    after: str | None = None
    page_size = client.settings.decomposition_page_size
    while True:
        page = await client.read_named("decomposition/lexicon", after=after, limit=page_size)
        rows.extend(page)
        if len(page) < page_size:
            return rows
        after = str(page[-1]["id"])


class LexiconCache:
    """One lexicon per graph client; a stale one is served while its rebuild runs.

    Building is reading the pages (awaited) and indexing them (CPU, about 3 s for 100k
    nodes, in a thread so that the event loop keeps answering). Concurrent requests share
    one build, and a request that gives up does not cancel it."""

    def __init__(self) -> None:
        self._lexicon: Lexicon | None = None
        self._building: asyncio.Task[Lexicon] | None = None

    async def _build(self, client: GraphClient) -> Lexicon:
        rows = await read_lexicon_rows(client)
        lexicon = await asyncio.to_thread(Lexicon.from_rows, rows)
        self._lexicon = lexicon
        return lexicon

    def _shared_build(self, client: GraphClient) -> asyncio.Task[Lexicon]:
        if self._building is None or self._building.done():
            self._building = asyncio.create_task(self._build(client))
            self._building.add_done_callback(_log_failure)
        return self._building

    async def get(self, client: GraphClient, ttl_s: float) -> Lexicon:
        """``ttl_s`` <= 0: a fresh lexicon, built for this call (what the tests use)."""
        if ttl_s <= 0:
            return await self._build(client)
        lex = self._lexicon
        if lex is None:
            return await asyncio.shield(self._shared_build(client))
        if time.monotonic() - lex.built_at > ttl_s:
            self._shared_build(client)
        return lex

    def close(self) -> None:
        if self._building is not None:
            self._building.cancel()


def _log_failure(task: asyncio.Task[Lexicon]) -> None:
    """A failed build is retried by the next request; say why it failed, once."""
    if not task.cancelled() and task.exception() is not None:
        log.warning("building the term lexicon failed: %s", task.exception())


def lexicon_cache(client: GraphClient) -> LexiconCache:
    """The cache of one client (the API has one client per process); it lives on the client."""
    cache = getattr(client, "_decomposition_lexicon", None)
    if not isinstance(cache, LexiconCache):
        cache = LexiconCache()
        setattr(client, "_decomposition_lexicon", cache)  # noqa: B010
    return cache
