"""Findings of the trust-boundary review on deployment (OWASP API8, security
misconfiguration): compose defaulted to ``IKG_ENV=dev`` with a sample Neo4j password,
Redis had no password (anyone who reached it could publish tasks), Flower had no
authentication, and prod mode accepted API keys of any length.

``docker compose config`` runs for real (the compose CLI, no engine); the Redis command
of the compose file runs with the local ``redis-server``."""

from __future__ import annotations

import os
import re
import shutil
import socket
import subprocess
import time
from pathlib import Path
from typing import Any
from urllib.parse import urlparse

import pytest
import redis
from pydantic import ValidationError

from services.core.settings import MIN_API_KEY_CHARS, REPO_ROOT, Settings
from tests.test_compose import COMPOSE_FILE, DOCKERIGNORE, SECRETS, docker_compose_config, run_compose


@pytest.fixture(scope="module")
def resolved() -> dict[str, Any]:
    return docker_compose_config("--profile", "flower")


def test_compose_has_no_sample_secret_and_names_each_missing_one() -> None:
    nothing = run_compose(env={})
    assert nothing.returncode != 0
    for name in SECRETS:
        assert f"required variable {name} is missing a value" in nothing.stderr, name
        one_missing = run_compose("--profile", "flower", env={k: v for k, v in SECRETS.items() if k != name})
        assert one_missing.returncode != 0 and f"required variable {name} is missing" in one_missing.stderr
    text = COMPOSE_FILE.read_text(encoding="utf-8")
    for name in SECRETS:
        assert not re.search(rf"\$\{{{name}:?-", text), f"{name} must have no default in the compose file"


def test_the_stack_runs_in_prod_mode_which_the_settings_accept(resolved: dict[str, Any]) -> None:
    for name in ("api", "worker"):
        env = resolved["services"][name]["environment"]
        assert env["IKG_ENV"] == "prod"
        given = {k.removeprefix("IKG_").lower(): v for k, v in env.items() if k.startswith("IKG_")}
        Settings(**given)  # the prod checks pass: long keys, a real Neo4j password, Redis with a password
        short = {**given, "api_keys": "short-key:write"}
        with pytest.raises(ValidationError, match=f"shorter than {MIN_API_KEY_CHARS}"):
            Settings(**short)


def test_redis_requires_its_password_and_every_client_carries_it(resolved: dict[str, Any], tmp_path: Path) -> None:
    password = SECRETS["IKG_REDIS_PASSWORD"]
    redis_service = resolved["services"]["redis"]
    assert redis_service["environment"]["REDISCLI_AUTH"] == password  # what the healthcheck's redis-cli uses
    assert password not in " ".join(redis_service["command"]), "not on a command line `ps` shows"
    services = resolved["services"]
    urls = [services[n]["environment"]["IKG_REDIS_URL"] for n in ("api", "worker")]
    urls.append(services["flower"]["environment"]["CELERY_BROKER_URL"])
    for url in urls:
        assert urlparse(url).password == password and urlparse(url).hostname == "redis"
    # The container's command for real, with the local redis-server on a free port.
    command = redis_service["command"][-1]
    assert command.endswith("exec redis-server /tmp/redis.conf")
    port = _free_port()
    script = command.replace("$$", "$").replace("/tmp/redis.conf", str(tmp_path / "redis.conf"))
    script += f" --port {port} --dir {tmp_path}"
    if shutil.which("redis-server") is None:
        pytest.fail("redis-server is not installed (apt-get install -y redis-server)")
    proc = subprocess.Popen(
        ["sh", "-c", script], env={**os.environ, "REDISCLI_AUTH": password}, stdout=subprocess.DEVNULL
    )
    try:
        _wait_for_port(port)
        with pytest.raises(redis.AuthenticationError):
            redis.Redis(port=port, socket_timeout=5).ping()
        assert redis.Redis(port=port, password=password, socket_timeout=5).ping()
    finally:
        proc.terminate()
        proc.wait(timeout=20)


def test_flower_is_behind_basic_auth(resolved: dict[str, Any]) -> None:
    flower = resolved["services"]["flower"]
    assert flower["environment"]["FLOWER_BASIC_AUTH"] == f"ikg:{SECRETS['IKG_FLOWER_PASSWORD']}"
    assert SECRETS["IKG_REDIS_PASSWORD"] not in " ".join(flower["command"]), "the broker URL is not on its command line"
    assert "127.0.0.1:5555" in " ".join(f"{p['host_ip']}:{p['target']}" for p in flower["ports"])


def test_prod_refuses_short_api_keys_naming_only_their_positions() -> None:
    long_key, short = "k" * MIN_API_KEY_CHARS, "s" * (MIN_API_KEY_CHARS - 1)
    prod = {"env": "prod", "neo4j_password": "s3cret-and-long", "redis_url": "redis://:pw@redis:6379/0"}
    with pytest.raises(ValidationError, match=rf"#2, #3 shorter than {MIN_API_KEY_CHARS} characters") as error:
        Settings(**prod, api_keys=f"{long_key}:write,{short}:read,abc:write")
    assert short not in str(error.value)
    assert Settings(**prod, api_keys=f"{long_key}:write").api_key_scopes == {long_key: "write"}


def test_secrets_stay_out_of_git_and_the_image() -> None:
    for ignore in (REPO_ROOT / ".gitignore", DOCKERIGNORE):
        assert ".env" in ignore.read_text(encoding="utf-8").split(), ignore.name


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _wait_for_port(port: int, timeout: float = 20.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                return
        time.sleep(0.1)
    raise AssertionError(f"nothing listens on {port}")
