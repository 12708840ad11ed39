"""The one Settings class of the service (env prefix ``IKG_``).

Outside dev mode it refuses unsafe defaults: no API keys or short ones, no Neo4j password
or a sample one, a Redis URL without a password.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Literal
from urllib.parse import urlsplit

from pydantic import Field, SecretStr, field_validator, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

REPO_ROOT = Path(__file__).resolve().parents[2]
UNSAFE_PASSWORDS = frozenset({"", "changethis", "password", "neo4j", "changethis-please"})
"""Sample passwords (the defaults, Neo4j's own, and the one docker-compose.yml once had)
that ``IKG_ENV=prod`` refuses."""
MIN_API_KEY_CHARS = 32
"""Shortest API key ``IKG_ENV=prod`` accepts: 32 random characters are out of reach of
guessing over the network (``openssl rand -hex 24`` gives 48)."""

Scope = Literal["read", "write"]
DecompositionMethods = Literal["rules", "rules+semantic", "rules+semantic+maxprob"]
SemanticTextFeatures = Literal["text", "embedding"]


class Settings(BaseSettings):
    """Runtime configuration. Every field can be set as ``IKG_<FIELD>`` in the environment."""

    # hide_input_in_errors: a validation error must not echo a key or password.
    # use_attribute_docstrings: each field's docstring is its description (docs/configuration.md).
    model_config = SettingsConfigDict(
        env_prefix="IKG_", extra="ignore", hide_input_in_errors=True, use_attribute_docstrings=True
    )

    env: Literal["dev", "test", "prod"] = "dev"
    """``dev`` and ``test`` allow generated keys and the sample password; ``prod`` does not."""

    neo4j_uri: str = "bolt://127.0.0.1:7687"
    """Bolt address of Neo4j the service connects to."""
    neo4j_user: str = "neo4j"
    """Neo4j user name."""
    neo4j_password: SecretStr | None = None
    """Neo4j password. If unset, the local launcher generates one once and keeps it in
    ``<var_dir>/neo4j/password`` (mode 0600), and the service reads it from there."""
    neo4j_database: str = "neo4j"
    """Database name inside Neo4j."""
    neo4j_bolt_host: str = "127.0.0.1"
    """Where the local (embedded) Neo4j launcher binds Bolt (loopback unless allowed below)."""
    neo4j_bolt_port: int = 7687
    """Port of the local launcher's Bolt listener."""
    neo4j_allow_remote: bool = False
    """Let the local launcher bind a non-loopback ``IKG_NEO4J_BOLT_HOST``."""
    neo4j_heap: str = Field(default="4g", pattern=r"^[1-9][0-9]*[mg]$")
    """Heap of the local launcher's JVM (``-Xms``/``-Xmx``), e.g. ``4g`` or ``1536m``. 4g
    keeps G1's young collections out of large ingests; a small test graph needs far less."""
    neo4j_start_timeout_s: float = 120.0
    """How long ``ikg neo4j start`` waits for Bolt to answer."""

    redis_url: str = "redis://127.0.0.1:6379/0"
    """Broker and result backend of the training workers."""

    api_host: str = "127.0.0.1"
    """Bind address of ``ikg serve``."""
    api_port: int = 8000
    """Port of ``ikg serve``."""
    api_keys: SecretStr = SecretStr("")
    """Comma-separated ``key:scope`` items, scope ``read`` or ``write`` (write includes read)."""

    var_dir: Path = REPO_ROOT / "var"
    """Local data: the Neo4j store, logs, runs and policy artifacts. Gitignored."""

    ingest_max_items: int = Field(default=50_000, ge=1)
    """Nodes plus edges accepted by one ingest request; more gives 413."""
    ingest_batch_size: int = Field(default=5_000, ge=1)
    """Rows per ``UNWIND`` statement inside the one ingest transaction."""
    retry_after_s: int = 5
    """Retry-After sent with a 503 when Neo4j is unreachable."""

    # --- workers: Celery on Redis, jobs, policy store, reuse (section 3.3, Step 4) ---
    worker_concurrency: int = Field(default=1, ge=1)
    """Training processes per ``ikg worker``; each trains one job at a time (prefetch 1)."""
    worker_torch_threads: int = Field(default=1, ge=1)
    """``torch.set_num_threads`` in each worker process, so N workers do not oversubscribe the cores."""
    training_soft_time_limit_s: int = Field(default=6 * 3600, ge=1)
    """A training task past this raises inside the task; the job is recorded as failed."""
    training_time_limit_s: int = Field(default=6 * 3600 + 300, ge=1)
    """Hard limit: the worker child running the task is killed past this."""
    broker_visibility_timeout_s: int = Field(default=3600, ge=1)
    """Redis re-delivers an unacknowledged task after this (a lost worker's task comes back)."""
    job_heartbeat_s: float = Field(default=5.0, gt=0)
    """A running job's worker writes a heartbeat (and reads a cancel request) this often."""
    job_stale_after_s: float = Field(default=60.0, gt=0)
    """The reconciler re-queues a running job whose heartbeat is older than this."""
    job_requeue_after_s: float = Field(default=30.0, ge=0)
    """The reconciler re-enqueues a queued job missing from Redis for this long (Redis lost it)."""
    job_max_attempts: int = Field(default=3, ge=1)
    """Deliveries of a job before the reconciler records it as failed."""
    reconcile_every_s: float = Field(default=15.0, gt=0)
    """How often each worker runs the reconciler."""
    job_max_timesteps: int = Field(default=5_000_000, ge=1)
    """Largest ``budget.timesteps`` a job may ask for; a larger one is a 422."""
    job_max_wall_clock_s: float = Field(default=24 * 3600, gt=0)
    """Largest ``budget.wall_clock_s`` a job may ask for; a job without one stops after this."""
    job_max_replay_bytes: int = Field(default=4 * 1024**3, ge=1)
    """Largest replay buffer a job may allocate (buffer_size times the transition size of its
    configuration); a larger one is a 422."""
    job_max_queued: int = Field(default=100, ge=1)
    """Queued jobs at most; creating another answers 429 with Retry-After."""
    job_queue_retry_after_s: int = Field(default=60, ge=1)
    """Retry-After of that 429."""
    artifact_max_bytes: int = Field(default=256 * 1024**2, ge=1024)
    """Largest file (policy zip, metadata, curve) the artifact store takes or serves; a job
    whose artifact is larger fails with that reason."""
    artifact_dir: Path | None = None
    """Policy artifact store (content addressed by sha256); default ``<var_dir>/artifacts``.
    Point every host's workers and API at one shared path to scale across machines."""
    runs_dir: Path | None = None
    """Per-job run directories (checkpoints, logs, curves); default ``<var_dir>/runs``."""
    fusion_similarity_threshold: float = Field(default=0.95, ge=-1.0, le=1.0)
    """Eq. 13 complement: cosine of the concatenated vectors at or above which two
    configurations are fused (the better performer is kept)."""
    # --- foundation: limits, timeouts, retries --------------------------------------------
    neo4j_read_timeout_s: float = Field(default=15.0, gt=0)
    """Transaction timeout of every read; past it Neo4j stops the query and the API answers 504."""
    neo4j_write_timeout_s: float = Field(default=60.0, gt=0)
    """Transaction timeout of every write (one ingest request is one transaction)."""
    neo4j_server_tx_timeout_s: float = Field(default=120.0, gt=0)
    """``db.transaction.timeout`` of the local launcher: a server-side backstop for any client."""
    neo4j_retry_time_s: float = Field(default=3.0, ge=0)
    """Longest time the driver retries a transient error (deadlock, memory pool) with back-off."""
    schema_check_interval_s: float = Field(default=10.0, ge=0)
    """How often the service checks that the Neo4j store is still the one it set up the schema on."""
    max_body_bytes: int = Field(default=64 * 1024 * 1024, ge=1024)
    """Largest request body (JSON or multipart); larger gets 413 before it is read whole."""
    rule_query_concurrency: int = Field(default=1, ge=1)
    """Rule queries running at once (per process); more wait, so open-ended queries cannot
    take the cores from node look-ups."""

    # --- Knowledge extraction, entity resolution and quality (section 3.1.1) ---------
    extraction_spacy_model: str = ""
    """An installed spaCy pipeline (e.g. ``en_core_web_sm``) to tokenise and parse with;
    empty = spaCy's blank English plus rules (no model download, ever)."""
    extraction_max_documents: int = Field(default=100, ge=1)
    """Documents accepted by one ``POST /v1/ingest/text``; more gives 413."""
    extraction_max_document_chars: int = Field(default=100_000, ge=1)
    """Characters per document; a longer one is a 422 naming its path."""
    extraction_max_known_entities: int = Field(default=200_000, ge=1)
    """Graph nodes loaded into the term corpus and the resolution index."""
    extraction_open_vocabulary: bool = False
    """Also extract terms no gazetteer lists (noun phrases typed by MiniLM similarity, needs
    the ``bench`` dependency group); off by default: it costs precision on known text."""
    extraction_merge_threshold: float = Field(default=0.9, ge=0.0, le=1.0)
    """Resolution score at or above which an extracted entity becomes the existing node."""
    extraction_proposal_threshold: float = Field(default=0.75, ge=0.0, le=1.0)
    """Score at or above which a merge is proposed (listed by ``GET /v1/quality``) but not applied."""
    extraction_conflict_policy: Literal["flag", "refuse"] = "flag"
    """New data contradicting a stored value: ``refuse`` the request (422), or ``flag`` it
    (kept as a separate node that ``GET /v1/quality`` reports as a conflict)."""
    extraction_embedding_property: str = "embedding"
    """Node property holding an embedding vector; used for resolution when both sides have one."""
    extraction_document_timeout_s: float = Field(default=1.0, gt=0)
    """Time bound of each document's extraction (and of a spec sheet, and of the resolution
    step of a request); past it the request is a 504 and nothing is written."""
    extraction_corpus_timeout_s: float = Field(default=60.0, gt=0)
    """Time bound of building the term corpus from the graph's names (once per worker and
    graph state, then cached; it grows with ``IKG_EXTRACTION_MAX_KNOWN_ENTITIES``), and, as a
    stage of its own, of loading the open-vocabulary typer (once per worker)."""
    quality_max_items: int = Field(default=20_000, ge=1)
    """Most nodes (and, separately, relationships) one quality check reads; a larger graph
    is refused with 413 before anything is read."""
    quality_concurrency: int = Field(default=1, ge=1)
    """Quality checks running at once (per process); another one gets 429 with Retry-After."""
    quality_timeout_s: float = Field(default=30.0, gt=0)
    """Time bound of the checks themselves, once the graph is read; past it the answer is 504."""

    # --- CPU work off the event loop (services/offload): extraction, spec sheets, quality, inference
    cpu_workers: int = Field(default=2, ge=1)
    """Worker processes for CPU-heavy request work, each one call at a time."""
    cpu_queue: int = Field(default=2, ge=0)
    """Heavy calls that may wait for a busy worker; one more gets 429 with Retry-After."""
    cpu_queue_wait_s: float = Field(default=0.25, gt=0)
    """Longest wait for a free worker before the call gets 429. With the document bound it
    bounds a request's CPU work (:meth:`extraction_budget_s`)."""
    cpu_worker_max_tasks: int = Field(default=200, ge=1)
    """Calls after which a worker process is replaced by a fresh one (caches stay bounded)."""

    # --- embedding (GCN + TransE, Eq. 1-3; hyper-parameters live in EmbeddingConfig) ---
    embedding_page_size: int = Field(default=2_000, ge=1)
    """Nodes per page when the training graph is streamed from Neo4j, and rows per write-back batch."""
    embedding_max_top_k: int = Field(default=100, ge=1)
    """Largest top_k a semantic query may ask for."""
    embedding_max_text_length: int = Field(default=2_000, ge=1)
    """Longest bare text a semantic query may embed."""
    embedding_torch_threads: int = Field(default=1, ge=1)
    """torch threads for embedding training and inference (the machine is shared)."""
    embedding_inference_timeout_s: float = Field(default=10.0, gt=0)
    """Time bound of one inductive embedding (a text or a new node's neighbourhood); past it 504."""
    embedding_holdout_fraction: float = Field(default=0.1, ge=0.0, lt=1.0)
    """Edges held out to measure link prediction when the IKG model is trained with evaluation."""
    embedding_refresh_debounce_s: float = Field(default=2.0, ge=0.0)
    """After an ingest that changed the graph, the embedding refresh (default queue) starts
    this long after the first write of a burst; the writes within it share one refresh."""
    embedding_model_recheck_s: float = Field(default=5.0, ge=0.0)
    """How long Algorithm 1 keeps using the embedding model it found before looking again:
    a retrained, replaced or deleted model node is picked up within this time."""

    # --- decomposition (Algorithm 1: /v1/decompose, /v1/configure) ---------------------
    decomposition_methods: DecompositionMethods = "rules+semantic+maxprob"
    """Which search steps of Algorithm 1 run: ``rules`` (no embeddings at all, also none for
    SEM_D), ``rules+semantic`` (Eq. 2 and SEM_D, no Find_maxprob_task) or all of them."""
    semantic_lambda: float = Field(default=0.2, ge=-1.0, le=1.0)
    """lambda, on the raw cosine in [-1, 1]: an embedding match counts when its cosine reaches
    it. It is the default of ``POST /v1/query/semantic``'s ``threshold`` and Algorithm 1's
    least cosine of every embedding sub-task (Find_maxprob_task's best match, Eq. 3, and
    Task_search_semantic's cos(h + e, t), Eq. 2). The seed's embeddings put true
    component-task pairs at cosines of about 0.2-0.5."""
    semantic_text_features: SemanticTextFeatures = "text"
    """What a bare-text source of Find_maxprob_task (Eq. 3) is ranked on, in
    ``POST /v1/query/semantic`` (a text and no relation) and in Algorithm 1 (a component
    the graph does not hold): ``text``, the cosine of its text block (the current model's
    text features of a name) to the nodes' stored ones (``text_embedding``), or
    ``embedding``, its inductive embedding against the trained embeddings. The default is
    the better of the two on ``bench/bench_embedding_text_features.py``'s bare-text
    queries (table in docs/embeddings.md). A model without text features always ranks on
    the embeddings; a node source always does."""
    decomposition_semantic_max_distance: float = Field(default=0.8, ge=0.0)
    """Task_search_semantic: largest ||h + e - t|| (Eq. 2) accepted as a translation hit. On the
    seed graph the HAS_PROPERTY edges the model learned lie at 0.36-0.71."""
    decomposition_rho: float = Field(default=0.2, ge=-2.0, le=2.0)
    """rho of Conflict: phi = STR_D - SEM_D (Eq. 4) above it means two configurations conflict.
    On the seed graph, configurations of one kind of set-up have phi < 0 and different
    kinds 0.07-0.59."""
    decomposition_damping: float = Field(default=0.85, gt=0.0, lt=1.0)
    """d of PageRank (Eq. 5) in Fusion."""
    decomposition_str_d_scale: float = Field(default=2.0, gt=0.0)
    """STR_D is the Dijkstra distance d mapped to [0, 1) as d / (d + scale)."""
    decomposition_reuse_min_success: float = Field(default=0.8, ge=0.0, le=1.0)
    """A stored Policy with the same configuration hash is reused when its evaluated success
    rate is at least this ... (below it, it is stored but not linked SOLVED_BY)"""
    decomposition_reuse_max_collision: float = Field(default=0.02, ge=0.0, le=1.0)
    """... and its evaluated collision rate at most this."""
    decomposition_cache_ttl_s: float = Field(default=60.0, ge=0.0)
    """Age after which the in-memory term lexicon of the graph is rebuilt (in the background)."""
    decomposition_page_size: int = Field(default=5_000, ge=1)
    """Nodes per read when the analytics refresh loads the graph (with their outgoing edges) and
    when the decomposition's term lexicon is built."""

    @field_validator("api_keys")
    @classmethod
    def _check_keys(cls, value: SecretStr) -> SecretStr:
        parse_api_keys(value.get_secret_value())
        return value

    @model_validator(mode="after")
    def _refuse_unsafe_defaults(self) -> Settings:
        if self.env == "prod":
            if not self.api_keys.get_secret_value().strip():
                raise ValueError("IKG_API_KEYS must be set outside dev mode (IKG_ENV=prod)")
            short = short_api_keys(self.api_keys.get_secret_value())
            if short:
                raise ValueError(
                    f"IKG_API_KEYS: key item(s) #{', #'.join(map(str, short))} shorter than {MIN_API_KEY_CHARS} "
                    "characters; outside dev mode (IKG_ENV=prod) every key must be at least that long"
                )
            if self.neo4j_password is None:
                raise ValueError("IKG_NEO4J_PASSWORD must be set outside dev mode (IKG_ENV=prod)")
            if self.neo4j_password.get_secret_value() in UNSAFE_PASSWORDS:
                raise ValueError("IKG_NEO4J_PASSWORD is an unsafe default; set a real one")
            redis = urlsplit(self.redis_url)
            if redis.scheme in ("redis", "rediss") and not redis.password:
                raise ValueError(
                    "IKG_REDIS_URL has no password; outside dev mode (IKG_ENV=prod) Redis must require one "
                    "(redis://:PASSWORD@host:6379/0)"
                )
        return self

    @property
    def api_key_scopes(self) -> dict[str, Scope]:
        return parse_api_keys(self.api_keys.get_secret_value())

    @property
    def neo4j_dir(self) -> Path:
        return self.var_dir / "neo4j"

    @property
    def artifact_store_dir(self) -> Path:
        return self.artifact_dir if self.artifact_dir is not None else self.var_dir / "artifacts"

    @property
    def job_runs_dir(self) -> Path:
        return self.runs_dir if self.runs_dir is not None else self.var_dir / "runs"

    @property
    def neo4j_password_file(self) -> Path:
        return self.neo4j_dir / "password"

    def extraction_budget_s(self, documents: int = 1) -> float:
        """What bounds the CPU work of one extraction request once it has a worker (a spec
        sheet counts as one document), however its stages add up: past it the request is a
        504. With the wait for a worker, 1.25 s for one document by default."""
        return self.extraction_document_timeout_s * documents

    def neo4j_auth(self) -> tuple[str, str]:
        """(user, password): ``IKG_NEO4J_PASSWORD`` if set, else the local launcher's
        generated password file, else empty (which Neo4j will refuse, answered as 503)."""
        if self.neo4j_password is not None:
            return self.neo4j_user, self.neo4j_password.get_secret_value()
        try:
            return self.neo4j_user, self.neo4j_password_file.read_text(encoding="utf-8").strip()
        except FileNotFoundError:
            return self.neo4j_user, ""

    @property
    def embedding_dir(self) -> Path:
        """The content-addressed store of the embedding models' weights (``<sha256>.pt``)."""
        return self.var_dir / "embeddings"


def short_api_keys(value: str) -> list[int]:
    """Positions (1-based, as :func:`parse_api_keys` counts) of keys shorter than
    :data:`MIN_API_KEY_CHARS`; the keys themselves are secrets and are never named."""
    items = [raw.strip() for raw in value.split(",")]
    return [i for i, item in enumerate(items, 1) if item and len(item.rpartition(":")[0]) < MIN_API_KEY_CHARS]


def parse_api_keys(value: str) -> dict[str, Scope]:
    """Parse ``key:scope,key:scope`` into a mapping; raise ValueError naming the bad item."""
    keys: dict[str, Scope] = {}
    for position, raw in enumerate(value.split(","), 1):
        item = raw.strip()
        if not item:
            continue
        key, sep, scope = item.rpartition(":")
        if not sep or not key or scope not in ("read", "write"):
            # The item holds a secret: name its position and scope, never the key itself.
            raise ValueError(
                f"bad API key item #{position} (scope {scope if sep else None!r}): expected 'key:read' or 'key:write'"
            )
        keys[key] = "write" if scope == "write" else "read"
    return keys


@lru_cache(maxsize=1)
def get_settings() -> Settings:
    return Settings()
