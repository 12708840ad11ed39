# The IKG-MARL service and its Neo4j 5.26 graph.
#
#   IKG_NEO4J_PASSWORD=... IKG_API_KEYS=mykey:write docker compose up --build
#
# Neo4j needs a password of at least 8 characters; the default below is for dev
# only (IKG_ENV=prod refuses it, and an empty IKG_API_KEYS).
# The redis and worker (Celery, queues `training` and `default`) services arrive
# with the worker issue.
name: ikg-marl

services:
  neo4j:
    image: neo4j:5.26-community
    environment:
      NEO4J_AUTH: "neo4j/${IKG_NEO4J_PASSWORD:-changethis-please}"
      # No plugins: the service only uses built-in Cypher and vector indexes.
      NEO4J_server_memory_heap_max__size: "${IKG_NEO4J_HEAP:-1G}"
      # A server-side bound on every transaction (the service also sets its own, shorter ones).
      NEO4J_db_transaction_timeout: "120s"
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

  api:
    build:
      context: .
      dockerfile: Dockerfile
    image: ikg-marl:latest
    command: ["ikg", "serve", "--host", "0.0.0.0", "--port", "8000"]
    environment:
      IKG_ENV: "${IKG_ENV:-dev}"
      IKG_NEO4J_URI: "bolt://neo4j:7687"
      IKG_NEO4J_USER: "neo4j"
      IKG_NEO4J_PASSWORD: "${IKG_NEO4J_PASSWORD:-changethis-please}"
      IKG_API_KEYS: "${IKG_API_KEYS:-}"
    ports:
      - "127.0.0.1:8000:8000"
    volumes:
      - ikg_var:/app/var
    depends_on:
      neo4j:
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

volumes:
  neo4j_data:
  neo4j_logs:
  ikg_var:
