"""Offscreen rendering through MuJoCo's ``Renderer`` (EGL or OSMesa when headless).

Rendering is optional: without a GL backend :class:`GLUnavailableError` says so and
names the ``MUJOCO_GL`` values to try, instead of a raw OpenGL traceback.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
from numpy.typing import NDArray


class GLUnavailableError(RuntimeError):
    """No OpenGL context could be created for offscreen rendering."""


def gl_hint() -> str:
    backend = os.environ.get("MUJOCO_GL", "<unset, glfw>")
    return (
        f"no OpenGL backend for offscreen rendering (MUJOCO_GL={backend}). "
        "Try MUJOCO_GL=egl (needs libegl1) or MUJOCO_GL=osmesa (needs libosmesa6)."
    )


def render_rgb(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    *,
    width: int = 960,
    height: int = 720,
    camera: str = "overview",
) -> NDArray[np.uint8]:
    """One RGB frame of the scene from the named camera."""
    try:
        renderer = mujoco.Renderer(model, height=height, width=width)
    except Exception as exc:  # GL errors come as several exception types
        raise GLUnavailableError(gl_hint()) from exc
    try:
        option = mujoco.MjvOption()
        option.sitegroup[2] = 1  # show the targets
        renderer.update_scene(data, camera=camera, scene_option=option)
        frame: NDArray[np.uint8] = renderer.render()
    finally:
        renderer.close()
    return frame


_PROBE = (
    "import mujoco\n"
    "m = mujoco.MjModel.from_xml_string(\"<mujoco><worldbody><geom size='.1'/>"
    '</worldbody></mujoco>")\n'
    "r = mujoco.Renderer(m, height=8, width=8)\n"
    "r.close()\n"
)


def gl_available(backend: str | None = None) -> bool:
    """True when a tiny offscreen render works with ``MUJOCO_GL=backend``.

    Probed in a subprocess because MuJoCo picks its GL backend once, at import time.
    """
    import subprocess
    import sys

    env = dict(os.environ)
    env["MUJOCO_GL"] = backend or os.environ.get("MUJOCO_GL", "egl")
    try:
        proc = subprocess.run([sys.executable, "-c", _PROBE], env=env, capture_output=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return False
    return proc.returncode == 0


def save_png(frame: NDArray[np.uint8], path: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    plt.imsave(path, frame)
    return path


def render_env_png(env: Any, path: Path, *, width: int = 960, height: int = 720) -> Path:
    """Render the env's current state (e.g. the final poses) to a PNG."""
    return save_png(render_rgb(env.model, env.data, width=width, height=height), path)


EPISODE_SIZE = (320, 240)
"""Width and height of a rendered episode: small enough to write back with every policy."""
EPISODE_EVERY = 2
"""Render every second control step (12.5 frames per second at the default 25 Hz)."""
# Shadows, reflections and the skybox are most of a software-rendered frame's cost
# (about 1.3 s against 0.15 s per 320x240 frame on the busy test machine, llvmpipe EGL).
_CHEAP_FLAGS = ("mjRND_SHADOW", "mjRND_REFLECTION", "mjRND_SKYBOX")


class EpisodeRecorder:
    """Frames of one episode from one offscreen renderer, written as an animated GIF."""

    def __init__(self, model: mujoco.MjModel, *, every: int = EPISODE_EVERY, camera: str = "overview") -> None:
        width, height = EPISODE_SIZE
        try:
            self.renderer = mujoco.Renderer(model, height=height, width=width)
        except Exception as exc:  # GL errors come as several exception types
            raise GLUnavailableError(gl_hint()) from exc
        self.option = mujoco.MjvOption()
        self.option.sitegroup[2] = 1  # show the targets
        self.every, self.camera, self.steps = every, camera, 0
        self.frames: list[NDArray[np.uint8]] = []

    def capture(self, data: mujoco.MjData) -> None:
        """Called once per control step; keeps every ``every``-th frame (and the first)."""
        if self.steps % self.every == 0:
            self.renderer.update_scene(data, camera=self.camera, scene_option=self.option)
            for flag in _CHEAP_FLAGS:
                self.renderer.scene.flags[getattr(mujoco.mjtRndFlag, flag)] = 0
            self.frames.append(self.renderer.render().copy())
        self.steps += 1

    def write_gif(self, path: Path, *, control_hz: float) -> Path:
        """The frames as a looping GIF played at the episode's real speed."""
        from PIL import Image

        if not self.frames:
            raise ValueError("no frame was captured")
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        images = [Image.fromarray(frame) for frame in self.frames]
        delay_ms = round(1000 * self.every / control_hz)
        images[0].save(path, save_all=True, append_images=images[1:], duration=delay_ms, loop=0, optimize=True)
        return path

    def close(self) -> None:
        self.renderer.close()
