"""Build, start, stop and inspect the local embedded Neo4j (``io.ikg.neo4j.Launcher``).

Layout under ``settings.neo4j_dir`` (``var/neo4j`` by default)::

    neo4j.pid        pid of the running launcher JVM
    launcher.log     the JVM's stdout+stderr (READY line, user log, shutdown messages)
    launcher.log.1   the previous run's log
    data/            everything Neo4j writes: databases/, transactions/, logs/debug.log, tmp/

The JVM is started detached (own session), so it outlives the ``ikg neo4j start`` process.
"""

from __future__ import annotations

import contextlib
import fcntl
import functools
import ipaddress
import math
import os
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

from neo4j import GraphDatabase
from neo4j.exceptions import DriverError, Neo4jError

from services.core.settings import Settings

PROJECT_DIR = Path(__file__).resolve().parent
"""The Maven project (``pom.xml``, ``src/main/java``)."""
POM = PROJECT_DIR / "pom.xml"
SOURCES = PROJECT_DIR / "src"
TARGET = PROJECT_DIR / "target"
CLASSES = TARGET / "classes"
LIB = TARGET / "lib"
BUILD_STAMP = TARGET / ".ikg-build-ok"
MAIN_CLASS = "io.ikg.neo4j.Launcher"
MIN_JAVA = 17
PAGE_CACHE = "512m"

JVM_FLAGS: tuple[str, ...] = (
    # G1 is the collector Neo4j is tuned and supported on.
    "-XX:+UseG1GC",
    # Size GC threads, the common ForkJoin pool and Netty's event loops for the 2 cores we have,
    # whatever the container/cgroup reports.
    "-XX:ActiveProcessorCount=2",
    # After an OOM the DBMS state is undefined: die, and let the next start recover from the
    # transaction log, rather than limp on.
    "-XX:+ExitOnOutOfMemoryError",
    "-XX:-OmitStackTraceInFastThrow",
    # No /tmp/hsperfdata_<user> file: the launcher writes nothing outside its own directory.
    "-XX:-UsePerfData",
    # Without these Neo4j falls back to slower paths and warns in debug.log: the page cache
    # cannot reach DirectByteBuffer internals, and native fadvise/preallocation of transaction
    # logs fails with "Incorrect file descriptor".
    "--add-opens=java.base/java.nio=ALL-UNNAMED",
    "--add-opens=java.base/java.io=ALL-UNNAMED",
    "--add-opens=java.base/sun.nio.ch=ALL-UNNAMED",
    "-Dio.netty.tryReflectionSetAccessible=true",
    "-Dlog4j2.disable.jmx=true",
    "-Dfile.encoding=UTF-8",
)

_MVN_OFFLINE_TIMEOUT_S = 600.0
_MVN_ONLINE_TIMEOUT_S = 1800.0
_PROBE_TIMEOUT_S = 2.0

_children: dict[int, subprocess.Popen[bytes]] = {}
"""JVMs started by this Python process, so they can be reaped (no zombies) and their status read."""


class Neo4jLauncherError(RuntimeError):
    """Building, starting or stopping the local Neo4j failed; the message says why."""


@dataclass(frozen=True)
class Neo4jStatus:
    running: bool
    """A launcher JVM for this var dir is alive (per the pid file)."""
    pid: int | None
    bolt_uri: str
    answering: bool
    """Bolt at ``bolt_uri`` answered ``RETURN 1`` (whoever serves it)."""


# --------------------------------------------------------------------------------------- paths


def data_dir(settings: Settings) -> Path:
    return settings.neo4j_dir.resolve() / "data"


def pid_file(settings: Settings) -> Path:
    return settings.neo4j_dir / "neo4j.pid"


def log_file(settings: Settings) -> Path:
    return settings.neo4j_dir / "launcher.log"


def bolt_uri(settings: Settings) -> str:
    host = settings.neo4j_bolt_host
    if ":" in host and not host.startswith("["):
        host = f"[{host}]"
    return f"bolt://{host}:{settings.neo4j_bolt_port}"


def classpath() -> str:
    return f"{CLASSES}{os.pathsep}{LIB}{os.sep}*"


# --------------------------------------------------------------------------------------- build


