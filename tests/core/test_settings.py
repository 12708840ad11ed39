"""The settings refuse unsafe defaults outside dev mode and parse API keys strictly."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from services.core.settings import MIN_API_KEY_CHARS, Settings, parse_api_keys

KEY = "k" * MIN_API_KEY_CHARS
REDIS = "redis://:redis-secret@127.0.0.1:6379/0"
PROD = {"env": "prod", "api_keys": f"{KEY}:write", "neo4j_password": "s3cret-and-long", "redis_url": REDIS}


def test_api_keys_parse_with_scopes() -> None:
    assert parse_api_keys("a:read, b:write,,") == {"a": "read", "b": "write"}
    assert parse_api_keys("tok:en:write") == {"tok:en": "write"}


@pytest.mark.parametrize("bad", ["nokey", "k:admin", ":write"])
def test_bad_key_items_are_refused(bad: str) -> None:
    with pytest.raises(ValidationError, match="bad API key item"):
        Settings(api_keys=bad)


def test_prod_refuses_missing_keys_and_sample_password() -> None:
    with pytest.raises(ValidationError, match="IKG_API_KEYS must be set"):
        Settings(**{**PROD, "api_keys": ""})
    with pytest.raises(ValidationError, match="unsafe default"):
        Settings(**{**PROD, "neo4j_password": "changethis"})
    assert Settings(**PROD).api_key_scopes == {KEY: "write"}
    assert Settings(env="dev").api_key_scopes == {}


@pytest.mark.parametrize("sample", ["changethis", "changethis-please", "neo4j", "password"])
def test_prod_refuses_every_sample_password(sample: str) -> None:
    with pytest.raises(ValidationError, match="unsafe default"):
        Settings(**{**PROD, "neo4j_password": sample})


@pytest.mark.parametrize("url", ["redis://127.0.0.1:6379/0", "redis://user@redis:6379/0", "rediss://redis:6380/0"])
def test_prod_refuses_a_redis_url_without_password(url: str) -> None:
    with pytest.raises(ValidationError, match="IKG_REDIS_URL has no password"):
        Settings(**{**PROD, "redis_url": url})
    assert Settings(**{**PROD, "redis_url": "rediss://:secret@redis:6380/0"}).redis_url.startswith("rediss://")


def test_dev_and_test_allow_short_keys() -> None:
    short = "s" * (MIN_API_KEY_CHARS - 1)
    assert Settings(env="test", api_keys=f"{short}:write").api_key_scopes == {short: "write"}


def test_secrets_never_appear_in_errors_or_reprs() -> None:
    with pytest.raises(ValidationError) as error:
        Settings(api_keys="super-secret-key:admin")
    assert "super-secret-key" not in str(error.value)
    settings = Settings(api_keys="super-secret-key:write", neo4j_password="hunter2-hunter2")
    text = repr(settings) + str(settings) + settings.model_dump_json()
    assert "super-secret-key" not in text and "hunter2" not in text
    prod = Settings(**PROD)
    assert prod.neo4j_auth()[1] == "s3cret-and-long"


def test_prod_needs_an_explicit_password() -> None:
    with pytest.raises(ValidationError, match="IKG_NEO4J_PASSWORD must be set"):
        Settings(**{**PROD, "neo4j_password": None})
