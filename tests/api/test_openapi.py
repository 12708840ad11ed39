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
    assert set(node_in["discriminator"]["mapping"]) == set(ONTOLOGY.labels)
    resource = schemas["ResourceNode"]
    assert resource["properties"]["label"]["enum"] == ["Resource"]
    props = schemas[resource["properties"]["properties"]["$ref"].rsplit("/", 1)[1]]
    assert props["additionalProperties"] is False and props["required"] == ["name"]
    assert props["properties"]["dof"]["type"] == "integer" and props["properties"]["dof"]["maximum"] == 2**63 - 1
    assert props["properties"]["payload_kg"]["type"] == "number"
    edge_in = schemas["EdgeIn"]
    assert set(edge_in["discriminator"]["mapping"]) == set(ONTOLOGY.relationships)
    assert schemas["Hop"]["properties"]["types"]["items"]["enum"] == sorted(ONTOLOGY.relationships)
    assert schemas["NodeOut"]["properties"]["label"]["enum"] == sorted(ONTOLOGY.labels)


def test_every_status_code_that_can_come_back_is_documented() -> None:
    paths = spec()["paths"]

    def codes(path: str, method: str) -> set[str]:
        return set(paths[path][method]["responses"])

    assert codes("/v1/ingest", "post") == {"200", "400", "401", "403", "409", "413", "422", "503", "504"}
    assert codes("/v1/ingest/csv", "post") == {"200", "400", "401", "403", "409", "413", "422", "503", "504"}
    assert codes("/v1/nodes/{node_id}", "get") == {"200", "401", "404", "422", "503", "504"}
    assert codes("/v1/query", "post") == {"200", "400", "401", "413", "422", "503", "504"}
    assert codes("/healthz", "get") == {"200"}
    problem = paths["/v1/query"]["post"]["responses"]["422"]["content"]["application/problem+json"]["schema"]
    assert problem == {"$ref": "#/components/schemas/Problem"}
    label = next(p for p in paths["/v1/nodes"]["get"]["parameters"] if p["name"] == "label")
    assert label["schema"]["enum"] == sorted(ONTOLOGY.labels)