def _which(tool: str, why: str) -> str:
    path = shutil.which(tool)
    if path is None:
        raise Neo4jLauncherError(
            f"`{tool}` was not found on PATH; it is needed {why}. "
            f"Install it (e.g. `apt-get install {_APT_HINTS.get(tool, tool)}`) or fix PATH."
        )
    return path


_APT_HINTS = {"java": "openjdk-17-jdk-headless", "mvn": "maven"}


@functools.lru_cache(maxsize=8)
def _java_major(java: str) -> int:
    try:
        out = subprocess.run([java, "-version"], capture_output=True, text=True, timeout=60, check=False)
    except OSError as exc:
        raise Neo4jLauncherError(f"could not run `{java} -version`: {exc}") from exc
    text = out.stderr + out.stdout
    match = re.search(r'version "(\d+)(?:\.(\d+))?', text)
    if match is None:
        raise Neo4jLauncherError(f"could not read the Java version from `{java} -version`: {text!r}")
    major = int(match.group(1))
    if major == 1 and match.group(2) is not None:  # 1.8 -> 8
        major = int(match.group(2))
    return major


def require_java() -> str:
    """Path of a ``java`` >= 17 on PATH, or a :class:`Neo4jLauncherError` saying what is wrong."""
    java = _which("java", "to run the embedded Neo4j 5.26 (Java 17 or newer)")
    major = _java_major(java)
    if major < MIN_JAVA:
        raise Neo4jLauncherError(
            f"`{java}` is Java {major}; Neo4j 5.26 needs Java {MIN_JAVA} or newer. Put a JDK 17+ first on PATH."
        )
    return java


def _neo4j_version() -> str:
    match = re.search(r"<neo4j\.version>([^<]+)</neo4j\.version>", POM.read_text(encoding="utf-8"))
    if match is None:  # pragma: no cover - the pom is ours
        raise Neo4jLauncherError(f"{POM} has no <neo4j.version> property")
    return match.group(1).strip()


def _newest_input_mtime() -> float:
    newest = POM.stat().st_mtime
    for path in SOURCES.rglob("*"):
        if path.is_file():
            newest = max(newest, path.stat().st_mtime)
    return newest


def is_built() -> bool:
    """The launcher classes and dependency jars exist and are newer than the pom and sources."""
    if not (BUILD_STAMP.is_file() and (CLASSES / "io/ikg/neo4j/Launcher.class").is_file()):
        return False
    if not (LIB / f"neo4j-{_neo4j_version()}.jar").is_file():
        return False
    return BUILD_STAMP.stat().st_mtime >= _newest_input_mtime()


def _m2_has_neo4j() -> bool:
    version = _neo4j_version()
    repo = Path.home() / ".m2" / "repository" / "org" / "neo4j" / "neo4j" / version
    return (repo / f"neo4j-{version}.jar").is_file()


@contextlib.contextmanager
def _file_lock(path: Path) -> Iterator[None]:
    """An exclusive advisory lock, held across processes for the duration of the block."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("a") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


def _run_mvn(mvn: str, *, offline: bool) -> subprocess.CompletedProcess[str]:
    cmd = [mvn, "-q", "-B", *(["-o"] if offline else []), "-f", str(POM), "package"]
    timeout = _MVN_OFFLINE_TIMEOUT_S if offline else _MVN_ONLINE_TIMEOUT_S
    try:
        return subprocess.run(
            cmd,
            cwd=PROJECT_DIR,
            capture_output=True,
            text=True,
            timeout=timeout,
            check=False,
            stdin=subprocess.DEVNULL,
        )
    except subprocess.TimeoutExpired as exc:
        raise Neo4jLauncherError(f"`{' '.join(cmd)}` did not finish within {timeout:.0f}s") from exc


def ensure_built(settings: Settings) -> Path:
    """Build the launcher with Maven unless its output is up to date; return the target dir.

    Tries ``mvn -o`` first when ~/.m2 already holds the Neo4j jars, then falls back to an online
    build (the first build downloads ~170 MB into ~/.m2).
    """
    del settings  # the build does not depend on runtime settings; kept for a uniform API
    require_java()
    if is_built():
        return TARGET
    TARGET.mkdir(parents=True, exist_ok=True)
    with _file_lock(TARGET / ".build.lock"):
        if is_built():  # built by a concurrent caller while we waited for the lock
            return TARGET
        mvn = _which("mvn", "to build the Neo4j launcher (Maven 3.8+)")
        result: subprocess.CompletedProcess[str] | None = None
        if _m2_has_neo4j():
            result = _run_mvn(mvn, offline=True)
        if result is None or result.returncode != 0:
            result = _run_mvn(mvn, offline=False)
        if result.returncode != 0:
            output = (result.stdout + result.stderr).strip().splitlines()
            tail = "\n".join(output[-40:])
            raise Neo4jLauncherError(f"`mvn package` failed for {POM} (exit {result.returncode}):\n{tail}")
        BUILD_STAMP.write_text(datetime.now(UTC).isoformat() + "\n", encoding="utf-8")
    return TARGET


# ------------------------------------------------------------------------------------ process


def _proc_state(pid: int) -> str | None:
    """The /proc state letter of ``pid`` (``Z`` for a zombie), or None if it does not exist."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text(encoding="utf-8", errors="replace")
    except FileNotFoundError:
        return None
    except OSError:
        return "?"
    # "pid (comm) S ..." - comm may contain spaces and parentheses, so split at the last ")".
    rest = stat.rpartition(")")[2].split()
    return rest[0] if rest else "?"


