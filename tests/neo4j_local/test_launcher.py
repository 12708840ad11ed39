"""The local Neo4j launcher, against a real second JVM on a free port with its own var dir."""

from __future__ import annotations

import os
import socket
import stat
import uuid
from pathlib import Path

import pytest
from neo4j import GraphDatabase

from services.core.settings import Settings
from services.neo4j_local import Neo4jLauncherError, launcher
from tests.conftest import TEST_NEO4J_HEAP


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        port: int = sock.getsockname()[1]
        return port


def _settings(tmp_path: Path, port: int) -> Settings:
    return Settings(
        env="test",
        var_dir=tmp_path,
        neo4j_bolt_host="127.0.0.1",
        neo4j_bolt_port=port,
        neo4j_uri=f"bolt://127.0.0.1:{port}",
        neo4j_database="neo4j",
        neo4j_start_timeout_s=240.0,
        neo4j_heap=TEST_NEO4J_HEAP,
    )


def _count_probes(settings: Settings, token: str) -> int:
    with GraphDatabase.driver(launcher.bolt_uri(settings), auth=settings.neo4j_auth()) as driver:
        records, _, _ = driver.execute_query(
            "MATCH (p:LauncherProbe {token: $token}) RETURN count(p) AS n",
            token=token,
            database_=settings.neo4j_database,
        )
        return int(records[0]["n"])


@pytest.mark.slow
def test_start_write_sigterm_restart_keeps_data(tmp_path: Path) -> None:
    settings = _settings(tmp_path, _free_port())
    token = uuid.uuid4().hex
    pid = launcher.start(settings)
    try:
        assert launcher.start(settings) == pid, "start must be idempotent"
        st = launcher.status(settings)
        assert st.running and st.answering and st.pid == pid
        assert st.bolt_uri == f"bolt://127.0.0.1:{settings.neo4j_bolt_port}"
        assert launcher.pid_file(settings).read_text().strip() == str(pid)

        with GraphDatabase.driver(st.bolt_uri, auth=settings.neo4j_auth()) as driver:
            summary = driver.execute_query(
                "UNWIND range(1, 3) AS i CREATE (:LauncherProbe {token: $token, i: i})",
                token=token,
                database_=settings.neo4j_database,
            ).summary
            assert summary.counters.nodes_created == 3
        assert _count_probes(settings, token) == 3

        assert launcher.stop(settings, timeout_s=60) is True
        with pytest.raises(ProcessLookupError):
            os.kill(pid, 0)
        assert not launcher.pid_file(settings).exists()
        st = launcher.status(settings)
        assert not st.running and not st.answering
        log = launcher.log_file(settings).read_text(encoding="utf-8")
        assert "SHUTDOWN COMPLETE (clean)" in log
        assert f"pid {pid} exited with status 0" in log, "SIGTERM must end in exit status 0"
        assert "SIGKILL" not in log
        assert launcher.stop(settings) is False, "stopping a stopped instance is a no-op"

        # Everything stays inside the var dir.
        assert (tmp_path / "neo4j" / "data" / "databases" / "neo4j").is_dir()
        assert (tmp_path / "neo4j" / "data" / "logs" / "debug.log").is_file()

        pid2 = launcher.start(settings)
        assert pid2 != pid
        assert _count_probes(settings, token) == 3, "data written before SIGTERM must survive"
        debug_log = (tmp_path / "neo4j" / "data" / "logs" / "debug.log").read_text("utf-8")
        # After a SIGKILL, Neo4j logs "Transaction logs recovery is required" and "Recovery
        # completed" on the next start; a clean shutdown checkpointed, so neither appears.
        assert "recovery is required" not in debug_log, "a clean shutdown needs no recovery"
        assert "Recovery completed" not in debug_log
    finally:
        launcher.stop(settings, timeout_s=60)


def test_ensure_built_without_java_on_path(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    empty = tmp_path / "empty-bin"
    empty.mkdir()
    monkeypatch.setenv("PATH", str(empty))
    with pytest.raises(Neo4jLauncherError, match=r"`java` was not found on PATH"):
        launcher.ensure_built(_settings(tmp_path, 7687))


def test_ensure_built_rejects_old_java(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    bin_dir = tmp_path / "old-java-bin"
    bin_dir.mkdir()
    java = bin_dir / "java"
    java.write_text("#!/bin/sh\necho 'openjdk version \"11.0.20\" 2023-07-18' >&2\n", encoding="utf-8")
    java.chmod(java.stat().st_mode | stat.S_IXUSR)
    monkeypatch.setenv("PATH", str(bin_dir))
    with pytest.raises(Neo4jLauncherError, match=r"Java 11; Neo4j 5.26 needs Java 17"):
        launcher.ensure_built(_settings(tmp_path, 7687))


def test_start_refuses_a_port_held_by_someone_else(tmp_path: Path) -> None:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        sock.listen(1)
        settings = _settings(tmp_path, sock.getsockname()[1])
        with pytest.raises(Neo4jLauncherError, match="already in use"):
            launcher.start(settings)
    assert not launcher.pid_file(settings).exists()


def test_the_heap_is_the_setting(tmp_path: Path) -> None:
    """``IKG_NEO4J_HEAP`` sizes the JVM both ways (a fixed heap, no resizing pauses)."""
    command = launcher._command("java", _settings(tmp_path, 7687).model_copy(update={"neo4j_heap": "1536m"}))
    assert command[1:3] == ["-Xms1536m", "-Xmx1536m"]
    assert not [flag for flag in command[3:] if flag.startswith(("-Xms", "-Xmx"))]
