"""Pure-Python ``neo4j`` driver vs. the same driver with ``neo4j-rust-ext``.

The Rust extension is the compiled module ``neo4j._rust`` (shipped by the ``neo4j-rust-ext``
wheel inside the ``neo4j`` package). The driver imports it in try/except blocks in
``neo4j._codec.packstream`` (v1, v2, ``_common``) and ``neo4j.vector`` and falls back to pure
Python packstream when the import fails. So the same workload runs in two worker subprocesses
of this script: one as installed, one with a meta-path finder that makes ``neo4j._rust``
unimportable before ``neo4j`` is first imported. Each worker reports whether the Rust codec was
actually active, so a silently broken block would be visible in the result.

Workload (per repeat, against an already running Neo4j, ``IKG_NEO4J_URI``):
  * fetch: ``UNWIND range(1,$n) AS i RETURN i, toString(i) AS s`` with n=200,000, all records
    consumed -> records/s;
  * round trips: 2,000 sequential auto-commit ``RETURN $x AS x`` -> round-trips/s.

Usage:  .venv/bin/python bench/bench_neo4j_driver_rust_ext.py [--rounds 2] [--repeats 3]
Writes var/bench/neo4j_driver_rust_ext.json (`--update-results`: bench/results/). Starts no
server: exits 2 if Neo4j does not answer (start it with ``ikg neo4j start``).
"""

from __future__ import annotations

import argparse
import importlib.abc
import importlib.machinery
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from collections.abc import Sequence
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path
from types import ModuleType
from typing import Any

FETCH_QUERY = "UNWIND range(1, $n) AS i RETURN i, toString(i) AS s"
ROUND_TRIP_QUERY = "RETURN $x AS x"
MODES = ("rust", "pure")
METRICS = (
    "records_per_s",
    "round_trips_per_s",
    "records_per_client_cpu_s",
    "round_trips_per_client_cpu_s",
)


class _BlockRustExt(importlib.abc.MetaPathFinder):
    """Makes ``neo4j._rust`` (and its submodules) fail to import, as if not installed."""

    def find_spec(
        self,
        fullname: str,
        path: Sequence[str] | None,
        target: ModuleType | None = None,
    ) -> importlib.machinery.ModuleSpec | None:
        if fullname == "neo4j._rust" or fullname.startswith("neo4j._rust."):
            raise ModuleNotFoundError(f"blocked for benchmarking: {fullname}", name=fullname)
        return None


# ------------------------------------------------------------------------------------- worker


def _worker(mode: str, uri: str, user: str, password: str, database: str, args: Any) -> None:
    if mode == "pure":
        if "neo4j" in sys.modules:
            raise RuntimeError("neo4j was imported before the Rust extension could be blocked")
        sys.meta_path.insert(0, _BlockRustExt())

    import neo4j
    from neo4j._codec.packstream import v1 as packstream_v1

    rust_active = getattr(packstream_v1, "_rust_unpack", None) is not None
    if rust_active != (mode == "rust"):
        raise RuntimeError(f"mode {mode}: Rust codec active = {rust_active}, expected otherwise")

    fetch_rates: list[float] = []
    rt_rates: list[float] = []
    fetch_cpu_rates: list[float] = []
    rt_cpu_rates: list[float] = []
    with neo4j.GraphDatabase.driver(uri, auth=(user, password)) as driver:
        driver.verify_connectivity()
        with driver.session(database=database) as session:
            # Warm-up: connection, server-side plan cache, Python code paths.
            list(session.run(FETCH_QUERY, n=10_000))
            for x in range(100):
                session.run(ROUND_TRIP_QUERY, x=x).single(strict=True)

            for _ in range(args.repeats):
                t0, c0 = time.perf_counter(), time.process_time()
                count = 0
                checksum = 0
                for record in session.run(FETCH_QUERY, n=args.records):
                    count += 1
                    checksum += record[0] + len(record[1])
                elapsed = time.perf_counter() - t0
                cpu = time.process_time() - c0
                if count != args.records:
                    raise RuntimeError(f"fetched {count} records, expected {args.records}")
                fetch_rates.append(count / elapsed)
                fetch_cpu_rates.append(count / cpu)

                t0, c0 = time.perf_counter(), time.process_time()
                for x in range(args.round_trips):
                    value = session.run(ROUND_TRIP_QUERY, x=x).single(strict=True)[0]
                    if value != x:
                        raise RuntimeError(f"round trip returned {value!r} for {x!r}")
                rt_rates.append(args.round_trips / (time.perf_counter() - t0))
                rt_cpu_rates.append(args.round_trips / (time.process_time() - c0))

    json.dump(
        {
            "mode": mode,
            "rust_codec_active": rust_active,
            "records_per_s": fetch_rates,
            "round_trips_per_s": rt_rates,
            "records_per_client_cpu_s": fetch_cpu_rates,
            "round_trips_per_client_cpu_s": rt_cpu_rates,
        },
        sys.stdout,
    )


# ------------------------------------------------------------------------------------- parent


def _machine() -> dict[str, Any]:
    info: dict[str, Any] = {
        "platform": platform.platform(),
        "machine": platform.machine(),
        "cpu_count": os.cpu_count(),
        "python": sys.version.split()[0],
        "python_implementation": platform.python_implementation(),
    }
    try:
        for line in Path("/proc/cpuinfo").read_text(encoding="utf-8").splitlines():
            if line.startswith("model name"):
                info["cpu_model"] = line.split(":", 1)[1].strip()
                break
        for line in Path("/proc/meminfo").read_text(encoding="utf-8").splitlines():
            if line.startswith("MemTotal:"):
                info["mem_total_gib"] = round(int(line.split()[1]) / 1024 / 1024, 1)
                break
    except OSError:
        pass
    return info


