"""Which physics a figure was measured with: MuJoCo's version and the CPU.

A genome scores the same on every run and worker count of one machine, but MuJoCo's
floating point differs in its last bits between releases and between CPU makers, and a
creature's trial is chaotic enough to carry that into a different score (zoo/forward's
walker: 0.922 recorded with MuJoCo 4.0.1 on an Intel Xeon, 0.929 with 4.0.1 and 0.935
with 4.1.0 on an AMD EPYC). Exact figures are therefore recorded with the platform they
came from (zoo/platform.toml), and compared exactly only on that platform.
"""

from __future__ import annotations

from pathlib import Path


def cpu_vendor() -> str:
    """The CPU's vendor id (GenuineIntel, AuthenticAMD, ...), else 'unknown'."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("vendor_id"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    import platform

    return platform.processor() or "unknown"


def physics_platform() -> dict:
    """{"mujoco": version, "cpu_vendor": vendor}: what an exact figure depends on."""
    import mujoco

    return {"mujoco": mujoco.__version__, "cpu_vendor": cpu_vendor()}
