"""The encoder weights of each embedding model, content-addressed like policy artifacts.

A model node in the graph names its weights by one thing only, the sha256 the embedding
service recorded when it saved them. Anyone who can write to the graph can forge such a
node, so nothing the node says is a path, and nothing is trusted because the node says it:

* the weights live in an :class:`~services.policies.store.ArtifactStore` under
  ``<settings.embedding_dir>/<sha256>.pt``; only the service writes there;
* :func:`load` reads the file once, hashes those bytes, and deserialises the very bytes
  it checked, with ``torch.load(weights_only=True)``: tensors and plain containers only,
  so even bytes that are a pickle with code in it cannot run that code;
* loaded models are cached by digest, so a node that is replaced or deleted is simply
  a different (or no) key next time, and a failure is never cached.
"""

from __future__ import annotations

import io
import threading
from collections import OrderedDict
from typing import Final

import torch

from services.core.settings import Settings
from services.embedding.errors import ModelArtifactInvalid, ModelArtifactMissing
from services.embedding.train import TrainedEmbedding
from services.policies.store import ArtifactMissing, ArtifactStore, check_digest

KIND: Final = "pt"
CACHE_SIZE = 2
"""Models kept loaded per process: the current one and the one it replaces."""


def model_store(settings: Settings) -> ArtifactStore:
    return ArtifactStore(settings.embedding_dir)


def save(store: ArtifactStore, trained: TrainedEmbedding) -> str:
    """Serialise ``trained`` (tensors and plain data only) into the store; its sha256."""
    buffer = io.BytesIO()
    torch.save(trained.state(), buffer)
    return store.put_bytes(buffer.getvalue(), KIND)


_CACHE: OrderedDict[str, TrainedEmbedding] = OrderedDict()
_LOCK = threading.Lock()


def load(store: ArtifactStore, digest: str, *, version: int) -> TrainedEmbedding:
    """The model stored under ``digest``, verified before deserialising; cached by digest.

    :class:`ModelArtifactMissing` or :class:`ModelArtifactInvalid` (never anything else)
    when it cannot be used; ``version`` only names the model in those messages."""
    with _LOCK:
        if digest in _CACHE:
            _CACHE.move_to_end(digest)
            return _CACHE[digest]
    try:
        data = store.read_verified(check_digest(digest), KIND)
    except ValueError as exc:  # not a digest at all, or ArtifactCorrupt
        raise ModelArtifactInvalid(f"embedding model v{version}: {exc}") from exc
    except ArtifactMissing as exc:
        raise ModelArtifactMissing(
            f"the weights of embedding model v{version} ({digest[:12]}...) are not in the embedding store"
        ) from exc
    try:
        state = torch.load(io.BytesIO(data), map_location="cpu", weights_only=True)
        trained = TrainedEmbedding.from_state(state)
    except Exception as exc:  # whatever went wrong, these bytes are not a usable model
        raise ModelArtifactInvalid(
            f"the weights of embedding model v{version} are not a model this service saved"
        ) from exc
    with _LOCK:
        _CACHE[digest] = trained
        while len(_CACHE) > CACHE_SIZE:
            _CACHE.popitem(last=False)
    return trained


__all__ = [
    "KIND",
    "load",
    "model_store",
    "save",
]
