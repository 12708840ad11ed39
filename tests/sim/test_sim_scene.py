"""Procedural scene: compact default layout, MJCF export, layout files."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import mujoco
import numpy as np
from typer.testing import CliRunner

from services.cli.sim import app
from services.sim.scene import LayoutSpec, build_spec, export_xml
from services.sim.ur5 import REACH


def test_default_layout_is_compact_and_overlapping() -> None:
    layout = LayoutSpec.compact(4)
    bases = np.array(layout.base_positions)
    gaps = [np.linalg.norm(a - b) for a, b in itertools.combinations(bases, 2)]
    assert min(gaps) == np.float64(min(gaps))
    assert abs(min(gaps) - 1.0) < 1e-9  # 1 m square
    assert min(gaps) < 2 * REACH


def test_scene_compiles_for_many_arm_counts() -> None:
    for n in (1, 2, 3, 5):
        model = build_spec(LayoutSpec.compact(n)).compile()
        assert model.nu == 6 * n
        assert model.nq == 6 * n


def test_export_round_trip(tmp_path: Path) -> None:
    path = export_xml(LayoutSpec.compact(3), tmp_path / "scene.xml")
    model = mujoco.MjModel.from_xml_path(str(path))
    assert model.nq == 18
    assert model.site("target_2").id >= 0


def test_layout_json_round_trip_and_shuffle(tmp_path: Path) -> None:
    layout = LayoutSpec.compact(4)
    (tmp_path / "l.json").write_text(json.dumps(layout.to_dict()))
    assert LayoutSpec.load(tmp_path / "l.json") == layout
    shuffled = layout.shuffled(seed=3)
    assert shuffled.n_arms == 4
    assert shuffled != layout
    assert shuffled == layout.shuffled(seed=3)


def test_cli_export(tmp_path: Path) -> None:
    out = tmp_path / "s.xml"
    result = CliRunner().invoke(app, ["export", "--arms", "2", "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert mujoco.MjModel.from_xml_path(str(out)).nu == 12


def test_randomised_layout_is_seeded_and_within_its_ranges() -> None:
    draws = [LayoutSpec.randomised(4, np.random.default_rng(s), spacing=(0.8, 1.2), jitter=0.1) for s in (1, 1, 2)]
    assert draws[0] == draws[1] and draws[0] != draws[2]
    for layout in draws:
        xy = np.array(layout.base_positions)[:, :2]
        neighbours = np.linalg.norm(xy - np.roll(xy, -1, axis=0), axis=1)
        # spacing 0.8-1.2 m, each end moved at most 0.1 m along x and y
        assert np.all((neighbours > 0.8 - 0.3) & (neighbours < 1.2 + 0.3))
        assert all(-np.pi <= y <= np.pi for y in layout.base_yaws)
