"""`make run` / `make test` name every missing system tool with its install line, in seconds."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

from services.core import prerequisites
from services.core.settings import REPO_ROOT

SCRIPT = REPO_ROOT / "services" / "core" / "prerequisites.py"


def _path_without(bin_dir: Path, hidden: set[str]) -> str:
    """A PATH of one new directory linking every executable on the current PATH but ``hidden``."""
    bin_dir.mkdir()
    for directory in os.environ["PATH"].split(os.pathsep):
        if not os.path.isdir(directory):
            continue
        for entry in os.scandir(directory):
            link = bin_dir / entry.name
            if entry.name in hidden or link.exists() or not os.access(entry.path, os.X_OK):
                continue
            link.symlink_to(entry.path)
    return str(bin_dir)


def _check(command: str, path: str) -> tuple[subprocess.CompletedProcess[str], float]:
    start = time.monotonic()
    done = subprocess.run(
        [sys.executable, str(SCRIPT), command],
        env={"PATH": path, "HOME": os.environ.get("HOME", "/root")},
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    return done, time.monotonic() - start


def test_this_machine_has_every_prerequisite_of_make_test() -> None:
    done, _ = _check("test", os.environ["PATH"])
    assert done.returncode == 0, done.stderr


def test_each_missing_tool_is_named_with_its_install_line_in_seconds(tmp_path: Path) -> None:
    done, seconds = _check("test", _path_without(tmp_path / "bin", {"redis-server", "docker", "jq"}))
    assert done.returncode == 1
    assert seconds < 15
    named = {tool.name for tool in prerequisites.TOOLS if f"  - {tool.name}: " in done.stderr}
    assert named == {"redis-server 7", "docker CLI", "docker compose plugin", "jq"}
    for line in ("apt-get install -y redis-server", "apt-get install -y docker.io", "make compose-plugin"):
        assert line in done.stderr


def test_make_run_does_not_ask_for_the_test_only_tools(tmp_path: Path) -> None:
    done, _ = _check("run", _path_without(tmp_path / "no-docker", {"docker", "chromium", "chromium-browser"}))
    assert done.returncode == 0, done.stderr
    done, _ = _check("run", _path_without(tmp_path / "no-redis", {"redis-server"}))
    assert done.returncode == 1 and "apt-get install -y redis-server" in done.stderr


def test_the_readme_table_is_generated_from_the_list() -> None:
    text = prerequisites.README.read_text(encoding="utf-8")
    assert prerequisites.updated(text) == text, "run: python3 services/core/prerequisites.py --docs"
    for tool in prerequisites.TOOLS:
        assert tool.install in text
