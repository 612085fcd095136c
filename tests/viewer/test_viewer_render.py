"""`esp render` writes watchable clips and stills on a machine with no display."""

from __future__ import annotations

import json

import numpy as np
import pytest
from viewer_support import ZOO, esp, needs_render

pytestmark = [pytest.mark.viewer, needs_render]
SEEKER = ZOO / "light_seeker.json"


def test_mp4_has_one_frame_per_tick_and_shows_a_creature(tmp_path, artifacts):
    import imageio_ffmpeg

    out = artifacts / "light_seeker.mp4"
    proc = esp("render", SEEKER, "--out", out, "--duration", "1", "--fps", "10",
               "--size", "160x120")
    assert proc.returncode == 0, proc.stderr
    assert "11/11 frames" in proc.stderr  # the progress bar reached the end
    reader = imageio_ffmpeg.read_frames(str(out))
    meta = next(reader)
    assert tuple(meta["size"]) == (160, 120)
    frames = [np.frombuffer(f, np.uint8).reshape(120, 160, 3) for f in reader]
    assert len(frames) == 11
    # Not a blank image: floor, creature and overlay give real contrast.
    assert frames[5].std() > 10


def test_png_still_has_time_overlay_and_gif_animates(tmp_path, artifacts):
    from PIL import Image

    png = artifacts / "light_seeker.png"
    assert esp("render", SEEKER, "--out", png, "--at", "2.0").returncode == 0
    img = np.asarray(Image.open(png).convert("RGB"))
    assert img.shape == (480, 640, 3)
    # The overlay box behind "t = 2.00 s" is black; the floor there is not.
    assert img[12:18, 5:8].max() < 40 and img[200:220, 600:620].mean() > 60

    gif = tmp_path / "clip.gif"
    assert esp("render", SEEKER, "--out", gif, "--duration", "0.5", "--fps", "8",
               "--size", "96x72").returncode == 0
    with Image.open(gif) as g:
        assert g.n_frames == 5


def test_a_trace_file_renders_and_scene_and_drive_options_are_checked(tmp_path):
    trace = tmp_path / "t.json"
    assert esp("trace", SEEKER, "--out", trace).returncode == 0
    doc = json.loads(trace.read_text())
    assert doc["frames"]
    assert esp("render", trace, "--out", tmp_path / "t.png").returncode == 0
    scene = tmp_path / "scene.json"
    scene.write_text('{"schema": 1, "duration": 1.0, "lights": [{"position": [-1, 1, 0.2]}]}')
    assert esp("render", SEEKER, "--scene", scene, "--out", tmp_path / "s.png").returncode == 0
    scene.write_text('{"schema": 1, "lights": [{"position": "north"}]}')
    proc = esp("render", SEEKER, "--scene", scene, "--out", tmp_path / "s2.png")
    assert proc.returncode == 2 and "lights[0].position" in proc.stderr
    bad = esp("render", SEEKER, "--out", tmp_path / "d.png", "--drive", "jump=1")
    assert bad.returncode == 2
    assert "drive jump: no such skill" in bad.stderr


def test_bad_inputs_are_one_line_errors(tmp_path):
    broken = tmp_path / "broken.json"
    broken.write_text('{"schema": 1, "root": 1, "segments": [{"id": 1, "shape": "cube"}]}')
    proc = esp("render", broken, "--out", tmp_path / "x.mp4")
    assert proc.returncode == 2
    assert proc.stderr.startswith("esp: error: ") and "segments[0]" in proc.stderr
    assert not (tmp_path / "x.mp4").exists()
    proc = esp("render", SEEKER, "--out", tmp_path / "x.avi")
    assert proc.returncode == 2 and "unknown output type" in proc.stderr
