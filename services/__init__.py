"""The IKG-MARL service package."""

import os

# MuJoCo picks its GL backend once, when it is first imported, and several modules here
# import it, so the headless default is set before any of them: without a display,
# offscreen rendering (``ikg marl eval --render``, the episode a worker renders at
# write-back) uses EGL. An explicit MUJOCO_GL wins; without EGL installed, rendering
# reports GLUnavailableError and everything else works as before.
if not os.environ.get("DISPLAY"):
    os.environ.setdefault("MUJOCO_GL", "egl")
