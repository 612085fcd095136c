"""The local web viewer (`esp serve`): a Starlette app served by uvicorn.

HTTP (JSON unless noted):
- `/` and `/static/...`: the built front end (static/, shipped in the package).
- `/api/sources`: every source (docs of esp.viewer.catalog) with its items or run summary;
  read on each request, so a run that is still going shows its new generations.
- `/api/trace?source=ID&item=NAME` or `?source=ID&stage=N[&generation=G]`: a trace of the
  item (a trace file as is, a genome simulated on its task) or of a run's stage champion /
  a generation's best.
- WebSocket `/api/live?source=...` (same selectors): the creature simulated in real time.
  The server sends `{"type": "hello", "static", "skills", "groups"}` then
  `{"type": "frame", ...}` about 30 times a second; the page sends
  `{"type": "light", "index": 0, "x": 1.0, "y": 0.5}` or
  `{"type": "drive", "skill": "name", "value": 0.7 | null}`. A malformed message gets
  `{"type": "error", "message"}` and the session goes on.
Binds 127.0.0.1 unless told otherwise. Errors are JSON `{"error": message}` with 400, 404
or 422 (a genome that cannot become a creature).
"""

from __future__ import annotations

import asyncio
import json
import socket
import time
from collections import OrderedDict
from pathlib import Path

from starlette.applications import Starlette
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse
from starlette.routing import Mount, Route, WebSocketRoute
from starlette.staticfiles import StaticFiles
from starlette.websockets import WebSocket, WebSocketDisconnect

from esp.errors import EspError, RunError
from esp.genome.codec import genome_from_dict
from esp.viewer import catalog
from esp.viewer.traces import check_trace, is_trace, make_trace, read_json

STATIC = Path(__file__).parent / "static"
LIVE_FPS = 30
CACHE_SIZE = 32


class _BadRequest(Exception):
    def __init__(self, status: int, message: str):
        super().__init__(message)
        self.status = status


class Viewer:
    """The app's state: the sources and a small cache of simulated traces."""

    def __init__(self, paths: list[Path]):
        self.sources = {s.id: s for s in catalog.build_catalog(paths)}
        self._cache: OrderedDict = OrderedDict()

    def source(self, params) -> catalog.Source:
        sid = params.get("source", "")
        if sid not in self.sources:
            raise _BadRequest(404, f"no source {sid!r}")
        return self.sources[sid]

    def selection(self, params) -> tuple[dict, str, dict]:
        """(document, label, task info) named by a request's query parameters."""
        src = self.source(params)
        if src.kind == "run":
            try:
                stage = int(params.get("stage", ""))
                gen = params.get("generation")
                generation = None if gen in (None, "") else int(gen)
            except ValueError:
                raise _BadRequest(400, "stage and generation must be integers") from None
            try:
                doc, settings = catalog.run_genome(src.path, stage, generation)
            except KeyError as err:
                raise _BadRequest(404, f"{src.label}: no {err.args[0]}") from None
            except RunError as err:
                raise _BadRequest(404, str(err)) from None
            label = f"{src.label} stage {stage} " + (
                "champion" if generation is None else f"generation {generation} best")
            task = {"task": settings.get("task", "forward"),
                    "params": settings.get("task_params", {})}
            return doc, label, task
        name = params.get("item", "")
        try:
            path = catalog.item_path(src, name)
        except KeyError:
            raise _BadRequest(404, f"{src.label}: no item {name!r}") from None
        try:
            doc = read_json(path)
        except EspError as err:
            raise _BadRequest(422, str(err)) from None
        return doc, str(path.relative_to(src.path.parent)), {"task": "forward", "params": {}}

    def genome(self, doc: dict, label: str):
        if is_trace(doc):
            raise _BadRequest(400, f"{label}: a trace cannot be simulated live; "
                                   "open a genome")
        try:
            return genome_from_dict(doc, label)
        except EspError as err:
            raise _BadRequest(422, str(err)) from None

    def trace(self, params) -> dict:
        doc, label, task = self.selection(params)
        if is_trace(doc):
            try:
                return check_trace(doc, label)
            except EspError as err:
                raise _BadRequest(422, str(err)) from None
        key = json.dumps([doc, task], sort_keys=True)
        if key in self._cache:
            self._cache.move_to_end(key)
            return self._cache[key]
        genome = self.genome(doc, label)
        try:
            trace = make_trace(genome, task=task["task"], params=task["params"],
                               meta={"genome": label})
        except EspError as err:
            raise _BadRequest(422, f"{label}: {err}") from None
        self._cache[key] = trace
        if len(self._cache) > CACHE_SIZE:
            self._cache.popitem(last=False)
        return trace


def _error(err: _BadRequest) -> JSONResponse:
    return JSONResponse({"error": str(err)}, status_code=err.status)


