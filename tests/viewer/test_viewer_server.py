"""`esp serve` over plain HTTP and WebSocket: only the given paths are served, bad input
gets clear answers, and the server keeps going."""

from __future__ import annotations

import asyncio
import json
import shutil
import socket
import subprocess
import sys
import urllib.error
import urllib.request

import pytest
from viewer_support import ROOT, ZOO, esp, needs_server

pytestmark = [pytest.mark.viewer, needs_server]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    root = tmp_path_factory.mktemp("srv")
    zoo = root / "zoo"
    shutil.copytree(ZOO, zoo)
    (zoo / "broken.json").write_text('{"schema": 1, "root": 1, "segments": '
                                     '[{"id": 1, "shape": "cube"}]}')
    (root / "secret.json").write_text('{"password": "hunter2-not-served"}')
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "esp.cli", "serve", str(zoo),
                             "--port", str(port)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, cwd=ROOT)
    line = proc.stdout.readline()
    assert line.startswith(f"esp viewer on http://127.0.0.1:{port}/"), proc.stderr.read()
    yield f"127.0.0.1:{port}"
    proc.terminate()
    proc.wait(timeout=10)


def get(host: str, path: str) -> tuple[int, bytes]:
    try:
        with urllib.request.urlopen(f"http://{host}{path}", timeout=30) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as err:
        return err.code, err.read()


def raw_get(host: str, path: str) -> bytes:
    """A request line sent as is (no client-side normalisation of `..`)."""
    h, p = host.split(":")
    with socket.create_connection((h, int(p)), timeout=10) as s:
        s.sendall(f"GET {path} HTTP/1.1\r\nHost: {host}\r\nConnection: close\r\n\r\n".encode())
        data = b""
        while chunk := s.recv(65536):
            data += chunk
    return data


def test_page_and_sources_list_the_zoo(server):
    status, body = get(server, "/")
    assert status == 200 and b"/static/app.js" in body
    status, body = get(server, "/static/app.js")
    assert status == 200 and len(body) > 10_000
    sources = json.loads(get(server, "/api/sources")[1])
    names = {it["name"]: it for it in sources[0]["items"]}
    assert "light_seeker.json" in names and "light_seeker.meta.json" not in names
    assert names["light_seeker.json"]["meta"]["origin"] == "hand-designed"


@pytest.mark.parametrize("path", [
    "/api/trace?source=s0&item=../secret.json",
    "/api/trace?source=s0&item=..%2Fsecret.json",
    "/api/trace?source=s0&item=%2Fetc%2Fpasswd",
    "/static/../../../../etc/passwd",
    "/static/%2e%2e/%2e%2e/%2e%2e/%2e%2e/etc/passwd",
    "/static/..%2f..%2f..%2fcli.py",
])
def test_nothing_outside_the_given_paths_is_served(server, path):
    reply = raw_get(server, path)
    head = reply.split(b"\r\n", 1)[0]
    assert b" 404 " in head or b" 400 " in head, head
    assert b"hunter2" not in reply and b"root:" not in reply and b"COMMAND_MODULES" not in reply


def test_a_genome_is_simulated_into_a_trace_and_a_bad_one_named(server):
    status, body = get(server, "/api/trace?source=s0&item=light_seeker.json")
    trace = json.loads(body)
    assert status == 200 and trace["schema"] == 1 and len(trace["frames"]) > 100
    assert trace["static"]["lights"], "a creature with eyes gets a light to see"
    status, body = get(server, "/api/trace?source=s0&item=broken.json")
    assert status == 422 and "segments[0]" in json.loads(body)["error"]
    status, body = get(server, "/api/trace?source=s9&item=x.json")
    assert status == 404 and "no source" in json.loads(body)["error"]


def test_malformed_live_messages_are_answered_and_the_session_goes_on(server):
    import websockets

    async def session():
        url = f"ws://{server}/api/live?source=s0&item=light_seeker.json"
        async with websockets.connect(url) as ws:
            hello = json.loads(await ws.recv())
            assert hello["type"] == "hello" and hello["skills"] == ["seek_light"]
            for bad in ["not json", "[1, 2]", '{"type": "light", "x": "a", "y": 1}',
                        '{"type": "light", "index": 7, "x": 0, "y": 0}',
                        '{"type": "drive", "skill": "fly", "value": 1}',
                        '{"type": "drive", "skill": "seek_light", "value": 3}',
                        '{"type": "teleport"}']:
                await ws.send(bad)
            await ws.send('{"type": "light", "index": 0, "x": -2.0, "y": 1.5}')
            errors, last = 0, None
            for _ in range(200):
                msg = json.loads(await ws.recv())
                if msg["type"] == "error":
                    errors += 1
                else:
                    last = msg
                if errors == 7 and last and last["lights"][0][:2] == [-2.0, 1.5]:
                    break
            assert errors == 7
            assert last["type"] == "frame" and last["lights"][0][:2] == [-2.0, 1.5]
            assert last["failure"] is None

    asyncio.run(session())


def test_missing_run_and_busy_port_are_clear_errors(tmp_path):
    proc = esp("serve", tmp_path / "nope", "--port", str(free_port()))
    assert proc.returncode == 2
    assert "nope: no such run folder, folder or file" in proc.stderr
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        proc = esp("serve", ZOO, "--port", str(port))
    assert proc.returncode == 2 and "port is probably in use" in proc.stderr
