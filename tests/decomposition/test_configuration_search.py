"""Find_configuration's choice of evidence and the choice of the task context, on plain
rows (no Neo4j)."""

from __future__ import annotations

from typing import Any

from services.decomposition.configuration import configurations_for
from services.decomposition.divide import ContextCandidate, choose_context
from services.decomposition.models import GraphRef, KnownTask


def row(config: str, *, n: int, success: float, via: str | None = None, kind: str = "reach") -> dict[str, Any]:
    return {
        "id": config,
        "name": config,
        "kind": kind,
        "scope": "own" if via is None else "context",
        "via": via,
        "via_kind": None if via is None else "reach",
        "properties": {"n_agents": n},
        "success_rate": success,
        "nodes": [{"id": config, "label": "Configuration", "name": config}],
        "types": [],
        "resources": ["resource:ur5"],
    }


ROWS = {
    # the gripper's hold sub-task has its own case: one arm holds, one welds
    "task:hold": [row("config:hold_weld", n=2, success=0.9), row("config:reach_2", n=2, success=0.97, via="task:mrr")],
    "task:reach": [row("config:reach_2", n=2, success=0.97), row("config:reach_4", n=4, success=0.94, via="task:mrr")],
    "task:pick": [
        row("config:pick_tray", n=1, success=0.92, kind="pick"),
        row("config:reach_2", n=2, success=0.97, via="task:mrr", kind="pick"),
    ],
    "task:pan": [row("config:reach_4", n=4, success=0.94, via="task:mrr")],
}


def ids(found: list[Any]) -> list[str]:
    return [c.node.id for c in found]


def test_a_component_only_sub_task_is_no_evidence_for_the_task() -> None:
    """Three arms reaching: the gripper carries hold, whose case is hold-and-weld; the
    request names reach, so the configuration comes from reach's cases and the context's."""
    found = configurations_for(
        ROWS, subtasks=["task:hold", "task:reach", "task:pan"], named=["task:reach"],
        instances=frozenset({"task:mrr"}), resource_id="resource:ur5", n_agents=3,
    )  # fmt: skip
    assert ids(found) == ["config:reach_2"]


def test_context_cases_apply_only_to_a_task_the_request_is_an_instance_of() -> None:
    """Two arms picking from a tray: reaching is the context only because pick is one of
    its sub-tasks, so its 2-arm case does not outrank the tray case."""
    found = configurations_for(
        ROWS, subtasks=["task:pick", "task:pan"], named=["task:pick"], instances=frozenset(),
        resource_id="resource:ur5", n_agents=2,
    )  # fmt: skip
    assert ids(found) == ["config:pick_tray"]
    as_instance = configurations_for(
        ROWS, subtasks=["task:pick", "task:pan"], named=["task:pick"], instances=frozenset({"task:mrr"}),
        resource_id="resource:ur5", n_agents=2,
    )  # fmt: skip
    assert ids(as_instance) == ["config:pick_tray"]  # a reaching case is no record of picking


def test_without_named_sub_tasks_the_instance_cases_then_any_case() -> None:
    whole = configurations_for(
        ROWS, subtasks=["task:hold", "task:pan"], named=[], instances=frozenset({"task:mrr"}),
        resource_id="resource:ur5", n_agents=4,
    )  # fmt: skip
    assert ids(whole) == ["config:reach_2", "config:reach_4"]
    anything = configurations_for(
        ROWS, subtasks=["task:hold"], named=[], instances=frozenset(), resource_id="resource:ur5", n_agents=2
    )
    assert ids(anything) == ["config:hold_weld"]
    other_robot = configurations_for(
        ROWS, subtasks=["task:hold"], named=[], instances=frozenset(), resource_id="resource:kuka", n_agents=2
    )
    assert other_robot == []


def candidate(task_id: str, score: float, *, instance: bool, named: bool = False) -> ContextCandidate:
    task = KnownTask(node=GraphRef(id=task_id, label="Task", name=task_id), score=score, evidence=[], instance=instance)
    return ContextCandidate(task, named, frozenset({f"{task_id}/sub"}))


def test_the_context_prefers_what_the_request_is_an_instance_of() -> None:
    ranked = [candidate("task:mrr", 3.0, instance=False), candidate("task:battery", 2.5, instance=True)]
    chosen = choose_context(ranked, lambda ids: {})
    assert [c.task.node.id for c in chosen] == ["task:battery"]


def test_a_task_named_in_full_is_always_in_the_context() -> None:
    ranked = [candidate("task:mrr", 6.0, instance=True), candidate("task:battery", 2.0, instance=True, named=True)]
    assert [c.task.node.id for c in choose_context(ranked, lambda ids: {})] == ["task:mrr", "task:battery"]


def test_a_tie_on_resources_alone_goes_to_the_task_the_words_describe() -> None:
    ranked = [candidate(t, 1.0, instance=False) for t in ("task:mrr", "task:paint", "task:weld")]
    chosen = choose_context(ranked, lambda ids: {"task:weld": 0.06, "task:mrr": 0.01})
    assert [c.task.node.id for c in chosen] == ["task:weld"]
    assert not chosen[0].task.instance and "DESCRIBED 0.060" in chosen[0].task.evidence
    undecided = choose_context(ranked, lambda ids: {})
    assert len(undecided) == 3


def test_a_case_counts_only_for_the_targets_it_was_measured_on() -> None:
    """A trained policy's case (95 % on spread targets) is no evidence for a request whose
    targets are contested: the recorded case without a distribution (94 %) is chosen, and
    for a spread request the measured one still wins."""
    trained = {**row("config:trained_4", n=4, success=0.95), "case_distribution": "spread"}
    rows = {"task:reach": [trained, row("config:reach_4", n=4, success=0.94)]}
    kwargs: dict[str, Any] = {
        "subtasks": ["task:reach"], "named": ["task:reach"], "instances": frozenset(),
        "resource_id": "resource:ur5", "n_agents": 4,
    }  # fmt: skip
    assert ids(configurations_for(rows, distribution="contested", **kwargs)) == ["config:reach_4"]
    assert ids(configurations_for(rows, distribution="spread", **kwargs)) == ["config:trained_4"]
    assert ids(configurations_for(rows, **kwargs)) == ["config:trained_4"]  # distribution unknown
