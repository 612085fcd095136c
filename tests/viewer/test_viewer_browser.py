"""The web viewer as a person uses it: `esp serve` on a loopback port, a headless
Chromium page, the replay drawn, the light dragged in Live mode, the runs dashboard."""

from __future__ import annotations

import math
import shutil
import subprocess
import sys
import time

import numpy as np
import pytest
from viewer_support import CHROMIUM, ROOT, ZOO, needs_browser, needs_server

pytestmark = [pytest.mark.viewer, needs_server, needs_browser]
BROWSER_ARGS = ["--headless", "--no-sandbox", "--disable-gpu",
                "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--no-first-run"]


def free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def make_run(folder):
    """A real run database with two stages, as the ESP runner writes them."""
    from esp.genome.codec import load_genome
    from esp.store.db import GenerationRow, IndividualRow, RunStore

    genome = __import__("json").loads((ZOO / "light_seeker.json").read_text())
    load_genome(ZOO / "light_seeker.json")
    store = RunStore.create(folder, {"task": "forward", "generations": 3}, kind="esp")
    for name in ("forward", "turn_to_light"):
        sid = store.stage(name, {"generations": 3})
        for g in range(3):
            ind = IndividualRow(index=0, genome=genome, fitness=1.0 + g, failure=None,
                                origin="random")
            stats = GenerationRow(generation=g, task_params={}, best=1.0 + g, mean=0.5 + g,
                                  median=0.5, diversity=0.0, failures=0, evaluations=1,
                                  evals_per_second=1.0, wall_time=0.1)
            store.write_generation(sid, stats, [ind], ind)
        if name == "forward":
            store.finish_stage(sid)
    store.close()


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    root = tmp_path_factory.mktemp("serve")
    zoo = root / "zoo"
    shutil.copytree(ZOO, zoo)
    make_run(root / "run-a")
    (root / "secret.txt").write_text("not to be served")
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "esp.cli", "serve", str(zoo),
                             str(root / "run-a"), "--port", str(port)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            cwd=ROOT)
    line = proc.stdout.readline()
    assert f"http://127.0.0.1:{port}/" in line, proc.stderr.read()
    yield {"url": f"http://127.0.0.1:{port}/", "port": port, "root": root, "proc": proc}
    proc.terminate()
    proc.wait(timeout=10)


@pytest.fixture(scope="module")
def page(server):
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=str(CHROMIUM), args=BROWSER_ARGS)
        page = browser.new_page(viewport={"width": 1100, "height": 700})
        # Patience, not a speed target: on a loaded 2-core machine the page and the
        # server can take well over Playwright's default 30 s to answer.
        page.set_default_timeout(120_000)
        page.goto(server["url"])
        yield page
        browser.close()


def canvas_pixels(page, selector, path):
    from PIL import Image

    page.locator(selector).screenshot(path=str(path))
    return np.asarray(Image.open(path).convert("RGB")).astype(float)


def yaw(frame) -> float:
    w, x, y, z = frame["segments"][0][3:]
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def test_replay_draws_the_creature_and_plays(page, artifacts):
    page.get_by_role("button", name="light_seeker.json").click()
    page.wait_for_function("window.espViewer.trace && window.espViewer.replayFrameIndex > 5")
    time.sleep(0.5)
    img = canvas_pixels(page, "#replay-canvas", artifacts / "replay.png")
    # A drawn scene, not a blank canvas: floor, grid and creature differ strongly.
    assert img.std() > 8
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 50
    assert page.locator("#replay-overlay").inner_text().startswith("t = ")
    page.screenshot(path=str(artifacts / "view-replay.png"))


def test_dragging_the_light_turns_the_creature_towards_it(page, artifacts):
    page.get_by_role("button", name="Live").click()
    page.wait_for_function("window.espViewer.live && window.espViewer.live.frames > 10")
    frame = page.evaluate("window.espViewer.live.frame")
    start_yaw = yaw(frame)
    light = frame["lights"][0]
    com = frame["com"]
    # Drag the light from where it stands to the creature's left (+90 degrees).
    a = page.evaluate(f"window.espViewer.liveWorld.project({light[0]}, {light[1]}, 0)")
    target = (com[0] - 0.3 * math.sin(start_yaw) * 5, com[1] + 0.3 * math.cos(start_yaw) * 5)
    page.mouse.move(a["x"], a["y"])
    page.mouse.down()
    for k in range(1, 11):
        # Projected again at every step: the live camera may move while the mouse does
        # (on a loaded machine more frames pass during the drag).
        b = page.evaluate(f"window.espViewer.liveWorld.project({target[0]}, {target[1]}, 0)")
        page.mouse.move(a["x"] + (b["x"] - a["x"]) * k / 10, a["y"] + (b["y"] - a["y"]) * k / 10)
    page.mouse.up()
    moved = page.evaluate("window.espViewer.live.frame.lights[0]")
    assert math.hypot(moved[0] - target[0], moved[1] - target[1]) < 0.3
    time.sleep(4.0)
    frame = page.evaluate("window.espViewer.live.frame")
    turned = math.remainder(yaw(frame) - start_yaw, math.tau)
    assert turned > 0.2, f"heading changed by {turned:.3f} rad"
    assert "seek_light" in page.locator("#winners").inner_text()
    page.screenshot(path=str(artifacts / "view-live.png"))


def test_brain_view_groups_the_skill_and_marks_locks(page, artifacts):
    # Choose the creature again: the light dragged in the live test may have been
    # dropped on another item of the list, which then became the selection.
    page.get_by_role("button", name="Replay").click()
    page.get_by_role("button", name="light_seeker.json").click()
    page.wait_for_function("window.espViewer.trace && "
                           "window.espViewer.trace.meta.skills.length > 0")
    page.get_by_role("button", name="Brain").click()
    assert page.locator("#brain .skill text").first.text_content() == "skill: seek_light"
    assert page.locator("#brain .node.locked").count() == 12
    assert page.locator("#brain .node").count() == 22
    page.screenshot(path=str(artifacts / "view-brain.png"))


def test_dashboard_lists_the_stages_of_a_run(page, artifacts):
    page.get_by_role("button", name="Runs").click()
    rows = page.locator("#runs .stage-row")
    rows.first.wait_for()
    assert rows.count() == 2
    text = page.locator("#runs").inner_text()
    assert "forward" in text and "turn_to_light" in text and "finished" in text
    assert page.locator("#runs polyline").count() == 4  # best and mean per stage
    page.screenshot(path=str(artifacts / "view-runs.png"))
