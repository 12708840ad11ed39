"""The learning benchmark end to end in a real process: stopped by SIGTERM, it still
evaluates its final policy with and without the layer on both ranges and writes its result."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
# No gradient step (learning starts after the step count), so the run reaches its first
# progress report, where it stops, in seconds.
TINY = [
    "--arms", "2", "--horizon", "20", "--timesteps", "1000000", "--learning-starts", "1000000",
    "--batch-size", "32", "--buffer-size", "20000", "--net-arch", "32,32", "--eval-every", "0",
    "--checkpoint-every", "0", "--no-tensorboard", "--safety-prediction", "kinematic",
    "--final-episodes", "1", "--final-holdout-episodes", "1",
]  # fmt: skip


def test_sigterm_stops_the_run_which_still_evaluates_and_writes_its_result(tmp_path: Path) -> None:
    out = tmp_path / "result.json"
    log = tmp_path / "log.txt"
    args = [sys.executable, "bench/bench_learning.py", "--seed", "3", *TINY, "--out", str(tmp_path / "run")]
    with log.open("w") as fh:
        proc = subprocess.Popen(
            [*args, "--json", str(out)], cwd=ROOT, stdout=fh, stderr=subprocess.STDOUT, env={**os.environ}
        )
        deadline = time.monotonic() + 600
        while "cpu_model" not in log.read_text() and time.monotonic() < deadline:  # the run has begun
            assert proc.poll() is None, log.read_text()
            time.sleep(0.5)
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=600) == 0, log.read_text()
    result = json.loads(out.read_text())
    assert result["stopped_by_sigterm"] and not result["budget_stopped"]
    assert 0 < result["train"]["timesteps"] < 1_000_000
    assert result["final_eval_holdout"]["extra"]["safety_layer"] is None
    layer = result["final_eval_holdout_other_layer"]["extra"]["safety_layer"]
    assert layer["prediction"] == "kinematic" == result["decision_time"]["prediction"]
    assert result["machine"]["cpu_model"]
