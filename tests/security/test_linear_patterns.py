"""Finding: 8,000 digits held the API for 21-28 s (the QUANTITY and DOF patterns were
quadratic, the spec-sheet header pattern super-linear, and a long sentence made the
per-mention look-ups quadratic too).

Three checks:

- every regular expression in ``services/`` is RE2 (:func:`services.core.patterns.linear`)
  or one of the listed Python patterns, each with the reason it cannot backtrack;
- the whole CPU path of ``POST /v1/ingest/text`` (tokenizer, patterns, mentions,
  relations, attributes, resolution, the answer's JSON) does 4x the work for 4x the text
  on adversarial families, measured as a CPU-time ratio in the same run (a quadratic
  step gives 16x), also on texts hypothesis builds from a hazard alphabet;
- the spec-sheet parser and header pattern on the same kind of input.
"""

from __future__ import annotations

import ast
import time
from collections.abc import Callable
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from services.core.settings import REPO_ROOT, Settings
from services.extraction.models import TextDocument
from services.extraction.pipeline import load_nlp
from services.extraction.service import plan_text
from services.extraction.spec_sheet import header_unit, plan_spec_sheet

# Python-``re`` patterns allowed in services/, with why each is linear or never sees client text.
SINGLE_CLASS_RUN = "one character class repeated: the engine never revisits a character"
ALLOWED = {
    r"\{\{(\w+)\}\}": "Cypher files of the repository, not client text",
    r"^[a-z0-9_]+(/[a-z0-9_]+)*$": "statement names written in the code",
    r"(?<!^)(?=[A-Z])": "ontology labels (validated names), fixed-width look-arounds",
    r"\S+": SINGLE_CLASS_RUN,
    "f'[^\\\\W_]{{1,{MAX_CHUNK_CHARS}}}|\\\\S'": "a bounded class run or one character",
    r"\s+": SINGLE_CLASS_RUN,
    r"[a-z0-9]+": SINGLE_CLASS_RUN,
    r"\d+": SINGLE_CLASS_RUN,
    r"[^a-z0-9]+": SINGLE_CLASS_RUN,
    r"\w+": SINGLE_CLASS_RUN,
    r"(?<=[a-z0-9])[-./](?=[a-z0-9])": "one character between fixed-width look-arounds",
    r"^nsubj$": "dependency labels of the parser, not client text",
    r"^(dobj|obj|nsubjpass)$": "dependency labels of the parser, not client text",
    r"^[0-9a-f]{64}$": "anchored, fixed length",
    r'version "(\d+)(?:\.(\d+))?': "the output of `java -version`",
    r"<neo4j\.version>([^<]+)</neo4j\.version>": "the repository's pom.xml",
}
BUILT_AT_RUN_TIME = {
    ("spec_sheet.py", "NODE_ID_PATTERN"): "anchored, one bounded class run",
    ("prerequisites.py", "re.search(pattern"): "version probes of the local tools (make test), not client text",
    ("runner.py", "re.compile(JOB_ID_PATTERN)"): "anchored, one bounded class run (jobs.models.JOB_ID_PATTERN)",
    ("service.py", "re.search(NOT_BLANK"): "one character class, found once (extraction.models.NOT_BLANK)",
}
"""Where a pattern that is not a literal may reach ``re``: (file name, text of the line)."""
MATCHERS = {"compile", "search", "match", "fullmatch", "sub", "subn", "findall", "finditer", "split"}


def _python_patterns(path: Path) -> list[tuple[int, str | None]]:
    """(line, pattern literal or None when not a literal) of each ``re.<matcher>`` call."""
    out = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Attribute)
            and node.func.attr in MATCHERS
            and isinstance(node.func.value, ast.Name)
            and node.func.value.id == "re"
            and node.args
        ):
            first = node.args[0]
            if isinstance(first, ast.Constant) and isinstance(first.value, str):
                out.append((node.lineno, first.value))
            elif isinstance(first, ast.JoinedStr):
                out.append((node.lineno, ast.unparse(first)))
            else:
                out.append((node.lineno, None))
    return out


