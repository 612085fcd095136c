"""Loop state shared by both backends, and the plain-Python twin of loop.c.

`LoopState` owns every array the closed loop reads or writes (brain state, scratch,
frame records, accumulators, failure status). The native backend passes pointers to
these arrays to `esp_run` in loop.c; the Python backend (`python_steps`) updates the
same arrays with the reference brain and sensors, statement for statement in loop.c's
order, which is what makes the two bit-identical.
"""

from __future__ import annotations

import ctypes
import math
from collections.abc import Callable, Sequence

import mujoco
import numpy as np

from esp.brain.compile import BrainSpec
from esp.brain.reference import ReferenceBrain
from esp.sim import native
from esp.sim.sensors import muscle_length_signal, photoreceptor_signal

FAIL_NONFINITE, FAIL_WARNING, FAIL_SPEED, FAIL_NODETYPE = 1, 2, 3, 4
ACC_WORK, ACC_MAXSPEED, ACC_MAXFLOOR, ACC_COM, ACC_FAILVALUE, ACC_IMPACT = 0, 1, 2, 3, 6, 7
ACC_FRAMEPEAK = 10
IST_FRAMES, IST_FAILSTEP, IST_FAILCODE, IST_FAILINDEX, IST_SETTLED = 0, 1, 2, 3, 4
IST_DESTROYED, IST_IMPACT = 5, 6


def _i32(a) -> np.ndarray:
    return np.ascontiguousarray(a, np.int32)


def _f64(a) -> np.ndarray:
    return np.ascontiguousarray(a, np.float64)


