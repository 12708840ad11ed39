# Newcomer path: `make run` (whole local stack, seeded) and `make test` (whole suite).
SHELL := /bin/bash
PY := .venv/bin/python
IKG := .venv/bin/ikg
UV_VERSION := 0.13.8
export IKG_ENV ?= dev

.PHONY: install run stop test lint typecheck bench docs compose-plugin prerequisites-run prerequisites-test

install: .venv/.installed

.venv/.installed: pyproject.toml uv.lock
	@command -v uv >/dev/null 2>&1 || python3 -m pip install --quiet "uv==$(UV_VERSION)"
	uv sync --frozen --group bench --compile-bytecode
	@touch $@

COMPOSE_VERSION := v5.6.0
COMPOSE_PLUGIN := $(HOME)/.docker/cli-plugins/docker-compose

## The docker compose CLI plugin (tests/test_compose.py runs `docker compose config`; no
## engine needed), built from its Go module with the local Go toolchain.
compose-plugin:
	@command -v go >/dev/null 2>&1 || { echo "compose-plugin needs Go 1.26+ (https://go.dev/doc/install)"; exit 1; }
	@mkdir -p $(dir $(COMPOSE_PLUGIN))
	@scratch=$$(mktemp -d) && cd $$scratch && go mod init x >/dev/null 2>&1 \
	  && go get github.com/docker/compose/v5/cmd@$(COMPOSE_VERSION) \
	  && go build -o $(COMPOSE_PLUGIN) github.com/docker/compose/v5/cmd; \
	  status=$$?; rm -rf $$scratch; exit $$status
	docker compose version

REDIS_PORT = $$($(PY) -c 'from urllib.parse import urlparse; from services.core.settings import get_settings; print(urlparse(get_settings().redis_url).port or 6379)')
RUN_DIR := $(or $(IKG_VAR_DIR),var)/run

## Start local Neo4j and Redis, seed the paper's examples and the committed policy, start
## one training worker (log in var/run/worker.log), serve the API on http://127.0.0.1:8000.
run: prerequisites-run
	@$(MAKE) --no-print-directory install
	$(IKG) neo4j start
	@mkdir -p $(RUN_DIR)
	@port=$(REDIS_PORT); \
	if redis-cli -p $$port ping >/dev/null 2>&1; then echo "Redis already answering on port $$port"; \
	else redis-server --port $$port --bind 127.0.0.1 --daemonize yes --dir $(abspath $(RUN_DIR)) \
	  --pidfile $(abspath $(RUN_DIR))/redis.pid --logfile $(abspath $(RUN_DIR))/redis.log \
	  --appendonly yes && echo "Redis started on port $$port"; fi
	$(IKG) seed
	@if [ -f $(RUN_DIR)/worker.pid ] && kill -0 $$(cat $(RUN_DIR)/worker.pid) 2>/dev/null; then \
	  echo "Worker already running (pid $$(cat $(RUN_DIR)/worker.pid))"; \
	else nohup $(IKG) worker > $(RUN_DIR)/worker.log 2>&1 & echo $$! > $(RUN_DIR)/worker.pid; \
	  echo "Worker started (pid $$(cat $(RUN_DIR)/worker.pid), log $(RUN_DIR)/worker.log)"; fi
	@if [ -z "$$IKG_API_KEYS" ]; then \
	  key="dev-$$($(PY) -c 'import secrets; print(secrets.token_urlsafe(18))')"; \
	  export IKG_API_KEYS="$$key:write"; \
	  (umask 077; echo "$$key" > $(RUN_DIR)/api-key); \
	  echo "Generated dev API key (write scope, kept in $(RUN_DIR)/api-key): $$key"; \
	else rm -f $(RUN_DIR)/api-key; echo "Using IKG_API_KEYS from the environment"; fi; \
	echo "API docs: http://$${IKG_API_HOST:-127.0.0.1}:$${IKG_API_PORT:-8000}/docs"; \
	echo "Web console: http://$${IKG_API_HOST:-127.0.0.1}:$${IKG_API_PORT:-8000}/console/ (sign in with the key)"; \
	exec $(IKG) serve

## Stop the worker, Redis and Neo4j started by `make run`.
stop:
	-@if [ -f $(RUN_DIR)/worker.pid ]; then kill -TERM $$(cat $(RUN_DIR)/worker.pid) 2>/dev/null; rm -f $(RUN_DIR)/worker.pid; echo "worker stopped"; fi
	-@if [ -f $(RUN_DIR)/redis.pid ]; then kill -TERM $$(cat $(RUN_DIR)/redis.pid) 2>/dev/null; rm -f $(RUN_DIR)/redis.pid; echo "redis stopped"; fi
	-$(IKG) neo4j stop

## The whole suite against a real Neo4j, Redis and workers that the tests start themselves
## (and stop again, also on Ctrl-C or SIGTERM).
PYTEST_ARGS ?=
test: prerequisites-test
	@$(MAKE) --no-print-directory install
	$(PY) -m pytest $(PYTEST_ARGS)

## Name every missing system tool with its install line, in seconds, before anything else.
prerequisites-run prerequisites-test:
	@command -v python3 >/dev/null 2>&1 || { echo "missing: Python 3.11+ (apt-get install -y python3 python3-venv)" >&2; exit 1; }
	@python3 services/core/prerequisites.py $(@:prerequisites-%=%)

lint: install
	.venv/bin/ruff check .
	.venv/bin/ruff format --check services workers

typecheck: install
	.venv/bin/mypy

docs: install
	$(IKG) ontology docs
