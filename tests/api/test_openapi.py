"""The OpenAPI document describes the ontology exactly and every status code."""

from __future__ import annotations

from typing import Any

from services.api.app import create_app
from services.core.settings import Settings
from services.ontology import get_ontology

ONTOLOGY = get_ontology()


def spec() -> dict[str, Any]:
    return create_app(Settings(env="test")).openapi()


def test_labels_and_types_are_enums_and_nodes_a_discriminated_union() -> None:
    schemas = spec()["components"]["schemas"]
    node_in = schemas["NodeIn"]
    assert node_in["discriminator"]["propertyName"] == "label"
    # What the service owns is not in the request schema: no ingest may set it.
    assert set(node_in["discriminator"]["mapping"]) == set(ONTOLOGY.labels) - ONTOLOGY.owned_labels
    resource = schemas["ResourceNode"]
    assert resource["properties"]["label"]["enum"] == ["Resource"]
    props = schemas[resource["properties"]["properties"]["$ref"].rsplit("/", 1)[1]]
    assert props["additionalProperties"] is False and props["required"] == ["name"]
    assert props["properties"]["dof"]["type"] == "integer" and props["properties"]["dof"]["maximum"] == 2**63 - 1
    assert props["properties"]["payload_kg"]["type"] == "number"
    edge_in = schemas["EdgeIn"]
    assert set(edge_in["discriminator"]["mapping"]) == set(ONTOLOGY.relationships) - ONTOLOGY.owned_relationships
    assert schemas["Hop"]["properties"]["types"]["items"]["enum"] == sorted(ONTOLOGY.relationships)
    assert schemas["NodeOut"]["properties"]["label"]["enum"] == sorted(ONTOLOGY.labels)


def test_every_status_code_that_can_come_back_is_documented() -> None:
    paths = spec()["paths"]

    def codes(path: str, method: str) -> set[str]:
        return set(paths[path][method]["responses"])

    assert codes("/v1/ingest", "post") == {"200", "400", "401", "403", "409", "413", "422", "503", "504"}
    assert codes("/v1/ingest/csv", "post") == {"200", "400", "401", "403", "409", "413", "422", "429", "503", "504"}
    assert codes("/v1/nodes/{node_id}", "get") == {"200", "401", "404", "422", "503", "504"}
    assert codes("/v1/query", "post") == {"200", "400", "401", "413", "422", "503", "504"}
    assert codes("/healthz", "get") == {"200"}
    problem = paths["/v1/query"]["post"]["responses"]["422"]["content"]["application/problem+json"]["schema"]
    assert problem == {"$ref": "#/components/schemas/Problem"}
    label = next(p for p in paths["/v1/nodes"]["get"]["parameters"] if p["name"] == "label")
    assert label["schema"]["enum"] == sorted(ONTOLOGY.labels)


def test_what_the_service_owns_is_not_in_the_request_schema() -> None:
    schemas = spec()["components"]["schemas"]
    configuration = schemas["ConfigurationProperties"]["properties"]
    assert {"name", "n_agents"} <= set(configuration)
    assert not ONTOLOGY.label("Configuration").owned_properties & set(configuration)
    assert "fused" not in schemas["SimilarToEdgeProperties"]["properties"]


def test_every_route_reads_json_as_json_schema_does() -> None:
    from fastapi.routing import APIRoute, iter_route_contexts

    from services.api.json_body import JsonSchemaRoute

    app = create_app(Settings(env="test"))
    routes = [c.original_route for c in iter_route_contexts(app.routes)]
    api = [r for r in routes if isinstance(r, APIRoute) and r.include_in_schema]
    assert len(api) > 20
    assert [r.path for r in api if not isinstance(r, JsonSchemaRoute)] == []


def test_422s_a_schema_valid_request_can_get_name_their_rules() -> None:
    from services.api.openapi import RULES_BEYOND_SCHEMA

    paths = spec()["paths"]
    rules = {
        (path, method): set(op["responses"]["422"].get(RULES_BEYOND_SCHEMA, []))
        for path, ops in paths.items()
        for method, op in ops.items()
        if "422" in op["responses"]
    }
    assert rules[("/v1/ingest", "post")] >= {"duplicate", "dangling_reference", "endpoint_not_allowed"}
    assert rules[("/v1/ingest/csv", "post")] == {"*"}
    assert rules[("/v1/nodes", "get")] == {"bad_cursor"}
    assert rules[("/v1/nodes/{node_id}/neighbors", "get")] == set()
    assert rules[("/v1/jobs", "post")] == {"cross_field", "out_of_range"}
    assert {"cross_field", "out_of_range"} <= rules[("/v1/configure", "post")]


def test_the_job_caps_are_the_budget_schema_maxima() -> None:
    settings = Settings(env="test", job_max_timesteps=12_345, job_max_wall_clock_s=67.0)
    budget = create_app(settings).openapi()["components"]["schemas"]["Budget"]["properties"]
    assert {"type": "integer", "minimum": 1, "maximum": 12_345} in budget["timesteps"]["anyOf"]
    assert any(o.get("maximum") == 67.0 for o in budget["wall_clock_s"]["anyOf"])


def test_every_link_names_an_operation_and_the_policy_files_are_linked() -> None:
    document = spec()
    operations = {op["operationId"] for ops in document["paths"].values() for op in ops.values()}
    links = {
        (path, name): link
        for path, ops in document["paths"].items()
        for op in ops.values()
        for response in op["responses"].values()
        for name, link in response.get("links", {}).items()
    }
    assert {link["operationId"] for link in links.values()} <= operations
    policy_links = {name for path, name in links if path == "/v1/policies/{policy_id}"}
    assert policy_links == {"GetArtifact", "GetCurve", "GetEpisode", "GetOnnx"}
    assert links[("/v1/jobs", "GetJob")]["parameters"] == {"job_id": "$response.body#/id"}