class LoopState:
    """Everything one rollout's loop touches. `index` is an esp.sim.rollout.ModelIndex."""

    def __init__(self, index, spec: BrainSpec, strengths: Sequence[float],
                 overrides: dict[int, float], measure_from: int, record_every: int,
                 total_steps: int, impact_force: float = 0.0, impact_window: int = 1):
        m = index.model
        self.index, self.spec = index, spec
        self.measure_from, self.record_every = measure_from, max(1, int(record_every))
        self.strengths = _f64(strengths)
        self.override_row = _i32(list(overrides))
        self.override_value = _f64(list(overrides.values()))
        self.overrides = dict(overrides)
        n, g = spec.n_nodes, spec.n_groups
        ns, nm = len(index.segment_bodies), len(index.tendons)
        nr, nl = len(index.receptor_sites), len(index.light_bodies)
        if spec.n_muscles > nm or spec.n_receptors > nr:
            raise ValueError("brain bound to more muscles or receptors than the model has")
        self.body_segment = np.full(m.nbody, -1, np.int32)
        self.body_segment[index.segment_bodies] = np.arange(ns, dtype=np.int32)
        self.out, self.prev, self.dprev = np.zeros(n), np.zeros(n), np.zeros(n)
        self.delay_buf = np.zeros(max(1, spec.delay_total))
        self.delay_pos, self.delay_count = np.zeros(n, np.int32), np.zeros(n, np.int32)
        self.winners = np.full(max(1, g), -1, np.int32)
        self.clock_sigma = _i32(spec.clock_sigma if spec.clock_sigma is not None
                                else np.full(max(1, n), -1))
        self.restart_rows = _i32(spec.restart_sigmas if spec.restart_sigmas is not None
                                 else [])
        self.clock_origin = np.zeros(max(1, n), np.int64)
        # on before the first step, so a sigma node driven from the start never restarts
        self.restart_on = np.ones(max(1, len(self.restart_rows)), np.int32)
        self.muscle_signal, self.ctrl = np.zeros(max(1, nm)), np.zeros(max(1, nm))
        self.receptor_signal = np.zeros(max(1, nr))
        self.floor_seg = np.zeros(max(1, ns))
        nt = len(index.target_lethal)
        self.n_targets, self.impact_force = nt, float(impact_force)
        self.impact_window = max(1, int(impact_window))
        self.floor_ring = np.zeros(self.impact_window)
        self.geom_target = _i32(index.geom_target if nt else np.full(1, -1))
        self.target_lethal = _i32(index.target_lethal if nt else np.zeros(1))
        self.target_force = np.zeros(max(1, nt))
        self.target_touch = np.full(max(1, nt), -1, np.int64)
        frames = total_steps // self.record_every + 1
        self.max_frames = frames
        self.rec = {
            "time": np.zeros(frames), "xpos": np.zeros((frames, ns, 3)),
            "xquat": np.zeros((frames, ns, 4)), "com": np.zeros((frames, 3)),
            "ctrl": np.zeros((frames, nm)), "out": np.zeros((frames, n)),
            "muscle": np.zeros((frames, nm)), "receptor": np.zeros((frames, nr)),
            "winner": np.zeros((frames, g), np.int32), "light": np.zeros((frames, nl, 3)),
            "floor": np.zeros((frames, ns)), "floor_total": np.zeros(frames),
            "floor_mean": np.zeros(frames), "floor_peak": np.zeros(frames),
            "target": np.zeros((frames, nt)),
        }
        self.acc = np.zeros(12)
        self.ist = np.zeros(8, np.int64)
        self.ist[IST_FAILSTEP] = -1
        self.ist[IST_DESTROYED] = self.ist[IST_IMPACT] = -1
        self.brain: ReferenceBrain | None = None
        self.struct: native.LoopStruct | None = None

    # status views shared by both backends
    n_frames = property(lambda self: int(self.ist[IST_FRAMES]))
    fail_code = property(lambda self: int(self.ist[IST_FAILCODE]))
    fail_step = property(lambda self: int(self.ist[IST_FAILSTEP]))
    fail_index = property(lambda self: int(self.ist[IST_FAILINDEX]))
    fail_value = property(lambda self: float(self.acc[ACC_FAILVALUE]))
    destroyed_step = property(lambda self: int(self.ist[IST_DESTROYED]))
    impact_step = property(lambda self: int(self.ist[IST_IMPACT]))

    def hold(self, values: dict[int, float], spec: BrainSpec | None = None) -> None:
        """Hold `values` (row -> value) from the next step on, in place of the rows held
        so far; both backends read them. The immediate schedule is made for the rows a
        spec holds: where immediate rows start or stop being held, pass the same brain
        scheduled for `values` (BrainSpec.holding) as `spec`."""
        if spec is not None:
            self.spec = spec
            if self.brain is not None:  # the Python backend's brain reads the schedule too
                self.brain.spec = spec
        self.overrides = dict(values)
        self.override_row = _i32(list(values))
        self.override_value = _f64(list(values.values()))
        self.struct = None  # rebuilt with the new arrays on the next native call

    def fail(self, n: int, code: int, index: int = 0, value: float = 0.0) -> None:
        self.ist[IST_FAILSTEP], self.ist[IST_FAILCODE] = n, code
        self.ist[IST_FAILINDEX], self.acc[ACC_FAILVALUE] = index, value

    def make_struct(self) -> native.LoopStruct:
        s, ix = self.spec, self.index
        # keep every array alive (and contiguous) as long as the struct points at it
        self._keep = keep = {
            "type": _i32(s.types), "params": _f64(s.params), "input_start": _i32(s.input_start),
            "input_index": _i32(s.input_index), "delay_offset": _i32(s.delay_offset),
            "delay_length": _i32(s.delay_length), "sensor_index": _i32(s.sensor_index),
            "effector_index": _i32(s.effector_index), "group_start": _i32(s.group_start),
            "group_member": _i32(s.group_member), "muscle_tendon": _i32(ix.tendons),
            "muscle_actuator": _i32(ix.actuators), "muscle_rest": _f64(ix.muscle_rest),
            "receptor_site": _i32(ix.receptor_sites), "receptor_body": _i32(ix.receptor_bodies),
            "light_body": _i32(ix.light_bodies), "segment_body": _i32(ix.segment_bodies),
            "immediate_rows": _i32(s.immediate_rows),
            "immediate_after": _i32(s.immediate_after),
            "immediate_groups": _i32(s.immediate_groups),
            "restart_rows": self.restart_rows if len(self.restart_rows) else _i32([-1]),
        }
        ptr = {k: v.ctypes.data for k, v in keep.items()}
        for name in ("out", "prev", "dprev", "delay_buf", "delay_pos", "delay_count",
                     "winners", "override_row", "override_value", "body_segment",
                     "muscle_signal", "receptor_signal", "ctrl", "floor_seg", "acc", "ist",
                     "geom_target", "target_lethal", "target_force", "target_touch",
                     "floor_ring", "clock_sigma", "restart_on", "clock_origin"):
            ptr[name] = getattr(self, name).ctypes.data
        ptr["light_strength"] = self.strengths.ctypes.data
        for name, arr in self.rec.items():
            ptr["rec_" + name] = arr.ctypes.data
        return native.LoopStruct(
            n_nodes=s.n_nodes, n_groups=s.n_groups, n_overrides=len(self.override_row),
            n_muscles=len(ix.tendons), n_receptors=len(ix.receptor_sites),
            n_lights=len(ix.light_bodies), falloff=ix.falloff,
            n_segments=len(ix.segment_bodies), floor_geom=ix.floor_geom,
            speed_cap=ix.speed_cap, measure_from=self.measure_from,
            record_every=self.record_every, max_frames=self.max_frames,
            n_targets=self.n_targets, impact_force=self.impact_force,
            n_immediate=len(s.immediate_rows), impact_window=self.impact_window,
            n_restart=len(self.restart_rows), **ptr,
        )


