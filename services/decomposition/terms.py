"""The graph's own vocabulary: every node's name and aliases, as stemmed term phrases.

Divide_component and the fuzzy half of Task_search_rule match a task's words against
this vocabulary, never against fixed example sentences, so a paraphrase works as long
as its words (or their stems) name something the graph knows. Built from the graph
with one query and kept in memory; :class:`LexiconCache` rebuilds it in the background
once it is older than ``decomposition_cache_ttl_s``.
"""

from __future__ import annotations

import asyncio
import re
import time
from collections import defaultdict
from dataclasses import dataclass, field

from services.graph.client import GraphClient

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

    @classmethod
    def from_rows(cls, rows: list[dict[str, object]]) -> Lexicon:
        lex = cls(built_at=time.monotonic())
        phrases: dict[tuple[str, ...], list[Entry]] = defaultdict(list)
        words: dict[str, list[Entry]] = defaultdict(list)
        for row in rows:
            names = [str(row["name"])] + [str(a) for a in (row.get("aliases") or [])]  # type: ignore[attr-defined]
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
        return lex

    def lookup(self, text: str, labels: set[str] | None = None) -> list[Mention]:
        """Nodes named exactly by ``text`` (all its words, in order); labels filter."""
        phrase = tuple(tokens(text))
        return [Mention(e, 1.0, phrase) for e in self.by_phrase.get(phrase, []) if labels is None or e.label in labels]

    def mentions(self, text: str, labels: set[str] | None = None, *, partial: bool = True) -> list[Mention]:
        """Every node the text names: whole phrases first, then (if ``partial``) phrases whose
        rarer words cover at least half of them. One mention per node, best score kept."""
        words = tokens(text)
        best: dict[str, Mention] = {}

        def keep(m: Mention) -> None:
            if labels is not None and m.entry.label not in labels:
                return
            old = best.get(m.entry.id)
            if old is None or m.score > old.score:
                best[m.entry.id] = m

        for n in range(min(self.max_phrase, len(words)), 0, -1):
            for i in range(len(words) - n + 1):
                gram = tuple(words[i : i + n])
                for entry in self.by_phrase.get(gram, []):
                    keep(Mention(entry, 1.0, gram))
        if partial:
            present = set(words)
            for word in present:
                hits = self.by_word.get(word, [])
                if len(hits) > PARTIAL_MAX_DF:
                    continue
                for entry in hits:
                    covered = tuple(w for w in entry.phrase if w in present)
                    coverage = len(set(covered)) / len(set(entry.phrase))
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


class LexiconCache:
    """One lexicon per graph client; stale ones are served while a rebuild runs."""

    def __init__(self) -> None:
        self._lexicon: Lexicon | None = None
        self._lock = asyncio.Lock()
        self._rebuild: asyncio.Task[None] | None = None

    async def _build(self, client: GraphClient) -> None:
        rows = await client.read_named("decomposition/lexicon")
        self._lexicon = Lexicon.from_rows(rows)

    async def get(self, client: GraphClient, ttl_s: float) -> Lexicon:
        lex = self._lexicon
        if lex is None or ttl_s <= 0:
            async with self._lock:
                if self._lexicon is None or ttl_s <= 0:
                    await self._build(client)
            assert self._lexicon is not None
            return self._lexicon
        if time.monotonic() - lex.built_at > ttl_s and (self._rebuild is None or self._rebuild.done()):
            self._rebuild = asyncio.create_task(self._build(client))
        return lex

    def invalidate(self) -> None:
        self._lexicon = None


def lexicon_cache(client: GraphClient) -> LexiconCache:
    """The cache of one client (the API has one client per process); it lives on the client."""
    cache = getattr(client, "_decomposition_lexicon", None)
    if not isinstance(cache, LexiconCache):
        cache = LexiconCache()
        setattr(client, "_decomposition_lexicon", cache)  # noqa: B010
    return cache
