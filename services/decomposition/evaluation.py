"""Evaluation of Algorithm 1 on task cases with expected answers (``ikg decompose eval``).

A case is a request plus what it should give: the expected sub-task set (precision and
recall of decomposition, micro-averaged over cases), the expected configuration as
``marl_spec`` field values (exact-match rate), the expected status of ``/v1/configure``
(200 or 422), and optionally the expected unresolved components, search methods,
fallback and conflict resolutions.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field

from services.core.settings import Settings
from services.decomposition.models import ConfigureResult, DecomposeResult, TaskRequest
from services.decomposition.semantic import SemanticIndex
from services.decomposition.service import NothingToSimulate, configure, decompose
from services.graph.client import GraphClient


class Expected(BaseModel):
    model_config = ConfigDict(extra="forbid")

    status: Literal[200, 422] = 200
    subtasks: list[str] = Field(default_factory=list)
    methods: dict[str, str] = Field(
        default_factory=dict, description="component key -> the method that must find a sub-task for it"
    )
    unresolved: list[str] = Field(default_factory=list, description="component keys that must stay unresolved")
    unresolved_resources: list[str] = Field(default_factory=list)
    config: dict[str, Any] = Field(default_factory=dict, description="marl_spec dotted path -> value")
    fallback: bool | None = None
    conflicts: list[Literal["fused", "unfusable"]] = Field(default_factory=list)


class Case(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str
    covers: list[str] = Field(default_factory=list)
    request: TaskRequest
    expect: Expected


class CaseResult(BaseModel):
    name: str
    covers: list[str]
    true_positives: int
    false_positives: int
    false_negatives: int
    status_ok: bool
    config_exact: bool | None
    config_mismatches: dict[str, Any]
    checks_failed: list[str]
    methods: list[str]


class Report(BaseModel):
    cases: int
    precision: float
    recall: float
    config_exact_match: float
    config_cases: int
    status_accuracy: float
    all_checks_passed: int
    methods_seen: list[str]
    results: list[CaseResult]


def load_cases(path: Path) -> list[Case]:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    return [Case.model_validate(c) for c in data["cases"]]


def _get(data: Any, dotted: str) -> Any:
    for part in dotted.split("."):
        data = data.get(part) if isinstance(data, dict) else None
    return data


def _equal(a: Any, b: Any) -> bool:
    if isinstance(a, int | float) and isinstance(b, int | float) and not isinstance(a, bool):
        return math.isclose(float(a), float(b), rel_tol=1e-6, abs_tol=1e-9)
    return bool(a == b)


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
    mismatches: dict[str, Any] = {}
    exact: bool | None = None
    if case.expect.config:
        spec = conf.marl_spec.model_dump(mode="json") if conf else {}
        for dotted, value in case.expect.config.items():
            actual = _get(spec, dotted)
            if not _equal(actual, value):
                mismatches[dotted] = {"expected": value, "got": actual}
        exact = not mismatches
    if conf is not None:
        if case.expect.fallback is not None and conf.fallback != case.expect.fallback:
            failed.append(f"fallback {conf.fallback}")
        resolutions = sorted(c.resolution for c in conf.conflicts)
        if case.expect.conflicts and sorted(case.expect.conflicts) != resolutions:
            failed.append(f"conflicts {resolutions}")
    return CaseResult(
        name=case.name,
        covers=case.covers,
        true_positives=len(got & want),
        false_positives=len(got - want),
        false_negatives=len(want - got),
        status_ok=status == case.expect.status,
        config_exact=exact,
        config_mismatches=mismatches,
        checks_failed=failed,
        methods=sorted({s.method for s in dec.subtasks}),
    )


async def run_case(client: GraphClient, case: Case, settings: Settings, index: SemanticIndex) -> CaseResult:
    dec = await decompose(client, case.request, settings, index)
    try:
        conf: ConfigureResult | None = await configure(client, case.request, settings, index)
        status = 200
    except NothingToSimulate:
        conf, status = None, 422
    return score_case(case, dec, conf, status)


def summarise(results: list[CaseResult]) -> Report:
    tp = sum(r.true_positives for r in results)
    fp = sum(r.false_positives for r in results)
    fn = sum(r.false_negatives for r in results)
    with_config = [r for r in results if r.config_exact is not None]
    return Report(
        cases=len(results),
        precision=round(tp / (tp + fp), 4) if tp + fp else 1.0,
        recall=round(tp / (tp + fn), 4) if tp + fn else 1.0,
        config_exact_match=round(sum(bool(r.config_exact) for r in with_config) / len(with_config), 4)
        if with_config
        else 1.0,
        config_cases=len(with_config),
        status_accuracy=round(sum(r.status_ok for r in results) / len(results), 4) if results else 1.0,
        all_checks_passed=sum(not r.checks_failed and r.config_exact is not False for r in results),
        methods_seen=sorted({m for r in results for m in r.methods}),
        results=results,
    )


async def evaluate(client: GraphClient, cases: list[Case], settings: Settings, index: SemanticIndex) -> Report:
    return summarise([await run_case(client, case, settings, index) for case in cases])
