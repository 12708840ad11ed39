"""Attribute extraction: numbers with units ("payload 5 kg", "reach 850 mm", "±0.1 mm",
"180°/s", "below 40 °C"), normalised to SI with pint and attached to the mention of the
same sentence whose label has the property (section 3.1.1, attribute extraction).

The property is chosen by a keyword near the number (payload, reach, repeatability,
weight, speed, ...) among those whose unit has the quantity's dimension; an environment
factor (temperature, humidity, voltage) takes ``value`` / ``value_min`` / ``value_max``
in SI with its ``unit``, by the comparison words in front of the number.
"""

from __future__ import annotations

import re
from bisect import bisect_left, bisect_right
from collections import defaultdict
from dataclasses import dataclass, field

from spacy.tokens import Doc, Span

from services.core.patterns import linear
from services.extraction import units
from services.extraction.models import OPEN_VOCAB_EXTRACTOR, Attribute, Mention

EXTRACTOR = "units-pint/1"
_NUM = r"\d+(?:[.,]\d+)?"
_SAFE_UNITS = "|".join(
    re.escape(u).replace(r"\ ", r"\s?")
    for u in sorted(units.UNIT_ALIASES, key=len, reverse=True)
    if u not in ("db", "a", "n", "t", "h", "s", "k", "min", "w")
)
# RE2 (linear time); it has no look-ahead, so the character ending the unit is consumed
# and the quantity ends where the ``unit`` group ends.
QUANTITY = linear(
    rf"(?P<pm>±|\+/-|\+-)?\s?(?P<a>{_NUM})(?:\s?(?:-|–|to|and)\s?(?P<b>{_NUM}))?\s?(?P<unit>{_SAFE_UNITS})"
    r"(?:[^A-Za-z0-9]|$)",
    ignore_case=True,
)
# Group numbers, looked up once: re2 resolves a group name anew on every access.
_PM, _A, _B, _UNIT = (QUANTITY.groupindex[g] for g in ("pm", "a", "b", "unit"))
DOF = linear(
    r"(?P<n>\d+|three|four|five|six|seven)[\s-]"
    r"(?:rotating joints|revolute joints|joints|axes|axis|degrees of freedom|dof)\b",
    ignore_case=True,
)
NUMBER_WORDS = {"three": 3, "four": 4, "five": 5, "six": 6, "seven": 7}

_MASS = (
    ("Resource", "weight_kg"),
    ("ObjectEntity", "mass_kg"),
    ("Component", "mass_kg"),
    ("ObjectTemplate", "mass_kg"),
)
KEYWORDS: dict[str, tuple[tuple[str, str], ...]] = {
    "payload": (("Resource", "payload_kg"),),
    "reach": (("Resource", "reach_mm"),),
    "repeatability": (("Resource", "repeatability_mm"),),
    "weight": _MASS,
    "weighs": _MASS,
    "weighing": _MASS,
    "mass": _MASS,
    "speed": (("Resource", "max_speed_deg_s"), ("Component", "max_speed_deg_s")),
    "velocity": (("Resource", "max_speed_deg_s"), ("Component", "max_speed_deg_s")),
    "range": (("Resource", "joint_range_deg"), ("Component", "joint_range_deg")),
    "rotation": (("Resource", "joint_range_deg"), ("Component", "joint_range_deg")),
    "radius": (("TaskSpace", "radius_m"),),
    "distance": (("Constraint", "min_distance_m"),),
    "clearance": (("Constraint", "min_distance_m"),),
    "away": (("Constraint", "min_distance_m"),),
}
JOINT_PROPERTIES = frozenset({"max_speed_deg_s", "joint_range_deg"})
"""Properties a robot and each of its joints both have."""
KEYWORD_WINDOW = 6
"""Tokens before (or 3 after) the number searched for a property keyword."""
UPPER = ("below", "under", "less than", "lower than", "up to", "at most", "maximum", "max", "not exceed", "<", "≤")
LOWER = ("above", "over", "at least", "more than", "minimum", "min", "exceeds", ">", "≥")
ENV_UNITS = {"temperature": "kelvin", "humidity": "percent", "voltage": "volt", "electrical": "volt"}


@dataclass
class _Quantity:
    start: int
    end: int
    text: str
    low: float
    high: float | None
    unit: str
    plus_minus: bool


def _number(text: str) -> float:
    return float(text.replace(",", "."))


PLUS_MINUS = frozenset({"±", "+/-", "+-"})


