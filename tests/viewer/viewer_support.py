"""Shared pieces of the viewer tests: the CLI in a subprocess, skips, artifacts."""

from __future__ import annotations

import ctypes.util
import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
ZOO = ROOT / "zoo"
ARTIFACTS = ROOT / "test-artifacts" / "viewer"
CHROMIUM = Path("/usr/bin/chromium")


def esp(*args, cwd=None, timeout=120):
    return subprocess.run([sys.executable, "-m", "esp.cli", *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, timeout=timeout)


def have(*modules: str) -> bool:
    return all(importlib.util.find_spec(m) is not None for m in modules)


needs_render = pytest.mark.skipif(
    not have("PIL", "imageio_ffmpeg")
    or not (ctypes.util.find_library("OSMesa") or ctypes.util.find_library("EGL")),
    reason="needs the viewer extra and libosmesa6 (or EGL)")
needs_server = pytest.mark.skipif(not have("starlette", "uvicorn", "websockets"),
                                  reason="needs the viewer extra")
needs_browser = pytest.mark.skipif(not (have("playwright") and CHROMIUM.exists()),
                                   reason="needs Python playwright and /usr/bin/chromium")


@pytest.fixture(scope="session")
def artifacts() -> Path:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    return ARTIFACTS
