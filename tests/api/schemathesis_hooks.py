"""A check the contract test adds to schemathesis' own (loaded with ``SCHEMATHESIS_HOOKS``).

Schemathesis' ``positive_data_acceptance`` holds that a request valid against the schema
is accepted. Some rules of this API cannot be stated in JSON Schema (an id unique within
a batch, a reference into the graph, a file's contents); an operation names the
violation types of those rules under ``x-rules-beyond-schema`` in its 422 response. The
test lets ``positive_data_acceptance`` take a 422, and this check then requires every
violation of a schema-valid request's 422 to be one of those: any other 422 means the
schema promises what the service refuses, and fails the run.
"""

from __future__ import annotations

from typing import Any

import schemathesis

from services.api.openapi import RULES_BEYOND_SCHEMA

ANY_RULE = "*"
"""Declared by an operation whose parts are files: their contents have no JSON Schema."""


def declared_rules(case: Any) -> set[str]:
    responses = case.operation.definition.raw.get("responses") or {}
    return set((responses.get("422") or {}).get(RULES_BEYOND_SCHEMA) or [])


@schemathesis.check
def schema_valid_422_names_only_rules_beyond_the_schema(ctx: Any, response: Any, case: Any) -> bool | None:
    meta = case.meta
    if meta is None or not meta.generation.mode.is_positive or response.status_code != 422:
        return None
    try:
        violations = response.json().get("violations") or []
    except ValueError:
        violations = []
    found = {str(v.get("type")) for v in violations if isinstance(v, dict)}
    declared = declared_rules(case)
    if found and ANY_RULE in declared:
        return None
    undeclared = sorted(found - declared) if found else ["(no violation listed)"]
    if undeclared:
        raise AssertionError(
            f"a request valid against the schema got a 422 for {undeclared}; the operation declares only "
            f"{sorted(declared)} under {RULES_BEYOND_SCHEMA}: state the rule in the schema, or the schema "
            "promises what the service refuses"
        )
    return None
