"""Ingest throughput: the service's batched path vs. one transaction per item.

Generates a deterministic (seeded) IKG of ``cells`` x 50 nodes and ``cells`` x 150 edges
(2,000 cells: 100,000 nodes, 300,000 edges) with ontology labels, valid endpoint pairs and
small realistic property maps. A *cell* is one robot (Resource) with its components, tasks,
sub-tasks, functions, objects, templates, environment factors and task spaces; two SIMILAR_TO
edges per cell point to tasks of *earlier* cells, so any prefix of cells is a closed graph.

Measured in one run, on one dedicated Neo4j (started here under ``var/bench/`` on a free port,
stopped at the end; or ``IKG_NEO4J_URI`` if set, wiped with maintenance/delete_all):

  (a) batched: ``services.ingest.writer.ingest`` (validation + one transaction per call) on the
      full graph, split into calls of ~``--batch-items`` items of whole cells (a single 400k-item
      transaction does not fit the launcher's 1 GiB heap), into a wiped db; items/s.
  (b) re-ingest of the same batches (every item unchanged); items/s.
  (c) the same work both ways, on a SAMPLE - the first ``--sample-cells`` cells (500 nodes +
      1,500 edges by default), each into a wiped db: ``writer.ingest_per_item`` (one transaction
      per item) and ``writer.ingest`` (one transaction for the sample). Both run the same
      validation and the same statements (``writer.write_prepared``: CREATE for absent rows);
      only the transaction boundaries differ. Both rates and their ratio are reported.

Usage:  .venv/bin/python bench/bench_ingest_throughput.py [--cells 2000] [--repeats 3]
Writes var/bench/ingest_throughput.json (`--update-results`: bench/results/ingest_throughput.json).
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import json
import os
import platform
import random
import shutil
import signal
import socket
import statistics
import sys
import tempfile
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path
from typing import Any

from bench.helpers import REPO_ROOT
from services.core.results import add_output_options, output_path
from services.core.settings import Settings
from services.graph.client import GraphClient
from services.ingest.models import EdgeIn, IngestBatch, NodeIn
from services.ingest.writer import ingest, ingest_per_item

BENCH_VAR = REPO_ROOT / "var" / "bench"
TARGET_ITEMS_PER_S = 50_000
NODES_PER_CELL = 50
EDGES_PER_CELL = 150
PARTS = ("base", "shoulder", "elbow", "wrist 1", "wrist 2", "wrist 3", "gripper")
VERBS = ("reach", "rotate", "support", "pick", "place", "unscrew", "insert", "inspect")
FUNCTIONS = ("assembly", "disassembly")
SHAPES = ("box", "cylinder", "plate", "bolt")


# ------------------------------------------------------------------------------ the graph


@dataclass
class Cell:
    nodes: list[dict[str, Any]] = field(default_factory=list)
    edges: list[dict[str, Any]] = field(default_factory=list)


def _node(nodes: list[dict[str, Any]], node_id: str, label: str, **props: Any) -> str:
    nodes.append({"id": node_id, "label": label, "properties": props})
    return node_id


def _edge(edges: list[dict[str, Any]], source: str, rel: str, target: str, **props: Any) -> None:
    edges.append({"source": source, "target": target, "type": rel, "properties": props})


def _cell(c: int, rng: random.Random) -> Cell:
    """One robot cell: exactly 50 nodes and 150 edges (2 of them to earlier cells)."""
    cell = Cell()
    n, e = cell.nodes, cell.edges
    tag = f"c{c:05d}"

    def w() -> float:
        return round(rng.uniform(0.5, 2.0), 3)

    res = _node(
        n, f"resource:{tag}", "Resource", name=f"UR5 {tag}", kind="robot", model="UR5",
        manufacturer="Universal Robots", dof=6, payload_kg=5.0, reach_mm=850.0,
        repeatability_mm=0.1, weight_kg=round(rng.uniform(18, 21), 2),
    )  # fmt: skip
    comps: list[str] = []
    for k in range(14):  # 7 parts, each with a sub-part: base, base link, shoulder, ...
        part = PARTS[k // 2]
        name = f"{part} {tag}" if k % 2 == 0 else f"{part} link {tag}"
        comps.append(
            _node(
                n,
                f"component:{tag}:{k:02d}",
                "Component",
                name=name,
                kind="joint" if k % 2 == 0 else "link",
                joint_index=k // 2,
                mass_kg=round(rng.uniform(0.2, 4.0), 3),
            )  # fmt: skip
        )
    tasks: list[str] = []
    for t in range(20):  # 4 tasks, each with 4 sub-tasks
        top = t % 5 == 0
        verb = VERBS[rng.randrange(len(VERBS))]
        tasks.append(
            _node(
                n,
                f"task:{tag}:{t:02d}",
                "Task",
                name=f"{verb} {tag} {t}",
                kind=verb,
                level="task" if top else "subtask",
                n_agents=rng.randint(1, 4),
            )  # fmt: skip
        )
    funcs = [
        _node(n, f"function:{tag}:{f}", "TaskFunction", name=f"{fn} {tag}", kind=fn) for f, fn in enumerate(FUNCTIONS)
    ]
    objs = [
        _node(
            n,
            f"object:{tag}:{o}",
            "ObjectEntity",
            name=f"workpiece {tag} {o}",
            kind=SHAPES[o % len(SHAPES)],
            mass_kg=round(rng.uniform(0.05, 3.0), 3),
        )  # fmt: skip
        for o in range(7)
    ]
    envs = [
        _node(n, f"env:{tag}:0", "EnvironmentFactor", name=f"temperature {tag}", kind="temperature",
              value_min=15.0, value_max=30.0, unit="degC"),
        _node(n, f"env:{tag}:1", "EnvironmentFactor", name=f"layout {tag}", kind="layout", value_text="square_1m"),
    ]  # fmt: skip
    spaces = [
        _node(
            n,
            f"space:{tag}:{s}",
            "TaskSpace",
            name=f"workspace {tag} {s}",
            bounds_min_m=[-0.8, -0.8, 0.0],
            bounds_max_m=[0.8, 0.8, 1.2],
            radius_m=round(rng.uniform(0.5, 1.0), 3),
            compact=bool(s),
        )  # fmt: skip
        for s in range(2)
    ]
    templates = [
        _node(
            n,
            f"template:{tag}:{p}",
            "ObjectTemplate",
            name=f"template {tag} {p}",
            shape=SHAPES[p],
            size_mm=[round(rng.uniform(10, 300), 1) for _ in range(3)],
            mass_kg=round(rng.uniform(0.05, 3.0), 3),
        )  # fmt: skip
        for p in range(2)
    ]
    # edges: 14 + 2 + 49 + 16 + 12 + 20 + 8 + 16 + 4 + 7 + 2 = 150
    for k, comp in enumerate(comps):  # 14 HAS_COMPONENT
        parent = res if k % 2 == 0 else comps[k - 1]
        _edge(e, parent, "HAS_COMPONENT", comp, weight=1.0)
    for comp in rng.sample(comps, 2):  # 2 CAN_USE
        _edge(e, res, "CAN_USE", comp, confidence=round(rng.random(), 3))
    for comp in comps:  # 42 HAS_PROPERTY component -> task
        for task in rng.sample(tasks, 3):
            _edge(e, comp, "HAS_PROPERTY", task, weight=w(), confidence=round(rng.random(), 3))
    for obj in objs:  # 7 HAS_PROPERTY object -> task
        _edge(e, obj, "HAS_PROPERTY", rng.choice(tasks), weight=w())
    for t, task in enumerate(tasks):
        if t % 5:
            _edge(e, tasks[t - t % 5], "HAS_SUBTASK", task, order=t % 5)  # 16
            if t % 5 > 1:
                _edge(e, tasks[t - 1], "PRECEDES", task)  # 12
        _edge(e, task, "HAS_FUNCTION", funcs[t % 2], weight=1.0)  # 20
    for task in rng.sample(tasks, 8):  # 8 OPERATES_ON
        _edge(e, task, "OPERATES_ON", rng.choice(objs), weight=w())
    for t in range(0, 20, 5):  # 4 top tasks: 16 ENVIRONMENT, 4 REQUIREMENT
        for target in (envs[0], envs[1], spaces[0], templates[0]):
            _edge(e, tasks[t], "ENVIRONMENT", target, weight=w())
        _edge(e, tasks[t], "REQUIREMENT", res, quantity=1)
    for o, obj in enumerate(objs):  # 7 ATTRIBUTE
        _edge(e, obj, "ATTRIBUTE", templates[o % 2], confidence=round(rng.random(), 3))
    for k in range(2):  # 2 SIMILAR_TO, to an earlier cell (or within cell 0)
        other = rng.randrange(c) if c else 0
        target = f"task:c{other:05d}:{rng.randrange(20):02d}" if c else tasks[k + 1]
        _edge(e, tasks[k * 5], "SIMILAR_TO", target, similarity=round(rng.uniform(0.5, 1.0), 3))
    assert len(n) == NODES_PER_CELL and len(e) == EDGES_PER_CELL, (len(n), len(e))
    return cell


def generate_graph(cells: int = 2000, seed: int = 20261213) -> list[Cell]:
    """The deterministic IKG: ``cells`` x (50 nodes, 150 edges)."""
    rng = random.Random(seed)
    return [_cell(c, rng) for c in range(cells)]


def all_nodes(graph: Sequence[Cell]) -> list[dict[str, Any]]:
    return [node for cell in graph for node in cell.nodes]


def to_batches(graph: Sequence[Cell], items_per_batch: int) -> list[IngestBatch]:
    """Whole cells per batch (nodes before edges inside a batch), ~``items_per_batch`` items each."""
    per = max(1, items_per_batch // (NODES_PER_CELL + EDGES_PER_CELL))
    batches = []
    for start in range(0, len(graph), per):
        group = graph[start : start + per]
        batches.append(
            IngestBatch(
                nodes=[NodeIn(**node) for cell in group for node in cell.nodes],
                edges=[EdgeIn(**edge) for cell in group for edge in cell.edges],
            )
        )
    return batches


# --------------------------------------------------------------------------- environment


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class _Terminated(Exception):
    pass


def install_sigterm() -> None:
    """SIGTERM/SIGHUP unwind like Ctrl-C, so ``finally`` blocks stop what we started."""

    def handler(signum: int, frame: Any) -> None:
        raise _Terminated(f"signal {signum}")

    for sig in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, handler)


@contextlib.contextmanager
def bench_neo4j(tag: str, *, keep: bool = False) -> Iterator[tuple[Settings, str]]:
    """Settings for a Neo4j to benchmark against, and how it was obtained."""
    if os.environ.get("IKG_NEO4J_URI"):
        yield Settings(), "external (IKG_NEO4J_URI), wiped with maintenance/delete_all"
        return
    from services.neo4j_local import launcher

    BENCH_VAR.mkdir(parents=True, exist_ok=True)
    var_dir = Path(tempfile.mkdtemp(prefix=f"{tag}-", dir=BENCH_VAR))
    port = free_port()
    settings = Settings(var_dir=var_dir, neo4j_bolt_port=port, neo4j_uri=f"bolt://127.0.0.1:{port}")
    try:
        t0 = time.perf_counter()
        launcher.start(settings)
        print(f"[neo4j] started on {port} in {time.perf_counter() - t0:.1f}s ({var_dir})", flush=True)
        yield (
            settings,
            f"dedicated local launcher under var/bench on port {port} "
            f"(page cache {launcher.PAGE_CACHE}, heap {settings.neo4j_heap})",
        )
    finally:
        launcher.stop(settings)
        print("[neo4j] stopped", flush=True)
        if not keep:
            shutil.rmtree(var_dir, ignore_errors=True)


async def wipe(client: GraphClient) -> None:
    await client.run_auto_commit("maintenance/delete_all")


async def neo4j_server_version(client: GraphClient) -> str:
    async with client.driver.session(database=client.settings.neo4j_database) as session:
        result = await session.run("CALL dbms.components() YIELD name, versions, edition RETURN *")
        record = await result.single(strict=True)
        return f"{record['name']} {record['versions'][0]} {record['edition']}"


def machine_info() -> dict[str, Any]:
    model = platform.processor() or ""
    with contextlib.suppress(OSError):
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    load = os.getloadavg()
    return {
        "nproc": os.cpu_count(),
        "cpu_model": model,
        "platform": platform.platform(),
        "python": platform.python_version(),
        "loadavg_at_start": [round(x, 2) for x in load],
    }


def package_versions(*names: str) -> dict[str, str]:
    out = {}
    for name in names:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def median(values: Sequence[float]) -> float:
    return float(statistics.median(values))


def write_json(path: Path, payload: dict[str, Any]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(payload, indent=2) + "\n", encoding="utf-8")
    tmp.replace(path)


# ---------------------------------------------------------------------------- measures


async def ingest_batches(client: GraphClient, batches: Sequence[IngestBatch], batch_size: int) -> dict[str, Any]:
    """The service path; returns wall time and summed counts."""
    counts = {kind: {"created": 0, "updated": 0, "unchanged": 0} for kind in ("nodes", "edges")}
    t0 = time.perf_counter()
    for batch in batches:
        result = await ingest(client, batch, max_items=batch.size, batch_size=batch_size)
        for kind in ("nodes", "edges"):
            for key, value in getattr(result, kind).model_dump().items():
                counts[kind][key] += value
    wall = time.perf_counter() - t0
    items = sum(b.size for b in batches)
    return {"items": items, "calls": len(batches), "wall_s": round(wall, 3), "items_per_s": round(items / wall, 1),
            "counts": counts}  # fmt: skip


async def per_item(client: GraphClient, batch: IngestBatch) -> dict[str, Any]:
    """Baseline: ``writer.ingest_per_item``, the same validation and statements, one transaction per item."""
    t0 = time.perf_counter()
    result = await ingest_per_item(client, batch)
    wall = time.perf_counter() - t0
    counts = {kind: getattr(result, kind).model_dump() for kind in ("nodes", "edges")}
    return {"items": batch.size, "calls": batch.size, "wall_s": round(wall, 3),
            "items_per_s": round(batch.size / wall, 1), "counts": counts}  # fmt: skip


async def run(args: argparse.Namespace) -> dict[str, Any]:
    t0 = time.perf_counter()
    graph = generate_graph(args.cells, args.seed)
    t_gen = time.perf_counter() - t0
    t0 = time.perf_counter()
    batches = to_batches(graph, args.batch_items)
    sample = to_batches(graph[: args.sample_cells], 10**9)[0]
    sample_head = to_batches(graph[:1], 10**9)[0]  # one cell: warms the per-item plans
    t_parse = time.perf_counter() - t0
    n_nodes = sum(len(b.nodes) for b in batches)
    n_edges = sum(len(b.edges) for b in batches)
    print(f"[graph] {n_nodes} nodes, {n_edges} edges, {len(batches)} batches; generate {t_gen:.1f}s, "
          f"pydantic {t_parse:.1f}s; sample {len(sample.nodes)}+{len(sample.edges)}", flush=True)  # fmt: skip

    measurements: dict[str, list[dict[str, Any]]] = {"batched_full": [], "reingest_full": [],
                                                     "batched_sample": [], "per_item_sample": []}  # fmt: skip
    with bench_neo4j("ingest", keep=args.keep) as (settings, neo4j_how):
        client = GraphClient(settings)
        try:
            await client.ensure_schema()
            server = await neo4j_server_version(client)
            deadline = time.monotonic() + args.total_time_cap_s
            for _ in range(args.warmup_repeats):  # untimed: JIT, plan cache, page cache
                await wipe(client)
                await per_item(client, sample_head)
                await wipe(client)
                await ingest_batches(client, batches, args.batch_size)
                await ingest_batches(client, batches[:2], args.batch_size)
                print("[bench] warm-up done", flush=True)
            for rep in range(args.repeats):
                if time.monotonic() > deadline:
                    print("[bench] total time cap reached", flush=True)
                    break
                # The same items, the same statements: one transaction per item, then one for all.
                # Each timed run follows an untimed one on the same (wiped) graph, so both find
                # their plans cached for an empty graph: a wipe changes the statistics enough for
                # Neo4j to re-plan every statement, which would otherwise land in the timed run.
                await wipe(client)
                await per_item(client, sample_head)
                await wipe(client)
                m = await per_item(client, sample)
                assert m["counts"] == expected_counts(sample), m
                measurements["per_item_sample"].append(m)
                print(f"[{rep}] per-item sample  {m['items_per_s']:>9.0f} items/s ({m['items']} in {m['wall_s']}s)",
                      flush=True)  # fmt: skip
                await wipe(client)
                await ingest_batches(client, [sample], args.batch_size)
                await wipe(client)
                m = await ingest_batches(client, [sample], args.batch_size)
                assert m["counts"] == expected_counts(sample), m
                measurements["batched_sample"].append(m)
                print(f"[{rep}] batched sample   {m['items_per_s']:>9.0f} items/s ({m['wall_s']}s)", flush=True)
                await wipe(client)
                m = await ingest_batches(client, batches, args.batch_size)
                assert m["counts"]["nodes"]["created"] == n_nodes and m["counts"]["edges"]["created"] == n_edges, m
                measurements["batched_full"].append(m)
                print(f"[{rep}] batched full     {m['items_per_s']:>9.0f} items/s ({m['wall_s']}s)", flush=True)
                m = await ingest_batches(client, batches, args.batch_size)
                assert m["counts"]["nodes"]["unchanged"] == n_nodes and m["counts"]["edges"]["unchanged"] == n_edges, m
                measurements["reingest_full"].append(m)
                print(f"[{rep}] re-ingest full   {m['items_per_s']:>9.0f} items/s ({m['wall_s']}s)", flush=True)
                for m in (measurements[k][-1] for k in measurements):
                    m["loadavg_1m_after"] = round(os.getloadavg()[0], 2)
            if not args.keep_data:
                await wipe(client)
        finally:
            await client.close()

    med = {k: median([m["items_per_s"] for m in v]) for k, v in measurements.items() if v}
    pairs = zip(measurements["batched_sample"], measurements["per_item_sample"], strict=True)
    same_work = [b["items_per_s"] / p["items_per_s"] for b, p in pairs]
    return {
        "benchmark": "ingest_throughput",
        "date": datetime.now(UTC).isoformat(timespec="seconds"),
        "machine": machine_info(),
        "versions": {"neo4j_server": server, **package_versions("neo4j", "neo4j-rust-ext", "pydantic")},
        "neo4j": neo4j_how,
        "parameters": {
            "cells": args.cells,
            "seed": args.seed,
            "nodes": n_nodes,
            "edges": n_edges,
            "batch_items": args.batch_items,
            "ingest_calls": len(batches),
            "unwind_batch_size": args.batch_size,
            "sample_cells": args.sample_cells,
            "sample_nodes": len(sample.nodes),
            "sample_edges": len(sample.edges),
            "repeats": args.repeats,
            "warmup_repeats": args.warmup_repeats,
        },  # fmt: skip
        "untimed_prep_s": {"generate": round(t_gen, 2), "pydantic_models": round(t_parse, 2)},
        "measurements": measurements,
        "median_items_per_s": med,
        "ratio_batched_vs_per_item_same_sample": round(median(same_work), 1),
        "ratio_batched_vs_per_item_same_sample_each_repeat": [round(r, 1) for r in same_work],
        "target_items_per_s": TARGET_ITEMS_PER_S,
        "target_met": med["batched_full"] >= TARGET_ITEMS_PER_S,
        "notes": [
            "items/s = (nodes+edges) / wall time of the ingest() calls, which includes validate_batch and the "
            "in-transaction reference check; building the pydantic IngestBatch models is not timed.",
            f"batched_full writes the full graph in {len(batches)} ingest() calls (one transaction each) of whole "
            "cells into a wiped db; reingest_full repeats them (every item unchanged).",
            "per_item_sample and batched_sample are the SAME items (the first sample_cells cells) with the SAME "
            "statements (writer.write_prepared: CREATE for absent rows), each into a wiped db: one transaction "
            "per item vs one transaction for the sample. Their ratio is the honest batching gain.",
        ],
        "command": " ".join([".venv/bin/python", "bench/bench_ingest_throughput.py", *sys.argv[1:]]),
    }


def expected_counts(batch: IngestBatch) -> dict[str, dict[str, int]]:
    """Counts of a batch written into an empty graph: every item created."""
    return {
        "nodes": {"created": len(batch.nodes), "updated": 0, "unchanged": 0},
        "edges": {"created": len(batch.edges), "updated": 0, "unchanged": 0},
    }


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cells", type=int, default=2000, help="50 nodes + 150 edges each (default 2000)")
    p.add_argument("--seed", type=int, default=20261213)
    p.add_argument("--batch-items", type=int, default=50_000, help="items per ingest() call (whole cells)")
    p.add_argument("--batch-size", type=int, default=5_000, help="rows per UNWIND (IKG_INGEST_BATCH_SIZE)")
    p.add_argument("--sample-cells", type=int, default=10, help="cells in the same-work sample (50+150 items each)")
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--warmup-repeats", type=int, default=1, help="untimed cycles before the timed repeats")
    p.add_argument("--total-time-cap-s", type=float, default=1200.0, help="no new repeat starts after this")
    p.add_argument("--keep", action="store_true", help="keep the var/bench store directory")
    p.add_argument("--keep-data", action="store_true", help="do not wipe the graph at the end")
    add_output_options(p, "ingest_throughput", flag="--out")
    return p.parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(argv)
    install_sigterm()
    result = asyncio.run(run(args))
    out = output_path(args, "ingest_throughput")
    write_json(out, result)
    print(json.dumps({k: result[k] for k in ("median_items_per_s", "ratio_batched_vs_per_item_same_sample")}))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
