"""Node input features X for the GCN encoder (the H^0 of Eq. 1).

A node's feature vector is the concatenation of

* a one-hot of its ontology label (a fixed vocabulary, so unseen nodes of any label fit);
* a deterministic signed hashed bag of character n-grams and words of its name and
  description (no vocabulary to fit: a bare text or a new object name maps into the
  same space without retraining, which is what makes the inductive path possible);
* its numeric properties (integer, float, boolean) z-scored with the mean and standard
  deviation of the training graph, clipped to [-5, 5], plus one "present" bit each.

Everything needed to rebuild the features of a new node is in :class:`FeatureSpace`,
which is serialised with the model.
"""

from __future__ import annotations

import hashlib
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import numpy as np
import torch

_WORD = re.compile(r"\w+", re.UNICODE)
_CLIP = 5.0
_OWN_PREFIX = "embedding"
"""Properties this service writes itself (embedding, embedding_version) are not features."""


@lru_cache(maxsize=1 << 18)
def _bucket(token: str, buckets: int) -> tuple[int, float]:
    """A stable (process- and platform-independent) hash: index and sign."""
    digest = hashlib.blake2b(token.encode("utf-8"), digest_size=8).digest()
    value = int.from_bytes(digest, "little")
    return value % buckets, (1.0 if (value >> 63) & 1 else -1.0)


def text_tokens(text: str, ngram: int) -> list[str]:
    """Words plus character ``ngram``-grams of each padded word, lower-cased."""
    tokens: list[str] = []
    for word in _WORD.findall(text.lower()):
        tokens.append(f"w:{word}")
        padded = f"<{word}>"
        if len(padded) <= ngram:
            tokens.append(f"c:{padded}")
        else:
            tokens.extend(f"c:{padded[i : i + ngram]}" for i in range(len(padded) - ngram + 1))
    return tokens


def hashed_text(text: str, *, buckets: int, ngram: int) -> np.ndarray:
    """Signed hashed n-gram vector of ``text``, L2-normalised (zeros for empty text)."""
    vec = np.zeros(buckets, dtype=np.float32)
    for token in text_tokens(text, ngram):
        index, sign = _bucket(token, buckets)
        vec[index] += sign
    norm = float(np.linalg.norm(vec))
    return vec / norm if norm > 0 else vec


def node_text(properties: Mapping[str, Any]) -> str:
    """The text a node is described by: name, aliases and description."""
    parts = [str(properties.get("name") or "")]
    aliases = properties.get("aliases")
    if isinstance(aliases, list):
        parts.extend(str(a) for a in aliases)
    parts.append(str(properties.get("description") or ""))
    return " ".join(p for p in parts if p)


def numeric_properties(properties: Mapping[str, Any]) -> dict[str, float]:
    """The scalar numeric (and boolean) properties of a node."""
    out: dict[str, float] = {}
    for key, value in properties.items():
        if key.startswith(_OWN_PREFIX):
            continue
        if isinstance(value, bool):
            out[key] = 1.0 if value else 0.0
        elif isinstance(value, int | float) and math.isfinite(float(value)):
            out[key] = float(value)
    return out


@dataclass(frozen=True)
class FeatureSpace:
    """Fitted feature layout; ``to_dict``/``from_dict`` round-trip it with the model."""

    labels: tuple[str, ...]
    text_buckets: int
    ngram: int
    numeric_keys: tuple[str, ...] = ()
    numeric_mean: tuple[float, ...] = ()
    numeric_std: tuple[float, ...] = ()
    use_text: bool = True
    _label_index: dict[str, int] = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self) -> None:
        self._label_index.update({label: i for i, label in enumerate(self.labels)})

    @property
    def dim(self) -> int:
        return len(self.labels) + (self.text_buckets if self.use_text else 0) + 2 * len(self.numeric_keys)

    @classmethod
    def fit(
        cls,
        labels: Sequence[str],
        numerics: Sequence[Mapping[str, float]],
        *,
        label_vocabulary: Sequence[str],
        text_buckets: int,
        ngram: int,
        use_text: bool = True,
        max_numeric: int = 64,
    ) -> FeatureSpace:
        """Fix the label vocabulary and the numeric statistics from the training graph."""
        vocab = tuple(sorted(set(label_vocabulary) | set(labels)))
        counts: dict[str, int] = {}
        for row in numerics:
            for key in row:
                counts[key] = counts.get(key, 0) + 1
        keys = tuple(sorted(sorted(counts, key=lambda k: (-counts[k], k))[:max_numeric]))
        means, stds = [], []
        for key in keys:
            values = np.array([row[key] for row in numerics if key in row], dtype=np.float64)
            means.append(float(values.mean()))
            stds.append(float(values.std()) or 1.0)
        return cls(vocab, text_buckets, ngram, keys, tuple(means), tuple(stds), use_text)

    def transform(
        self, labels: Sequence[str], texts: Sequence[str], numerics: Sequence[Mapping[str, float]]
    ) -> torch.Tensor:
        """The (n, dim) float32 feature matrix; unknown labels get an all-zero one-hot."""
        n = len(labels)
        out = np.zeros((n, self.dim), dtype=np.float32)
        n_labels = len(self.labels)
        text_end = n_labels + (self.text_buckets if self.use_text else 0)
        for i, (label, text, numeric) in enumerate(zip(labels, texts, numerics, strict=True)):
            index = self._label_index.get(label)
            if index is not None:
                out[i, index] = 1.0
            if self.use_text and text:
                out[i, n_labels:text_end] = hashed_text(text, buckets=self.text_buckets, ngram=self.ngram)
            for j, key in enumerate(self.numeric_keys):
                if key in numeric:
                    z = (numeric[key] - self.numeric_mean[j]) / self.numeric_std[j]
                    out[i, text_end + 2 * j] = max(-_CLIP, min(_CLIP, z))
                    out[i, text_end + 2 * j + 1] = 1.0
        return torch.from_numpy(out)

    def to_dict(self) -> dict[str, Any]:
        return {
            "labels": list(self.labels),
            "text_buckets": self.text_buckets,
            "ngram": self.ngram,
            "numeric_keys": list(self.numeric_keys),
            "numeric_mean": list(self.numeric_mean),
            "numeric_std": list(self.numeric_std),
            "use_text": self.use_text,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> FeatureSpace:
        return cls(
            tuple(data["labels"]),
            int(data["text_buckets"]),
            int(data["ngram"]),
            tuple(data["numeric_keys"]),
            tuple(float(v) for v in data["numeric_mean"]),
            tuple(float(v) for v in data["numeric_std"]),
            bool(data.get("use_text", True)),
        )
