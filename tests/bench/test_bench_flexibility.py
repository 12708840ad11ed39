"""The flexibility benchmark runs end to end on the committed headline policy."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_flexibility_covers_every_arm_count_and_unseen_layout(tmp_path: Path) -> None:
    spec = importlib.util.spec_from_file_location("bench_flexibility", ROOT / "bench" / "bench_flexibility.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    out = tmp_path / "flex.json"
    policy = ROOT / "bench" / "results" / "policies" / "ur5x4_contested_s0"
    assert module.main(["--policy", str(policy), "--episodes", "1", "--json", str(out)]) == 0
    rows = json.loads(out.read_text())["rows"]
    settings = {(r["n_arms"], r["layout"]) for r in rows}
    assert {(n, "compact") for n in (2, 3, 4, 5, 8)} <= settings
    assert sum(layout.startswith("shuffled:") for _, layout in settings) == 3
