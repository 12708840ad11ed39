"""``ikg embed train|status|refresh|eval|eval-ikg``: graph embeddings from the command line."""

from __future__ import annotations

import asyncio
import json
from dataclasses import fields, replace
from pathlib import Path
from typing import Any

import typer

from services.embedding.config import EmbeddingConfig

app = typer.Typer(no_args_is_help=True)  # help: services/cli/commands.py
_DEFAULTS = EmbeddingConfig()


def build_config(seed: int, epochs: int, dim: int, overrides: list[str]) -> EmbeddingConfig:
    """The defaults of :class:`EmbeddingConfig` with the given flags and ``--set key=value``."""
    config = replace(_DEFAULTS, seed=seed, epochs=epochs, dim=dim)
    types = {f.name: type(getattr(_DEFAULTS, f.name)) for f in fields(EmbeddingConfig)}
    for item in overrides:
        key, sep, raw = item.partition("=")
        if not sep or key not in types:
            raise typer.BadParameter(f"--set {item!r}: expected key=value with key in {sorted(types)}")
        kind = types[key]
        value: Any = raw.lower() in ("1", "true", "yes") if kind is bool else kind(raw)
        config = replace(config, **{key: value})
    return config


SEED = typer.Option(_DEFAULTS.seed, "--seed", help="Seeds torch and numpy (reproducible).")
EPOCHS = typer.Option(_DEFAULTS.epochs, "--epochs", help="Passes over the training triples.")
DIM = typer.Option(_DEFAULTS.dim, "--dim", help="Embedding dimension.")
SET = typer.Option([], "--set", help="Any other EmbeddingConfig field, as key=value (repeatable).")


def _bar(total: int, desc: str) -> Any:
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="epoch")


@app.command()
def train(
    seed: int = SEED,
    epochs: int = EPOCHS,
    dim: int = DIM,
    overrides: list[str] = SET,
    evaluate: bool = typer.Option(True, "--evaluate/--no-evaluate", help="Also measure link prediction first."),
) -> None:
    """Train on the IKG in Neo4j, write the embeddings back and record the model."""
    from services.core.settings import get_settings
    from services.embedding.lifecycle import train_model
    from services.graph.client import GraphClient, GraphUnavailable

    config = build_config(seed, epochs, dim, overrides)
    settings = get_settings()
    bar = _bar(config.epochs, "training")

    def progress(epoch: int, loss: float) -> None:
        bar.update(epoch - bar.n)
        bar.set_postfix(loss=f"{loss:.4f}")

    async def run() -> Any:
        client = GraphClient(settings)
        try:
            return await train_model(client, settings, config=config, evaluate=evaluate, progress=progress)
        finally:
            await client.close()

    try:
        model = asyncio.run(run())
    except GraphUnavailable as exc:
        typer.echo(f"error: {exc}; start it with `ikg neo4j start`", err=True)
        raise typer.Exit(1) from exc
    finally:
        bar.close()
    holdout = model.metrics.get("holdout", {})
    typer.echo(
        f"embedding model v{model.version}: {model.n_nodes} nodes, {model.n_edges} edges, dim {model.dim}, "
        f"{model.train_seconds:.1f} s" + (f", held-out MRR {holdout['mrr']:.3f}" if "mrr" in holdout else "")
    )


def ensure_trained(settings: Any) -> None:
    """Train the default embedding model on the graph unless a usable current one covers
    every node (what ``ikg seed`` runs, so Algorithm 1's semantic steps are on), with a
    progress bar and one summary line."""
    import time

    from services.decomposition.semantic_index import ensure_embeddings
    from services.graph.client import GraphClient

    bar = None

    def progress(epoch: int, loss: float) -> None:
        nonlocal bar
        if bar is None:
            bar = _bar(_DEFAULTS.epochs, "embedding")
        bar.update(epoch - bar.n)
        bar.set_postfix(loss=f"{loss:.4f}")

    async def run() -> int:
        client = GraphClient(settings)
        try:
            return await ensure_embeddings(client, settings, progress=progress)
        finally:
            await client.close()

    started = time.perf_counter()
    try:
        version = asyncio.run(run())
    finally:
        if bar is not None:
            bar.close()
    if bar is None:
        typer.echo(f"embedding model v{version}: current (every node embedded)")
    else:
        typer.echo(f"embedding model v{version}: trained on the graph in {time.perf_counter() - started:.1f} s")