def _reap(pid: int) -> None:
    proc = _children.get(pid)
    if proc is not None:
        proc.poll()
        return
    with contextlib.suppress(ChildProcessError, OSError):
        os.waitpid(pid, os.WNOHANG)


def _pid_alive(pid: int) -> bool:
    _reap(pid)
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return _proc_state(pid) not in (None, "Z", "X")


def _is_our_launcher(pid: int, settings: Settings) -> bool:
    """Guards against pid reuse: the process must be the launcher for this data dir."""
    try:
        raw = Path(f"/proc/{pid}/cmdline").read_bytes()
    except FileNotFoundError:
        return False
    except OSError:
        return True  # no /proc access: trust the pid file
    args = raw.decode("utf-8", errors="replace").split("\0")
    if MAIN_CLASS not in args:
        return False
    try:
        return args[args.index("--data-dir") + 1] == str(data_dir(settings))
    except (ValueError, IndexError):
        return False


def _read_pid(settings: Settings) -> int | None:
    try:
        text = pid_file(settings).read_text(encoding="utf-8").strip()
    except FileNotFoundError:
        return None
    return int(text) if text.isdigit() else None


def _running_pid(settings: Settings) -> int | None:
    pid = _read_pid(settings)
    if pid is None or not _pid_alive(pid) or not _is_our_launcher(pid, settings):
        return None
    return pid


def _port_open(host: str, port: int, timeout_s: float = 1.0) -> bool:
    try:
        with socket.create_connection((host, port), timeout=timeout_s):
            return True
    except OSError:
        return False


def _bolt_answers(settings: Settings, timeout_s: float = _PROBE_TIMEOUT_S) -> bool:
    """True if Bolt on the configured host/port runs ``RETURN 1`` for us."""
    if not _port_open(settings.neo4j_bolt_host, settings.neo4j_bolt_port, timeout_s):
        return False
    try:
        with GraphDatabase.driver(
            bolt_uri(settings),
            auth=settings.neo4j_auth(),
            connection_timeout=timeout_s,
            connection_acquisition_timeout=timeout_s,
            max_transaction_retry_time=0,
        ) as driver:
            driver.verify_connectivity()
            records, _, _ = driver.execute_query("RETURN 1 AS one", database_=settings.neo4j_database)
            return bool(records) and records[0]["one"] == 1
    except (DriverError, Neo4jError, OSError):
        return False


def _log_tail(settings: Settings, lines: int = 30) -> str:
    try:
        text = log_file(settings).read_text(encoding="utf-8", errors="replace")
    except FileNotFoundError:
        return "(no launcher.log)"
    return "\n".join(text.rstrip().splitlines()[-lines:])


def _append_log(settings: Settings, message: str) -> None:
    with contextlib.suppress(OSError), log_file(settings).open("a", encoding="utf-8") as log:
        log.write(f"launcher.py {datetime.now(UTC).isoformat()} {message}\n")


