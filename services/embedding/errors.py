"""Errors of the embedding package, importable without torch (the API maps them to
problems at start-up; torch loads on the first embedding request)."""

from __future__ import annotations


class NoEmbeddingModel(LookupError):
    """No trained embedding model yet: semantic search needs ``ikg embed train`` first."""


class ModelUnusable(RuntimeError):
    """The current embedding model cannot be used (its record or its weights are bad or
    missing). The API answers 409 and the semantic steps of Algorithm 1 are off until a
    model is retrained (``ikg embed train``) or the bad record is removed."""


class ModelArtifactMissing(ModelUnusable):
    """The weights with the model's digest are not in this machine's embedding store."""


class ModelArtifactInvalid(ModelUnusable):
    """The stored bytes do not match the digest, or are not a model this service saved."""


class ModelRecordInvalid(ModelUnusable):
    """The ``EmbeddingModel`` node is not one this service wrote (a property is missing or
    has the wrong type)."""


class UnknownRelation(ValueError):
    """The relation has no TransE vector in the current model (not in its training graph)."""
