"""Entity resolution: variants merge, model numbers and types keep things apart, blocking
keeps look-ups bounded."""

from __future__ import annotations

import pytest

from services.extraction.evaluation import evaluate_resolution
from services.extraction.resolution import KnownEntity, ResolutionIndex, string_similarity

UR5 = KnownEntity("resource:ur5", "Resource", ("UR5", "Universal Robots UR5", "UR5 CB3"), "robot arm six joints")
UR10 = KnownEntity("resource:ur10", "Resource", ("UR10",))
GRIPPER = KnownEntity("component:gripper", "Component", ("UR5 gripper", "gripper"))


@pytest.mark.parametrize("name", ["UR5", "UR-5", "UR 5", "Universal Robots UR5 arm", "ur5"])
def test_variants_of_one_robot_resolve(name: str) -> None:
    best = ResolutionIndex.build([UR5, UR10, GRIPPER]).candidates(name, "Resource")[0]
    assert best.entity.id == "resource:ur5" and best.score >= 0.9


def test_model_numbers_and_labels_keep_entities_apart() -> None:
    index = ResolutionIndex.build([UR5, UR10, GRIPPER])
    assert string_similarity("UR5", "UR10") == 0.0
    assert string_similarity("wrist 1", "wrist 3") == 0.0
    assert [c.entity.id for c in index.candidates("UR10e", "Resource")] == ["resource:ur10"]
    assert all(c.entity.label == "Component" for c in index.candidates("UR5", "Component"))


def test_embeddings_and_context_enter_the_score() -> None:
    a = KnownEntity("component:a", "Component", ("base",), embedding=(1.0, 0.0))
    b = KnownEntity("component:b", "Component", ("base",), embedding=(0.0, 1.0))
    index = ResolutionIndex.build([a, b])
    best = index.candidates("base", "Component", embedding=(0.9, 0.1))[0]
    assert best.entity.id == "component:a" and "embedding" in best.reasons
    described = ResolutionIndex.build([UR5]).candidates("UR5", "Resource", context=frozenset({"joints"}))[0]
    assert described.reasons["context"] > 0


def test_blocking_bounds_the_candidates() -> None:
    many = [KnownEntity(f"component:g{i}", "Component", (f"gripper {i}",)) for i in range(5_000)]
    index = ResolutionIndex.build(many, max_candidates=50)
    assert len(index._block("gripper 42")) <= 1_100  # the common token is not scanned in full
    assert index.candidates("gripper 42", "Component")[0].entity.id == "component:g42"


def test_resolution_accuracy_on_the_gold_variants() -> None:
    report = evaluate_resolution()
    assert report["variants"] >= 50 and report["accuracy"] >= 0.9, report["errors"]