def _wait_exit(pid: int, timeout_s: float) -> bool:
    proc = _children.get(pid)
    if proc is not None:
        try:
            proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            return False
        return True
    deadline = time.monotonic() + timeout_s
    while _pid_alive(pid):
        if time.monotonic() > deadline:
            return False
        time.sleep(0.1)
    return True


def _printed_ready(settings: Settings) -> bool:
    try:
        return "\nREADY bolt://" in log_file(settings).read_text(encoding="utf-8", errors="replace")
    except FileNotFoundError:
        return False


def _wait_until_answering(settings: Settings, pid: int, proc: subprocess.Popen[bytes] | None) -> None:
    deadline = time.monotonic() + settings.neo4j_start_timeout_s
    uri = bolt_uri(settings)
    while True:
        code = proc.poll() if proc is not None else None
        if code is not None or (proc is None and not _pid_alive(pid)):
            how = f"exited with status {code}" if code is not None else "died"
            raise Neo4jLauncherError(
                f"Neo4j launcher (pid {pid}) {how} before {uri} answered. "
                f"Tail of {log_file(settings)}:\n{_log_tail(settings)}"
            )
        # Probe only once the JVM printed READY (after it set the password): earlier probes
        # would fail authentication, and enough failures lock the user out for a while.
        if _printed_ready(settings) and _bolt_answers(settings):
            return
        if time.monotonic() > deadline:
            raise Neo4jLauncherError(
                f"Neo4j (pid {pid}) did not answer on {uri} within "
                f"{settings.neo4j_start_timeout_s:.0f}s (IKG_NEO4J_START_TIMEOUT_S). "
                f"Tail of {log_file(settings)}:\n{_log_tail(settings)}"
            )
        time.sleep(0.5)


def ensure_password(settings: Settings) -> str:
    """``IKG_NEO4J_PASSWORD`` if set; otherwise the password generated on the first start and
    kept in ``<var_dir>/neo4j/password``, readable by this user only (mode 0600)."""
    if settings.neo4j_password is not None:
        return settings.neo4j_password.get_secret_value()
    path = settings.neo4j_password_file
    path.parent.mkdir(parents=True, exist_ok=True)
    with contextlib.suppress(FileExistsError):
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        with os.fdopen(fd, "w", encoding="utf-8") as out:
            out.write(secrets.token_urlsafe(24) + "\n")
    return path.read_text(encoding="utf-8").strip()


def _is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def _command(java: str, settings: Settings) -> list[str]:
    data = data_dir(settings)
    return [
        java,
        # Heap: Bolt buffers, query plans and transaction state (ON_HEAP by default, with
        # Neo4j's transaction memory pool capped at a fraction of this heap). Ingesting the
        # 400k items of bench_ingest_throughput's graph, G1 spent about 4 CPU-s in young
        # collections with a 1 GiB heap and under 1 s with 4 GiB, and the ingest ran ~15 %
        # faster (A/B in one run). A fixed size (IKG_NEO4J_HEAP): no resizing pauses.
        f"-Xms{settings.neo4j_heap}",
        f"-Xmx{settings.neo4j_heap}",
        *JVM_FLAGS,
        f"-XX:ErrorFile={settings.neo4j_dir.resolve()}/hs_err_pid%p.log",
        f"-Djava.io.tmpdir={data / 'tmp'}",
        "-cp",
        classpath(),
        MAIN_CLASS,
        "--data-dir",
        str(data),
        "--bolt-host",
        settings.neo4j_bolt_host,
        "--bolt-port",
        str(settings.neo4j_bolt_port),
        "--page-cache",
        PAGE_CACHE,
        "--tx-timeout-s",
        str(math.ceil(settings.neo4j_server_tx_timeout_s)),
    ]