def _version(dist: str) -> str | None:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return None


def _server_info(uri: str, user: str, password: str, database: str) -> dict[str, Any] | None:
    """Version/edition of the server, or None if it does not answer."""
    import neo4j
    from neo4j.exceptions import DriverError, Neo4jError

    try:
        with neo4j.GraphDatabase.driver(uri, auth=(user, password), connection_timeout=5.0) as driver:
            driver.verify_connectivity()
            records, _, _ = driver.execute_query(
                "CALL dbms.components() YIELD name, versions, edition RETURN name, versions, edition",
                database_=database,
            )
    except (DriverError, Neo4jError, OSError) as exc:
        print(f"Neo4j is not answering at {uri}: {exc}", file=sys.stderr)
        return None
    rec = records[0]
    return {"uri": uri, "name": rec["name"], "version": rec["versions"][0], "edition": rec["edition"]}


def _warm_server(uri: str, user: str, password: str, database: str, args: Any) -> None:
    """Let the server JIT-compile the query paths before anything is measured."""
    import neo4j

    with (
        neo4j.GraphDatabase.driver(uri, auth=(user, password)) as driver,
        driver.session(database=database) as session,
    ):
        for _ in range(3):
            list(session.run(FETCH_QUERY, n=args.records))
        for x in range(args.round_trips):
            session.run(ROUND_TRIP_QUERY, x=x).single(strict=True)


def _run_worker(mode: str, argv: list[str]) -> dict[str, Any]:
    cmd = [sys.executable, str(Path(__file__).resolve()), "--worker", mode, *argv]
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False, timeout=1800)
    if proc.returncode != 0:
        raise SystemExit(f"worker {mode} failed (exit {proc.returncode}):\n{proc.stderr}")
    result: dict[str, Any] = json.loads(proc.stdout)
    return result


def _summary(samples: list[float]) -> dict[str, float]:
    return {
        "median": round(statistics.median(samples), 1),
        "best": round(max(samples), 1),
        "worst": round(min(samples), 1),
    }


def main() -> int:
    # Imported here: nothing of the service (nor the driver) may load before the worker's import guard.
    from services.core.results import add_output_options, measured_args, output_path

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--records", type=int, default=200_000)
    parser.add_argument("--round-trips", type=int, default=2_000)
    parser.add_argument("--repeats", type=int, default=3, help="measurements per worker")
    parser.add_argument("--rounds", type=int, default=2, help="rust/pure worker pairs")
    add_output_options(parser, "neo4j_driver_rust_ext", flag="--output")
    parser.add_argument("--worker", choices=MODES, help=argparse.SUPPRESS)
    args = parser.parse_args()
    args.output = output_path(args, "neo4j_driver_rust_ext")

    from services.core.settings import get_settings

    settings = get_settings()
    uri, (user, password) = settings.neo4j_uri, settings.neo4j_auth()
    database = settings.neo4j_database

    if args.worker is not None:
        _worker(args.worker, uri, user, password, database, args)
        return 0

    server = _server_info(uri, user, password, database)
    if server is None:
        print(
            "Start it first (e.g. `.venv/bin/ikg neo4j start`) or point IKG_NEO4J_URI at one; "
            "this benchmark starts nothing itself.",
            file=sys.stderr,
        )
        return 2

    worker_argv = [
        f"--records={args.records}",
        f"--round-trips={args.round_trips}",
        f"--repeats={args.repeats}",
    ]
    _warm_server(uri, user, password, database, args)
    load_before = os.getloadavg()
    samples: dict[str, dict[str, list[float]]] = {m: {k: [] for k in METRICS} for m in MODES}
    for round_no in range(args.rounds):
        order = MODES if round_no % 2 == 0 else MODES[::-1]  # alternate to spread drift
        for mode in order:
            res = _run_worker(mode, worker_argv)
            for key in METRICS:
                samples[mode][key] += res[key]
            print(
                f"{mode:4s}: records/s {statistics.median(res['records_per_s']):>10,.0f}   "
                f"round-trips/s {statistics.median(res['round_trips_per_s']):>8,.0f}",
                file=sys.stderr,
            )
    load_after = os.getloadavg()

    results = {m: {k: _summary(v) for k, v in samples[m].items()} for m in MODES}
    ratio = {k: round(results["rust"][k]["median"] / results["pure"][k]["median"], 2) for k in METRICS}
    report = {
        "benchmark": "neo4j_driver_rust_ext",
        "date": datetime.now(UTC).isoformat(timespec="seconds"),
        "command": " ".join([Path(sys.executable).name, *measured_args(sys.argv)]),
        "machine": {
            **_machine(),
            "loadavg_before": [round(x, 2) for x in load_before],
            "loadavg_after": [round(x, 2) for x in load_after],
        },
        "versions": {
            "neo4j_driver": _version("neo4j"),
            "neo4j_rust_ext": _version("neo4j-rust-ext"),
            "server": server,
        },
        "workload": {
            "fetch_query": FETCH_QUERY,
            "records": args.records,
            "round_trip_query": ROUND_TRIP_QUERY,
            "round_trips": args.round_trips,
            "repeats_per_worker": args.repeats,
            "rounds": args.rounds,
            "fetch_size": "driver default (1000)",
            "note": "client and server share the same 2 cores (and other jobs: see loadavg); "
            "one session per worker, auto-commit queries; *_per_s are wall-clock rates, "
            "*_per_client_cpu_s divide by the client process's CPU time, which is what the "
            "Rust codec changes and is less sensitive to contention; medians over all repeats",
        },
        "results": results,
        "ratio_rust_over_pure": ratio,
        "samples": samples,
    }
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    print(json.dumps({"results": results, "ratio_rust_over_pure": ratio}, indent=2))
    print(f"wrote {args.output}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
