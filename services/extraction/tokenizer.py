"""A tokenizer whose work is linear in the text, around spaCy's own.

spaCy's tokenizer splits each whitespace-delimited chunk by stripping one prefix or
suffix at a time and searching the rest again, so a chunk of n punctuation marks costs
O(n^2) (60k ``(`` took minutes). Chunks up to :data:`MAX_CHUNK_CHARS` still go through
spaCy unchanged, so ordinary text is tokenized exactly as before; a longer chunk (no real
word is that long) is split linearly into runs of word characters and single other
characters (word runs cut every :data:`MAX_CHUNK_CHARS`, so no request adds a huge string
to the vocabulary). ``doc.text`` is always the input text, so character offsets keep their meaning.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from spacy.tokens import Doc
from spacy.vocab import Vocab

MAX_CHUNK_CHARS = 32
"""Longest whitespace-free chunk handed to spaCy's tokenizer (its cost grows with the square
of a chunk's affixes; at 32 characters it stays about as cheap per character as plain text)."""
# Both are single character-class runs: a backtracking engine never revisits a character.
_CHUNK = re.compile(r"\S+")
_PIECE = re.compile(rf"[^\W_]{{1,{MAX_CHUNK_CHARS}}}|\S")


class BoundedTokenizer:
    """``nlp.tokenizer`` replacement: spaCy for ordinary chunks, a linear split for long ones."""

    def __init__(self, vocab: Vocab, base: Callable[[str], Doc], max_chunk: int = MAX_CHUNK_CHARS) -> None:
        self.vocab = vocab
        self.base = base
        self.max_chunk = max_chunk

    def __call__(self, text: str) -> Doc:
        long_chunks = [m.span() for m in _CHUNK.finditer(text) if m.end() - m.start() > self.max_chunk]
        if not long_chunks:
            return self.base(text)
        words: list[str] = []
        spaces: list[bool] = []
        pos = 0
        for start, end in long_chunks:
            if start > pos:
                self._add_base(text[pos:start], words, spaces)
            for piece in _PIECE.finditer(text, start, end):
                words.append(piece.group())
                spaces.append(False)
            pos = end
            # One space after a token is its trailing whitespace, as spaCy records it.
            if pos < len(text) and text[pos] == " ":
                spaces[-1] = True
                pos += 1
        if pos < len(text):
            self._add_base(text[pos:], words, spaces)
        return Doc(self.vocab, words=words, spaces=spaces)

    def _add_base(self, segment: str, words: list[str], spaces: list[bool]) -> None:
        for token in self.base(segment):
            words.append(token.text)
            spaces.append(bool(token.whitespace_))

    def __getattr__(self, name: str) -> object:
        # pipe(), rules, explain() and the rest of spaCy's tokenizer API stay available.
        return getattr(self.base, name)
