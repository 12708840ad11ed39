"""/v1/decompose and /v1/configure over the seeded IKG, through the API."""

from __future__ import annotations

from typing import Any

from fastapi.testclient import TestClient

from services.decomposition.models import PAPER_EXAMPLE, PARAPHRASE_EXAMPLE, UNKNOWN_EXAMPLE


def _subtasks(body: dict[str, Any]) -> set[str]:
    return {s["task"]["id"] for s in body["subtasks"]}


def test_paper_example_yields_the_papers_configuration(dec_api: TestClient) -> None:
    r = dec_api.post("/v1/configure", json=PAPER_EXAMPLE)
    assert r.status_code == 200, r.text
    body = r.json()
    spec = body["marl_spec"]
    assert spec["n_agents"] == 4
    assert spec["observation"]["radius_m"] == 0.85
    assert spec["action"]["dof"] == 6
    assert spec["action"]["joint_range_deg"] == 360.0 and spec["action"]["max_speed_deg_s"] == 180.0
    assert spec["action"]["payload_kg"] == 5.0 and spec["action"]["reach_mm"] == 850.0
    assert {"group", "individual", "penalty"} <= spec["reward"].keys()
    assert spec["reward"]["group"] > 0 and spec["reward"]["individual"] > 0 and spec["reward"]["penalty"] > 0
    # every value comes from the graph, and says from where
    assert spec["provenance"]["observation.radius_m"] == "space:observation_radius_85cm"
    assert spec["provenance"]["action.dof"] == "resource:ur5"
    assert spec["provenance"]["layout"] == "env:compact_workspace_layout"
    assert body["defaults"] == ["budget"] and body["fallback"] is False
    # built on a recorded 4-arm reaching configuration (not on the gripper's hold-and-weld case)
    base = next(c for c in body["configurations"] if c["node"]["id"] == body["base"]["id"])
    assert base["n_agents"] == 4 and "task:reach" in base["subtasks"]
    subtasks = _subtasks(body["decomposition"])
    assert {"task:rotate", "task:support", "task:reach", "task:pick"} <= subtasks
    wrist = [s for s in body["decomposition"]["subtasks"] if s["component"] == "component:ur5:wrist_1"]
    assert wrist[0]["task"]["id"] == "task:rotate" and wrist[0]["method"] == "rule"
    assert [p["via"] for p in wrist[0]["path"]] == [None, "HAS_PROPERTY"]


def test_paraphrase_with_another_count(dec_api: TestClient) -> None:
    spec = dec_api.post("/v1/configure", json=PARAPHRASE_EXAMPLE).json()["marl_spec"]
    assert spec["n_agents"] == 3
    assert spec["observation"]["radius_m"] == 0.85 and spec["action"]["dof"] == 6
    assert spec["reward"]["penalty"] > 0


def test_unknown_resource_is_422_on_configure_and_200_on_decompose(dec_api: TestClient) -> None:
    r = dec_api.post("/v1/configure", json=UNKNOWN_EXAMPLE)
    assert r.status_code == 422
    assert r.headers["content-type"].startswith("application/problem+json")
    violations = r.json()["violations"]
    assert violations == [
        {
            "path": "body.resources[0].name",
            "message": "no Resource named 'KUKA KR16' in the IKG",
            "type": "unknown_resource",
        }
    ]
    d = dec_api.post("/v1/decompose", json={**UNKNOWN_EXAMPLE, "objects": ["steel frame"]})
    assert d.status_code == 200, d.text
    body = d.json()
    assert body["unresolved_resources"] == ["KUKA KR16"]
    assert [u["component"] for u in body["unresolved"]] == ["request.objects[0]"]


def test_fallback_says_which_parts_are_defaults(dec_api: TestClient) -> None:
    task = {
        "name": "Paint",
        "description": "two UR5 robots spray paint a car door panel",
        "resources": [{"name": "UR5"}],
    }
    body = dec_api.post("/v1/configure", json=task).json()
    assert body["fallback"] is True and body["configurations"] == []
    assert {"reward.group", "reward.individual", "reward.penalty", "horizon"} <= set(body["defaults"])
    assert body["marl_spec"]["provenance"]["action.dof"] == "resource:ur5"
    assert body["marl_spec"]["n_agents"] == 2  # "two" in the description


def test_bounds_are_checked_before_any_work(dec_api: TestClient) -> None:
    too_many = {"name": "x", "resources": [{"name": "UR5", "count": 31}]}
    r = dec_api.post("/v1/configure", json=too_many)
    assert r.status_code == 422 and r.json()["violations"][0]["path"] == "body.resources[0].count"
    long = {"name": "x" * 201, "description": "d" * 2001, "objects": ["o"] * 33}
    paths = {v["path"] for v in dec_api.post("/v1/decompose", json=long).json()["violations"]}
    assert paths == {"body.name", "body.description", "body.objects"}
    bad = {"name": "x", "thresholds": {"damping": 1.5, "lambda_maxprob": 2}}
    paths = {v["path"] for v in dec_api.post("/v1/decompose", json=bad).json()["violations"]}
    assert paths == {"body.thresholds.damping", "body.thresholds.lambda_maxprob"}


def test_an_explicit_layout_has_one_base_per_agent(dec_api: TestClient) -> None:
    """A rule between the layout and the resources: a 422 it names, not a 500."""
    body = {**PAPER_EXAMPLE, "layout": {"base_positions": [[0.0, 0.0, 0.0]]}}
    r = dec_api.post("/v1/configure", json=body)
    assert r.status_code == 422, r.text
    assert [(v["path"], v["type"]) for v in r.json()["violations"]] == [("body.layout.base_positions", "cross_field")]
    far = {**PAPER_EXAMPLE, "layout": {"base_positions": [[60.0, 0.0, 0.0]] * 4}}
    r = dec_api.post("/v1/configure", json=far)
    assert r.status_code == 422 and r.json()["violations"][0]["path"] == "body.layout.base_positions[0][0]"


def test_a_budget_over_the_operators_caps_is_refused_without_training_too(dec_api: TestClient) -> None:
    """The caps are the Budget schema's maxima, so they hold wherever a budget is taken."""
    body = {**PAPER_EXAMPLE, "budget": {"wall_clock_s": 10.0**9, "timesteps": 10**12}}
    r = dec_api.post("/v1/configure", json=body)
    assert r.status_code == 422, r.text
    assert {v["path"] for v in r.json()["violations"]} == {"body.budget.wall_clock_s", "body.budget.timesteps"}


def test_thresholds_default_from_settings_and_override_per_request(dec_api: TestClient) -> None:
    base = dec_api.post("/v1/decompose", json=PAPER_EXAMPLE).json()["thresholds"]
    assert base["lambda_maxprob"] == 0.2 and base["damping"] == 0.85
    over = {**PAPER_EXAMPLE, "thresholds": {"lambda_maxprob": 0.7, "rho": 0.2, "damping": 0.6}}
    body = dec_api.post("/v1/configure", json=over).json()
    th = body["decomposition"]["thresholds"]
    assert (th["lambda_maxprob"], th["rho"], th["damping"]) == (0.7, 0.2, 0.6)


def test_recorded_conflict_is_fused_by_importance(dec_api: TestClient) -> None:
    task = {
        "name": "Tray",
        "description": "one UR5 picks a workpiece from a tray and places it back on the tray",
        "resources": [{"name": "UR5", "count": 1}],
    }
    body = dec_api.post("/v1/configure", json=task).json()
    pair = [c for c in body["conflicts"] if {c["a"], c["b"]} == {"config:ur5_pick_tray", "config:ur5_place_tray"}]
    assert len(pair) == 1 and pair[0]["recorded"] and pair[0]["resolution"] == "fused"
    kept = {c["node"]["id"] for c in body["configurations"]}
    assert len(kept & {"config:ur5_pick_tray", "config:ur5_place_tray"}) == 1


def test_openapi_documents_both_endpoints_with_examples(dec_api: TestClient) -> None:
    spec = dec_api.get("/openapi.json").json()
    for path in ("/v1/decompose", "/v1/configure"):
        op = spec["paths"][path]["post"]
        examples = op["requestBody"]["content"]["application/json"]["examples"]
        assert {"paper", "paraphrase", "unknown"} <= examples.keys()
        assert "422" in op["responses"]


def test_read_scope_is_enough_and_a_key_is_needed(dec_api: TestClient) -> None:
    from tests.conftest import READ_KEY

    assert dec_api.post("/v1/decompose", json=PAPER_EXAMPLE, headers={"X-API-Key": READ_KEY}).status_code == 200
    assert dec_api.post("/v1/decompose", json=PAPER_EXAMPLE, headers={"X-API-Key": ""}).status_code == 401


def test_every_embedding_subtask_meets_lambda_on_every_case(dec_api: TestClient) -> None:
    """Semantic and max-prob sub-tasks are answers only when their cosine reaches lambda,
    on every seed case, with the embedding model trained (semantic steps on)."""
    from services.cli.decompose import DEFAULT_CASES
    from services.decomposition.evaluation import load_cases

    methods: set[str] = set()
    for case in load_cases(DEFAULT_CASES):
        r = dec_api.post("/v1/decompose", json=case.request.model_dump(mode="json", exclude_none=True))
        assert r.status_code == 200, (case.name, r.text)
        body = r.json()
        assert body["semantic_available"] is True
        lam = body["thresholds"]["lambda_maxprob"]  # the setting, or the case's override
        for s in body["subtasks"]:
            methods.add(s["method"])
            if s["method"] in ("semantic", "maxprob"):
                assert s["score"] >= lam, (case.name, s)
    assert {"rule", "semantic"} <= methods  # the semantic step really ran and was held to lambda
