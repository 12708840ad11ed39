"""Relation extraction between mentions of one sentence, typed by the ontology.

Surface patterns (always): for each rule, a mention takes the nearest earlier mention
of the rule's labels (in the rule's label priority; the rules are data,
``data/relation_rules.yaml``) and the rule fires if the words in
between carry one of its triggers, or, for adjacency rules, are only a few words with
no clause break. Dependency patterns (only when the pipeline has a parser): a task verb's
subject and object. Every edge is checked against the ontology's allowed endpoint labels
before it is returned, so an extracted edge is always valid for ``/v1/ingest``.
"""

from __future__ import annotations

import re
from bisect import bisect_left
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

import yaml
from pydantic import BaseModel, ConfigDict, Field, StrictBool, StrictInt, StrictStr, ValidationError
from spacy.tokens import Doc, Span

from services.extraction.models import Mention, Relation
from services.ontology import Ontology, get_ontology

EXTRACTOR_SURFACE = "surface-patterns/1"
EXTRACTOR_DEPENDENCY = "dependency-patterns/1"
CLAUSE_BREAK = frozenset({";", ":", ".", "!", "?", "(", ")"})
NUMBER_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8}


RULES_FILE = Path(__file__).with_name("data") / "relation_rules.yaml"


class Rule(BaseModel):
    """One surface rule of ``data/relation_rules.yaml`` (the file explains the fields)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    type: StrictStr
    left: tuple[StrictStr, ...] = Field(min_length=1)
    """Labels of the earlier mention, in priority order (nearest of the first label wins)."""
    right: frozenset[StrictStr] = Field(min_length=1)
    triggers: tuple[StrictStr, ...] = ()
    """Phrases of which one must occur between the two mentions; empty = adjacency rule."""
    max_gap: StrictInt = Field(ge=0)
    reverse: StrictBool = False
    """The edge goes from the later mention to the earlier one."""
    forbid: tuple[StrictStr, ...] = ()
    """Phrases that must not occur in between (adjacency rules)."""
    confidence: float = Field(default=0.8, ge=0.0, le=1.0)
    breaks_ok: frozenset[StrictStr] = frozenset()
    """Clause-break tokens this rule may cross ("Maintenance: lubricate ...")."""


class RelationRulesInvalid(ValueError):
    """``relation_rules.yaml`` is malformed; the message names the rule and the field."""


def _check_ontology(rule: Rule, ontology: Ontology) -> list[str]:
    problems = [] if rule.type in ontology.relationships else [f"type {rule.type!r} is not a relationship type"]
    problems += [
        f"label {label!r} is not in the ontology"
        for label in (*rule.left, *sorted(rule.right))
        if label not in ontology.labels
    ]
    problems += [
        f"breaks_ok {token!r} is not a clause break" for token in sorted(rule.breaks_ok) if token not in CLAUSE_BREAK
    ]
    return problems


def load_rules(path: Path = RULES_FILE, ontology: Ontology | None = None) -> tuple[Rule, ...]:
    """The rules of ``path``, validated (fields, ontology types and labels);
    :class:`RelationRulesInvalid` naming the first bad rule."""
    ontology = ontology or get_ontology()
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    entries = data.get("rules") if isinstance(data, dict) else None
    if not isinstance(entries, list) or not entries:
        raise RelationRulesInvalid(f"{path}: expected a non-empty list under `rules`")
    rules = []
    for number, entry in enumerate(entries, start=1):
        kind = entry.get("type", "no type") if isinstance(entry, dict) else "not a mapping"
        name = f"rule {number} ({kind})"
        try:
            rule = Rule.model_validate(entry)
        except ValidationError as exc:
            fields = "; ".join(f"{'.'.join(map(str, e['loc'])) or 'rule'}: {e['msg']}" for e in exc.errors())
            raise RelationRulesInvalid(f"{path}: {name}: {fields}") from None
        problems = _check_ontology(rule, ontology)
        if problems:
            raise RelationRulesInvalid(f"{path}: {name}: {'; '.join(problems)}")
        rules.append(rule)
    return tuple(rules)


RULES = load_rules()
"""Priority order: the first rule that links a pair wins."""


@dataclass
class _Slot:
    index: int
    mention: Mention
    span: Span


def _has_phrase(words: list[str], phrase: str) -> bool:
    target = phrase.split()
    n = len(target)
    return any(words[i : i + n] == target for i in range(len(words) - n + 1))


def _between(doc: Doc, a: _Slot, b: _Slot) -> list[str]:
    return [t.lower_ for t in doc[a.span.end : b.span.start]]


def _matches(rule: Rule, words: list[str], intervening: int) -> str | None:
    """The trigger that makes ``rule`` fire over ``words``, or None. Adjacency rules do not
    reach over another mention ("picks the module from the tray" is not picks -> tray)."""
    if len(words) > rule.max_gap or any((w in CLAUSE_BREAK and w not in rule.breaks_ok) or w.isspace() for w in words):
        return None
    if rule.triggers:
        return next((t for t in rule.triggers if _has_phrase(words, t)), None)
    if intervening or any(_has_phrase(words, f) for f in rule.forbid):
        return None
    return "adjacent"


class _Latest:
    """Per label, the position of the latest mention so far and of the latest named one:
    the nearest earlier mention in O(1) instead of a scan of the sentence."""

    def __init__(self) -> None:
        self.any: dict[str, int] = {}
        self.named: dict[str, int] = {}

    def add(self, position: int, slot: _Slot) -> None:
        self.any[slot.mention.label] = position
        if not slot.mention.generic:
            self.named[slot.mention.label] = position

    def nearest(self, label: str, slots: list[_Slot]) -> int | None:
        """The closest earlier mention of ``label``; a named one over a class word before it
        ("The UR5 is a collaborative robot with six joints": the UR5 has the joints)."""
        last = self.any.get(label)
        if last is not None and slots[last].mention.generic and label in self.named:
            return self.named[label]
        return last


def _quantity(doc: Doc, slot: _Slot) -> int | None:
    if slot.span.start == 0:
        return None
    before = doc[slot.span.start - 1]
    if before.like_num and before.text.isdigit():
        return int(before.text)
    return NUMBER_WORDS.get(before.lower_)


def _surface_relations(doc: Doc, slots: list[_Slot], sentence: Span) -> list[Relation]:
    allowed = get_ontology().relationships
    linked: set[frozenset[int]] = set()
    claimed: set[tuple[int, str]] = set()
    """(mention, trigger): one trigger word links a mention once ("X requires Y": not also Z requires Y)."""
    out: list[Relation] = []
    for rule in RULES:
        latest = _Latest()
        for j, b in enumerate(slots):
            if b.mention.label in rule.right:
                for label in rule.left:
                    position = latest.nearest(label, slots)
                    if position is None:
                        continue
                    a = slots[position]
                    if frozenset((a.index, b.index)) in linked or a.mention.name == b.mention.name:
                        continue
                    if b.span.start - a.span.end > rule.max_gap:
                        continue  # the words in between are never read: the gap alone rules it out
                    intervening = j - position - 1
                    trigger = _matches(rule, _between(doc, a, b), intervening)
                    if trigger is None or (trigger != "adjacent" and (b.index, trigger) in claimed):
                        continue
                    src, dst = (b, a) if rule.reverse else (a, b)
                    if not allowed[rule.type].allows(src.mention.label, dst.mention.label):
                        continue
                    linked.add(frozenset((a.index, b.index)))
                    claimed.add((b.index, trigger))
                    out.append(
                        Relation(
                            document_id=b.mention.document_id,
                            source=src.index,
                            target=dst.index,
                            type=rule.type,
                            start=sentence.start_char,
                            end=sentence.end_char,
                            trigger=trigger,
                            confidence=rule.confidence,
                            extractor=EXTRACTOR_SURFACE,
                            quantity=_quantity(doc, dst) if dst.mention.label == "Resource" else None,
                        )
                    )
                    break
            latest.add(j, b)
    return out + _shared_subjects(doc, slots, out, sentence)


def _shared_subjects(doc: Doc, slots: list[_Slot], found: list[Relation], sentence: Span) -> list[Relation]:
    """ "The gripper picks the module and places it": the second verb shares the subject."""
    extra: list[Relation] = []
    subjects: dict[int, list[Relation]] = defaultdict(list)
    """task mention -> the relations that give it a subject"""
    for rel in found:
        if rel.type == "HAS_PROPERTY":
            subjects[rel.target].append(rel)
        elif rel.type == "USES_RESOURCE" and rel.trigger == "adjacent":
            subjects[rel.source].append(rel)
    existing = {(r.source, r.target, r.type) for r in found}
    tasks = [s for s in slots if s.mention.label == "Task"]
    for t1, t2 in zip(tasks, tasks[1:], strict=False):
        words = _between(doc, t1, t2)
        if "and" not in words or any(w in CLAUSE_BREAK for w in words):
            continue
        for rel in subjects.get(t1.index, ()):
            src, dst = (rel.source, t2.index) if rel.type == "HAS_PROPERTY" else (t2.index, rel.target)
            if (src, dst, rel.type) in existing:
                continue
            existing.add((src, dst, rel.type))
            extra.append(rel.model_copy(update={"source": src, "target": dst, "trigger": "and", "confidence": 0.6}))
    return extra


SEQUENCE_OPENERS = frozenset({"then", "next", "afterwards", "finally", "subsequently"})


def _sequence_across(sentence: Span, previous: list[_Slot], inside: list[_Slot]) -> list[Relation]:
    """ "... tighten the screws. Then the robot inserts the connector.": the last task of the
    previous sentence PRECEDES the first task of a sentence that opens with "Then"."""
    if not previous or not inside or sentence[0].lower_ not in SEQUENCE_OPENERS:
        return []
    before = [s for s in previous if s.mention.label == "Task"]
    after = [s for s in inside if s.mention.label == "Task"]
    if not before or not after:
        return []
    a, b = before[-1], after[0]
    return [
        Relation(
            document_id=b.mention.document_id,
            source=a.index,
            target=b.index,
            type="PRECEDES",
            start=a.span.sent.start_char,
            end=sentence.end_char,
            trigger=sentence[0].lower_,
            confidence=0.7,
            extractor=EXTRACTOR_SURFACE,
        )
    ]


_SUBJECT = re.compile(r"^nsubj$")
_OBJECT = re.compile(r"^(dobj|obj|nsubjpass)$")


def _dependency_relations(doc: Doc, slots: list[_Slot], sentence: Span) -> list[Relation]:
    """A task verb's grammatical subject and object (only with a trained parser)."""
    by_token = {i: s for s in slots for i in range(s.span.start, s.span.end)}
    out: list[Relation] = []
    for task in (s for s in slots if s.mention.label == "Task"):
        head = task.span.root
        for child in head.children:
            other = by_token.get(child.i)
            if other is None or other is task:
                continue
            rel_type: str | None = None
            src, dst = other, task
            if _SUBJECT.match(child.dep_) and other.mention.label == "Component":
                rel_type = "HAS_PROPERTY"
            elif _SUBJECT.match(child.dep_) and other.mention.label == "Resource":
                rel_type, src, dst = "USES_RESOURCE", task, other
            elif _OBJECT.match(child.dep_) and other.mention.label == "ObjectEntity":
                rel_type, src, dst = "OPERATES_ON", task, other
            if rel_type is None:
                continue
            out.append(
                Relation(
                    document_id=task.mention.document_id,
                    source=src.index,
                    target=dst.index,
                    type=rel_type,
                    start=sentence.start_char,
                    end=sentence.end_char,
                    trigger=child.dep_,
                    confidence=0.85,
                    extractor=EXTRACTOR_DEPENDENCY,
                )
            )
    return out


def extract_relations(doc: Doc, mentions: list[Mention]) -> list[Relation]:
    """Typed relations, sentence by sentence; dependency edges first when a parser ran."""
    slots = []
    for i, m in enumerate(mentions):
        span = doc.char_span(m.start, m.end, alignment_mode="expand")
        if span is not None:
            slots.append(_Slot(i, m, span))
    slots.sort(key=lambda s: (s.span.start, s.index))
    starts = [s.span.start for s in slots]
    out: list[Relation] = []
    parsed = doc.has_annotation("DEP")
    previous: list[_Slot] = []
    for sentence in doc.sents:
        inside = slots[bisect_left(starts, sentence.start) : bisect_left(starts, sentence.end)]
        out += _sequence_across(sentence, previous, inside)
        previous = inside or previous
        if len(inside) < 2:
            continue
        found = _dependency_relations(doc, inside, sentence) if parsed else []
        seen = {(r.source, r.target) for r in found}
        for rel in _surface_relations(doc, inside, sentence):
            if (rel.source, rel.target) not in seen and (rel.target, rel.source) not in seen:
                found.append(rel)
        out.extend(found)
    return out
