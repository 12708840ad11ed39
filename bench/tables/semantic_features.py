"""Docs table: which features bare-text semantic search ranks on (embedding, text block, fusion)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bench.tables.common import load, table
from services.core.settings import Settings

FEATURES = {
    "search": "trained embedding (query embedded inductively)",
    "search_text_block_only": "text block alone",
    "search_fusion": "fusion (mean of the two cosines)",
}
SETTING_SECTION = {"embedding": "search", "text": "search_text_block_only"}
"""``IKG_SEMANTIC_TEXT_FEATURES`` value -> the section of the results it ranks like."""


def _cells(section: dict[str, Any]) -> list[str]:
    return [
        f"{section['all']['mrr']['mean']:.3f} ± {section['all']['mrr']['sd']:.3f}",
        f"{section['all']['hits_at_1']['mean']:.3f}",
        f"{section['all']['hits_at_3']['mean']:.3f}",
        f"{section['name']['mrr']['mean']:.3f}",
        f"{section['paraphrase']['mrr']['mean']:.3f}",
    ]


def render(results_dir: Path) -> str:
    data = load(results_dir, "semantic_features")
    rows = []
    best: tuple[float, str, str] = (-1.0, "", "")
    for encoder, result in data["encoders"].items():
        for section, label in FEATURES.items():
            if section not in result:
                continue
            rows.append([f"`{encoder}`", label, *_cells(result[section])])
            best = max(best, (result[section]["all"]["mrr"]["mean"], encoder, label))
    header = ["text encoder", "features ranked", "MRR (mean ± sd)", "Hits@1", "Hits@3", "MRR, name variants",
              "MRR, paraphrases"]  # fmt: skip
    q = data["queries"]
    default = Settings.model_fields["semantic_text_features"].default
    served = FEATURES[SETTING_SECTION[default]]
    verdict = "the best measured" if served == best[2] else f"**not** the best measured ({best[2]})"
    return (
        table(header, rows)
        + f"\nBest: **{best[2]}** with `{best[1]}` text features (MRR {best[0]:.3f}). "
        + f"Served by default (`IKG_SEMANTIC_TEXT_FEATURES={default}`): {served}, {verdict}. "
        + f"{q['n']} bare-text queries "
        + f"([{q['file']}](../{q['file']})) on the seed IKG (10 % of the edges held out, one model per "
        + f"seed, seeds {next(iter(data['configs'].values()))['seeds']}). "
        + f"Reproduce: `.venv/bin/python {data['command'].removeprefix('python ').strip()}`.\n"
    )
