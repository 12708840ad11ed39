"""docker-compose.yml and the Dockerfile agree with the Settings class.

The compose file is the deployment path of the service; a variable name the Settings
class does not know, or a port that drifts from the defaults, fails silently at run
time, so it is checked here instead (no Docker engine needed). That it is secure by
default (prod mode, required secrets, Redis password, Flower auth) is shown by
tests/security/test_deployment.py with the helpers below.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import tempfile
from typing import Any
from urllib.parse import urlparse

import pytest
import yaml

from services.core.settings import MIN_API_KEY_CHARS, REPO_ROOT, Settings

COMPOSE_FILE = REPO_ROOT / "docker-compose.yml"
DOCKERFILE = REPO_ROOT / "Dockerfile"
DOCKERIGNORE = REPO_ROOT / ".dockerignore"


@pytest.fixture(scope="module")
def compose() -> dict[str, Any]:
    data = yaml.safe_load(COMPOSE_FILE.read_text(encoding="utf-8"))
    assert isinstance(data, dict)
    return data


def _environment(service: dict[str, Any]) -> dict[str, str]:
    env = service.get("environment") or {}
    if isinstance(env, list):
        return dict(item.split("=", 1) if "=" in item else (item, "") for item in env)
    return {str(k): str(v) for k, v in env.items()}


def _container_ports(service: dict[str, Any]) -> dict[int, int]:
    """Container port -> published host port, from short or long port syntax."""
    ports: dict[int, int] = {}
    for entry in service.get("ports") or []:
        if isinstance(entry, dict):
            target = int(entry["target"])
            ports[target] = int(entry.get("published") or target)
            continue
        parts = str(entry).split("/")[0].split(":")
        ports[int(parts[-1])] = int(parts[-2]) if len(parts) >= 2 else int(parts[-1])
    return ports


def _default(field: str) -> Any:
    """The declared default, independent of any IKG_* variable set in this shell."""
    return Settings.model_fields[field].default


def _command_text(service: dict[str, Any]) -> str:
    command = service.get("command", "")
    return " ".join(command) if isinstance(command, list) else str(command)


def test_services_exist(compose: dict[str, Any]) -> None:
    assert {"neo4j", "redis", "api", "worker", "flower"} <= set(compose["services"])


def test_neo4j_image_auth_volume_healthcheck(compose: dict[str, Any]) -> None:
    neo4j = compose["services"]["neo4j"]
    assert neo4j["image"] == "neo4j:5.26-community"
    auth = _environment(neo4j).get("NEO4J_AUTH", "")
    assert auth.startswith("neo4j/") and "IKG_NEO4J_PASSWORD" in auth
    assert "none" not in auth.lower()
    volumes = [
        str(v) if not isinstance(v, dict) else f"{v['source']}:{v['target']}" for v in neo4j.get("volumes") or []
    ]
    data_volumes = [v for v in volumes if v.split(":")[1] == "/data"]
    assert data_volumes, "neo4j needs a volume for /data"
    assert data_volumes[0].split(":")[0] in (compose.get("volumes") or {}), "use a named volume"
    test = neo4j["healthcheck"]["test"]
    text = " ".join(test) if isinstance(test, list) else test
    assert "cypher-shell" in text or "7474" in text
    assert "NEO4J_PLUGINS" not in _environment(neo4j)


def test_api_depends_on_healthy_neo4j(compose: dict[str, Any]) -> None:
    api = compose["services"]["api"]
    assert api["depends_on"]["neo4j"]["condition"] == "service_healthy"
    assert api["build"]
    test = api["healthcheck"]["test"]
    assert "/healthz" in (" ".join(test) if isinstance(test, list) else test)
    assert "ikg serve" in _command_text(api)


def test_api_environment_names_settings_fields(compose: dict[str, Any]) -> None:
    env = _environment(compose["services"]["api"])
    ikg_vars = [name for name in env if name.startswith("IKG_")]
    for required in (
        "IKG_NEO4J_URI",
        "IKG_NEO4J_USER",
        "IKG_NEO4J_PASSWORD",
        "IKG_API_KEYS",
        "IKG_ENV",
    ):
        assert required in ikg_vars
    fields = set(Settings.model_fields)
    unknown = [name for name in ikg_vars if name.removeprefix("IKG_").lower() not in fields]
    assert not unknown, f"not Settings fields: {unknown}"
    assert urlparse(env["IKG_NEO4J_URI"]).hostname == "neo4j"


def test_ports_match_settings_defaults(compose: dict[str, Any]) -> None:
    api_port = _default("api_port")
    bolt_port = urlparse(_default("neo4j_uri")).port
    assert bolt_port is not None
    api = compose["services"]["api"]
    assert _container_ports(api).get(api_port) == api_port
    assert f"--port {api_port}" in _command_text(api)
    assert _container_ports(compose["services"]["neo4j"]).get(bolt_port) == bolt_port
    assert urlparse(_environment(api)["IKG_NEO4J_URI"]).port == bolt_port


def test_dockerfile_serves_the_api_port() -> None:
    text = DOCKERFILE.read_text(encoding="utf-8")
    api_port = _default("api_port")
    assert re.search(r"^FROM python:3\.11-slim\b", text, re.M)
    assert re.search(rf"^EXPOSE {api_port}\b", text, re.M)
    assert "uv sync --frozen --no-dev" in text
    assert re.search(r"^USER (?!root\b)\S+", text, re.M), "run as a non-root user"
    served = re.search(r"^(?:CMD|ENTRYPOINT) .*ikg.*serve.*", text, re.M)
    assert served and str(api_port) in served.group(0)
    ignored = DOCKERIGNORE.read_text(encoding="utf-8").split()
    for entry in (".git", ".venv/", "var/", "runs/"):
        assert entry in ignored


SECRETS = {
    "IKG_NEO4J_PASSWORD": "neo4j0secret0for0tests",
    "IKG_REDIS_PASSWORD": "redis0secret0for0tests",
    "IKG_FLOWER_PASSWORD": "flower0secret0for0tests",
    "IKG_API_KEYS": f"{'w' * MIN_API_KEY_CHARS}:write,{'r' * MIN_API_KEY_CHARS}:read",
}
"""What an operator must set; the file gives none of them a default."""


def run_compose(*args: str, env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    """``docker compose config`` by the real compose CLI (the plugin .ci/run builds), with an
    empty env file, so a developer's ``.env`` does not change the outcome."""
    docker = shutil.which("docker")
    assert docker is not None, "the docker CLI is needed for `docker compose config`"
    with tempfile.NamedTemporaryFile("w", suffix=".env") as env_file:
        return subprocess.run(
            [
                docker,
                "compose",
                "-f",
                str(COMPOSE_FILE),
                "--env-file",
                env_file.name,
                *args,
                "config",
                "--format",
                "json",
            ],
            capture_output=True,
            text=True,
            timeout=120,
            check=False,
            cwd=REPO_ROOT,
            env={**{k: v for k, v in os.environ.items() if not k.startswith("IKG_")}, **env},
        )


