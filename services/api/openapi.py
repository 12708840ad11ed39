"""An OpenAPI document that says exactly what the service accepts and answers.

The ontology and the settings are known at start-up, so the generated schema is
completed with them:

- labels and relationship types are enums wherever a client names one (a pattern for
  the comma-separated ``types`` of a neighbourhood);
- a node (edge) in a batch is a discriminated union by ``label`` (``type``): each member
  carries that label's typed property model (``ResourceProperties``, ...), without what
  the service owns (no ingest may set it: Job, Policy, EmbeddingModel, owned properties
  and relationship types are not in the request schema);
- limits that are settings (``IKG_EMBEDDING_MAX_TOP_K``, ...) are the schema's maxima;
- every status code that can come back is documented with the problem+json schema:
  400 (malformed body), 401/403 (scoped routes), 404 (path parameters), 409 (writes),
  413 (bodies), 422 (parameters or bodies), 503 and 504 (routes that reach Neo4j);
- a 422 that a request valid against this schema can still get names the rules behind
  it under ``x-rules-beyond-schema``: the violation types of rules JSON Schema cannot
  state (an id unique within a batch, a reference into the graph, a file's contents).
  The contract test holds every other 422 of a schema-valid request to be a bug.

The runtime checks stay where they are (they report every violation at once, with
paths); this only describes them, and the contract test checks that both agree.
"""

from __future__ import annotations

from typing import Any, NamedTuple

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi
from pydantic import BaseModel, Field

from services.api.deps import route_table
from services.core.settings import Settings
from services.ontology import Ontology
from services.ontology.validation import label_model, relationship_model

REF = "#/components/schemas/{model}"
NO_NEO4J = {"/healthz", "/v1/whoami"}
RULES_BEYOND_SCHEMA = "x-rules-beyond-schema"
"""Key of a 422 response listing the violation types a schema-valid request can get."""


def beyond_schema(description: str, *violation_types: str) -> dict[str, Any]:
    """A route's 422 response whose rules the schema cannot state (see the module docstring)."""
    return {"description": description, RULES_BEYOND_SCHEMA: sorted(violation_types)}


class ViolationOut(BaseModel):
    path: str = Field(examples=["nodes[0].properties.payload_kg"], description="Where, as a JSON path.")
    message: str
    type: str = Field(examples=["float_type", "unknown_label", "dangling_reference"])


class Problem(BaseModel):
    """An error (RFC 9457 problem+json)."""

    type: str = "about:blank"
    title: str
    status: int
    detail: str | None = None
    violations: list[ViolationOut] | None = Field(default=None, description="Present on every 422.")


_DESCRIPTIONS = {
    "400": "Malformed request (an unreadable body or header)",
    "401": "No or unknown `X-API-Key` (checked before the body is read)",
    "403": "The key has read scope; the route needs write",
    "404": "No such resource",
    "409": "A concurrent request wrote the same ids; retry",
    "413": "Body larger than `IKG_MAX_BODY_BYTES`, or more items/rows than `IKG_INGEST_MAX_ITEMS`",
    "422": "Every violation, with its path (nothing was written)",
    "503": "Neo4j is unavailable or busy; see Retry-After",
    "504": "The query ran past its timeout and was stopped",
}


def _problem_response(code: str, existing: dict[str, Any] | None) -> dict[str, Any]:
    response = dict(existing or {})
    response.setdefault("description", _DESCRIPTIONS[code])
    content = dict(response.get("content") or {})
    content.pop("application/json", None)
    media = dict(content.get("application/problem+json") or {})
    media["schema"] = {"$ref": REF.format(model="Problem")}
    content["application/problem+json"] = media
    response["content"] = content
    return response


def _codes_for(path: str, method: str, operation: dict[str, Any], scope: str | None) -> list[str]:
    codes = []
    has_body = "requestBody" in operation
    if has_body:
        codes += ["400", "413"]
    if scope is not None:
        codes.append("401")
    if scope == "write":
        codes += ["403", "409"]
    if "{" in path:
        codes.append("404")
    if has_body or operation.get("parameters"):
        codes.append("422")
    if path not in NO_NEO4J:
        codes += ["503", "504"]
    return sorted(set(codes))


def _list_pattern(names: list[str]) -> str:
    """Comma-separated names, spaces around each allowed, empty for none: what
    :func:`services.api.routes.nodes.split_types` accepts, exactly."""
    one = "(" + "|".join(names) + ")"
    return f"^( *{one} *(, *{one} *)*)?$"


def _without_owned(
    schemas: dict[str, Any], members: dict[str, type[BaseModel]], owned: dict[str, frozenset[str]]
) -> None:
    """Drop what the service owns from the property models a request may carry."""
    for name, model in members.items():
        schema = schemas[model.__name__]
        for prop in owned[name]:
            schema.get("properties", {}).pop(prop, None)
        if "required" in schema:
            schema["required"] = [r for r in schema["required"] if r not in owned[name]]


