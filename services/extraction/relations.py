"""Relation extraction between mentions of one sentence, typed by the ontology.

Surface patterns (always): for each rule, a mention takes the nearest earlier mention
of the rule's labels (in the rule's label priority) and the rule fires if the words in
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

from spacy.tokens import Doc, Span

from services.extraction.models import Mention, Relation
from services.ontology import get_ontology

EXTRACTOR_SURFACE = "surface-patterns/1"
EXTRACTOR_DEPENDENCY = "dependency-patterns/1"
CLAUSE_BREAK = frozenset({";", ":", ".", "!", "?", "(", ")"})
NUMBER_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8}


@dataclass(frozen=True)
class Rule:
    type: str
    left: tuple[str, ...]
    """Labels of the earlier mention, in priority order (nearest of the first label wins)."""
    right: frozenset[str]
    triggers: tuple[str, ...] = ()
    """Phrases of which one must occur between the two mentions; empty = adjacency rule."""
    max_gap: int = 8
    reverse: bool = False
    """The edge goes from the later mention to the earlier one."""
    forbid: tuple[str, ...] = ()
    """Phrases that must not occur in between (adjacency rules)."""
    confidence: float = 0.8
    breaks_ok: frozenset[str] = frozenset()
    """Clause-break tokens this rule may cross ("Maintenance: lubricate ...")."""


def _labels(*names: str) -> frozenset[str]:
    return frozenset(names)


_OBJECT_STOPS = ("with", "using", "by", "before", "after", "then", "requires", "require", "and", "while", "in", "at")

# Priority order: the first rule that links a pair wins.
RULES: tuple[Rule, ...] = (
    Rule(
        "PRECEDES", ("Task",), _labels("Task"), ("before", "then", "prior to", "followed by", "afterwards", "next"), 14
    ),
    Rule("PRECEDES", ("Task",), _labels("Task"), ("after", "once"), 14, reverse=True),
    Rule(
        "REQUIREMENT",
        ("Task", "ObjectEntity"),
        _labels("EnvironmentFactor", "Resource", "TaskSpace", "Constraint", "ObjectTemplate"),
        ("require", "requires", "required", "need", "needs", "needed", "demand", "demands", "calls for", "only"),
        10,
    ),
    Rule(
        "REQUIREMENT",
        ("Resource", "EnvironmentFactor", "TaskSpace", "Constraint", "ObjectTemplate"),
        _labels("Task"),
        ("required for", "needed for", "required to", "needed to", "necessary for", "required during"),
        8,
        reverse=True,
    ),
    Rule(
        "CONSTRAINED_BY",
        ("Task", "Resource", "Component"),
        _labels("Constraint"),
        ("must", "keep", "keeps", "respect", "observe", "limited", "subject", "within", "exceed", "maintain", "below"),
        10,
    ),
    Rule(
        "CONFLICTS_WITH",
        ("Resource", "Component", "Task"),
        _labels("Resource", "Component", "Task"),
        ("conflicts with", "conflict with", "cannot be used with", "interferes with", "collides with", "incompatible"),
        8,
    ),
    Rule(
        "CAN_USE",
        ("Resource",),
        _labels("Component"),
        (
            "can use",
            "uses",
            "use",
            "mount",
            "mounts",
            "switches to",
            "swaps",
            "changes to",
            "can be fitted",
            "picks up",
        ),
        8,
    ),
    Rule(
        "HAS_COMPONENT",
        ("Resource", "Component"),
        _labels("Component"),
        (
            "has",
            "have",
            "with",
            "equipped",
            "features",
            "consists",
            "comprises",
            "includes",
            "'s",
            "fitted",
            "contains",
        ),
        14,
    ),
    Rule(
        "HAS_COMPONENT",
        ("Component",),
        _labels("Resource", "Component"),
        ("of the", "of", "on the", "of each"),
        3,
        reverse=True,
    ),
    Rule("HAS_COMPONENT", ("Resource",), _labels("Component"), (), 0, confidence=0.7),
    Rule(
        "ATTRIBUTE",
        ("ObjectEntity", "Component", "Resource"),
        _labels("ObjectTemplate", "EnvironmentFactor"),
        ("has a", "have a", "with a", "sensitive", "depends on", "needs", "requires", "affected by", "rated"),
        8,
    ),
    Rule(
        "OPERATES_ON",
        ("ObjectEntity",),
        _labels("Task"),
        ("is", "are", "was", "were", "be", "been", "gets", "get"),
        4,
        reverse=True,
    ),
    Rule("HAS_PROPERTY", ("Task",), _labels("Component"), ("with", "using", "by", "via"), 6, reverse=True),
    Rule("USES_RESOURCE", ("Task",), _labels("Resource"), ("with", "using", "by"), 6),
    Rule("HAS_PROPERTY", ("Component",), _labels("Task"), (), 4, forbid=(",", "and", "which", "that"), confidence=0.7),
    Rule(
        "USES_RESOURCE",
        ("Resource",),
        _labels("Task"),
        (),
        4,
        reverse=True,
        forbid=(",", "and", "which", "that"),
        confidence=0.7,
    ),
    Rule("OPERATES_ON", ("Task",), _labels("ObjectEntity"), (), 5, forbid=(",", *_OBJECT_STOPS), confidence=0.7),
    # A task done to a part ("lubricate the gearbox"): OPERATES_ON cannot end at a Component.
    Rule(
        "HAS_PROPERTY",
        ("Task",),
        _labels("Component"),
        (),
        4,
        reverse=True,
        forbid=(",", *_OBJECT_STOPS),
        confidence=0.7,
    ),
    Rule(
        "ENVIRONMENT",
        ("Task", "ObjectEntity"),
        _labels("EnvironmentFactor", "ObjectTemplate", "TaskSpace"),
        ("in", "inside", "within", "under", "at", "takes place", "performed", "carried out", "done"),
        10,
    ),
    Rule("HAS_FUNCTION", ("Task",), _labels("TaskFunction"), ("for", "during", "part of", "in", "of", "step"), 12),
    Rule(
        "HAS_FUNCTION",
        ("TaskFunction",),
        _labels("Task"),
        ("during", "in", ",", ":", "starts", "step", "begins"),
        14,
        reverse=True,
        breaks_ok=frozenset({":"}),
    ),
)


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
