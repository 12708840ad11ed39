"""``POST /v1/jobs``, ``GET /v1/jobs``, ``GET /v1/jobs/{id}``, ``DELETE /v1/jobs/{id}``."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Path, Query, Response

from services.api.deps import CeleryDep, ClientDep, ReadScope, SettingsDep, WriteScope
from services.api.json_body import JsonSchemaRoute
from services.api.openapi import beyond_schema
from services.jobs import service
from services.jobs.models import JOB_ID_PATTERN, JobCreate, JobOut, JobPage, JobState
from services.ontology.violations import VType

router = APIRouter(prefix="/v1/jobs", tags=["jobs"], route_class=JsonSchemaRoute)
JobId = Annotated[str, Path(pattern=JOB_ID_PATTERN, examples=["job:3f2a9c"])]
_ERRORS: dict[int | str, dict[str, Any]] = {
    404: {"description": "No such job"},
    422: {"description": "Invalid request; `violations` lists every problem"},
}


@router.post(
    "",
    response_model=JobOut,
    status_code=202,
    responses={
        **_ERRORS,
        200: {"model": JobOut, "description": "A job with this id already exists; it is returned"},
        409: {"description": "The id names a node that is not a job"},
        422: beyond_schema(
            "Invalid request; `violations` lists every problem. Beyond the schema: a rule between fields "
            "(`cross_field`: a target radius below the other, one yaw per base, the environment given once, ...) "
            "and the operator's caps (`out_of_range`: the replay buffer a job allocates, IKG_JOB_MAX_REPLAY_BYTES, "
            "and the default or the marl_spec's timesteps over IKG_JOB_MAX_TIMESTEPS)",
            VType.CROSS_FIELD,
            VType.OUT_OF_RANGE,
        ),
        429: {"description": "IKG_JOB_MAX_QUEUED jobs are queued already; see Retry-After"},
    },
    dependencies=[WriteScope],
    summary="Queue a training job (Algorithm 2 on a worker)",
)
async def create_job(
    body: JobCreate, client: ClientDep, celery: CeleryDep, settings: SettingsDep, response: Response
) -> JobOut:
    job, created = await service.create(client, celery, body=body, settings=settings)
    response.status_code = 202 if created else 200
    response.headers["Location"] = f"/v1/jobs/{job.id}"
    return job


@router.get(
    "",
    response_model=JobPage,
    responses={
        **_ERRORS,
        422: beyond_schema("Invalid parameter, or a cursor this service did not issue", "bad_cursor"),
    },
    dependencies=[ReadScope],
    summary="List jobs, newest first",
)
async def list_jobs(
    client: ClientDep,
    state: Annotated[JobState | None, Query(description="Only jobs in this state.")] = None,
    limit: Annotated[int, Query(ge=1, le=200)] = 20,
    cursor: Annotated[str | None, Query(max_length=500, description="`next_cursor` of the previous page.")] = None,
) -> JobPage:
    return await service.list_jobs(client, state=state, limit=limit, cursor=cursor)


@router.get("/{job_id}", response_model=JobOut, responses=_ERRORS, dependencies=[ReadScope], summary="One job")
async def get_job(job_id: JobId, client: ClientDep) -> JobOut:
    return await service.get(client, job_id=job_id)


@router.delete(
    "/{job_id}",
    response_model=JobOut,
    responses={**_ERRORS, 409: {"description": "The job already succeeded or failed"}},
    dependencies=[WriteScope],
    summary="Cancel a job (a running one stops cleanly and keeps its partial checkpoint)",
)
async def cancel_job(job_id: JobId, client: ClientDep) -> JobOut:
    return await service.cancel(client, job_id=job_id)
