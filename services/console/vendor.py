"""Vendor the console's JavaScript libraries: ``python -m services.console.vendor``.

Each library is fetched once with ``npm pack`` (the package tarball, nothing installed),
and only its built file(s) and its licence are copied to ``static/vendor/<name>-<version>/``.
``static/vendor/VENDORED.json`` records the version, the tarball's integrity hash and the
sha256 of every copied file; ``tests/console/test_static.py`` checks the files against it,
so an edited or half-updated vendor directory fails the tests. The console itself never
reaches a registry or a CDN.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import subprocess
import tarfile
import tempfile
from dataclasses import dataclass
from pathlib import Path

from services.console.router import STATIC_DIR

VENDOR_DIR = STATIC_DIR / "vendor"
MANIFEST = VENDOR_DIR / "VENDORED.json"


@dataclass(frozen=True)
class Library:
    name: str
    version: str
    files: tuple[str, ...]
    """Paths inside the package (``package/`` prefix stripped)."""
    licence: str = "LICENSE"
    used_for: str = ""

    @property
    def directory(self) -> str:
        return f"{self.name}-{self.version}"


LIBRARIES = (Library("uplot", "1.6.32", ("dist/uPlot.esm.js", "dist/uPlot.min.css"), used_for="learning curves"),)


def sha256_file(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _pack(lib: Library, workdir: Path) -> tuple[Path, str]:
    done = subprocess.run(
        ["npm", "pack", "--json", f"{lib.name}@{lib.version}"],
        cwd=workdir,
        capture_output=True,
        text=True,
        check=True,
    )
    info = json.loads(done.stdout)[0]
    return workdir / str(info["filename"]), str(info["integrity"])


def vendor(lib: Library, workdir: Path) -> dict[str, object]:
    tarball, integrity = _pack(lib, workdir)
    out = VENDOR_DIR / lib.directory
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    files: dict[str, str] = {}
    with tarfile.open(tarball) as archive:
        for inner in (*lib.files, lib.licence):
            member = archive.extractfile(f"package/{inner}")
            if member is None:
                raise FileNotFoundError(f"{lib.name}@{lib.version} has no {inner}")
            target = out / Path(inner).name
            target.write_bytes(member.read())
            files[f"{lib.directory}/{target.name}"] = sha256_file(target)
    return {
        "name": lib.name,
        "version": lib.version,
        "npm_integrity": integrity,
        "licence": f"{lib.directory}/{Path(lib.licence).name}",
        "used_for": lib.used_for,
        "files": files,
    }


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        entries = [vendor(lib, Path(tmp)) for lib in LIBRARIES]
    MANIFEST.write_text(json.dumps({"command": "python -m services.console.vendor", "libraries": entries}, indent=2))
    print(f"wrote {MANIFEST.relative_to(STATIC_DIR.parent)}")


if __name__ == "__main__":
    main()