def test_every_pattern_in_services_is_re2_or_a_listed_linear_one() -> None:
    problems = []
    for path in sorted((REPO_ROOT / "services").rglob("*.py")):
        for line, pattern in _python_patterns(path):
            where = f"{path.relative_to(REPO_ROOT)}:{line}"
            if pattern is None:
                text = path.read_text().splitlines()[line - 1]
                if any(path.name == name and part in text for name, part in BUILT_AT_RUN_TIME):
                    continue
                problems.append(f"{where}: a pattern built at run time; use services.core.patterns.linear")
            elif pattern not in ALLOWED:
                problems.append(f"{where}: {pattern!r} is Python re; use services.core.patterns.linear")
    assert not problems, "\n".join(problems)


def _cpu(work: Callable[[], object], repeats: int = 3) -> float:
    """Least CPU time of ``repeats`` runs (CPU time, so other processes' load matters little)."""
    best = float("inf")
    for _ in range(repeats):
        started = time.process_time()
        work()
        best = min(best, time.process_time() - started)
    return best


def _text_work(text: str) -> Callable[[], object]:
    documents = [TextDocument(id="doc", text=text)]
    return lambda: plan_text(documents, [], Settings(env="test"), True)


FAMILIES = {
    "digits": "1",
    "parentheses": "(",
    "model sentences": "UR5. ",
    "one long sentence of mentions": "UR5, ",
    "quantities": "UR5 payload 5 kg, ",
    "ranges": "15-35 °C, ",
    "plus-minus": "±0.1mm",
    "decimal points": "1.",
    "joints": "6-axis six joints ",
    "punctuation": "([{<'\"-/\\|*+=&^%$#@~`",
}
SMALL, LARGE = 12_500, 50_000


@pytest.fixture(scope="module", autouse=True)
def warm() -> None:
    _text_work("The UR5 has a payload of 5 kg within 0.85 m.")()  # pint, spaCy and the matcher load once
    load_nlp("")


@pytest.mark.timeout(600)
@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_text_extraction_work_grows_linearly(family: str) -> None:
    unit = FAMILIES[family]
    small = _cpu(_text_work((unit * (SMALL // len(unit) + 1))[:SMALL]))
    large = _cpu(_text_work((unit * (LARGE // len(unit) + 1))[:LARGE]))
    ratio = large / max(small, 1e-3)
    assert ratio < 8, f"{family}: {LARGE} characters cost {ratio:.1f}x {SMALL} (linear 4x, quadratic 16x)"


HAZARDS = st.text(alphabet="1234567890.,-+±°%()[]/ \n\tkgmsCUR", min_size=1, max_size=12)


@pytest.mark.timeout(600)
@settings(max_examples=12, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(unit=HAZARDS)
def test_fuzzed_texts_cost_linear_work(unit: str) -> None:
    small_text = (unit * (SMALL // len(unit) + 1))[:SMALL]
    large_text = (unit * (LARGE // len(unit) + 1))[:LARGE]
    small, large = _cpu(_text_work(small_text), 2), _cpu(_text_work(large_text), 2)
    if small < 0.02:
        return  # too little work to measure a ratio; the families above cover the heavy cases
    assert large / small < 8, f"{unit!r}: {large / small:.1f}x for 4x the text"


MAPPING = "label: Resource\ncolumns: {Model: model, Name: name, 'Payload (kg)': payload_kg}\n"


@pytest.mark.timeout(600)
@pytest.mark.parametrize("cell", ["1", "(", "UR5. "])
def test_spec_sheet_work_grows_linearly(cell: str) -> None:
    def work(n: int) -> Callable[[], object]:
        value = (cell * (n // len(cell) + 1))[:n]
        sheet = f'Model,Name,Payload (kg),"{value}"\nUR5,UR5,"{value}",x\n'
        return lambda: plan_spec_sheet(sheet, MAPPING, [], Settings(env="test"))

    ratio = _cpu(work(4 * SMALL)) / max(_cpu(work(SMALL)), 1e-3)
    assert ratio < 8, f"{cell!r}: {ratio:.1f}x for 4x the cell"


def test_the_header_pattern_is_linear_on_parenthesis_headers() -> None:
    assert header_unit("Payload (lb)") == "lb" and header_unit("Reach [m]") == "m"
    for header in ("(", "Payload (", "x ["):
        small = _cpu(lambda h=header: header_unit(h * (15_000 // len(h))))  # type: ignore[misc]
        large = _cpu(lambda h=header: header_unit(h * (60_000 // len(h))))  # type: ignore[misc]
        assert large / max(small, 1e-4) < 8, f"{header!r}: {large / max(small, 1e-4):.1f}x for 4x the header"
