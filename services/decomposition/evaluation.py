"""Evaluation of Algorithm 1 on task cases with expected answers (``ikg decompose eval``).

A case is a request plus what it should give: the expected sub-task set (precision and
recall of decomposition, micro-averaged over cases), the expected configuration (the
Configuration node the ``marl_spec`` is built from, or null for the fallback, and
optionally ``marl_spec`` field values: together the exact-match rate), the task context,
the expected status of ``/v1/configure`` (200 or 422), and optionally the expected
unresolved components, search methods and conflict resolutions.

Each case belongs to a split: ``tune`` cases may be looked at while the search is
improved; ``heldout`` cases were frozen before (their digest is pinned in
``tests/decomposition/test_cases.py``) and only measure. Every case runs once per
method set, so the report shows what the GCN + TransE steps add to the rules.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field

from services.core.settings import Settings
from services.decomposition.models import ConfigureResult, DecomposeResult, TaskRequest
from services.decomposition.semantic import MethodSet, SemanticIndex, index_for
from services.decomposition.service import NothingToSimulate, configure
from services.graph.client import GraphClient

Split = Literal["tune", "heldout"]
SPLITS: tuple[Split, ...] = ("tune", "heldout")


class Expected(BaseModel):
    model_config = ConfigDict(extra="forbid")

    status: Literal[200, 422] = 200
    subtasks: list[str] = Field(default_factory=list)
    configuration: str | list[str] | None = Field(
        default=None,
        description="The Configuration the marl_spec must be built from (any of a list), or null for the "
        "fallback; checked only when the case gives it.",
    )
    context: list[str] | None = Field(default=None, description="The top-level Tasks of the answer's context.")
    methods: dict[str, str] = Field(
        default_factory=dict, description="component key -> the method that must find a sub-task for it"
    )
    unresolved: list[str] = Field(default_factory=list, description="component keys that must stay unresolved")
    unresolved_resources: list[str] = Field(default_factory=list)
    config: dict[str, Any] = Field(default_factory=dict, description="marl_spec dotted path -> value")
    fallback: bool | None = None
    conflicts: list[Literal["fused", "unfusable"]] = Field(default_factory=list)

    @property
    def checks_configuration(self) -> bool:
        return "configuration" in self.model_fields_set

    @property
    def configurations(self) -> list[str | None]:
        c = self.configuration
        return list(c) if isinstance(c, list) else [c]


class Case(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str
    split: Split = "tune"
    covers: list[str] = Field(default_factory=list)
    request: TaskRequest
    expect: Expected


class CaseResult(BaseModel):
    name: str
    split: Split
    covers: list[str]
    true_positives: int
    false_positives: int
    false_negatives: int
    status_ok: bool
    config_exact: bool | None
    configuration: str | None = Field(description="The Configuration the marl_spec was built from (None: fallback).")
    config_mismatches: dict[str, Any]
    context_ok: bool | None
    checks_failed: list[str]
    methods: list[str]


class Summary(BaseModel):
    cases: int
    precision: float
    recall: float
    config_exact_match: float
    config_cases: int
    context_accuracy: float
    status_accuracy: float
    all_checks_passed: int
    methods_seen: list[str]


class Report(BaseModel):
    method_set: MethodSet
    summaries: dict[str, Summary] = Field(description="all, tune and heldout")
    results: list[CaseResult]


def load_cases(path: Path) -> list[Case]:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    return [Case.model_validate(c) for c in data["cases"]]


def heldout_digest(path: Path) -> str:
    """sha256 of the held-out cases as written (canonical JSON of the raw YAML entries, by
    name): any change to one of them, or to which cases are held out, changes it."""
    raw = yaml.safe_load(path.read_text(encoding="utf-8"))["cases"]
    held = sorted((c for c in raw if c.get("split") == "heldout"), key=lambda c: str(c["name"]))
    return hashlib.sha256(json.dumps(held, sort_keys=True).encode("utf-8")).hexdigest()


def _get(data: Any, dotted: str) -> Any:
    for part in dotted.split("."):
        data = data.get(part) if isinstance(data, dict) else None
    return data


def _equal(a: Any, b: Any) -> bool:
    if isinstance(a, int | float) and isinstance(b, int | float) and not isinstance(a, bool):
        return math.isclose(float(a), float(b), rel_tol=1e-6, abs_tol=1e-9)
    return bool(a == b)


def base_configuration(conf: ConfigureResult | None) -> str | None:
    return None if conf is None or conf.base is None else conf.base.id


def _config_check(case: Case, conf: ConfigureResult | None) -> tuple[bool | None, dict[str, Any]]:
    expect = case.expect
    if not expect.config and not expect.checks_configuration:
        return None, {}
    mismatches: dict[str, Any] = {}
    if expect.checks_configuration:
        got = base_configuration(conf)
        if got not in expect.configurations:
            mismatches["configuration"] = {"expected": expect.configuration, "got": got}
    spec = conf.marl_spec.model_dump(mode="json") if conf else {}
    for dotted, value in expect.config.items():
        actual = _get(spec, dotted)
        if not _equal(actual, value):
            mismatches[dotted] = {"expected": value, "got": actual}
    return not mismatches, mismatches


def score_case(case: Case, dec: DecomposeResult, conf: ConfigureResult | None, status: int) -> CaseResult:
    got = {s.task.id for s in dec.subtasks}
    want = set(case.expect.subtasks)
    failed: list[str] = []
    if status != case.expect.status:
        failed.append(f"status {status} != {case.expect.status}")
    found_by: dict[str, set[str]] = {}
    for s in dec.subtasks:
        found_by.setdefault(s.component, set()).add(s.method)
    for key, method in case.expect.methods.items():
        if method not in found_by.get(key, set()):
            failed.append(f"{key} found by {sorted(found_by.get(key, set()))}, expected {method}")
    unresolved = {u.component for u in dec.unresolved}
    failed += [f"{key} should be unresolved" for key in case.expect.unresolved if key not in unresolved]
    if sorted(dec.unresolved_resources) != sorted(case.expect.unresolved_resources):
        failed.append(f"unresolved resources {dec.unresolved_resources}")
    context_ok: bool | None = None
    if case.expect.context is not None:
        context = sorted(k.node.id for k in dec.context)
        context_ok = context == sorted(case.expect.context)
        if not context_ok:
            failed.append(f"context {context}")
    exact, mismatches = _config_check(case, conf)
    if conf is not None:
        if case.expect.fallback is not None and conf.fallback != case.expect.fallback:
            failed.append(f"fallback {conf.fallback}")
        resolutions = sorted(c.resolution for c in conf.conflicts)
        if case.expect.conflicts and sorted(case.expect.conflicts) != resolutions:
            failed.append(f"conflicts {resolutions}")
    return CaseResult(
        name=case.name,
        split=case.split,
        covers=case.covers,
        true_positives=len(got & want),
        false_positives=len(got - want),
        false_negatives=len(want - got),
        status_ok=status == case.expect.status,
        config_exact=exact,
        configuration=base_configuration(conf),
        config_mismatches=mismatches,
        context_ok=context_ok,
        checks_failed=failed,
        methods=sorted({s.method for s in dec.subtasks}),
    )


async def run_case(client: GraphClient, case: Case, settings: Settings, index: SemanticIndex) -> CaseResult:
    """``/v1/configure`` on the case (its answer holds the decomposition); a 422 keeps the
    decomposition it was refused with."""
    try:
        conf: ConfigureResult | None = await configure(client, case.request, settings, index)
        assert conf is not None
        dec, status = conf.decomposition, 200
    except NothingToSimulate as exc:
        conf, dec, status = None, exc.decomposition, 422
    return score_case(case, dec, conf, status)


def _rate(hits: int, total: int) -> float:
    return round(hits / total, 4) if total else 1.0


def summarise(results: list[CaseResult]) -> Summary:
    tp = sum(r.true_positives for r in results)
    fp = sum(r.false_positives for r in results)
    fn = sum(r.false_negatives for r in results)
    with_config = [r for r in results if r.config_exact is not None]
    with_context = [r for r in results if r.context_ok is not None]
    return Summary(
        cases=len(results),
        precision=_rate(tp, tp + fp),
        recall=_rate(tp, tp + fn),
        config_exact_match=_rate(sum(bool(r.config_exact) for r in with_config), len(with_config)),
        config_cases=len(with_config),
        context_accuracy=_rate(sum(bool(r.context_ok) for r in with_context), len(with_context)),
        status_accuracy=_rate(sum(r.status_ok for r in results), len(results)),
        all_checks_passed=sum(not r.checks_failed and r.config_exact is not False for r in results),
        methods_seen=sorted({m for r in results for m in r.methods}),
    )


async def evaluate(
    client: GraphClient,
    cases: list[Case],
    settings: Settings,
    index: SemanticIndex,
    *,
    method_set: MethodSet = "rules+semantic+maxprob",
    progress: Callable[[str], None] | None = None,
) -> Report:
    """Every case with one method set, summarised over all cases and per split."""
    chosen = index_for(method_set, index)
    results = []
    for case in cases:
        results.append(await run_case(client, case, settings, chosen))
        if progress is not None:
            progress(case.name)
    summaries = {"all": summarise(results)}
    summaries.update({split: summarise([r for r in results if r.split == split]) for split in SPLITS})
    return Report(method_set=method_set, summaries=summaries, results=results)
