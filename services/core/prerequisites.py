"""The system tools `make run` and `make test` need, each with the line that installs it.

One list, three uses: `make run` and `make test` run this file first (with the system
``python3``, before the virtual environment exists, so it imports nothing but the
standard library) and stop within seconds naming every missing tool with its install
line; the README's prerequisites table is generated from it
(``python3 services/core/prerequisites.py --docs``; a test checks it is current).

    python3 services/core/prerequisites.py run|test     # exit 1 naming what is missing
    python3 services/core/prerequisites.py --docs [--check]
"""

from __future__ import annotations

import ctypes.util
import re
import shutil
import subprocess
import sys
import sysconfig
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

README = Path(__file__).resolve().parents[2] / "README.md"
START, END = "<!-- prerequisites -->", "<!-- /prerequisites -->"
_PROBE_TIMEOUT_S = 10.0


def _output(*command: str) -> str | None:
    """stdout + stderr of a quick probe, or None if it is missing or fails."""
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=_PROBE_TIMEOUT_S, check=False)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return done.stdout + done.stderr if done.returncode == 0 else None


def _version_at_least(text: str | None, pattern: str, minimum: tuple[int, ...]) -> bool:
    match = re.search(pattern, text or "")
    return match is not None and tuple(int(g) for g in match.groups()) >= minimum


def _on_path(tool: str) -> Callable[[], bool]:
    return lambda: shutil.which(tool) is not None


def _jdk17() -> bool:
    # `java -version` prints `openjdk version "17.0.15"` (or `"1.8.0_x"` for Java 8) on stderr
    return shutil.which("javac") is not None and _version_at_least(
        _output("java", "-version"), r'version "(\d+)', (17,)
    )


def _maven() -> bool:
    return _version_at_least(_output("mvn", "-v"), r"Apache Maven (\d+)\.(\d+)", (3, 8))


def _python311() -> bool:
    return sys.version_info >= (3, 11)


def _uv() -> bool:
    """uv itself, or a pip that `make install` may install it with (not a PEP 668 system Python)."""
    if shutil.which("uv") is not None:
        return True
    managed = Path(sysconfig.get_path("stdlib")) / "EXTERNALLY-MANAGED"
    in_venv = sys.prefix != sys.base_prefix
    return (in_venv or not managed.exists()) and _output(sys.executable, "-m", "pip", "--version") is not None


def _chromium() -> bool:
    return shutil.which("chromium") is not None or shutil.which("chromium-browser") is not None


def _egl() -> bool:
    return ctypes.util.find_library("EGL") is not None


def _compose_plugin() -> bool:
    return shutil.which("docker") is not None and _output("docker", "compose", "version") is not None


@dataclass(frozen=True)
class Tool:
    name: str
    needed_by: str
    install: str
    present: Callable[[], bool]
    for_run: bool  # False: only `make test` needs it


TOOLS: tuple[Tool, ...] = (
    Tool("GNU make", "`make run`, `make test`", "`apt-get install -y make`", _on_path("make"), True),
    Tool("curl", "the examples (and their test)", "`apt-get install -y curl`", _on_path("curl"), True),
    Tool("jq", "the examples (and their test)", "`apt-get install -y jq`", _on_path("jq"), True),
    Tool("Python 3.11+", "everything", "`apt-get install -y python3 python3-venv`", _python311, True),
    Tool("uv 0.13.8", "`make install` (the locked environment)",
         "`apt-get install -y pipx && pipx install uv==0.13.8` (where `pip install` works, `make` does it)",
         _uv, True),
    Tool("JDK 17+", "the local Neo4j", "`apt-get install -y openjdk-17-jdk-headless`", _jdk17, True),
    Tool("Maven 3.8+", "the local Neo4j (its jars come from Maven Central on the first start)",
         "`apt-get install -y maven`", _maven, True),
    Tool("redis-server 7", "the job queue", "`apt-get install -y redis-server`", _on_path("redis-server"), True),
    Tool("Chromium", "`make test` (`/docs` and `/redoc` render offline)", "`apt-get install -y chromium`",
         _chromium, False),
    Tool("EGL", "`make test` (offscreen MuJoCo rendering)", "`apt-get install -y libegl1 libegl-mesa0`", _egl,
         False),
    Tool("docker CLI", "`make test` (`docker compose config`; no engine is started)",
         "`apt-get install -y docker.io`", _on_path("docker"), False),
    Tool("docker compose plugin", "`make test` (`docker compose config`)",
         "`make compose-plugin` (builds it with Go 1.26+)", _compose_plugin, False),
)  # fmt: skip


def missing(command: str) -> list[Tool]:
    """The tools ``make <command>`` needs that this machine lacks."""
    return [tool for tool in TOOLS if (tool.for_run or command == "test") and not tool.present()]


def render() -> str:
    rows = ["| Tool | Needed by | Install |", "|---|---|---|"]
    rows += [f"| {tool.name} | {tool.needed_by} | {tool.install} |" for tool in TOOLS]
    return "\n".join(rows)


def updated(text: str) -> str:
    head, start, rest = text.partition(START)
    _, end, tail = rest.partition(END)
    if not start or not end:
        raise ValueError(f"README.md has no {START} ... {END} block")
    return f"{head}{START}\n{render()}\n{END}{tail}"


def _docs(check: bool) -> int:
    text = README.read_text(encoding="utf-8")
    new = updated(text)
    if check:
        if new != text:
            print(
                "README.md prerequisites are stale; run python3 services/core/prerequisites.py --docs", file=sys.stderr
            )
            return 1
        return 0
    README.write_text(new, encoding="utf-8")
    return 0


def main(argv: list[str]) -> int:
    if argv[:1] == ["--docs"]:
        return _docs("--check" in argv)
    if len(argv) != 1 or argv[0] not in ("run", "test"):
        print(__doc__, file=sys.stderr)
        return 2
    lacking = missing(argv[0])
    if not lacking:
        return 0
    print(f"make {argv[0]}: {len(lacking)} missing prerequisite(s); install each, then run it again:", file=sys.stderr)
    for tool in lacking:
        plain = tool.install.replace("`", "")
        print(f"  - {tool.name}: {plain}    [needed by {tool.needed_by.replace('`', '')}]", file=sys.stderr)
    return 1


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
