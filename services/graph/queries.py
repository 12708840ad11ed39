"""Loads every Cypher statement by name from ``cypher/``, all at start-up.

Code that runs a statement declares its name at import time with :func:`named`
(``GET_NODE = named("nodes/get_node")``); :meth:`QueryLibrary.check` then makes a missing
or unreadable file stop the service's start with a message naming it, instead of
failing a request later.

Values are always ``$parameters``. A few statements need a label, a relationship
type or a hop bound, which Cypher cannot take as parameters; those are written as
``{{placeholder}}`` and filled here, only from the ontology allow-list or a fixed
set, so no caller-supplied text can reach the statement.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from functools import lru_cache
from pathlib import Path

from services.core.settings import REPO_ROOT
from services.ontology import Ontology, get_ontology

CYPHER_DIR = REPO_ROOT / "cypher"
_PLACEHOLDER = re.compile(r"\{\{(\w+)\}\}")
_NAME = re.compile(r"^[a-z0-9_]+(/[a-z0-9_]+)*$")
DIRECTIONS: dict[str, tuple[str, str]] = {"out": ("-", "->"), "in": ("<-", "-"), "both": ("-", "-")}
MAX_DEPTH = 3
KNOWN_PLACEHOLDERS = frozenset({"label", "name", "rel_type", "rel_types", "depth", "left", "right"})
_DECLARED: set[str] = set()


class QueryFileError(RuntimeError):
    """A declared statement is missing, unreadable or malformed: the service cannot start."""


def named(name: str) -> str:
    """Declare that code runs ``cypher/<name>.cypher``; returns ``name``."""
    if not _NAME.match(name):
        raise ValueError(f"bad query name {name!r}")
    _DECLARED.add(name)
    return name


def declared() -> frozenset[str]:
    return frozenset(_DECLARED)


class QueryLibrary:
    def __init__(self, root: Path = CYPHER_DIR, ontology: Ontology | None = None) -> None:
        self.root = root
        self.ontology = ontology or get_ontology()
        self._texts: dict[str, str] = {}
        self._problems: dict[str, str] = {}
        for path in sorted(root.rglob("*.cypher")):
            name = str(path.relative_to(root).with_suffix(""))
            try:
                text = path.read_text(encoding="utf-8")
            except (OSError, UnicodeDecodeError) as exc:
                self._problems[name] = f"cannot read {path}: {exc}"
                continue
            unknown = set(_PLACEHOLDER.findall(text)) - KNOWN_PLACEHOLDERS
            if not text.strip():
                self._problems[name] = f"{path} is empty"
            elif unknown:
                self._problems[name] = f"{path} has unknown placeholders {sorted(unknown)}"
            else:
                self._texts[name] = text

    def names(self) -> list[str]:
        return sorted(self._texts)

    def check(self, required: frozenset[str] | set[str] | None = None) -> None:
        """Raise :class:`QueryFileError` naming every required statement that is not usable."""
        wanted = declared() if required is None else frozenset(required)
        problems = [self._problems[n] for n in sorted(self._problems)]
        problems += [f"{self.root / n}.cypher does not exist" for n in sorted(wanted - self._texts.keys())]
        if problems:
            raise QueryFileError("Cypher statements the service needs are not usable:\n  " + "\n  ".join(problems))

    def text(self, name: str) -> str:
        """The raw statement (placeholders unfilled)."""
        try:
            return self._texts[name]
        except KeyError:
            raise KeyError(f"no Cypher statement {name!r} under {self.root}") from None

    def placeholders(self, name: str) -> set[str]:
        return set(_PLACEHOLDER.findall(self.text(name)))

    def get(self, name: str) -> str:
        """A statement that has no placeholders."""
        text = self.text(name)
        if _PLACEHOLDER.search(text):
            raise ValueError(f"query {name!r} needs render(): {sorted(self.placeholders(name))}")
        return text

    def render(
        self,
        name: str,
        *,
        label: str | None = None,
        rel_type: str | None = None,
        rel_types: Iterable[str] | None = None,
        depth: int | None = None,
        direction: str | None = None,
    ) -> str:
        """Fill placeholders from allow-lists only; anything else is a ValueError."""
        values: dict[str, str] = {}
        if label is not None:
            values["label"] = self.ontology.require_label(label)
            values["name"] = f"ikg_{_snake(label)}_{_placeholder_suffix(name)}"
        if rel_type is not None:
            values["rel_type"] = self.ontology.require_relationship(rel_type)
        if rel_types is not None:
            types = [self.ontology.require_relationship(t) for t in rel_types]
            values["rel_types"] = (":" + "|".join(types)) if types else ""
        if depth is not None:
            if not isinstance(depth, int) or not 1 <= depth <= MAX_DEPTH:
                raise ValueError(f"depth must be an integer in 1..{MAX_DEPTH}")
            values["depth"] = str(depth)
        if direction is not None:
            if direction not in DIRECTIONS:
                raise ValueError(f"direction must be one of {sorted(DIRECTIONS)}")
            values["left"], values["right"] = DIRECTIONS[direction]
        text = self.text(name)
        missing = set(_PLACEHOLDER.findall(text)) - values.keys()
        if missing:
            raise ValueError(f"query {name!r} needs values for {sorted(missing)}")
        return _PLACEHOLDER.sub(lambda m: values[m.group(1)], text)


def _snake(label: str) -> str:
    return re.sub(r"(?<!^)(?=[A-Z])", "_", label).lower()


def _placeholder_suffix(name: str) -> str:
    # ddl/constraint_unique_id -> unique_id ; ddl/index_name -> name
    stem = name.rsplit("/", 1)[-1]
    return stem.removeprefix("constraint_").removeprefix("index_")


@lru_cache(maxsize=1)
def get_queries() -> QueryLibrary:
    return QueryLibrary()
