"""The local Neo4j runs with authentication, on loopback only unless allowed."""

from __future__ import annotations

import stat
from pathlib import Path

import neo4j
import pytest
from neo4j.exceptions import AuthError

from services.core.settings import Settings
from services.neo4j_local import Neo4jLauncherError, launcher


def test_password_is_generated_once_with_mode_0600(tmp_path: Path) -> None:
    settings = Settings(env="test", var_dir=tmp_path)
    first = launcher.ensure_password(settings)
    assert len(first) >= 24
    assert stat.S_IMODE(settings.neo4j_password_file.stat().st_mode) == 0o600
    assert launcher.ensure_password(settings) == first
    assert settings.neo4j_auth() == ("neo4j", first)
    explicit = Settings(env="test", var_dir=tmp_path, neo4j_password="from-the-environment")
    assert launcher.ensure_password(explicit) == "from-the-environment"


def test_a_non_loopback_bind_needs_an_explicit_setting(tmp_path: Path) -> None:
    settings = Settings(env="test", var_dir=tmp_path, neo4j_bolt_host="0.0.0.0", neo4j_bolt_port=1)
    with pytest.raises(Neo4jLauncherError, match="IKG_NEO4J_ALLOW_REMOTE"):
        launcher.start(settings)
    assert not launcher.pid_file(settings).exists()


def test_the_test_neo4j_refuses_a_wrong_password(neo4j_settings: Settings, sync_driver: neo4j.Driver) -> None:
    sync_driver.verify_connectivity()
    with neo4j.GraphDatabase.driver(neo4j_settings.neo4j_uri, auth=("neo4j", "not-the-password")) as wrong:
        with pytest.raises(AuthError):
            wrong.verify_connectivity()
    records, _, _ = sync_driver.execute_query("SHOW SETTINGS YIELD name, value WHERE name = 'db.transaction.timeout'")
    assert records[0]["value"] not in ("0", "0s", "PT0S")
