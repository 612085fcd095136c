"""Videos and stills of a trace with MuJoCo's own offscreen renderer (`esp render`).

A render model is rebuilt from the trace alone (docs/trace.md): one mocap body per
segment with its shape and size, receptor eyes, glowing light markers with a real
MuJoCo light each, and a checkered floor. Each output frame sets the mocap poses from the
nearest trace frame; muscles (coloured by activation) and floor contacts are drawn as
extra scene geoms; a follow camera tracks the centre of mass; the time and the skill in
control are written on the image. Output: .mp4 (H.264 via imageio-ffmpeg), .gif, .png.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from esp.errors import InputError

FORMATS = (".mp4", ".gif", ".png")
_SHAPE = {"box": mujoco.mjtGeom.mjGEOM_BOX, "sphere": mujoco.mjtGeom.mjGEOM_SPHERE,
          "capsule": mujoco.mjtGeom.mjGEOM_CAPSULE}


@dataclass(frozen=True, kw_only=True)
class RenderOptions:
    """width, height: pixels; fps: output frames per second; duration: seconds of trace
    time to show (None: all of it); at: trace time in s of a .png still (None: middle)."""

    width: int = 640
    height: int = 480
    fps: int = 30
    duration: float | None = None
    at: float | None = None


def render_spec(trace: dict) -> mujoco.MjSpec:
    """A model that shows the trace's creature: mocap segments, eyes, lights, floor."""
    static = trace["static"]
    spec = mujoco.MjSpec()
    spec.visual.headlight.ambient = [0.35, 0.35, 0.35]
    spec.visual.headlight.diffuse = [0.4, 0.4, 0.4]
    spec.visual.quality.shadowsize = 2048
    tex = spec.add_texture(name="grid", type=mujoco.mjtTexture.mjTEXTURE_2D,
                           builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER, width=256,
                           height=256, rgb1=[0.78, 0.8, 0.82], rgb2=[0.62, 0.65, 0.68])
    mat = spec.add_material(name="grid", texrepeat=[8, 8], reflectance=0.05)
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = tex.name
    spec.add_material(name="glow", rgba=[1.0, 0.85, 0.2, 1], emission=1.0)
    world = spec.worldbody
    world.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[20, 20, 0.1],
                   material="grid")
    world.add_light(name="sun", pos=[0, 0, 6], dir=[0.2, 0.3, -1], castshadow=True,
                    diffuse=[0.5, 0.5, 0.5])
    for seg in static["segments"]:
        body = world.add_body(name=f"seg{seg['index']}", mocap=True)
        hue = 0.55 if seg["parent"] < 0 else 0.08
        rgba = [0.25 + 0.5 * hue, 0.45, 0.85 - hue, 1.0]
        body.add_geom(type=_SHAPE.get(seg["shape"], mujoco.mjtGeom.mjGEOM_BOX),
                      size=seg["size"], rgba=rgba)
    for rec in static.get("receptors", []):
        body = spec.body(f"seg{rec['segment']}")
        if body is not None:
            body.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.015, 0, 0],
                          pos=rec["position"], rgba=[0.05, 0.05, 0.05, 1])
    for light in static.get("lights", []):
        body = world.add_body(name=f"light{light['index']}", mocap=True)
        body.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.05, 0, 0],
                      material="glow", castshadow=0)
        body.add_light(pos=[0, 0, 0.3], dir=[0, 0, -1], diffuse=[0.8, 0.7, 0.3],
                       cutoff=60, castshadow=False)
    return spec


def skill_in_control(trace: dict, frame: dict) -> str:
    """Names of the pandemonium winners of a frame ('' when none or no groups).
    Winners are skill names (null: none); positions within the group are read too."""
    groups = trace["static"].get("pandemonium") or []
    names = []
    for group, w in zip(groups, frame.get("winners") or [], strict=False):
        if isinstance(w, str):
            names.append(w)
        elif isinstance(w, int) and 0 <= w < len(group):
            names.append(group[w])
    return ", ".join(names)