def native_steps(state: LoopState, m: mujoco.MjModel, d: mujoco.MjData, n0: int, k: int) -> int:
    lib = native.load()
    if state.struct is None:
        state.struct = state.make_struct()
    state.struct.step0, state.struct.nsteps = n0, k
    return int(lib.esp_run(m._address, d._address, ctypes.byref(state.struct)))


def _top_speed(state: LoopState, m, d, vel: np.ndarray) -> tuple[float, int]:
    top, top_seg = 0.0, -1
    for s, body in enumerate(state.index.segment_bodies):
        mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_BODY, int(body), vel, 0)
        speed = math.sqrt(vel[3] * vel[3] + vel[4] * vel[4] + vel[5] * vel[5])
        if top_seg < 0 or speed > top:
            top, top_seg = speed, s
    return top, top_seg


def _floor_forces(state: LoopState, m, d, n: int, f6: np.ndarray) -> tuple[float, bool]:
    """Creature-ground normal force, the floor's and every vulnerable target's (and per
    target, creature-target force, first touch); True when a dangerous target was
    touched this step."""
    floor = state.index.floor_geom
    total = 0.0
    destroyed = False
    state.floor_seg[:] = 0.0
    state.target_force[:] = 0.0
    geom_target, nt = state.geom_target, state.n_targets
    geoms, efc = d.contact.geom, d.contact.efc_address
    for c in range(d.ncon):
        g0, g1 = int(geoms[c][0]), int(geoms[c][1])
        target = -1
        if g0 == floor:
            other = g1
        elif g1 == floor:
            other = g0
        elif nt > 0 and geom_target[g0] >= 0:
            target, other = int(geom_target[g0]), g1
        elif nt > 0 and geom_target[g1] >= 0:
            target, other = int(geom_target[g1]), g0
        else:
            continue
        if other < 0 or efc[c] < 0:
            continue
        seg = int(state.body_segment[m.geom_bodyid[other]])
        if seg < 0:
            continue
        mujoco.mj_contactForce(m, d, c, f6)
        if target >= 0:
            state.target_force[target] += f6[0]
            if state.target_touch[target] < 0:
                state.target_touch[target] = n
            if state.target_lethal[target]:
                destroyed = True
                continue
            # a vulnerable disc lies on the floor: a blow on it strikes the ground there
        state.floor_seg[seg] += f6[0]
        total += float(f6[0])
    return total, destroyed


def _windowed(state: LoopState, n: int, floor_total: float) -> float:
    """Floor force averaged over the last `impact_window` steps (summed in slot order,
    like loop.c, so both backends agree to the bit)."""
    ring = state.floor_ring
    ring[n % state.impact_window] = floor_total
    total = 0.0
    for k in range(state.impact_window):
        total += float(ring[k])
    return total / state.impact_window


def _record(state: LoopState, d, now: float, floor_total: float, floor_mean: float) -> None:
    f = int(state.ist[IST_FRAMES])
    state.ist[IST_FRAMES] += 1
    ix, r = state.index, state.rec
    nm, nr = len(ix.tendons), len(ix.receptor_sites)
    r["time"][f] = now
    r["xpos"][f] = d.xpos[ix.segment_bodies]
    r["xquat"][f] = d.xquat[ix.segment_bodies]
    r["floor"][f] = state.floor_seg[: len(ix.segment_bodies)]
    r["com"][f] = d.subtree_com[ix.segment_bodies[0]]
    r["ctrl"][f] = state.ctrl[:nm]
    r["out"][f] = state.out
    r["muscle"][f] = state.muscle_signal[:nm]
    r["receptor"][f] = state.receptor_signal[:nr]
    r["winner"][f] = state.winners[: state.spec.n_groups]
    r["light"][f] = d.xpos[ix.light_bodies]
    r["floor_total"][f] = floor_total
    r["floor_mean"][f] = floor_mean
    r["floor_peak"][f] = state.acc[ACC_FRAMEPEAK]
    state.acc[ACC_FRAMEPEAK] = 0.0
    r["target"][f] = state.target_force[: state.n_targets]