def _settings_limits(schemas: dict[str, Any], settings: Settings) -> None:
    """Limits the settings hold, as the maxima of the fields they bound."""
    limits = {
        ("SemanticQuery", "top_k"): ("maximum", settings.embedding_max_top_k),
        ("TextDocument", "text"): ("maxLength", settings.extraction_max_document_chars),
    }
    for (model, field), (key, value) in limits.items():
        if model in schemas:
            schemas[model]["properties"][field][key] = value
    nullable_limits: dict[tuple[str, str, str], tuple[str, float]] = {
        ("SemanticSource", "text", "string"): ("maxLength", settings.embedding_max_text_length),
        ("Budget", "timesteps", "integer"): ("maximum", settings.job_max_timesteps),
        ("Budget", "wall_clock_s", "number"): ("maximum", settings.job_max_wall_clock_s),
    }
    for (model, field, kind), (key, limit) in nullable_limits.items():
        for option in schemas.get(model, {}).get("properties", {}).get(field, {}).get("anyOf", []):
            if option.get("type") == kind:
                option[key] = limit


def _enum_label(schema: dict[str, Any], names: list[str]) -> None:
    schema.pop("anyOf", None)
    schema["type"] = "string"
    schema["enum"] = names


def _enum_or_null(schema: dict[str, Any], names: list[str]) -> None:
    """A string field naming a label or type: the enum, keeping ``null`` if it was allowed."""
    nullable = any(option.get("type") == "null" for option in schema.get("anyOf", []))
    schema.pop("anyOf", None)
    schema.pop("type", None)
    if nullable:
        schema["anyOf"] = [{"type": "string", "enum": names}, {"type": "null"}]
    else:
        schema.update({"type": "string", "enum": names})


def _strip_defaults(schema: dict[str, Any]) -> dict[str, Any]:
    for prop in schema.get("properties", {}).values():
        if prop.get("default", 0) is None:
            prop.pop("default")
    return schema


def _union(schemas: dict[str, Any], base: str, key: str, members: dict[str, type[BaseModel]], member_name: str) -> None:
    """Replace ``schemas[base]`` with a oneOf of one object per ontology name, discriminated by ``key``."""
    template = schemas[base]
    mapping = {}
    one_of = []
    for name, model in members.items():
        props_name = model.__name__
        schemas[props_name] = _strip_defaults(model.model_json_schema(ref_template=REF))
        member = member_name.format(name=model.__name__.removesuffix("Properties").removesuffix("Edge"))
        body = {k: dict(v) for k, v in template["properties"].items()}
        body[key] = {
            "type": "string",
            "const": name,
            "enum": [name],
            "description": template["properties"][key].get("description", ""),
        }
        body["properties"] = {"$ref": REF.format(model=props_name)}
        required = sorted(set(template.get("required", [])) | {key, "properties"})
        schemas[member] = {
            "type": "object",
            "title": member,
            "additionalProperties": False,
            "properties": body,
            "required": required,
        }
        mapping[name] = REF.format(model=member)
        one_of.append({"$ref": REF.format(model=member)})
    schemas[base] = {
        "title": base,
        "description": template.get("description", f"One of the ontology's {key}s, with its typed properties."),
        "oneOf": one_of,
        "discriminator": {"propertyName": key, "mapping": mapping},
    }


class Link(NamedTuple):
    """An OpenAPI link: from a response of ``source`` to the operation ``target``."""

    source: tuple[str, str, str]
    """Path, method and status of the response the link is on."""
    name: str
    target: tuple[str, str]
    """Path and method of the operation it leads to."""
    parameter: str
    expression: str


_FILES = {"GetArtifact": "artifact", "GetCurve": "curve.png", "GetEpisode": "episode", "GetOnnx": "onnx"}
LINKS: tuple[Link, ...] = (
    Link(
        ("/v1/ingest", "post", "200"),
        "GetFirstNode",
        ("/v1/nodes/{node_id}", "get"),
        "node_id",
        "$request.body#/nodes/0/id",
    ),
    Link(
        ("/v1/ingest", "post", "200"),
        "NeighborsOfFirstNode",
        ("/v1/nodes/{node_id}/neighbors", "get"),
        "node_id",
        "$request.body#/nodes/0/id",
    ),
    Link(("/v1/jobs", "post", "202"), "GetJob", ("/v1/jobs/{job_id}", "get"), "job_id", "$response.body#/id"),
    Link(("/v1/jobs", "post", "202"), "CancelJob", ("/v1/jobs/{job_id}", "delete"), "job_id", "$response.body#/id"),
    *(
        Link(
            ("/v1/policies/{policy_id}", "get", "200"),
            name,
            (f"/v1/policies/{{policy_id}}/{file}", "get"),
            "policy_id",
            "$response.body#/id",
        )
        for name, file in _FILES.items()
    ),
)
"""Links from a response to reading (or cancelling) what it names; each expression
resolves in every response it is on, but one: an ingest of an empty batch (a valid
request) has no first node, and OpenAPI links have no condition, while the link is right
for every other batch. Nothing links to ``GET /v1/policies/{id}``: a worker writes a
policy when a training ends, and the ids a response carries before that (a job's or a
configure answer's ``policy_id``) are null, so no link to it would resolve."""