class TraceRenderer:
    """Renders frames of one trace; use as a context manager (frees the GL context)."""

    def __init__(self, trace: dict, width: int, height: int):
        self.trace = trace
        self.model = render_spec(trace).compile()
        self.model.vis.global_.offwidth = max(width, 640)
        self.model.vis.global_.offheight = max(height, 480)
        self.data = mujoco.MjData(self.model)
        self.renderer = mujoco.Renderer(self.model, height, width)
        self.camera = mujoco.MjvCamera()
        self.camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        self.camera.azimuth, self.camera.elevation = 135.0, -25.0
        size = max((max(s["size"]) for s in trace["static"]["segments"]), default=0.1)
        self.camera.distance = max(1.2, 8.0 * size)
        self._lookat: np.ndarray | None = None
        seg_ids = [mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, f"seg{i}")
                   for i in range(len(trace["static"]["segments"]))]
        self._seg_mocap = [int(self.model.body_mocapid[b]) for b in seg_ids]
        self._light_mocap = [
            int(self.model.body_mocapid[mujoco.mj_name2id(
                self.model, mujoco.mjtObj.mjOBJ_BODY, f"light{i}")])
            for i in range(len(trace["static"].get("lights", [])))]

    def __enter__(self) -> TraceRenderer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.renderer.close()

    def frame_at(self, t: float) -> dict:
        frames = self.trace["frames"]
        times = [f["t"] for f in frames]
        i = int(np.clip(np.searchsorted(times, t), 0, len(frames) - 1))
        return frames[i]

    def render(self, frame: dict) -> np.ndarray:
        """One RGB image (height, width, 3) of a trace frame."""
        d = self.data
        for mocap, pose in zip(self._seg_mocap, frame["segments"], strict=False):
            d.mocap_pos[mocap], d.mocap_quat[mocap] = pose[:3], pose[3:]
        for mocap, pos in zip(self._light_mocap, frame.get("lights", []), strict=False):
            d.mocap_pos[mocap] = pos
        mujoco.mj_kinematics(self.model, d)
        com = np.asarray(frame["com"], np.float64)
        # The follow camera eases towards the creature so the motion stays readable.
        self._lookat = com if self._lookat is None else self._lookat + 0.15 * (
            com - self._lookat)
        self.camera.lookat[:] = self._lookat
        self.renderer.update_scene(d, camera=self.camera)
        self._draw_muscles(frame)
        self._draw_contacts(frame)
        return self.renderer.render()

    def _world(self, frame: dict, segment: int, local) -> np.ndarray:
        pose = frame["segments"][segment]
        mat = np.zeros(9)
        mujoco.mju_quat2Mat(mat, np.asarray(pose[3:], np.float64))
        return np.asarray(pose[:3]) + mat.reshape(3, 3) @ np.asarray(local, np.float64)

    def _add_geom(self) -> mujoco.MjvGeom | None:
        scn = self.renderer.scene
        if scn.ngeom >= scn.maxgeom:
            return None
        scn.ngeom += 1
        return scn.geoms[scn.ngeom - 1]

    def _draw_muscles(self, frame: dict) -> None:
        acts = frame.get("muscles") or []
        for j, mus in enumerate(self.trace["static"].get("muscles", [])):
            a = self._world(frame, mus["a"]["segment"], mus["a"]["position"])
            b = self._world(frame, mus["b"]["segment"], mus["b"]["position"])
            u = float(acts[j]) if j < len(acts) else 0.0
            g = self._add_geom()
            if g is None:
                return
            mujoco.mjv_initGeom(g, mujoco.mjtGeom.mjGEOM_CAPSULE, np.zeros(3), np.zeros(3),
                                np.eye(3).ravel(), np.array([0.9, 0.2 + 0.6 * (1 - u),
                                                             0.2, 1.0], np.float32))
            mujoco.mjv_connector(g, mujoco.mjtGeom.mjGEOM_CAPSULE, 0.006 + 0.006 * u, a, b)

    def _draw_contacts(self, frame: dict) -> None:
        for seg, force in frame.get("contacts") or []:
            pos = np.asarray(frame["segments"][int(seg)][:3], np.float64).copy()
            pos[2] = 0.002
            g = self._add_geom()
            if g is None:
                return
            r = min(0.06, 0.01 + 0.004 * math.sqrt(max(force, 0.0)))
            mujoco.mjv_initGeom(g, mujoco.mjtGeom.mjGEOM_CYLINDER, np.array([r, r, 0.001]),
                                pos, np.eye(3).ravel(),
                                np.array([0.9, 0.1, 0.1, 0.6], np.float32))


def _overlay(image: np.ndarray, text: str) -> np.ndarray:
    from PIL import Image, ImageDraw, ImageFont

    img = Image.fromarray(image)
    draw = ImageDraw.Draw(img)
    size = max(12, image.shape[0] // 28)
    font = ImageFont.load_default(size=size)
    box = draw.textbbox((8, 8), text, font=font)
    draw.rectangle((box[0] - 4, box[1] - 4, box[2] + 4, box[3] + 4), fill=(0, 0, 0))
    draw.text((8, 8), text, fill=(255, 255, 255), font=font)
    return np.asarray(img)


def caption(trace: dict, frame: dict) -> str:
    """The overlay text: time and the skill in control."""
    skill = skill_in_control(trace, frame)
    return f"t = {frame['t']:.2f} s" + (f"   skill: {skill}" if skill else "")


class _Bar:
    """A progress bar on stderr (rewritten in place on a terminal)."""

    def __init__(self, total: int, label: str):
        self.total, self.label = total, label
        self.tty = sys.stderr.isatty()
        self.step = max(1, total // 10)

    def update(self, done: int) -> None:
        if not self.tty and done % self.step and done != self.total:
            return
        filled = int(30 * done / max(1, self.total))
        text = f"{self.label} [{'#' * filled}{'.' * (30 - filled)}] {done}/{self.total} frames"
        sys.stderr.write(("\r\x1b[2K" + text) if self.tty else text + "\n")
        if self.tty and done == self.total:
            sys.stderr.write("\n")
        sys.stderr.flush()


def render_trace(trace: dict, out: str | Path, options: RenderOptions = RenderOptions(),
                 progress: bool = True) -> Path:
    """Write `trace` as a video (.mp4, .gif) or a still (.png) and return the path."""
    out = Path(out)
    suffix = out.suffix.lower()
    if suffix not in FORMATS:
        raise InputError(str(out), "", f"unknown output type; use one of {', '.join(FORMATS)}")
    if options.width < 16 or options.height < 16 or options.fps < 1:
        raise InputError("<argument>", "size/fps", "size at least 16x16, fps at least 1")
    # H.264 in yuv420p needs even dimensions.
    width, height = options.width // 2 * 2, options.height // 2 * 2
    frames = trace["frames"]
    t0, t_end = frames[0]["t"], frames[-1]["t"]
    if options.duration is not None:
        t_end = min(t_end, t0 + options.duration)
    if suffix == ".png":
        times = [options.at if options.at is not None else 0.5 * (t0 + t_end)]
    else:
        count = max(1, int(round((t_end - t0) * options.fps)) + 1)
        times = [t0 + k / options.fps for k in range(count)]
    bar = _Bar(len(times), f"render {out.name}") if progress else None
    images = []
    with TraceRenderer(trace, width, height) as tr:
        if suffix == ".png":
            # Warm the follow camera up to the still's moment.
            tr._lookat = np.asarray(tr.frame_at(times[0])["com"], np.float64)
        for k, t in enumerate(times):
            frame = tr.frame_at(t)
            images.append(_overlay(tr.render(frame), caption(trace, frame)))
            if bar:
                bar.update(k + 1)
    out.parent.mkdir(parents=True, exist_ok=True)
    _write(images, out, options.fps)
    return out


def _write(images: list[np.ndarray], out: Path, fps: int) -> None:
    from PIL import Image

    tmp = out.with_name(out.stem + ".tmp" + out.suffix)
    suffix = out.suffix.lower()
    if suffix == ".png":
        Image.fromarray(images[0]).save(tmp)
    elif suffix == ".gif":
        pics = [Image.fromarray(a) for a in images]
        pics[0].save(tmp, save_all=True, append_images=pics[1:], loop=0,
                     duration=int(round(1000 / fps)))
    else:
        import imageio_ffmpeg

        h, w = images[0].shape[:2]
        writer = imageio_ffmpeg.write_frames(str(tmp), (w, h), fps=fps, codec="libx264",
                                             pix_fmt_out="yuv420p", macro_block_size=2,
                                             quality=7)
        writer.send(None)
        for a in images:
            writer.send(np.ascontiguousarray(a))
        writer.close()
    tmp.replace(out)
