"""``GET /v1/whoami``: what the presented key may do, so a client (the web console) can
show the actions a key allows without trying them."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Depends
from pydantic import BaseModel, Field

from services.api.deps import require_read
from services.api.json_body import JsonSchemaRoute
from services.core.settings import Scope

router = APIRouter(prefix="/v1", tags=["auth"], route_class=JsonSchemaRoute)


class WhoAmI(BaseModel):
    model_config = {"json_schema_extra": {"examples": [{"scope": "write"}]}}

    scope: Scope = Field(description="`read`: every GET. `write`: also ingest, training jobs and cancelling them.")


@router.get(
    "/whoami",
    response_model=WhoAmI,
    summary="The scope of the presented API key",
)
async def whoami(scope: Annotated[Scope, Depends(require_read)]) -> WhoAmI:
    return WhoAmI(scope=scope)
