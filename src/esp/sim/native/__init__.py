"""Loader for the native closed-loop core (esp/sim/native/loop.c).

The C file is compiled on first use with the system C compiler against the headers and
the `libmujoco.so.*` shipped inside the installed `mujoco` wheel, so the headers always
match the library this process runs. The shared object lands in a per-user cache keyed
by a hash of the source, the MuJoCo version, the compiler and the flags; it is written
under a temporary name and renamed into place, so parallel workers may race safely.
It is called through ctypes, which releases the GIL for the duration of the call.

Without a working compiler `load()` returns None after one warning, and rollouts use the
plain-Python path (same results, slower).
"""

from __future__ import annotations

import ctypes
import glob
import hashlib
import os
import shutil
import subprocess
import tempfile
import warnings
from functools import cache
from pathlib import Path

import mujoco

from esp.brain.nodes import NODE_TYPES

SOURCE = Path(__file__).with_name("loop.c")
# bit-identity with the Python reference needs strict IEEE evaluation: no contraction
# into fused multiply-adds, no fast-math reassociation
CFLAGS = ("-O2", "-ffp-contract=off", "-fno-fast-math", "-fPIC", "-shared", "-std=gnu11")

_P = ctypes.c_void_p
_I = ctypes.c_int
_LL = ctypes.c_longlong
_D = ctypes.c_double


class LoopStruct(ctypes.Structure):
    """Mirror of `esp_loop` in loop.c (same field order and types)."""

    _fields_ = [
        ("n_nodes", _I), ("type", _P), ("params", _P), ("input_start", _P),
        ("input_index", _P), ("delay_offset", _P), ("delay_length", _P),
        ("sensor_index", _P), ("effector_index", _P), ("n_groups", _I),
        ("group_start", _P), ("group_member", _P),
        ("out", _P), ("prev", _P), ("dprev", _P), ("delay_buf", _P), ("delay_pos", _P),
        ("delay_count", _P), ("winners", _P),
        ("n_overrides", _I), ("override_row", _P), ("override_value", _P),
        ("n_muscles", _I), ("muscle_tendon", _P), ("muscle_actuator", _P),
        ("muscle_rest", _P), ("n_receptors", _I), ("receptor_site", _P),
        ("receptor_body", _P), ("n_lights", _I), ("light_body", _P),
        ("light_strength", _P), ("falloff", _D), ("n_segments", _I), ("segment_body", _P),
        ("body_segment", _P), ("floor_geom", _I), ("speed_cap", _D),
        ("muscle_signal", _P), ("receptor_signal", _P), ("ctrl", _P), ("floor_seg", _P),
        ("step0", _LL), ("nsteps", _LL), ("measure_from", _LL), ("record_every", _LL),
        ("max_frames", _LL),
        ("rec_time", _P), ("rec_xpos", _P), ("rec_xquat", _P), ("rec_com", _P),
        ("rec_ctrl", _P), ("rec_out", _P), ("rec_muscle", _P), ("rec_receptor", _P),
        ("rec_winner", _P), ("rec_light", _P), ("rec_floor", _P), ("rec_floor_total", _P),
        ("acc", _P), ("ist", _P),
        ("n_targets", _I), ("geom_target", _P), ("target_lethal", _P), ("target_force", _P),
        ("target_touch", _P), ("rec_target", _P), ("impact_force", _D),
        ("n_immediate", _I), ("immediate_rows", _P), ("immediate_after", _P),
        ("immediate_groups", _P), ("impact_window", _I), ("floor_ring", _P),
        ("rec_floor_mean", _P), ("rec_floor_peak", _P),
        ("n_restart", _I), ("restart_rows", _P), ("clock_sigma", _P), ("restart_on", _P),
        ("clock_origin", _P),
    ]


def _mujoco_dir() -> Path:
    return Path(mujoco.__file__).parent


def _library() -> Path:
    libs = sorted(glob.glob(str(_mujoco_dir() / "libmujoco.so*")))
    if not libs:
        raise FileNotFoundError("no libmujoco.so* inside the mujoco package")
    return Path(libs[-1])


def _defines() -> list[str]:
    # node type codes come from the one table, esp.brain.nodes
    return [f"-DESP_T_{t.name.upper()}={t.code}" for t in NODE_TYPES.values()]


def _compiler() -> str | None:
    # an explicit CC is honoured as given; otherwise the usual names
    if os.environ.get("CC"):
        return shutil.which(os.environ["CC"])
    return shutil.which("cc") or shutil.which("gcc")


def cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(Path.home(), ".cache")
    return Path(base) / "esp" / "native"


def build(compiler: str) -> Path:
    """Compile loop.c (if not cached) and return the shared object's path."""
    lib = _library()
    version = subprocess.run([compiler, "--version"], capture_output=True, text=True,
                             check=True).stdout
    key = hashlib.sha256()
    for part in (SOURCE.read_bytes(), mujoco.__version__.encode(), str(lib).encode(),
                 version.encode(), " ".join(CFLAGS + tuple(_defines())).encode()):
        key.update(part)
        key.update(b"\0")
    out_dir = cache_dir()
    target = out_dir / f"esp_loop_{key.hexdigest()[:20]}.so"
    if target.exists():
        return target
    out_dir.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(suffix=".so", dir=out_dir)
    os.close(fd)
    cmd = [compiler, *CFLAGS, *_defines(), f"-I{_mujoco_dir() / 'include'}", str(SOURCE),
           "-o", tmp, str(lib), f"-Wl,-rpath,{lib.parent}", "-lm"]
    try:
        subprocess.run(cmd, capture_output=True, text=True, check=True)
        os.replace(tmp, target)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return target


@cache
def load() -> ctypes.CDLL | None:
    """The native library with `esp_run` ready to call, or None (one warning) if it
    cannot be built here."""
    compiler = _compiler()
    try:
        if compiler is None:
            raise FileNotFoundError("no C compiler found (set CC)")
        lib = ctypes.CDLL(str(build(compiler)))
    except (OSError, subprocess.CalledProcessError) as exc:
        detail = getattr(exc, "stderr", "") or str(exc)
        warnings.warn(f"esp native loop unavailable, using the Python path: {detail}",
                      RuntimeWarning, stacklevel=2)
        return None
    lib.esp_run.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.POINTER(LoopStruct)]
    lib.esp_run.restype = ctypes.c_longlong
    return lib
