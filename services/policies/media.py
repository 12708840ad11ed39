"""Step 4 packaging, the parts people watch or deploy: a rendered evaluation episode (GIF)
and the deterministic actor as ONNX, stored content-addressed beside the SB3 zip.

The worker calls :func:`store_media` at write-back; the seed registers the files committed
beside a policy (``episode.gif``, ``policy.onnx``, made with ``ikg marl eval --render`` and
``ikg marl export``). Either way the Policy node names them only by their sha256
(``episode_sha256``, ``onnx_sha256``), and the API serves exactly the verified bytes.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

from services.policies.store import ArtifactKind, ArtifactStore

log = logging.getLogger(__name__)
EPISODE_FILE = "episode.gif"
ONNX_FILE = "policy.onnx"
_COMMITTED: tuple[tuple[str, ArtifactKind, str], ...] = (
    (EPISODE_FILE, "gif", "episode_sha256"),
    (ONNX_FILE, "onnx", "onnx_sha256"),
)


def store_media(store: ArtifactStore, *, model: Any, episode_gif: Path | None, work_dir: Path) -> dict[str, str]:
    """Store the episode (if one was rendered) and the ONNX export of ``model``; return the
    Policy properties that name them. A policy without them is still a policy: a missing GL
    backend or a failed export is logged, never a failed job."""
    props: dict[str, str] = {}
    if episode_gif is not None and Path(episode_gif).is_file():
        props["episode_sha256"] = store.put_file(Path(episode_gif), "gif")
    try:
        from services.marl.onnx_export import export_model_onnx

        props["onnx_sha256"] = store.put_file(export_model_onnx(model, Path(work_dir) / ONNX_FILE), "onnx")
    except Exception:  # torch.onnx raises many types; the policy itself is written regardless
        log.warning("ONNX export failed; the policy is written without it", exc_info=True)
    return props


def committed_media(store: ArtifactStore, artifact_dir: Path) -> dict[str, str]:
    """The media files committed beside a policy artifact, stored; their Policy properties."""
    props: dict[str, str] = {}
    for name, kind, key in _COMMITTED:
        path = Path(artifact_dir) / name
        if path.is_file():
            props[key] = store.put_file(path, kind)
    return props
