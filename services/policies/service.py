"""Policy verbs: ``get``, ``artifact_bytes``, ``curve_png``, ``episode_gif``, ``onnx_bytes``;
``artifact_available`` is what reuse (``services.decomposition.reuse``) asks of a candidate."""

from __future__ import annotations

import asyncio

from services.graph.client import GraphClient
from services.policies.models import PolicyOut
from services.policies.store import ArtifactKind, ArtifactStore, check_digest


class PolicyNotFound(LookupError):
    def __init__(self, policy_id: str) -> None:
        super().__init__(f"no policy with id {policy_id!r}")


class ArtifactUnavailable(LookupError):
    """The policy has no artifact in this service's store (e.g. an ingested Policy node)."""


def artifact_available(store: ArtifactStore, sha256: object, kind: ArtifactKind = "zip") -> bool:
    """Whether this service's store holds the file a Policy names (a Policy without its
    artifact, e.g. one planted in the database, could not be loaded and is never reused)."""
    return isinstance(sha256, str) and store.has(sha256, kind)


async def get(client: GraphClient, store: ArtifactStore, *, policy_id: str) -> PolicyOut:
    rows = await client.read_named("policies/get_policy", id=policy_id)
    if not rows:
        raise PolicyNotFound(policy_id)
    p = rows[0]["policy"]
    return PolicyOut.from_row(
        rows[0],
        artifact_available=artifact_available(store, p.get("sha256")),
        episode_available=artifact_available(store, p.get("episode_sha256"), "gif"),
        onnx_available=artifact_available(store, p.get("onnx_sha256"), "onnx"),
    )


async def _stored_bytes(
    client: GraphClient, store: ArtifactStore, *, policy_id: str, digest_key: str, kind: ArtifactKind
) -> tuple[str, bytes]:
    rows = await client.read_named("policies/get_policy", id=policy_id)
    if not rows:
        raise PolicyNotFound(policy_id)
    digest = rows[0]["policy"].get(digest_key)
    try:
        check_digest(digest)
    except ValueError as exc:
        raise ArtifactUnavailable(f"policy {policy_id!r} has no {kind} in the artifact store") from exc
    if not store.has(digest, kind):
        raise ArtifactUnavailable(f"policy {policy_id!r} has no {kind} in the artifact store")
    # Read once and verified; the response is built from exactly these bytes.
    return digest, await asyncio.to_thread(store.read_verified, digest, kind)


async def artifact_bytes(client: GraphClient, store: ArtifactStore, *, policy_id: str) -> tuple[str, bytes]:
    return await _stored_bytes(client, store, policy_id=policy_id, digest_key="sha256", kind="zip")


async def curve_png(client: GraphClient, store: ArtifactStore, *, policy_id: str) -> tuple[str, bytes]:
    return await _stored_bytes(client, store, policy_id=policy_id, digest_key="curve_sha256", kind="png")


async def episode_gif(client: GraphClient, store: ArtifactStore, *, policy_id: str) -> tuple[str, bytes]:
    return await _stored_bytes(client, store, policy_id=policy_id, digest_key="episode_sha256", kind="gif")


async def onnx_bytes(client: GraphClient, store: ArtifactStore, *, policy_id: str) -> tuple[str, bytes]:
    return await _stored_bytes(client, store, policy_id=policy_id, digest_key="onnx_sha256", kind="onnx")
