"""The rendered episode and the ONNX actor: recorded from the last evaluation episode,
exported from the loaded model, stored content-addressed and served as verified bytes."""

from __future__ import annotations

import asyncio
import hashlib
import json
import math
from pathlib import Path

import neo4j
import numpy as np
import pytest
from fastapi.testclient import TestClient
from PIL import Image
from typer.testing import CliRunner

from services.cli.graph_commands import default_seed_files
from services.cli.marl import app as marl_app
from services.core.settings import REPO_ROOT, Settings
from services.marl.artifact import load_policy_artifact
from services.marl.evaluate import LastEpisodeGif, PolicyController, run_episodes
from services.marl.onnx_export import onnx_actions
from services.policies.media import EPISODE_FILE, ONNX_FILE, committed_media, store_media
from services.policies.seed import COMMITTED, register_committed
from services.policies.store import ArtifactStore
from services.seed.loader import seed_files
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env
from services.sim.render import EPISODE_EVERY, EPISODE_SIZE, gl_available

HEADLINE = REPO_ROOT / "bench" / "results" / "policies" / "ur5x4"
needs_gl = pytest.mark.skipif(not gl_available(), reason="no offscreen GL backend (apt-get install libegl1)")


@needs_gl
def test_the_last_episode_is_rendered_at_its_real_speed(tmp_path: Path) -> None:
    model, meta = load_policy_artifact(HEADLINE)
    env = MultiUR5Env(EnvConfig.from_dict(meta["env_config"]).with_(n_arms=2, horizon=9, seed=None))
    gif = LastEpisodeGif(2, tmp_path / "episode.gif")
    run_episodes(
        env, PolicyController(model, env.possible_agents), episodes=2, seed=3,
        on_step=gif.on_step, on_episode_end=gif.on_episode_end,
    )  # fmt: skip
    assert gif.written == tmp_path / "episode.gif"
    image = Image.open(gif.written)
    assert image.size == EPISODE_SIZE
    assert image.n_frames == math.ceil(9 / EPISODE_EVERY), "only the last episode, every other step"
    assert image.info["duration"] == round(1000 * EPISODE_EVERY / env.config.control_hz)


@needs_gl
def test_ikg_marl_eval_renders_the_whole_last_episode_to_a_gif_path(tmp_path: Path) -> None:
    out, still = tmp_path / "run.gif", tmp_path / "poses.png"
    args = ["eval", "--policy", str(HEADLINE), "--arms", "2", "--episodes", "1", "--horizon", "9", "--json"]
    result = CliRunner().invoke(marl_app, [*args, "--render", str(out)])
    assert result.exit_code == 0, result.output
    assert json.loads(result.output)["extra"]["render_gif"] == str(out)
    assert Image.open(out).n_frames == math.ceil(9 / EPISODE_EVERY)
    result = CliRunner().invoke(marl_app, [*args, "--render", str(still)])  # any other suffix: the final poses
    assert result.exit_code == 0, result.output
    assert json.loads(result.output)["extra"]["render_png"] == str(still)
    assert Image.open(still).format == "PNG"


def test_store_media_exports_an_onnx_actor_that_acts_like_the_model(tmp_path: Path) -> None:
    model, _ = load_policy_artifact(HEADLINE)
    store = ArtifactStore(tmp_path / "store")
    props = store_media(store, model=model, episode_gif=tmp_path / "not-rendered.gif", work_dir=tmp_path)
    assert set(props) == {"onnx_sha256"}, "no episode file, no episode property"
    onnx = store.path_for(props["onnx_sha256"], "onnx")
    obs = np.random.default_rng(0).uniform(-1, 1, (5, *model.observation_space.shape)).astype(np.float32)
    expected, _ = model.predict(obs, deterministic=True)
    assert np.allclose(onnx_actions(onnx, obs), expected, atol=1e-5)


def test_the_committed_policies_carry_their_episode_and_onnx(tmp_path: Path) -> None:
    """Every committed policy has its rendered episode and its ONNX actor beside the zip,
    and the ONNX acts like the zip's model."""
    store = ArtifactStore(tmp_path)
    for committed in COMMITTED:
        props = committed_media(store, committed.artifact_dir)
        assert set(props) == {"episode_sha256", "onnx_sha256"}, committed.artifact_dir
        gif = (committed.artifact_dir / EPISODE_FILE).read_bytes()
        assert props["episode_sha256"] == hashlib.sha256(gif).hexdigest() and gif.startswith(b"GIF89a")
        assert store.has(props["onnx_sha256"], "onnx")
        model, _ = load_policy_artifact(committed.artifact_dir)
        obs = np.random.default_rng(1).uniform(-1, 1, (5, *model.observation_space.shape)).astype(np.float32)
        expected, _ = model.predict(obs, deterministic=True)
        assert np.allclose(onnx_actions(committed.artifact_dir / ONNX_FILE, obs), expected, atol=1e-5)


def test_the_api_serves_the_episode_and_the_onnx_it_stored(
    api: TestClient, neo4j_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    asyncio.run(seed_files(default_seed_files(), settings=neo4j_settings))
    register_committed(neo4j_settings)
    policy = api.get("/v1/policies/policy:ur5x4").json()
    assert policy["episode_available"] and policy["onnx_available"]
    episode = api.get("/v1/policies/policy:ur5x4/episode")
    assert episode.status_code == 200 and episode.headers["content-type"] == "image/gif"
    assert episode.headers["x-content-sha256"] == hashlib.sha256(episode.content).hexdigest()
    assert episode.content == (HEADLINE / EPISODE_FILE).read_bytes()
    onnx = api.get("/v1/policies/policy:ur5x4/onnx")
    assert onnx.status_code == 200 and onnx.headers["content-disposition"].startswith("attachment")
    assert onnx.content == (HEADLINE / ONNX_FILE).read_bytes()
    # A policy node without media (as an older write-back left it): 404 problem+json, not a 5xx.
    clean_graph.execute_query("MATCH (p:Policy {id: 'policy:ur5x4'}) REMOVE p.episode_sha256, p.onnx_sha256")
    assert api.get("/v1/policies/policy:ur5x4").json()["episode_available"] is False
    for path in ("episode", "onnx"):
        missing = api.get(f"/v1/policies/policy:ur5x4/{path}")
        assert missing.status_code == 404 and missing.headers["content-type"] == "application/problem+json"
    assert api.get("/v1/policies/policy:nope/episode").status_code == 404