@app.command()
def status() -> None:
    """The current model and how many nodes are newer than it."""
    from services.core.settings import get_settings
    from services.embedding import ModelRecordInvalid, NoEmbeddingModel
    from services.embedding.lifecycle import status as get_status
    from services.graph.client import GraphClient

    async def run() -> Any:
        client = GraphClient(get_settings())
        try:
            return await get_status(client)
        finally:
            await client.close()

    try:
        st = asyncio.run(run())
    except (NoEmbeddingModel, ModelRecordInvalid) as exc:
        typer.echo(str(exc))
        raise typer.Exit(3) from exc
    m = st.model
    typer.echo(
        json.dumps(
            {"version": m.version, "trained_at": m.trained_at, "stale_nodes": st.stale_nodes, "metrics": m.metrics},
            indent=2,
        )
    )


@app.command()
def refresh() -> None:
    """Re-embed the stale nodes (added, edited, or with edges added or removed since their
    embedding) and their neighbours, without retraining."""
    from services.core.settings import get_settings
    from services.embedding import ModelUnusable, NoEmbeddingModel
    from services.embedding.inductive import refresh as run_refresh
    from services.graph.client import GraphClient

    settings = get_settings()

    async def run() -> Any:
        client = GraphClient(settings)
        try:
            return await run_refresh(client, settings)
        finally:
            await client.close()

    try:
        result = asyncio.run(run())
    except (NoEmbeddingModel, ModelUnusable) as exc:
        typer.echo(f"error: {exc}; retrain with `ikg embed train`", err=True)
        raise typer.Exit(3) from exc
    typer.echo(f"model v{result.version}: {result.stale_before} stale nodes, {result.refreshed} embeddings refreshed")


@app.command("eval")
def eval_files(
    train_file: Path = typer.Option(..., "--train", exists=True, dir_okay=False, help="TSV: head, relation, tail."),
    valid_file: Path = typer.Option(..., "--valid", exists=True, dir_okay=False),
    test_file: Path = typer.Option(..., "--test", exists=True, dir_okay=False),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object."),
    seed: int = SEED,
    epochs: int = EPOCHS,
    dim: int = DIM,
    overrides: list[str] = SET,
) -> None:
    """Train on --train and report filtered link prediction (both directions, realistic
    ties) on --test: MRR and Hits@1/3/10. Valid and test triples are filtered too."""
    import torch

    from services.core.settings import get_settings
    from services.embedding.triples import evaluate_triple_files

    torch.set_num_threads(get_settings().embedding_torch_threads)
    config = build_config(seed, epochs, dim, overrides)
    bar = None if as_json else _bar(config.epochs, "training")

    def progress(epoch: int, loss: float) -> None:
        if bar is not None:
            bar.update(epoch - bar.n)
            bar.set_postfix(loss=f"{loss:.4f}")

    result = evaluate_triple_files(train_file, valid_file, test_file, config, progress=progress)
    if bar is not None:
        bar.close()
    if as_json:
        typer.echo(json.dumps(result, sort_keys=True))
    else:
        for key in ("mrr", "hits_at_1", "hits_at_3", "hits_at_10"):
            typer.echo(f"{key}: {result[key]:.4f}")


@app.command("eval-ikg")
def eval_ikg(
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object."),
    seed: int = SEED,
    epochs: int = EPOCHS,
    dim: int = DIM,
    overrides: list[str] = SET,
) -> None:
    """Hold out a share of the IKG's edges (IKG_EMBEDDING_HOLDOUT_FRACTION), train on the
    rest from Neo4j and rank the held-out ones. Writes nothing to the graph."""
    import torch

    from services.core.settings import get_settings
    from services.embedding import store
    from services.embedding.lifecycle import evaluate_holdout
    from services.graph.client import GraphClient

    config = build_config(seed, epochs, dim, overrides)
    settings = get_settings()
    torch.set_num_threads(settings.embedding_torch_threads)

    async def pull() -> Any:
        client = GraphClient(settings)
        try:
            data, snapshot = await store.pull_graph(client, page_size=settings.embedding_page_size)
            return data, snapshot, [lb for lb in client.queries.ontology.labels if lb != store.MODEL_LABEL]
        finally:
            await client.close()

    data, snapshot, vocabulary = asyncio.run(pull())
    metrics = evaluate_holdout(data, config, fraction=settings.embedding_holdout_fraction, label_vocabulary=vocabulary)
    result = {**metrics, "snapshot_hash": snapshot, "n_nodes": data.num_nodes, "n_edges": int(data.triples.shape[0])}
    if as_json:
        typer.echo(json.dumps(result, sort_keys=True))
    else:
        for key in ("mrr", "hits_at_1", "hits_at_3", "hits_at_10"):
            typer.echo(f"{key}: {result[key]:.4f}")