def docker_compose_config(*args: str, env: dict[str, str] | None = None) -> dict[str, Any]:
    result = run_compose(*args, env={**SECRETS, **(env or {})})
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert isinstance(data, dict)
    return data


@pytest.fixture(scope="module")
def resolved() -> dict[str, Any]:
    return docker_compose_config("--profile", "flower")


def test_docker_compose_config_resolves_the_full_stack(resolved: dict[str, Any]) -> None:
    assert set(docker_compose_config()["services"]) == {"neo4j", "redis", "api", "worker"}
    assert set(resolved["services"]) == {"neo4j", "redis", "api", "worker", "flower"}
    for name, service in resolved["services"].items():
        assert service.get("healthcheck") or name == "flower", f"{name} has no healthcheck"
        image = service["image"]
        assert ":" in image and not image.endswith(":latest") or name in ("api", "worker"), f"{name}: pin {image}"
    assert re.fullmatch(r"redis:7\.\d+\.\d+(-alpine)?", resolved["services"]["redis"]["image"])
    assert resolved["services"]["neo4j"]["image"] == "neo4j:5.26-community"
    assert re.fullmatch(r"mher/flower:\d+\.\d+\.\d+", resolved["services"]["flower"]["image"])


def test_worker_is_scalable_and_configured_from_settings(resolved: dict[str, Any]) -> None:
    worker, api = resolved["services"]["worker"], resolved["services"]["api"]
    assert "container_name" not in worker and not worker.get("ports"), "--scale worker=N needs neither"
    assert worker["image"] == api["image"], "one image for api and worker"
    assert " ".join(worker["command"]).startswith("ikg worker")
    assert "training" in " ".join(worker["command"]) and "default" in " ".join(worker["command"])
    fields = set(Settings.model_fields)
    for service in (api, worker):
        env = service["environment"]
        unknown = [k for k in env if k.startswith("IKG_") and k.removeprefix("IKG_").lower() not in fields]
        assert not unknown, f"not Settings fields: {unknown}"
        redis_url = urlparse(env["IKG_REDIS_URL"])
        assert redis_url.hostname == "redis" and redis_url.port == urlparse(_default("redis_url")).port
        assert service["depends_on"]["redis"]["condition"] == "service_healthy"
        assert service["depends_on"]["neo4j"]["condition"] == "service_healthy"
        # The artifact store is on the volume every api and worker container mounts.
        mounts = {v["target"]: v["source"] for v in service["volumes"]}
        store = env["IKG_ARTIFACT_DIR"]
        assert any(store.startswith(target + "/") and mounts[target] == "ikg_var" for target in mounts), store
    assert worker["environment"]["IKG_WORKER_CONCURRENCY"] == str(_default("worker_concurrency"))
    assert worker["environment"]["IKG_WORKER_TORCH_THREADS"] == str(_default("worker_torch_threads"))
    redis_port = urlparse(_default("redis_url")).port
    assert _container_ports(resolved["services"]["redis"]).get(redis_port) == redis_port


def test_compose_reads_overrides_from_the_environment() -> None:
    data = docker_compose_config(env={"IKG_WORKER_CONCURRENCY": "3"})
    assert data["services"]["worker"]["environment"]["IKG_WORKER_CONCURRENCY"] == "3"
    assert data["services"]["api"]["environment"]["IKG_API_KEYS"] == SECRETS["IKG_API_KEYS"]