def _add_links(spec: dict[str, Any]) -> None:
    """:data:`LINKS` into the document, naming each target by its operationId."""
    paths = spec.get("paths", {})
    for link in LINKS:
        (source, method, status), (target, target_method) = link.source, link.target
        try:
            response = paths[source][method]["responses"][status]
            operation = paths[target][target_method]
        except KeyError:
            continue
        response.setdefault("links", {})[link.name] = {
            "operationId": operation["operationId"],
            "parameters": {link.parameter: link.expression},
            "description": operation.get("summary", ""),
        }


def complete_openapi(app: FastAPI, ontology: Ontology, settings: Settings) -> dict[str, Any]:
    """Generate the schema once and complete it from the ontology (see the module docstring)."""
    if app.openapi_schema:
        return app.openapi_schema
    spec = get_openapi(
        title=app.title,
        version=app.version,
        description=app.description,
        routes=app.routes,
        tags=app.openapi_tags,
    )
    components = spec.setdefault("components", {})
    schemas = components.setdefault("schemas", {})
    schemas["ViolationOut"] = ViolationOut.model_json_schema(ref_template=REF)
    schemas["Problem"] = Problem.model_json_schema(ref_template=REF)
    labels = sorted(ontology.labels)
    types = sorted(ontology.relationships)

    if "NodeIn" in schemas:
        ingestible = {n: label_model(n, ontology) for n in labels if not ontology.label(n).owned}
        _union(schemas, "NodeIn", "label", ingestible, "{name}Node")
        _without_owned(schemas, ingestible, {n: ontology.label(n).owned_properties for n in ingestible})
    if "EdgeIn" in schemas:
        ingestible = {t: relationship_model(t, ontology) for t in types if not ontology.relationship(t).owned}
        _union(schemas, "EdgeIn", "type", ingestible, "{name}Edge")
        _without_owned(schemas, ingestible, {t: ontology.relationship(t).owned_properties for t in ingestible})
    for name in ("SemanticQuery", "SemanticSource"):
        for field, names in (("target_label", labels), ("label", labels), ("relation", types)):
            prop = schemas.get(name, {}).get("properties", {}).get(field)
            if prop is not None:
                _enum_or_null(prop, names)
    _settings_limits(schemas, settings)
    for name in ("NodeOut", "NodeHit", "Neighbor"):
        if name in schemas and "label" in schemas[name].get("properties", {}):
            _enum_label(schemas[name]["properties"]["label"], labels)
    if "EdgeOut" in schemas:
        _enum_label(schemas["EdgeOut"]["properties"]["type"], types)
    if "NodePattern" in schemas:
        label = schemas["NodePattern"]["properties"]["label"]
        label["anyOf"] = [{"type": "string", "enum": labels}, {"type": "null"}]
    if "Hop" in schemas:
        schemas["Hop"]["properties"]["types"]["items"] = {"type": "string", "enum": types}

    scopes = {(entry.path, method.lower()): entry.scope for entry in route_table(app) for method in entry.methods}
    for path, operations in spec.get("paths", {}).items():
        for method, operation in operations.items():
            for parameter in operation.get("parameters", []):
                if path == "/v1/nodes" and parameter["name"] == "label":
                    parameter["schema"] = {"type": "string", "enum": labels}
                if path == "/v1/nodes/{node_id}/neighbors" and parameter["name"] == "types":
                    limit = parameter["schema"]["anyOf"][0]["maxLength"]
                    parameter["schema"] = {"type": "string", "maxLength": limit, "pattern": _list_pattern(types)}
            responses = operation.setdefault("responses", {})
            if not (operation.get("parameters") or "requestBody" in operation):
                responses.pop("422", None)
            for code in _codes_for(path, method, operation, scopes.get((path, method))):
                responses[code] = _problem_response(code, responses.get(code))
    _add_links(spec)
    schemas.pop("HTTPValidationError", None)
    schemas.pop("ValidationError", None)
    app.openapi_schema = spec
    return spec
