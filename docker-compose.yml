# The full IKG-MARL stack: Neo4j 5.26, Redis 7, the API and a scalable Celery worker pool,
# in prod mode. Every secret is a required variable, with no default: without one,
# `docker compose config` and `up` stop and name it. Generate them once into `.env`
# (which compose reads; .gitignore and .dockerignore keep it out of git and the image):
#
#   umask 077; { echo "IKG_NEO4J_PASSWORD=$(openssl rand -hex 24)"
#                echo "IKG_REDIS_PASSWORD=$(openssl rand -hex 24)"
#                echo "IKG_FLOWER_PASSWORD=$(openssl rand -hex 24)"
#                echo "IKG_API_KEYS=$(openssl rand -hex 24):write,$(openssl rand -hex 24):read"; } > .env
#   docker compose up --build --scale worker=2
#   docker compose run --rm api ikg seed          # the paper's example + the committed 4-arm policy
#   docker compose --profile flower up flower     # optional Celery dashboard on :5555 (basic auth)
#
# The api refuses to start with an API key shorter than 32 characters or a sample Neo4j
# password (IKG_ENV=prod). Redis requires its password, and the broker and result-backend
# URLs carry it; Flower asks for IKG_FLOWER_USER (default ikg) and IKG_FLOWER_PASSWORD.
# Secrets are letters and digits (they go into URLs). The api and every worker share the
# `ikg_var` volume: the policy artifact store lives there, so a policy a worker writes is
# the one the API serves. Workers on other hosts need the same store (a shared volume or
# mounted path) and the same Redis and Neo4j. See docs/deployment.md and docs/security.md.
name: ikg-marl

x-ikg-env: &ikg-env
  IKG_ENV: "prod"
  IKG_NEO4J_URI: "bolt://neo4j:7687"
  IKG_NEO4J_USER: "neo4j"
  IKG_NEO4J_PASSWORD: "${IKG_NEO4J_PASSWORD:?set IKG_NEO4J_PASSWORD (docs/deployment.md)}"
  IKG_REDIS_URL: "redis://:${IKG_REDIS_PASSWORD:?set IKG_REDIS_PASSWORD (docs/deployment.md)}@redis:6379/0"
  IKG_API_KEYS: "${IKG_API_KEYS:?set IKG_API_KEYS (docs/deployment.md)}"
  IKG_ARTIFACT_DIR: "/app/var/artifacts"
  IKG_RUNS_DIR: "/app/var/runs"

services:
  neo4j:
    image: neo4j:5.26-community
    environment:
      NEO4J_AUTH: "neo4j/${IKG_NEO4J_PASSWORD:?set IKG_NEO4J_PASSWORD (docs/deployment.md)}"
      # No plugins: the service only uses built-in Cypher and vector indexes.
      # 4G as the local launcher: with 1G, young collections took about 4 CPU-seconds per
      # 400k ingested items (transaction state lives on the heap), with 4G under 1.
      NEO4J_server_memory_heap_initial__size: "${IKG_NEO4J_HEAP:-4G}"
      NEO4J_server_memory_heap_max__size: "${IKG_NEO4J_HEAP:-4G}"
      # A server-side bound on every transaction (the service also sets its own, shorter ones).
      NEO4J_db_transaction_timeout: "120s"
      # Keep-alive only while streaming, as the local launcher does: no receive-timeout hint,
      # so the driver does not wrap every socket read in a timer (the service bounds each call).
      NEO4J_server_bolt_connection__keep__alive__for__requests: "STREAMING"
    volumes:
      - neo4j_data:/data
      - neo4j_logs:/logs
    ports:
      - "127.0.0.1:7687:7687"
      - "127.0.0.1:7474:7474"
    healthcheck:
      test:
        - CMD-SHELL
        - "cypher-shell -a bolt://localhost:7687 -u neo4j -p \"$${NEO4J_AUTH#neo4j/}\" 'RETURN 1' || exit 1"
      interval: 10s
      timeout: 10s
      retries: 12
      start_period: 30s
    restart: unless-stopped

  redis:
    image: redis:7.4.2-alpine
    # A password (whoever can publish to Redis runs tasks on the workers), written to a
    # config file inside the container rather than onto redis-server's command line,
    # where `ps` on the host would show it; redis-cli reads REDISCLI_AUTH itself.
    # Append-only file: queued messages survive a Redis restart (and if they do not,
    # the reconciler re-enqueues every queued job from Neo4j).
    environment:
      REDISCLI_AUTH: "${IKG_REDIS_PASSWORD:?set IKG_REDIS_PASSWORD (docs/deployment.md)}"
    command:
      - sh
      - -c
      - >-
        umask 077 &&
        printf 'requirepass "%s"\nappendonly yes\n' "$$REDISCLI_AUTH" > /tmp/redis.conf &&
        exec redis-server /tmp/redis.conf
    volumes:
      - redis_data:/data
    ports:
      - "127.0.0.1:6379:6379"
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 3s
      retries: 10
    restart: unless-stopped

  api:
    build:
      context: .
      dockerfile: Dockerfile
    image: ikg-marl:latest
    command: ["ikg", "serve", "--host", "0.0.0.0", "--port", "8000"]
    environment:
      <<: *ikg-env
    ports:
      - "127.0.0.1:8000:8000"
    volumes:
      - ikg_var:/app/var
    depends_on:
      neo4j:
        condition: service_healthy
      redis:
        condition: service_healthy
    healthcheck:
      test:
        - CMD
        - python
        - -c
        - "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=3)"
      interval: 15s
      timeout: 5s
      retries: 5
      start_period: 20s
    restart: unless-stopped

  # Scale with `--scale worker=N`: no container name, no published port. Each replica
  # trains one job at a time per pool process (IKG_WORKER_CONCURRENCY).
  worker:
    image: ikg-marl:latest
    command: ["ikg", "worker", "--queues", "training,default", "--hostname", "ikg@%h"]
    environment:
      <<: *ikg-env
      IKG_WORKER_CONCURRENCY: "${IKG_WORKER_CONCURRENCY:-1}"
      IKG_WORKER_TORCH_THREADS: "${IKG_WORKER_TORCH_THREADS:-1}"
      OMP_NUM_THREADS: "${IKG_WORKER_TORCH_THREADS:-1}"
    volumes:
      - ikg_var:/app/var
    depends_on:
      neo4j:
        condition: service_healthy
      redis:
        condition: service_healthy
      api:
        condition: service_started
    healthcheck:
      test:
        - CMD-SHELL
        - "celery -A workers.app inspect ping --destination ikg@$$HOSTNAME --timeout 10 || exit 1"
      interval: 30s
      timeout: 20s
      retries: 3
      start_period: 60s
    stop_grace_period: 60s
    restart: unless-stopped

  # Flower can inspect and revoke tasks: behind basic auth, and given the broker URL
  # through the environment (Celery reads CELERY_BROKER_URL), not on its command line.
  flower:
    profiles: ["flower"]
    image: mher/flower:2.0.1
    command: ["celery", "flower", "--port=5555"]
    environment:
      CELERY_BROKER_URL: "redis://:${IKG_REDIS_PASSWORD:?set IKG_REDIS_PASSWORD (docs/deployment.md)}@redis:6379/0"
      FLOWER_BASIC_AUTH: "${IKG_FLOWER_USER:-ikg}:${IKG_FLOWER_PASSWORD:?set IKG_FLOWER_PASSWORD (docs/deployment.md)}"
    ports:
      - "127.0.0.1:5555:5555"
    depends_on:
      redis:
        condition: service_healthy
    restart: unless-stopped

volumes:
  neo4j_data:
  neo4j_logs:
  redis_data:
  ikg_var:
