"""`esp render` (videos and stills) and `esp serve` (the local web viewer).

Both need the optional extra `esp-creatures[viewer]`; without it they say what to
install. See docs/viewer.md.
"""

from __future__ import annotations

import argparse
import importlib.util
from pathlib import Path
from typing import Any

from esp.errors import EspError, InputError

_VIEWER_MODULES = {"render": ("PIL", "imageio_ffmpeg"), "serve": ("starlette", "uvicorn")}


def _drive(text: str) -> tuple[str, float]:
    key, sep, value = text.partition("=")
    try:
        if not sep or not key:
            raise ValueError
        return key, float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected SKILL=VALUE, got {text!r}") from None


def _require(command: str) -> None:
    missing = [m for m in _VIEWER_MODULES[command] if importlib.util.find_spec(m) is None]
    if missing:
        raise EspError(f"`esp {command}` needs the viewer extra ({', '.join(missing)} "
                       "missing): pip install 'esp-creatures[viewer]'")


def add_commands(sub: Any, handlers: dict[str, Any]) -> None:
    p = sub.add_parser("render", help="render a genome or trace to .mp4, .gif or .png")
    p.add_argument("source", type=Path, metavar="GENOME_OR_TRACE")
    p.add_argument("--out", type=Path, required=True, help="output file: .mp4, .gif or .png")
    p.add_argument("--size", default="640x480", help="WIDTHxHEIGHT in pixels (640x480)")
    p.add_argument("--fps", type=int, default=30, help="frames per second (30)")
    p.add_argument("--duration", type=float, help="seconds to show (default: all)")
    p.add_argument("--at", type=float, help="time in s of a .png still (default: middle)")
    p.add_argument("--task", default="forward", help="task whose scenario a genome runs")
    p.add_argument("--scene", type=Path, help="scene file, JSON or TOML (docs/scene.md)")
    p.add_argument("--drive", type=_drive, action="append", default=[],
                   metavar="SKILL=VALUE", help="hold a skill's sigma node (repeatable)")
    handlers["render"] = cmd_render

    p = sub.add_parser("serve", help="the web viewer: replay, live light, brain, runs")
    p.add_argument("paths", type=Path, nargs="*", metavar="RUN",
                   help="run folders, folders of genomes/traces, or files (default: .)")
    p.add_argument("--port", type=int, default=8000)
    p.add_argument("--host", default="127.0.0.1",
                   help="address to bind (default 127.0.0.1: this machine only)")
    handlers["serve"] = cmd_serve


def _size(text: str) -> tuple[int, int]:
    w, sep, h = text.lower().partition("x")
    if not sep or not w.isdigit() or not h.isdigit():
        raise InputError("<argument>", "size", f"expected WIDTHxHEIGHT, got {text!r}")
    return int(w), int(h)


def cmd_render(args: argparse.Namespace) -> int:
    from esp.viewer.gl import choose_backend

    _require("render")
    choose_backend()
    from esp.sim.scenefile import load_scene_file
    from esp.viewer.render import FORMATS, RenderOptions, render_trace
    from esp.viewer.traces import load_any

    if args.out.suffix.lower() not in FORMATS:
        raise InputError(str(args.out), "", f"unknown output type; use {', '.join(FORMATS)}")
    width, height = _size(args.size)
    kw: dict[str, Any] = {"task": args.task}
    if args.scene:
        kw["scene_file"] = load_scene_file(args.scene)
    if args.drive:
        kw["drive_names"] = dict(args.drive)
    if args.duration is not None:
        if args.duration <= 0:
            raise InputError("<argument>", "duration", "must be positive")
        kw["duration"] = args.duration
    trace = load_any(args.source, **kw)
    options = RenderOptions(width=width, height=height, fps=args.fps,
                            duration=args.duration, at=args.at)
    out = render_trace(trace, args.out, options)
    print(f"{out} written")
    return 0


def cmd_serve(args: argparse.Namespace) -> int:
    _require("serve")
    from esp.viewer.server import serve

    return serve(args.paths or [Path(".")], host=args.host, port=args.port)
