"""Offscreen render (skipped with a reason when no GL backend is available).

MuJoCo chooses its GL backend at import time, so the CLI runs in a subprocess with
``MUJOCO_GL=egl`` (or whatever the environment sets).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from services.sim.render import gl_available

BACKEND = os.environ.get("MUJOCO_GL", "egl")

pytestmark = pytest.mark.skipif(
    not gl_available(BACKEND), reason=f"no OpenGL backend with MUJOCO_GL={BACKEND}; try egl/osmesa"
)


def test_render_png(tmp_path: Path) -> None:
    out = tmp_path / "scene.png"
    cmd = [
        sys.executable,
        "-m",
        "services.cli.main",
        "sim",
        "render",
        "--arms",
        "2",
        "--out",
        str(out),
        "--width",
        "160",
        "--height",
        "120",
    ]
    proc = subprocess.run(cmd, env={**os.environ, "MUJOCO_GL": BACKEND}, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    import matplotlib.image as mpimg

    img = mpimg.imread(out)
    assert img.shape[:2] == (120, 160)
    assert img.std() > 0.01  # not a blank frame
