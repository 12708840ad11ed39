"""The settings refuse unsafe defaults outside dev mode and parse API keys strictly."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from services.core.settings import REPO_ROOT, Settings, parse_api_keys


def test_api_keys_parse_with_scopes() -> None:
    assert parse_api_keys("a:read, b:write,,") == {"a": "read", "b": "write"}
    assert parse_api_keys("tok:en:write") == {"tok:en": "write"}


@pytest.mark.parametrize("bad", ["nokey", "k:admin", ":write"])
def test_bad_key_items_are_refused(bad: str) -> None:
    with pytest.raises(ValidationError, match="bad API key item"):
        Settings(api_keys=bad)


def test_prod_refuses_missing_keys_and_sample_password() -> None:
    with pytest.raises(ValidationError, match="IKG_API_KEYS must be set"):
        Settings(env="prod", api_keys="", neo4j_password="s3cret-and-long")
    with pytest.raises(ValidationError, match="unsafe default"):
        Settings(env="prod", api_keys="k:write", neo4j_password="changethis")
    assert Settings(env="prod", api_keys="k:write", neo4j_password="s3cret-and-long").api_key_scopes == {"k": "write"}
    assert Settings(env="dev").api_key_scopes == {}


@pytest.mark.parametrize("sample", ["changethis", "changethis-please", "neo4j", "password"])
def test_prod_refuses_every_sample_password_including_compose(sample: str) -> None:
    with pytest.raises(ValidationError, match="unsafe default"):
        Settings(env="prod", api_keys="k:write", neo4j_password=sample)
    compose = (REPO_ROOT / "docker-compose.yml").read_text()
    assert "changethis-please" in compose  # the compose default is in the refused set


def test_secrets_never_appear_in_errors_or_reprs() -> None:
    with pytest.raises(ValidationError) as error:
        Settings(api_keys="super-secret-key:admin")
    assert "super-secret-key" not in str(error.value)
    settings = Settings(api_keys="super-secret-key:write", neo4j_password="hunter2-hunter2")
    text = repr(settings) + str(settings) + settings.model_dump_json()
    assert "super-secret-key" not in text and "hunter2" not in text
    prod = Settings(env="prod", api_keys="k:write", neo4j_password="s3cret-and-long")
    assert prod.neo4j_auth()[1] == "s3cret-and-long"


def test_prod_needs_an_explicit_password() -> None:
    with pytest.raises(ValidationError, match="IKG_NEO4J_PASSWORD must be set"):
        Settings(env="prod", api_keys="k:write", neo4j_password=None)