def create_app(paths: list[Path]) -> Starlette:
    """The viewer app for these paths (RunError for a missing path)."""
    viewer = Viewer(paths)

    async def index(request: Request):
        return FileResponse(STATIC / "index.html")

    async def sources(request: Request):
        out = []
        for src in viewer.sources.values():
            try:
                out.append(catalog.describe(src))
            except EspError as err:
                out.append({"id": src.id, "kind": src.kind, "label": src.label,
                            "error": str(err)})
        return JSONResponse(out)

    async def trace(request: Request):
        try:
            doc = await asyncio.to_thread(viewer.trace, request.query_params)
        except _BadRequest as err:
            return _error(err)
        return JSONResponse(doc)

    async def live(ws: WebSocket):
        await ws.accept()
        try:
            doc, label, _ = viewer.selection(ws.query_params)
            session = _new_session(viewer.genome(doc, label))
        except (_BadRequest, EspError) as err:
            await ws.send_json({"type": "error", "message": str(err), "fatal": True})
            await ws.close()
            return
        await _live_loop(ws, session)

    routes = [
        Route("/", index),
        Route("/api/sources", sources),
        Route("/api/trace", trace),
        WebSocketRoute("/api/live", live),
        Mount("/static", StaticFiles(directory=STATIC), name="static"),
    ]
    return Starlette(routes=routes)


def _new_session(genome):
    from esp.sim.trace import _static
    from esp.viewer.live import LiveSession
    from esp.viewer.traces import genome_meta

    session = LiveSession(genome)
    # The same static part a trace of this creature would carry (docs/trace.md).
    session.static = _static(session.built, genome)
    session.meta = genome_meta(genome)
    return session


def _apply(session, message: str) -> None:
    """One message from the page; ValueError for anything malformed."""
    try:
        msg = json.loads(message)
    except ValueError:
        raise ValueError("not JSON") from None
    if not isinstance(msg, dict):
        raise ValueError("expected a JSON object")
    kind = msg.get("type")
    if kind == "light":
        index = msg.get("index", 0)
        if not isinstance(index, int) or isinstance(index, bool):
            raise ValueError("light index must be an integer")
        session.set_light(index, msg.get("x"), msg.get("y"), msg.get("z"))
    elif kind == "drive":
        value = msg.get("value")
        if isinstance(value, bool):
            raise ValueError("drive value must be a number or null")
        session.set_drive(str(msg.get("skill")), value)
    else:
        raise ValueError(f"unknown message type {kind!r}")


async def _live_loop(ws: WebSocket, session) -> None:
    await ws.send_json({"type": "hello", "static": session.static, "meta": session.meta,
                        "skills": list(session.skills),
                        "groups": [list(g) for g in session.genome.pandemonium]})
    period = 1.0 / LIVE_FPS

    async def receive():
        while True:
            text = await ws.receive_text()
            try:
                _apply(session, text)
            except (ValueError, TypeError) as err:
                await ws.send_json({"type": "error", "message": str(err)})

    reader = asyncio.create_task(receive())
    try:
        next_tick = time.monotonic()
        while not reader.done():
            session.advance(period)
            await ws.send_json({"type": "frame", **session.frame()})
            next_tick += period
            await asyncio.sleep(max(0.0, next_tick - time.monotonic()))
            if time.monotonic() - next_tick > 1.0:  # fell far behind: do not catch up
                next_tick = time.monotonic()
    except (WebSocketDisconnect, RuntimeError):
        pass
    finally:
        reader.cancel()
        if reader.done() and not reader.cancelled() and reader.exception() is not None:
            if not isinstance(reader.exception(), WebSocketDisconnect | RuntimeError):
                raise reader.exception()


def check_port(host: str, port: int) -> None:
    """RunError if the address cannot be bound (e.g. the port is in use)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind((host, port))
        except OSError as err:
            raise RunError(f"cannot listen on {host}:{port} ({err.strerror}); the port is "
                           "probably in use: choose another with --port") from None


def serve(paths: list[Path], host: str = "127.0.0.1", port: int = 8000) -> int:
    """Run the viewer until interrupted; the address is printed once it accepts requests."""
    import uvicorn

    app = create_app(paths)
    check_port(host, port)
    server = uvicorn.Server(uvicorn.Config(app, host=host, port=port, log_level="warning"))

    async def run() -> None:
        task = asyncio.create_task(server.serve())
        while not server.started and not task.done():
            await asyncio.sleep(0.02)
        if server.started:
            print(f"esp viewer on http://{host}:{port}/ (Ctrl-C stops it)", flush=True)
        await task

    try:
        asyncio.run(run())
    except KeyboardInterrupt:
        pass
    return 0
