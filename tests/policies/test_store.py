"""The content-addressed artifact store: read once, verified, names only from digests."""

from __future__ import annotations

from pathlib import Path

import pytest

from services.policies.store import ArtifactCorrupt, ArtifactMissing, ArtifactStore, ArtifactTooLarge, sha256_bytes


def test_put_and_read_verified(tmp_path: Path) -> None:
    store = ArtifactStore(tmp_path)
    digest = store.put_bytes(b"weights", "zip")
    assert digest == sha256_bytes(b"weights")
    assert store.read_verified(digest, "zip") == b"weights"
    assert store.put_bytes(b"weights", "zip") == digest, "storing twice is idempotent"
    assert not list(tmp_path.glob(".incoming-*")), "no temp files left behind"


def test_tampered_file_is_refused(tmp_path: Path) -> None:
    store = ArtifactStore(tmp_path)
    digest = store.put_bytes(b"weights", "zip")
    store.path_for(digest, "zip").write_bytes(b"evil pickle")
    with pytest.raises(ArtifactCorrupt):
        store.read_verified(digest, "zip")


@pytest.mark.parametrize("digest", ["../../etc/passwd", "/etc/passwd", "A" * 64, "0" * 63, ""])
def test_names_come_only_from_digests(tmp_path: Path, digest: str) -> None:
    store = ArtifactStore(tmp_path)
    with pytest.raises(ValueError):
        store.read_verified(digest, "zip")
    assert not store.has(digest, "zip")


def test_missing(tmp_path: Path) -> None:
    with pytest.raises(ArtifactMissing):
        ArtifactStore(tmp_path).read_verified("0" * 64, "zip")


def test_files_past_max_bytes_are_neither_stored_nor_read(tmp_path: Path) -> None:
    store = ArtifactStore(tmp_path / "store", max_bytes=1024)
    assert store.read_verified(store.put_bytes(b"x" * 1024, "zip"), "zip") == b"x" * 1024
    with pytest.raises(ArtifactTooLarge, match="IKG_ARTIFACT_MAX_BYTES"):
        store.put_bytes(b"x" * 1025, "zip")
    big = tmp_path / "big.zip"
    big.write_bytes(b"y" * 4096)
    with pytest.raises(ArtifactTooLarge):
        store.put_file(big, "zip")
    digest = ArtifactStore(tmp_path / "store").put_bytes(b"z" * 4096, "zip")  # written without the cap
    with pytest.raises(ArtifactTooLarge):
        store.read_verified(digest, "zip")
    assert len(list((tmp_path / "store").glob("*.zip"))) == 2
