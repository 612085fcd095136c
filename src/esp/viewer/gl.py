"""Choose MuJoCo's OpenGL backend before mujoco is imported (it reads MUJOCO_GL once).

Without a display and without MUJOCO_GL set, OSMesa (Debian: libosmesa6) is used when
its library is present, else EGL. An explicit MUJOCO_GL is always respected.
"""

from __future__ import annotations

import ctypes.util
import os
import sys


def choose_backend() -> str:
    """Set MUJOCO_GL if unset and return the backend in force ('' means a window system)."""
    current = os.environ.get("MUJOCO_GL")
    if current is None and not os.environ.get("DISPLAY") and not os.environ.get(
            "WAYLAND_DISPLAY"):
        current = "osmesa" if ctypes.util.find_library("OSMesa") else "egl"
        if "mujoco" not in sys.modules:
            os.environ["MUJOCO_GL"] = current
    return current or ""
