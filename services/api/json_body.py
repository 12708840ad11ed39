"""JSON bodies read the way JSON Schema reads them, so the OpenAPI document and the
validation accept exactly the same requests.

- An integral number is an integer: ``5.0`` satisfies ``"type": "integer"`` in JSON
  Schema, so it is decoded as ``5``. Request models can then use strict types
  (``StrictInt``, ``StrictFloat``, ``StrictBool``, ``StrictStr``), which refuse ``true``
  for a number and ``"5"`` for an integer, as the schema does, and still accept it.
- ``NaN`` and ``Infinity`` are not JSON, and ``1e400`` fits no double; Python's decoder
  would take them, this one refuses them like any other malformed body (a 422
  ``json_invalid``).

Every router uses :class:`JsonSchemaRoute`.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Coroutine
from typing import Any

from fastapi import Request, Response
from fastapi.routing import APIRoute


def _number(text: str) -> int | float:
    value = float(text)
    if not math.isfinite(value):  # e.g. 1e400: valid JSON syntax, no double holds it
        raise json.JSONDecodeError(f"{text} is too large for a number", text, 0)
    return int(value) if value.is_integer() else value


def _not_json(name: str) -> Any:
    raise json.JSONDecodeError(f"{name} is not a JSON number", name, 0)


def loads(body: bytes | str) -> Any:
    """``json.loads`` with JSON Schema's numbers (see the module docstring)."""
    return json.loads(body, parse_float=_number, parse_constant=_not_json)


class JsonSchemaRequest(Request):
    async def json(self) -> Any:
        if not hasattr(self, "_json"):
            self._json = loads(await self.body())
        return self._json


class JsonSchemaRoute(APIRoute):
    """A route whose JSON body is decoded by :func:`loads`."""

    def get_route_handler(self) -> Callable[[Request], Coroutine[Any, Any, Response]]:
        handler = super().get_route_handler()

        async def decode_as_json_schema(request: Request) -> Response:
            return await handler(JsonSchemaRequest(request.scope, request.receive))

        return decode_as_json_schema