def start(settings: Settings, *, wait: bool = True) -> int:
    """Start the local Neo4j unless it runs already; return the launcher JVM's pid.

    With ``wait`` (the default) return only once Bolt answers ``RETURN 1``; raise
    :class:`Neo4jLauncherError` with the tail of launcher.log if the JVM dies first or
    ``settings.neo4j_start_timeout_s`` passes (a JVM started by this call is then stopped).
    """
    neo4j_dir = settings.neo4j_dir
    neo4j_dir.mkdir(parents=True, exist_ok=True)
    with _file_lock(neo4j_dir / ".launcher.lock"):
        pid = _running_pid(settings)
        if pid is not None:
            if wait:
                _wait_until_answering(settings, pid, _children.get(pid))
            return pid
        pid_file(settings).unlink(missing_ok=True)
        host, port = settings.neo4j_bolt_host, settings.neo4j_bolt_port
        if not _is_loopback(host) and not settings.neo4j_allow_remote:
            raise Neo4jLauncherError(
                f"IKG_NEO4J_BOLT_HOST={host} is not a loopback address; set IKG_NEO4J_ALLOW_REMOTE=true "
                "to let other machines reach this Neo4j"
            )
        if _port_open(host, port):
            raise Neo4jLauncherError(
                f"{host}:{port} is already in use by a process this launcher did not start "
                f"(no live pid in {pid_file(settings)}). Stop it, or pick another port with "
                "IKG_NEO4J_BOLT_PORT."
            )
        ensure_built(settings)
        java = require_java()
        (data_dir(settings) / "tmp").mkdir(parents=True, exist_ok=True)
        log = log_file(settings)
        if log.exists():
            log.replace(log.with_name(log.name + ".1"))
        cmd = _command(java, settings)
        # The password goes to the JVM through its environment, never its command line.
        env = {**os.environ, "IKG_NEO4J_USER": settings.neo4j_user, "IKG_NEO4J_PASSWORD": ensure_password(settings)}
        with log.open("ab") as out:
            out.write(f"launcher.py {datetime.now(UTC).isoformat()} exec: {' '.join(cmd)}\n".encode())
            out.flush()
            try:
                proc = subprocess.Popen(
                    cmd,
                    stdin=subprocess.DEVNULL,
                    stdout=out,
                    stderr=subprocess.STDOUT,
                    cwd=neo4j_dir,
                    env=env,
                    start_new_session=True,  # detached: survives the CLI, no SIGINT from a tty
                    close_fds=True,
                )
            except OSError as exc:
                raise Neo4jLauncherError(f"could not start `{java}`: {exc}") from exc
        _children[proc.pid] = proc
        pid_file(settings).write_text(f"{proc.pid}\n", encoding="utf-8")
        if wait:
            try:
                _wait_until_answering(settings, proc.pid, proc)
            except Neo4jLauncherError:
                if proc.poll() is None:
                    _terminate(settings, proc.pid, timeout_s=30.0)
                pid_file(settings).unlink(missing_ok=True)
                raise
        return proc.pid


def _terminate(settings: Settings, pid: int, timeout_s: float) -> bool:
    """SIGTERM, wait, then SIGKILL. True if the process went down on SIGTERM."""
    with contextlib.suppress(ProcessLookupError):
        os.kill(pid, signal.SIGTERM)
    clean = _wait_exit(pid, timeout_s)
    if not clean:
        _append_log(settings, f"pid {pid} still alive {timeout_s:.0f}s after SIGTERM: SIGKILL")
        print(
            f"warning: Neo4j (pid {pid}) ignored SIGTERM for {timeout_s:.0f}s; sent SIGKILL",
            file=sys.stderr,
        )
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signal.SIGKILL)
        if not _wait_exit(pid, 30.0):
            raise Neo4jLauncherError(f"Neo4j (pid {pid}) survived SIGKILL")
    proc = _children.pop(pid, None)
    if proc is not None:
        _append_log(settings, f"pid {pid} exited with status {proc.returncode}")
    return clean


def stop(settings: Settings, timeout_s: float = 60) -> bool:
    """Stop the local Neo4j: SIGTERM (clean shutdown), then SIGKILL after ``timeout_s``.

    Returns True if a running instance was stopped, False if none was running. Removes the
    pid file either way.
    """
    settings.neo4j_dir.mkdir(parents=True, exist_ok=True)
    with _file_lock(settings.neo4j_dir / ".launcher.lock"):
        pid = _running_pid(settings)
        if pid is None:
            pid_file(settings).unlink(missing_ok=True)
            return False
        _terminate(settings, pid, timeout_s)
        pid_file(settings).unlink(missing_ok=True)
        return True


def status(settings: Settings) -> Neo4jStatus:
    pid = _running_pid(settings)
    return Neo4jStatus(
        running=pid is not None,
        pid=pid,
        bolt_uri=bolt_uri(settings),
        answering=_bolt_answers(settings),
    )