def python_steps(state: LoopState, m: mujoco.MjModel, d: mujoco.MjData, n0: int, k: int) -> int:
    """The reference loop: same steps, same order, same arithmetic as esp_run in loop.c."""
    ix, spec = state.index, state.spec
    if state.brain is None:
        state.brain = ReferenceBrain(spec, m.opt.timestep)
    brain = state.brain
    dt = float(m.opt.timestep)
    nm = len(ix.tendons)
    lights_body = [int(b) for b in ix.light_bodies]
    vel, f6 = np.zeros(6), np.zeros(6)
    done = 0
    for n in range(n0, n0 + k):
        mujoco.mj_step1(m, d)
        top, top_seg = _top_speed(state, m, d, vel)
        if top > ix.speed_cap:
            state.fail(n, FAIL_SPEED, top_seg, top)
            break
        for j in range(nm):
            state.muscle_signal[j] = muscle_length_signal(float(d.ten_length[ix.tendons[j]]),
                                                          float(ix.muscle_rest[j]))
        light_pos = [d.xpos[b] for b in lights_body]
        for q, site in enumerate(ix.receptor_sites):
            state.receptor_signal[q] = photoreceptor_signal(m, d, int(site), light_pos,
                                                            state.strengths, ix.falloff)
        state.out[:] = brain.step(n, state.muscle_signal, state.receptor_signal,
                                  state.overrides)
        state.winners[: spec.n_groups] = brain.winners
        state.ctrl[:] = 0.0
        controls = brain.controls()
        state.ctrl[: len(controls)] = controls
        d.ctrl[ix.actuators] = state.ctrl[:nm]
        now = float(d.time)
        mujoco.mj_step2(m, d)
        floor_total, destroyed = _floor_forces(state, m, d, n, f6)
        floor_mean = _windowed(state, n, floor_total)
        if floor_mean > state.acc[ACC_FRAMEPEAK]:
            state.acc[ACC_FRAMEPEAK] = floor_mean
        if n >= state.measure_from:
            work = 0.0
            for j in range(nm):
                work += abs(float(d.actuator_force[ix.actuators[j]])
                            * float(d.ten_velocity[ix.tendons[j]])) * dt
            state.acc[ACC_WORK] += work
            if top > state.acc[ACC_MAXSPEED]:
                state.acc[ACC_MAXSPEED] = top
            if floor_mean > state.acc[ACC_MAXFLOOR]:
                state.acc[ACC_MAXFLOOR] = floor_mean
            if (state.impact_force > 0.0 and state.ist[IST_IMPACT] < 0
                    and floor_mean >= state.impact_force):
                state.ist[IST_IMPACT] = n
                state.acc[ACC_IMPACT : ACC_IMPACT + 3] = d.subtree_com[ix.segment_bodies[0]]
        if n == state.measure_from:
            state.acc[ACC_COM : ACC_COM + 3] = d.subtree_com[ix.segment_bodies[0]]
            state.ist[IST_SETTLED] = 1
        if n % state.record_every == 0 and state.ist[IST_FRAMES] < state.max_frames:
            _record(state, d, now, floor_total, floor_mean)
        done += 1
        if destroyed:
            state.ist[IST_DESTROYED] = n
            break
        if not (np.isfinite(d.qpos).all() and np.isfinite(d.qvel).all()):
            state.fail(n, FAIL_NONFINITE)
            break
        warned = [w for w in range(len(d.warning)) if d.warning[w].number > 0]
        if warned:
            state.fail(n, FAIL_WARNING, warned[0])
            break
    return done


def resolve_backend(backend: str) -> Callable[[LoopState, mujoco.MjModel, mujoco.MjData,
                                               int, int], int]:
    """The step function for "native" or "python"; native falls back to Python (with the
    loader's one warning) when it cannot be built."""
    if backend == "python":
        return python_steps
    if backend != "native":
        raise ValueError(f"unknown backend {backend!r} (native or python)")
    if native.load() is None:
        return python_steps
    return native_steps

