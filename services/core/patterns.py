"""Regular expressions over client text, in time linear in that text.

Every pattern that scans text a client sent (documents, spec-sheet cells and headers,
graph names that came from ingest) is compiled here, with RE2 (the ``google-re2``
package): RE2 runs an automaton instead of backtracking, so no input makes a match
super-linear. The only patterns left to Python's ``re`` are single character-class runs
(``\\w+``, ``[a-z0-9]+``, ``\\s+``) and fixed-width look-arounds, which a backtracking engine
also scans once; ``tests/security/test_linear_patterns.py`` holds both rules.

RE2 has no look-around and no back-references. With a ``str`` it encodes the text once per
call: use ``finditer`` over a long text, never a loop of ``search(text, pos)``.
"""

from __future__ import annotations

from typing import Any

import re2

LinearPattern = Any
"""A compiled RE2 pattern (``re2`` ships no type hints); its API mirrors ``re.Pattern``."""


def linear(pattern: str, *, ignore_case: bool = False) -> LinearPattern:
    """``pattern`` compiled with RE2; raises ``re2.error`` for syntax RE2 refuses."""
    options = re2.Options()
    options.case_sensitive = not ignore_case
    return re2.compile(pattern, options)
