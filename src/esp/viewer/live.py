"""A creature simulated in real time for the viewer's Live mode (paper section 4: the
user moves the light and the creature responds).

`LiveSession` runs the same closed loop as esp.sim.rollout (native core, or its Python
twin) in short chunks, keeping brain and physics state between them. Between chunks the
user may move a light and hold any skill's sigma node at a value (or release it). After
each chunk `frame()` gives a trace-format frame (docs/trace.md) of the latest state.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from esp.genome.types import Genome
from esp.sim.native import pyloop
from esp.sim.world import Scene
from esp.viewer.traces import scene_for

CHUNK_STEPS = 10  # physics steps per chunk (0.05 s at the default timestep)
LIGHT_BOUNDS = 10.0  # m: lights stay within this distance of the origin on each axis


class LiveSession:
    """One live creature. Call `advance(seconds)` repeatedly, then `frame()`."""

    def __init__(self, genome: Genome, scene: Scene | None = None, backend: str = "native"):
        from esp.body.express import express
        from esp.body.mjcf import build_model
        from esp.brain.compile import compile_brain
        from esp.sim.rollout import model_index

        self.genome = genome
        self.scene = scene_for(genome, scene or Scene())
        plan = express(genome)
        self.built = build_model(plan, self.scene)
        self.brain = compile_brain(genome, [m.ref for m in plan.muscles],
                                   [r.ref for r in plan.receptors])
        self.index = model_index(self.built)
        m = self.model = self.index.model
        m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_AUTORESET)
        self.data = mujoco.MjData(m)
        mujoco.mj_resetData(m, self.data)
        for light, mocap in zip(self.scene.lights, self.index.light_mocap, strict=True):
            self.data.mocap_pos[mocap] = light.position
        self.skills = {s.name: s.sigma for s in genome.skills}
        # Every skill's sigma row has an override slot; the first `active` ones are held.
        self._rows = [self.brain.row(s) for s in self.skills.values()]
        self.drives: dict[str, float] = {}
        self.state = pyloop.LoopState(
            self.index, self.brain, [lt.strength for lt in self.scene.lights],
            dict.fromkeys(self._rows, 0.0), 0, CHUNK_STEPS, CHUNK_STEPS)
        self._run = pyloop.resolve_backend(backend)
        self._apply_drives()
        self.steps = 0
        self.dt = float(m.opt.timestep)

    @property
    def failure(self) -> str | None:
        """Why the simulation stopped (None while it runs)."""
        if not self.state.fail_code:
            return None
        from esp.sim.rollout import _failure_text

        s = self.state
        return _failure_text(s.fail_code, s.fail_index, s.fail_value, s.fail_step, self.dt)

    def set_light(self, index: int, x: float, y: float, z: float | None = None) -> None:
        """Move light `index` to (x, y[, z]) m; ValueError for a bad index or number."""
        if not 0 <= index < len(self.index.light_mocap):
            raise ValueError(f"no light {index}")
        values = [x, y] + ([] if z is None else [z])
        if not all(isinstance(v, int | float) and math.isfinite(v) for v in values):
            raise ValueError("light position must be finite numbers")
        mocap = self.index.light_mocap[index]
        pos = self.data.mocap_pos[mocap]
        pos[0], pos[1] = np.clip([x, y], -LIGHT_BOUNDS, LIGHT_BOUNDS)
        if z is not None:
            pos[2] = float(np.clip(z, 0.0, LIGHT_BOUNDS))

    def set_drive(self, skill: str, value: float | None) -> None:
        """Hold `skill`'s sigma node at value in [0, 1], or release it (None)."""
        if skill not in self.skills:
            raise ValueError(f"no skill named {skill!r}")
        if value is None:
            self.drives.pop(skill, None)
        else:
            if not (isinstance(value, int | float) and 0.0 <= value <= 1.0):
                raise ValueError("drive value must be a number in [0, 1]")
            self.drives[skill] = float(value)
        self._apply_drives()

    def _apply_drives(self) -> None:
        s = self.state
        held = [(self.brain.row(self.skills[k]), v) for k, v in self.drives.items()]
        free = [r for r in self._rows if r not in {row for row, _ in held}]
        rows = [r for r, _ in held] + free
        s.override_row[:] = rows
        s.override_value[:] = [v for _, v in held] + [0.0] * len(free)
        s.overrides = dict(held)
        # Held sigma nodes schedule first, as in a rollout (BrainSpec.holding); the loop
        # state (node outputs, delays, physics) is kept, only the schedule changes.
        s.spec = self.brain.holding(s.overrides)
        if s.brain is not None:
            s.brain.spec = s.spec
        s.struct = s.make_struct()
        s.struct.n_overrides = len(held)

    def advance(self, seconds: float) -> None:
        """Simulate about `seconds` more (whole chunks); nothing after a failure."""
        chunks = max(1, int(round(seconds / (CHUNK_STEPS * self.dt))))
        for _ in range(chunks):
            if self.state.fail_code:
                return
            # One frame slot, reused: the loop records the chunk's first step.
            self.state.ist[pyloop.IST_FRAMES] = 0
            self.steps += self._run(self.state, self.model, self.data, self.steps,
                                    CHUNK_STEPS)

    def frame(self) -> dict:
        """The latest state as a trace frame (docs/trace.md; plus `failure`)."""
        d, ix, s = self.data, self.index, self.state
        pose = np.concatenate([d.xpos[ix.segment_bodies], d.xquat[ix.segment_bodies]], axis=1)
        contacts = [[i, round(float(v), 4)]
                    for i, v in enumerate(s.floor_seg[: len(ix.segment_bodies)]) if v > 0]
        return {
            "t": round(float(d.time), 4),
            "segments": np.round(pose, 5).tolist(),
            "com": np.round(d.subtree_com[ix.segment_bodies[0]], 5).tolist(),
            "muscles": np.round(s.ctrl[: len(ix.tendons)], 4).tolist(),
            "receptors": np.round(s.receptor_signal[: len(ix.receptor_sites)], 4).tolist(),
            "nodes": np.round(s.out, 4).tolist(),
            "lights": np.round(d.xpos[ix.light_bodies], 4).tolist(),
            "contacts": contacts,
            "winners": [None if w < 0 else group[w] for group, w in
                        zip(self.genome.pandemonium, s.winners[: self.brain.n_groups].tolist(),
                            strict=False)],
            "failure": self.failure,
        }
