"""The top-level ``ikg`` commands: where each lives and its one-line help (the one source).

`ikg --help` lists these without importing any of them, so it starts in well under a
second; a command's module (with its heavy imports: torch, MuJoCo, the Neo4j driver) is
imported only when that command runs or shows its own help.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Entry:
    module: str
    """Either defines ``app`` (a Typer sub-app) or ``register(app)``, which adds this command."""
    summary: str


COMMANDS: dict[str, Entry] = {
    "serve": Entry("services.cli.serve", "Serve the HTTP API (OpenAPI docs at /docs)."),
    "seed": Entry(
        "services.cli.graph_commands",
        "Load the paper's examples (or the given batch files) through validated, idempotent ingest.",
    ),
    "worker": Entry(
        "services.cli.worker", "Start a worker: trains queued jobs, writes policies back, runs the reconciler."
    ),
    "quality": Entry(
        "services.cli.extraction", "Quality check of the graph: uniqueness, validity, consistency, dangling, orphan."
    ),
    "neo4j": Entry("services.cli.neo4j", "Run the local (embedded) Neo4j 5.26."),
    "ontology": Entry("services.cli.graph_commands", "The IKG ontology (schema/ontology.yaml)."),
    "jobs": Entry("services.cli.worker", "Training jobs (the Celery worker pool)."),
    "extract": Entry("services.cli.extraction", "Knowledge extraction from manufacturing text (spaCy + rules)."),
    "decompose": Entry("services.cli.decompose", "Task decomposition and configuration search (Algorithm 1)."),
    "sim": Entry("services.cli.sim", "MuJoCo multi-UR5 scene tools."),
    "embed": Entry("services.cli.embed", "GCN + TransE graph embeddings (Eq. 1-3): train, status, refresh, eval."),
    "marl": Entry("services.cli.marl", "Train and evaluate shared-parameter SAC (Algorithm 2)."),
}


def summary(name: str) -> str:
    return COMMANDS[name].summary
