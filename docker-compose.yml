# The full IKG-MARL stack: Neo4j 5.26, Redis 7, the API and a scalable Celery worker pool.
#
#   IKG_NEO4J_PASSWORD=... IKG_API_KEYS=mykey:write docker compose up --build --scale worker=2
#   docker compose run --rm api ikg seed          # the paper's example + the committed 4-arm policy
#   docker compose --profile flower up flower     # optional Celery dashboard on :5555
#
# Neo4j needs a password of at least 8 characters; the default below is for dev only
# (IKG_ENV=prod refuses it together with an empty IKG_API_KEYS). The api and every
# worker share the `ikg_var` volume: the policy artifact store lives there, so a
# policy a worker writes is the one the API serves. Workers on other hosts need the
# same store (a shared volume or mounted path) and the same Redis and Neo4j.
name: ikg-marl

x-ikg-env: &ikg-env
  IKG_ENV: "${IKG_ENV:-dev}"
  IKG_NEO4J_URI: "bolt://neo4j:7687"
  IKG_NEO4J_USER: "neo4j"
  IKG_NEO4J_PASSWORD: "${IKG_NEO4J_PASSWORD:-changethis-please}"
  IKG_REDIS_URL: "redis://redis:6379/0"
  IKG_API_KEYS: "${IKG_API_KEYS:-}"
  IKG_ARTIFACT_DIR: "/app/var/artifacts"
  IKG_RUNS_DIR: "/app/var/runs"

services:
  neo4j:
    image: neo4j:5.26-community
    environment:
      NEO4J_AUTH: "neo4j/${IKG_NEO4J_PASSWORD:-changethis-please}"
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
    # Append-only file: queued messages survive a Redis restart (and if they do not,
    # the reconciler re-enqueues every queued job from Neo4j).
    command: ["redis-server", "--appendonly", "yes"]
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

  flower:
    profiles: ["flower"]
    image: mher/flower:2.0.1
    command: ["celery", "--broker=redis://redis:6379/0", "flower", "--port=5555"]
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