def quantities(text: str) -> list[_Quantity]:
    out = []
    unit_end = -1
    for m in QUANTITY.finditer(text):
        start, plus_minus = m.start(), bool(m.group(_PM))
        # "850mm±0.1mm": the "±" ended the previous unit, so RE2 consumed it there.
        if not plus_minus and unit_end >= 0 and text[unit_end:start] in PLUS_MINUS:
            start, plus_minus = unit_end, True
        unit_end = m.end(_UNIT)
        unit = units.pint_unit(m.group(_UNIT))
        if unit is None:
            continue
        out.append(
            _Quantity(
                start,
                unit_end,
                text[start:unit_end].strip(),
                _number(m.group(_A)),
                _number(b) if (b := m.group(_B)) else None,
                unit,
                plus_minus,
            )
        )
    return out


def _window_words(doc: Doc, sentence: Span, q: _Quantity) -> tuple[list[str], list[str]]:
    span = doc.char_span(q.start, q.end, alignment_mode="expand")
    if span is None:
        return [], []
    before = [t.lower_ for t in doc[max(sentence.start, span.start - KEYWORD_WINDOW) : span.start]]
    after = [t.lower_ for t in doc[span.end : min(sentence.end, span.end + 3)]]
    # A line break ends a spec-sheet row: keywords on another line do not count.
    if any("\n" in w for w in before):
        before = before[max(i for i, w in enumerate(before) if "\n" in w) + 1 :]
    if any("\n" in w for w in after):
        after = after[: min(i for i, w in enumerate(after) if "\n" in w)]
    return before, after


def _keyword_properties(before: list[str], after: list[str], q: _Quantity) -> list[tuple[str, str]]:
    found: list[tuple[str, str]] = []
    for word in [*reversed(before), *after]:
        for label, prop in KEYWORDS.get(word, ()):
            target = units.property_unit(prop)
            if target and units.same_dimension(q.unit, target) and (label, prop) not in found:
                found.append((label, prop))
    if not found and q.plus_minus:
        for label, prop in (
            ("Resource", "repeatability_mm"),
            ("Resource", "joint_range_deg"),
            ("Component", "joint_range_deg"),
        ):
            target = units.property_unit(prop)
            if target and units.same_dimension(q.unit, target):
                found.append((label, prop))
    if not found and units.same_dimension(q.unit, "deg/s"):
        found += [("Resource", "max_speed_deg_s"), ("Component", "max_speed_deg_s")]
    return found


Located = tuple[int, Mention]
"""A mention with its index in the document's mention list."""


@dataclass
class _Column:
    """Mentions of one label in document order (they never overlap, so their ends are
    sorted too): every look-up is a binary search, never a scan of the document."""

    starts: list[int] = field(default_factory=list)
    ends: list[int] = field(default_factory=list)
    items: list[Located] = field(default_factory=list)

    def add(self, item: Located) -> None:
        self.starts.append(item[1].start)
        self.ends.append(item[1].end)
        self.items.append(item)


class MentionIndex:
    """Closest mention of a label before or after a position, named ones first if asked."""

    def __init__(self, mentions: list[Mention]) -> None:
        self.columns: dict[tuple[str, bool], _Column] = defaultdict(_Column)
        for item in sorted(enumerate(mentions), key=lambda im: (im[1].start, im[1].end)):
            self.columns[(item[1].label, False)].add(item)
            if not item[1].generic:
                self.columns[(item[1].label, True)].add(item)

    def before(self, label: str, lo: int, pos: int, *, first: bool, named_first: bool) -> Located | None:
        """The first or last mention starting at or after ``lo`` and ending by ``pos``."""
        for named in (True, False) if named_first else (False,):
            column = self.columns.get((label, named))
            if column is not None:
                i, j = bisect_left(column.starts, lo), bisect_right(column.ends, pos)
                if i < j:
                    return column.items[i] if first else column.items[j - 1]
        return None

    def after(self, label: str, pos: int, hi: int, *, named_first: bool) -> Located | None:
        """The first mention starting in ``[pos, hi)``."""
        for named in (True, False) if named_first else (False,):
            column = self.columns.get((label, named))
            if column is not None:
                i = bisect_left(column.starts, pos)
                if i < len(column.starts) and column.starts[i] < hi:
                    return column.items[i]
        return None


def _nearest(index: MentionIndex, sentence: Span, q: _Quantity, label: str, *, first: bool = False) -> Located | None:
    """The closest mention of ``label`` in the sentence: preceding ones first, then following.

    ``first``: the first preceding one instead, the sentence subject ("The UR5 is a
    collaborative robot with a payload of 5 kg" describes the UR5)."""
    found = index.before(label, sentence.start_char, q.start, first=first, named_first=False)
    return found or index.after(label, q.end, sentence.end_char, named_first=False)


def _owner(index: MentionIndex, sentence: Span, q: _Quantity, label: str) -> tuple[int, Located] | None:
    """Who the quantity describes, and how sure (level 0 best): a mention of the sentence
    before it (a resource: the sentence subject), else the closest one earlier in the
    document ("UR5 specifications. Payload: 5 kg."), else one after it in the sentence.
    Named mentions win over class words ("the UR5 is a collaborative robot")."""
    if found := index.before(label, sentence.start_char, q.start, first=label == "Resource", named_first=True):
        return 0, found
    if found := index.before(label, 0, q.start, first=False, named_first=True):
        return 1, found
    if found := index.after(label, q.end, sentence.end_char, named_first=True):
        return 2, found
    return None


def _one_joint(found: tuple[int, Located]) -> bool:
    """A joint property goes to a part only when that part is one joint or axis named in
    the value's sentence ("joint 2", "the elbow axis"), never to the class word ("six
    rotating joints", whose speed is the robot's)."""
    level, (_, mention) = found
    specific = any(c.isdigit() for c in mention.text) or mention.extractor == OPEN_VOCAB_EXTRACTOR
    return level == 0 and specific


def _has_phrase(words: list[str], phrase: str) -> bool:
    target = phrase.split()
    n = len(target)
    return any(words[i : i + n] == target for i in range(len(words) - n + 1))


def _comparison(before: list[str]) -> str:
    words = " ".join(before[-3:]).split()
    if any(_has_phrase(words, w) for w in UPPER):
        return "value_max"
    if any(_has_phrase(words, w) for w in LOWER):
        return "value_min"
    return "value"


def _attribute(
    doc_id: str, index: int, prop: str, value: float, q: _Quantity, si: units.SIValue | None, confidence: float
) -> Attribute:
    return Attribute(
        document_id=doc_id,
        mention=index,
        property=prop,
        value=value,
        value_si=si.value if si else None,
        unit_si=si.unit if si else None,
        text=q.text,
        start=q.start,
        end=q.end,
        confidence=confidence,
        extractor=EXTRACTOR,
    )


def _environment(owner: tuple[int, Mention], q: _Quantity, before: list[str]) -> list[Attribute]:
    index, mention = owner
    doc_id = mention.document_id
    expected = ENV_UNITS.get(mention.kind or "")
    # A process parameter no term list names ("welding current") takes its value in SI.
    open_parameter = mention.kind is None and mention.extractor == OPEN_VOCAB_EXTRACTOR
    if not open_parameter and (expected is None or not units.same_dimension(q.unit, expected)):
        return []
    low = units.to_si(q.low, q.unit)
    if q.high is not None:
        high = units.to_si(q.high, q.unit)
        return [
            _attribute(doc_id, index, "value_min", low.value, q, low, 0.8),
            _attribute(doc_id, index, "value_max", high.value, q, high, 0.8),
        ]
    return [_attribute(doc_id, index, _comparison(before), low.value, q, low, 0.8)]


def extract_attributes(doc: Doc, mentions: list[Mention]) -> list[Attribute]:
    out: list[Attribute] = []
    index = MentionIndex(mentions)
    for sentence in doc.sents:
        for q in quantities(sentence.text):
            q.start += sentence.start_char
            q.end += sentence.start_char
            before, after = _window_words(doc, sentence, q)
            env = _nearest(index, sentence, q, "EnvironmentFactor")
            if env is not None and (env_attrs := _environment(env, q, before)):
                out.extend(env_attrs)
                continue
            owned = [
                (found, label, prop)
                for label, prop in _keyword_properties(before, after, q)
                if (found := _owner(index, sentence, q, label)) is not None
                and (label != "Component" or prop not in JOINT_PROPERTIES or _one_joint(found))
            ]
            if not owned:
                continue
            # The surest level wins; within it, a joint property goes to the owner nearest
            # before the value ("the UR5's joint 2 turns at 180 °/s" is the joint's speed),
            # any other to the label listed first.
            (level, (i, mention)), label, prop = min(
                owned,
                key=lambda o: (
                    o[0][0],
                    -o[0][1][1].start if o[2] in JOINT_PROPERTIES and o[0][1][1].start < q.start else 0,
                ),
            )
            target = units.property_unit(prop)
            value = units.convert(q.low, q.unit, target) if target else None
            if value is None:
                continue
            si = units.to_si(q.low, q.unit)
            out.append(_attribute(mention.document_id, i, prop, round(value, 9), q, si, 0.8 - 0.1 * level))
        for m in DOF.finditer(sentence.text):
            start = m.start() + sentence.start_char
            q = _Quantity(start, m.end() + sentence.start_char, m.group(0), 0.0, None, "dimensionless", False)
            owner = _nearest(index, sentence, q, "Resource", first=True) or index.before(
                "Resource", 0, q.start, first=False, named_first=False
            )
            if owner is None:
                continue
            n = m["n"].lower()
            dof = float(NUMBER_WORDS.get(n, 0) or int(n))
            out.append(_attribute(owner[1].document_id, owner[0], "dof", dof, q, None, 0.75))
    return out
