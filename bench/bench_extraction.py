"""Knowledge-extraction benchmarks (section 3.1.1): extraction throughput with the blank
spaCy pipeline, and entity-resolution time against graph size.

(a) throughput: the annotated corpus (both halves, ``tests/data/extraction``) repeated
    ``--repeats`` times through ``extract_documents`` (term-corpus NER + relations +
    attributes) with spaCy's blank English; documents/s and tokens/s. Baseline measured
    in the same run: the same documents through the bare blank pipeline (tokenizer +
    sentencizer only), so ``ratio`` is the share of raw spaCy speed our rules keep.
(b) resolution: seeded synthetic graphs of 1k, 10k and 100k names (manufacturing words +
    model codes, 5 labels); N/10 query names (half are variants of stored names, half are
    new) resolved through the blocking index. Time per query, total time, and the
    exponent k of total ~ N^k fitted over the sizes (k ~ 1: linear; all-pairs would be 2).
    Baseline in the same run: brute force (score every stored name of the label) on a
    sample of queries, per query and extrapolated to the full query set.

Usage:  .venv/bin/python bench/bench_extraction.py [--repeats 20] [--sizes 1000 10000 100000]
Writes extraction_throughput.json and extraction_resolution.json under var/bench/ (`--update-results`:
bench/results/, which the docs read).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import random
import time
from datetime import UTC, datetime
from importlib import metadata
from typing import Any

from services.core.results import add_update_option, results_dir
from services.extraction.evaluation import HALVES, load_half
from services.extraction.models import TextDocument
from services.extraction.pipeline import TermMatcher, extract_documents, load_nlp
from services.extraction.resolution import KnownEntity, ResolutionIndex
from services.extraction.terms import build_corpus
from services.ontology import get_ontology

SEED = 20261214
WORDS = (
    "gripper vacuum suction camera sensor torque force motor gearbox brake encoder flange wrist elbow shoulder base "
    "joint cable connector busbar module cell pack cover screw bolt nut housing tray pallet conveyor feeder spindle "
    "cutter drill nutrunner controller pendant fence curtain lamp valve pump hose clamp fixture jig plate bracket"
).split()
LABELS = ("Resource", "Component", "ObjectEntity", "Task", "EnvironmentFactor")


def machine() -> dict[str, Any]:
    return {
        "nproc": os.cpu_count(),
        "platform": platform.platform(),
        "python": platform.python_version(),
        "loadavg_at_start": [round(x, 2) for x in os.getloadavg()],
    }


def versions() -> dict[str, str]:
    return {p: metadata.version(p) for p in ("spacy", "rapidfuzz", "pint")}


def bench_throughput(repeats: int) -> dict[str, Any]:
    docs = [
        TextDocument(id=f"{d['id']}.{r}", text=d["text"]) for r in range(repeats) for h in HALVES for d in load_half(h)
    ]
    nlp = load_nlp("")
    matcher = TermMatcher.build(nlp, build_corpus(get_ontology()))
    list(extract_documents(docs[:8], nlp, matcher))  # warm-up
    started = time.perf_counter()
    extractions = list(extract_documents(docs, nlp, matcher))
    ours = time.perf_counter() - started
    tokens = sum(ex.tokens for ex in extractions)
    started = time.perf_counter()
    for _ in nlp.pipe((d.text for d in docs), batch_size=32):
        pass
    bare = time.perf_counter() - started
    return {
        "benchmark": "extraction_throughput",
        "command": f".venv/bin/python bench/bench_extraction.py --repeats {repeats}",
        "pipeline": "blank:en + sentencizer + term corpus rules",
        "documents": len(docs),
        "tokens": tokens,
        "terms": len(matcher.corpus),
        "seconds": round(ours, 4),
        "docs_per_s": round(len(docs) / ours, 1),
        "tokens_per_s": round(tokens / ours, 0),
        "baseline": {
            "what": "the same documents through the bare blank pipeline (tokenizer + sentencizer)",
            "seconds": round(bare, 4),
            "docs_per_s": round(len(docs) / bare, 1),
            "tokens_per_s": round(tokens / bare, 0),
        },
        "ratio_to_baseline": round(bare / ours, 4),
    }


def synthetic(n: int, rng: random.Random) -> list[KnownEntity]:
    out = []
    for i in range(n):
        words = rng.sample(WORDS, rng.randint(1, 3))
        code = f"{rng.choice('ABCDEFGHKLMNPRSTXZ')}{rng.choice('ABCDEFGHKLMNPRSTXZ')}-{rng.randint(1, 99_999)}"
        out.append(KnownEntity(f"x:{i}", LABELS[i % len(LABELS)], (f"{' '.join(words)} {code}",)))
    return out


def variant(name: str, rng: random.Random) -> str:
    roll = rng.random()
    if roll < 0.33:
        return name.replace("-", "")
    if roll < 0.66:
        return name.upper()
    return name.replace("-", " ")


def queries(entities: list[KnownEntity], m: int, rng: random.Random) -> list[tuple[str, str, str | None]]:
    out: list[tuple[str, str, str | None]] = []
    fresh = synthetic(m, random.Random(rng.random()))
    for i in range(m):
        if i % 2 == 0:
            e = rng.choice(entities)
            out.append((variant(e.names[0], rng), e.label, e.id))
        else:
            out.append((fresh[i].names[0] + " new", fresh[i].label, None))
    return out


def brute_force(index: ResolutionIndex, name: str, label: str) -> None:
    for e in index.entities:
        if e.label == label:
            index.score(name, e)


def bench_resolution(sizes: list[int], threshold: float, brute_sample: int) -> dict[str, Any]:
    rows = []
    for n in sizes:
        rng = random.Random(SEED + n)
        entities = synthetic(n, rng)
        started = time.perf_counter()
        index = ResolutionIndex.build(entities)
        build = time.perf_counter() - started
        qs = queries(entities, max(100, n // 10), rng)
        started = time.perf_counter()
        hits = 0
        for name, label, expected in qs:
            best = next(iter(index.candidates(name, label)), None)
            got = best.entity.id if best is not None and best.score >= threshold else None
            hits += got == expected
        total = time.perf_counter() - started
        sample = qs[:brute_sample]
        started = time.perf_counter()
        for name, label, _ in sample:
            brute_force(index, name, label)
        brute_per_query = (time.perf_counter() - started) / len(sample)
        rows.append(
            {
                "names": n,
                "queries": len(qs),
                "index_build_s": round(build, 4),
                "resolve_total_s": round(total, 4),
                "per_query_ms": round(1000 * total / len(qs), 4),
                "accuracy": round(hits / len(qs), 4),
                "brute_force_per_query_ms": round(1000 * brute_per_query, 3),
                "brute_force_total_s_extrapolated": round(brute_per_query * len(qs), 2),
                "speedup_vs_brute_force": round(brute_per_query * len(qs) / total, 1),
            }
        )
    first, last = rows[0], rows[-1]
    exponent = math.log(last["resolve_total_s"] / first["resolve_total_s"]) / math.log(last["names"] / first["names"])
    return {
        "benchmark": "extraction_resolution",
        "command": ".venv/bin/python bench/bench_extraction.py --sizes " + " ".join(str(s) for s in sizes),
        "workload": "N stored names; N/10 queries (half variants of stored names, half new); merge threshold "
        f"{threshold}",
        "rows": rows,
        "growth_exponent": round(exponent, 3),
        "growth_note": "total resolution time ~ N^k over the sizes; all-pairs comparison would give k = 2",
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=20, help="Copies of every annotated set.")
    parser.add_argument("--sizes", type=int, nargs="+", default=[1_000, 10_000, 100_000])
    parser.add_argument("--brute-sample", type=int, default=50, help="Queries timed with brute force per size.")
    parser.add_argument("--threshold", type=float, default=None, help="Merge threshold (default: settings).")
    add_update_option(parser)
    args = parser.parse_args(argv)
    results = results_dir(update_results=args.update_results)
    from services.core.settings import get_settings

    threshold = args.threshold if args.threshold is not None else get_settings().extraction_merge_threshold
    results.mkdir(parents=True, exist_ok=True)
    common = {"date": datetime.now(UTC).isoformat(timespec="seconds"), "machine": machine(), "versions": versions()}
    throughput = {**bench_throughput(args.repeats), **common}
    (results / "extraction_throughput.json").write_text(json.dumps(throughput, indent=2) + "\n", encoding="utf-8")
    print(json.dumps({k: throughput[k] for k in ("docs_per_s", "tokens_per_s", "ratio_to_baseline")}))
    resolution = {**bench_resolution(args.sizes, threshold, args.brute_sample), **common}
    (results / "extraction_resolution.json").write_text(json.dumps(resolution, indent=2) + "\n", encoding="utf-8")
    for row in resolution["rows"]:
        print(json.dumps(row))
    print("growth exponent", resolution["growth_exponent"])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
