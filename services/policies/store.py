"""The policy artifact store: files addressed by their sha256 (section 4, Step 4 packaging).

An SB3 zip holds pickled objects, so loading one runs code. Hence:

* artifacts live only in this store, under ``<root>/<sha256>.<kind>``, and a name is
  only ever built from a 64-hex digest (never from a path or URI a client could set);
* :meth:`ArtifactStore.read_verified` reads the file once into memory, hashes those
  bytes and returns them only if the hash matches, so nothing is checked and then
  re-opened (no time-of-check/time-of-use gap);
* the digest passed in comes from a Policy node the worker wrote; an ingested
  ``artifact_uri`` is never consulted;
* a file larger than ``max_bytes`` (``IKG_ARTIFACT_MAX_BYTES``) is neither stored nor
  read: its size is checked before its bytes are.
"""

from __future__ import annotations

import hashlib
import os
import re
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Literal

if TYPE_CHECKING:
    from services.core.settings import Settings

ArtifactKind = Literal["zip", "json", "png", "pt", "gif", "onnx"]
_SHA256 = re.compile(r"^[0-9a-f]{64}$")


class ArtifactMissing(LookupError):
    """No artifact with that digest in the store."""


class ArtifactCorrupt(ValueError):
    """The stored bytes do not hash to the digest they are filed under."""


class ArtifactTooLarge(ArtifactCorrupt):
    """Larger than the store's ``max_bytes``: not stored, and never read into memory."""


def sha256_bytes(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def check_digest(digest: str) -> str:
    """The digest itself, if it is 64 lowercase hex characters; else ValueError."""
    if not isinstance(digest, str) or not _SHA256.match(digest):
        raise ValueError("not a sha256 hex digest")
    return digest


class ArtifactStore:
    """A directory of content-addressed files; share it (a volume, NFS) across hosts."""

    def __init__(self, root: Path, *, max_bytes: int | None = None) -> None:
        self.root = Path(root)
        self.max_bytes = max_bytes
        """Largest file stored or read; ``None``: no cap."""

    @classmethod
    def from_settings(cls, settings: Settings) -> ArtifactStore:
        return cls(settings.artifact_store_dir, max_bytes=settings.artifact_max_bytes)

    def _check_size(self, size: int, kind: ArtifactKind) -> None:
        if self.max_bytes is not None and size > self.max_bytes:
            raise ArtifactTooLarge(
                f"{kind} artifact of {size} bytes is larger than {self.max_bytes} bytes (IKG_ARTIFACT_MAX_BYTES)"
            )

    def path_for(self, digest: str, kind: ArtifactKind) -> Path:
        return self.root / f"{check_digest(digest)}.{kind}"

    def put_bytes(self, data: bytes, kind: ArtifactKind) -> str:
        """Store ``data`` atomically (write to a temp file, rename); return its sha256."""
        self._check_size(len(data), kind)
        digest = sha256_bytes(data)
        target = self.path_for(digest, kind)
        if target.exists():
            return digest
        self.root.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=self.root, prefix=".incoming-")
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(data)
            os.replace(tmp, target)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
        return digest

    def put_file(self, path: Path, kind: ArtifactKind) -> str:
        with Path(path).open("rb") as fh:
            self._check_size(os.fstat(fh.fileno()).st_size, kind)
            data = fh.read() if self.max_bytes is None else fh.read(self.max_bytes + 1)
        return self.put_bytes(data, kind)

    def has(self, digest: str, kind: ArtifactKind) -> bool:
        try:
            return self.path_for(digest, kind).is_file()
        except ValueError:
            return False

    def read_verified(self, digest: str, kind: ArtifactKind) -> bytes:
        """The stored bytes, read once and checked against ``digest`` before anyone uses them."""
        path = self.path_for(digest, kind)
        try:
            with path.open("rb") as fh:  # the size of the very file that is read
                self._check_size(os.fstat(fh.fileno()).st_size, kind)
                data = fh.read() if self.max_bytes is None else fh.read(self.max_bytes + 1)
        except FileNotFoundError as exc:
            raise ArtifactMissing(f"no {kind} artifact {digest[:12]}... in the store") from exc
        if sha256_bytes(data) != digest:
            raise ArtifactCorrupt(f"{kind} artifact {digest[:12]}... does not match its sha256")
        return data
