"""Loading a stored policy: the only way the service turns artifact bytes into a model.

The digest comes from a Policy node the worker wrote; the bytes come from the store,
read once and verified (:meth:`ArtifactStore.read_verified`), and SB3 deserialises
those very bytes from memory. No path, URI or client-set property is ever opened.
"""

from __future__ import annotations

import io
from typing import Any

from services.policies.store import ArtifactStore


def load_model(store: ArtifactStore, sha256: str, *, device: str = "cpu") -> Any:
    """The SB3 SAC model stored under ``sha256`` (verified before deserialising)."""
    data = store.read_verified(sha256, "zip")
    from stable_baselines3 import SAC

    return SAC.load(io.BytesIO(data), device=device)
