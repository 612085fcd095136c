"""The closed-loop rollout (paper section 2: sensors -> brain -> muscles -> physics).

Per physics step n (brain time n * timestep), in this order:
1. `mj_step1`: kinematics and velocities of the current state;
2. speed check: the fastest creature segment over `speed_cap` ends the rollout;
3. sensors (esp.sim.sensors) -> one brain step (esp.brain.reference) -> muscle controls;
4. `mj_step2`: forces and integration;
5. creature-floor and creature-target normal contact forces (the first step each target is
   touched; touching a dangerous target ends the rollout as `destroyed_step`, which is
   not a failure); a vulnerable disc lies on the floor, so its force is floor force too
   (a blow on the disc strikes the ground there); the floor force averaged over the
   last IMPACT_WINDOW s (a ground impact is an impulse: a one-step contact spike of a
   walking gait is not one); after `settle` s: the first step whose averaged floor
   force reaches `impact_force` (N) and the centre of mass then; muscle work
   sum |actuator force * tendon velocity| * dt, top segment speed, top averaged floor
   force; the creature's centre of mass when measurement starts is `settled_com`;
6. every `record_every` steps a frame (state of step 1, signals and outputs of step 3);
7. a non-finite qpos/qvel or any MuJoCo warning ends the rollout.
Failures are data: `RolloutResult.failure` names the reason and `failure_step` the step.
MuJoCo's auto-reset is disabled so a diverging creature is never silently restarted.

Two backends run this same loop: "native" (esp/sim/native/loop.c, the fast path) and
"python" (the reference); they are bit-identical. Light paths are applied between chunks
of about 0.1 s, and a `Facing` layout at the chunk boundary where measurement starts,
identically for both. Several scenarios may reuse one built model: every
call resets its own MjData.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import mujoco
import numpy as np

from esp.body.physics import DEFAULT_PHYSICS, PhysicsSettings
from esp.brain.compile import BrainSpec
from esp.sim.native import pyloop as loop_py
from esp.sim.world import Scene

LightPath = Sequence[tuple[float, Sequence[float]]]
CHUNK_SECONDS = 0.1


@dataclass(frozen=True, kw_only=True)
class ModelIndex:
    """The MuJoCo ids a rollout needs, in plan order (docs/architecture.md names).

    muscle_rest: rest length in m of each muscle (the muscle-length signal's scale).
    light_bodies: body id of each mocap light; light_mocap: its mocap index.
    falloff: light falloff distance in m; speed_cap: segment speed limit in m/s.
    target_mocap: mocap index of each target body `target{t}`; target_lethal: 1 for a
    dangerous target (it has a `target{t}_spin` hinge); geom_target: per geom, the
    target it belongs to or -1.
    """

    model: mujoco.MjModel
    segment_bodies: np.ndarray
    tendons: np.ndarray
    actuators: np.ndarray
    muscle_rest: np.ndarray
    receptor_sites: np.ndarray
    receptor_bodies: np.ndarray
    light_bodies: np.ndarray
    light_mocap: np.ndarray
    floor_geom: int
    falloff: float
    speed_cap: float
    target_mocap: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int32))
    target_lethal: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int32))
    geom_target: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int32))


def index_by_names(
    model: mujoco.MjModel,
    muscle_rest: Sequence[float] | None = None,
    physics: PhysicsSettings = DEFAULT_PHYSICS,
) -> ModelIndex:
    """Index any model that follows the names in docs/architecture.md (seg{i}, muscle{j},
    eye{k}, light{l}, floor). Without `muscle_rest` the tendon lengths at qpos0 are used."""

    def run(kind: mujoco.mjtObj, prefix: str) -> np.ndarray:
        ids = []
        while (i := mujoco.mj_name2id(model, kind, f"{prefix}{len(ids)}")) >= 0:
            ids.append(i)
        return np.array(ids, np.int32)

    obj = mujoco.mjtObj
    tendons = run(obj.mjOBJ_TENDON, "muscle")
    sites = run(obj.mjOBJ_SITE, "eye")
    lights = run(obj.mjOBJ_BODY, "light")
    rest = model.tendon_length0[tendons] if muscle_rest is None else muscle_rest
    targets = run(obj.mjOBJ_BODY, "target")
    lethal = [int(mujoco.mj_name2id(model, obj.mjOBJ_JOINT, f"target{t}_spin") >= 0)
              for t in range(len(targets))]
    geom_target = np.full(model.ngeom, -1, np.int32)
    for g in range(model.ngeom if len(targets) else 0):
        body = int(model.geom_bodyid[g])
        while body > 0 and body not in targets:
            body = int(model.body_parentid[body])
        if body > 0:
            geom_target[g] = int(np.flatnonzero(targets == body)[0])
    return ModelIndex(
        model=model,
        segment_bodies=run(obj.mjOBJ_BODY, "seg"),
        tendons=tendons,
        actuators=run(obj.mjOBJ_ACTUATOR, "muscle"),
        muscle_rest=np.array(rest, np.float64),
        receptor_sites=sites,
        receptor_bodies=model.site_bodyid[sites].astype(np.int32),
        light_bodies=lights,
        light_mocap=model.body_mocapid[lights].astype(np.int32),
        floor_geom=mujoco.mj_name2id(model, obj.mjOBJ_GEOM, "floor"),
        falloff=physics.light_falloff,
        speed_cap=physics.speed_cap,
        target_mocap=model.body_mocapid[targets].astype(np.int32),
        target_lethal=np.array(lethal, np.int32),
        geom_target=geom_target,
    )


def model_index(built) -> ModelIndex:
    """A ModelIndex from an esp.body.mjcf.BuiltModel (or a ModelIndex itself)."""
    if isinstance(built, ModelIndex):
        return built
    return index_by_names(built.model, [m.rest_length for m in built.plan.muscles],
                          built.physics)


# Seconds over which the creature-floor force is averaged for peaks and ground impacts.
IMPACT_WINDOW = 0.05


def impact_window_steps(dt: float) -> int:
    return max(1, int(round(IMPACT_WINDOW / dt)))


@dataclass(frozen=True, kw_only=True)
class Facing:
    """Lay the scene out again when measurement starts, from where the creature faces
    then. A scene is authored for a creature at `origin` whose locomotion heading is
    `heading` (rad); the creature's own start (landing, a gait's first strokes) may turn
    it far from that (seed 2's walker: 97 degrees in its first second). So at the first
    measured step every light, light path and target is turned about `origin` by (the
    locomotion heading then - `heading`) and carried to the centre of mass then, keeping
    each one's distance and relative angle. Locomotion heading: the heading of root axis
    `axis` (0: x, 1: y) plus `offset` (rad)."""

    axis: int
    offset: float
    heading: float
    origin: tuple[float, float] = (0.0, 0.0)


@dataclass(frozen=True)
class Arrival:
    """Settling ends early once the creature's centre of mass is within `radius` m
    (horizontally) of light `light`'s ground point, checked every CHUNK_SECONDS; the
    measured `duration` follows from there (STRIKE's walk to its light, ended where
    ATTACK's approach would switch to striking)."""

    light: int
    radius: float


@dataclass(frozen=True, kw_only=True)
class RolloutConfig:
    """duration: measured time in s after settling; settle: s the brain and physics run
    before measurement starts; record_every: steps between frames; drive: brain node id
    -> value held every step (e.g. a skill's sigma node); light_paths: per light, None or
    (t, position) waypoints linearly interpolated in brain time (held beyond the ends);
    impact_force: N, a measured step whose averaged creature-floor force reaches it is a
    ground impact (`impact_step`); 0 records none. facing: lay the scene out again when
    measurement starts (Facing); None keeps it where it is. settle_drive: node id ->
    value held while settling in place of `drive` (None: `drive` throughout); a node
    it leaves out runs free while settling, and a node held only while settling runs
    free once measured (each phase has its own immediate schedule). settle_until: an
    Arrival that may end settling before `settle` s."""

    duration: float
    settle: float = 0.5
    record_every: int = 10
    drive: Mapping[int, float] = field(default_factory=dict)
    light_paths: Sequence[LightPath | None] | None = None
    impact_force: float = 0.0
    facing: Facing | None = None
    settle_drive: Mapping[int, float] | None = None
    settle_until: Arrival | None = None


@dataclass(frozen=True, kw_only=True)
class RolloutResult:
    """Recorded frames (F frames, S segments, M muscles, R receptors, N nodes, G groups,
    L lights) and measurements. Positions in m, world frame; quaternions w, x, y, z."""

    times: np.ndarray  # [F]
    xpos: np.ndarray  # [F, S, 3] every segment body's position
    xquat: np.ndarray  # [F, S, 4]
    com: np.ndarray  # [F, 3] creature centre of mass
    controls: np.ndarray  # [F, M] muscle activations
    muscle_signals: np.ndarray  # [F, M] muscle-length sensor values
    receptor_signals: np.ndarray  # [F, R] photoreceptor sensor values
    outputs: np.ndarray  # [F, N] every brain node's output
    winners: np.ndarray  # [F, G] winning member per pandemonium group, -1 none
    light_positions: np.ndarray  # [F, L, 3]
    floor_force: np.ndarray  # [F, S] normal force of each segment on the floor and discs, N
    floor_total: np.ndarray  # [F]
    floor_mean: np.ndarray  # [F] floor force averaged over the IMPACT_WINDOW before each frame
    # [F] the largest such average over the steps since the previous frame: every step's
    # average belongs to one frame's, so a blow between two frames is not missed
    floor_peak: np.ndarray
    target_force: np.ndarray  # [F, T] normal force between creature and each target, N
    target_touch: np.ndarray  # [T] first step the creature touched each target, -1 never
    muscle_work: float  # J, summed after settling
    max_speed: float  # m/s, fastest segment after settling
    max_floor_force: float  # N, largest IMPACT_WINDOW-averaged floor force after settling
    settled_com: np.ndarray  # [3] centre of mass when measurement started
    steps: int  # physics steps completed
    timestep: float
    failure: str | None = None
    failure_step: int | None = None
    destroyed_step: int | None = None  # step a dangerous target destroyed the creature
    impact_step: int | None = None  # first measured step of a ground impact
    impact_com: np.ndarray | None = None  # [3] centre of mass at that step
    target_positions: np.ndarray | None = None  # [T, 2] targets' (x, y) while measured
    scene_turn: float = 0.0  # rad the scene was turned by when measurement started (Facing)
    arrived_step: int | None = None  # step an Arrival ended settling early, measured from it

    @property
    def destroyed(self) -> bool:
        return self.destroyed_step is not None

    @property
    def root_pos(self) -> np.ndarray:
        return self.xpos[:, 0]

    @property
    def root_quat(self) -> np.ndarray:
        return self.xquat[:, 0]


def light_position(path: LightPath, t: float) -> np.ndarray:
    """Linear interpolation of (t, position) waypoints at time t."""
    times = [float(w[0]) for w in path]
    points = np.array([w[1] for w in path], np.float64)
    return np.array([np.interp(t, times, points[:, i]) for i in range(3)])


def _failure_text(code: int, index: int, value: float, step: int, dt: float) -> str:
    when = f"at step {step} (t = {step * dt:.3f} s)"
    if code == loop_py.FAIL_NONFINITE:
        return f"non-finite state {when}"
    if code == loop_py.FAIL_WARNING:
        name = mujoco.mjtWarning(index).name
        return f"MuJoCo warning {name} {when}"
    if code == loop_py.FAIL_SPEED:
        return f"speed cap: segment {index} moved at {value:.3g} m/s {when}"
    return f"unknown brain node type {when}"


def rollout(
    built,
    brain: BrainSpec,
    scene: Scene | None,
    config: RolloutConfig,
    backend: str = "native",
    data: mujoco.MjData | None = None,
) -> RolloutResult:
    """Run one scenario; `built` is a BuiltModel or a ModelIndex. Never raises for physics
    failures. `data` (optional) is reused and reset, so scenarios can share one MjData."""
    index = model_index(built)
    m = index.model
    # divergence must be reported, never silently reset
    m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_AUTORESET)
    d = mujoco.MjData(m) if data is None else data
    mujoco.mj_resetData(m, d)
    lights = scene.all_lights if scene is not None else ()
    if len(lights) != len(index.light_bodies):
        raise ValueError(f"scene has {len(lights)} lights, model has {len(index.light_bodies)}")
    targets = scene.targets if scene is not None else ()
    if len(targets) != len(index.target_mocap):
        raise ValueError(f"scene has {len(targets)} targets, model has "
                         f"{len(index.target_mocap)}")
    for light, mocap in zip(scene.lights if scene is not None else (), index.light_mocap,
                            strict=False):
        d.mocap_pos[mocap] = light.position
    for target, mocap in zip(targets, index.target_mocap, strict=True):
        d.mocap_pos[mocap] = (*target.position, 0.0)
    overrides, settling = _phase_holds(brain, config)
    measured_brain = brain.holding(overrides)
    brain = brain.holding(settling) if settling != overrides else measured_brain
    dt = float(m.opt.timestep)
    settle_steps = int(round(config.settle / dt))
    measured_steps = int(round(config.duration / dt))
    total = settle_steps + measured_steps
    state = loop_py.LoopState(index, brain, [lt.strength for lt in lights], settling,
                              settle_steps, config.record_every, total, config.impact_force,
                              impact_window_steps(dt))
    paths = list(config.light_paths or ())
    run = loop_py.resolve_backend(backend)
    arrival = config.settle_until
    chunked = any(p for p in paths) or arrival is not None
    chunk = max(1, int(round(CHUNK_SECONDS / dt))) if chunked else total
    # nothing to do at settle end
    switched = config.facing is None and settling == overrides and arrival is None
    turn = 0.0
    arrived = None
    n = 0
    while n < total and state.fail_code == 0 and state.destroyed_step < 0:
        if not switched and n < settle_steps and n > 0 and _arrived(arrival, index, d):
            arrived = n  # measurement starts here, for the same duration
            state.measure_from, total = n, n + measured_steps
        if not switched and (n >= settle_steps or arrived is not None):
            if config.facing is not None:
                paths, turn = _face(config.facing, index, m, d, paths)
            state.hold(overrides, measured_brain)
            switched = True
        for path, mocap in zip(paths, index.light_mocap, strict=False):
            if path:
                d.mocap_pos[mocap] = light_position(path, n * dt)
        k = min(chunk, (total if switched else settle_steps) - n)
        n += run(state, m, d, n, k)
    return replace(_result(state, n, dt), scene_turn=turn, arrived_step=arrived,
                   target_positions=np.array(
        [d.mocap_pos[t][:2] for t in index.target_mocap], np.float64).reshape(-1, 2))


def _arrived(arrival: Arrival | None, index: ModelIndex, d) -> bool:
    """Whether the centre of mass is within the arrival radius of its light (Arrival)."""
    if arrival is None:
        return False
    com = d.subtree_com[int(index.segment_bodies[0])]
    light = d.xpos[int(index.light_bodies[arrival.light])]
    return float(np.hypot(com[0] - light[0], com[1] - light[1])) <= arrival.radius


def _phase_holds(brain, config: RolloutConfig) -> tuple[dict[int, float], dict[int, float]]:
    """(row -> value held once measured, row -> value held while settling)."""
    measured = {brain.row(i): float(v) for i, v in config.drive.items()}
    if config.settle_drive is None:
        return measured, measured
    return measured, {brain.row(i): float(v) for i, v in config.settle_drive.items()}


def _face(facing: Facing, index: ModelIndex, m, d, paths) -> tuple[list, float]:
    """Turn and carry every light, light path and target (Facing); returns the new
    paths and the turn (rad)."""
    mujoco.mj_kinematics(m, d)
    mujoco.mj_comPos(m, d)
    root = int(index.segment_bodies[0])
    axis = d.xmat[root].reshape(3, 3)[:, facing.axis]
    turn = math.atan2(axis[1], axis[0]) + facing.offset - facing.heading
    c, s = math.cos(turn), math.sin(turn)
    cx, cy = (float(v) for v in d.subtree_com[root][:2])
    ox, oy = facing.origin

    def place(p):
        x, y = float(p[0]) - ox, float(p[1]) - oy
        return (cx + c * x - s * y, cy + s * x + c * y, float(p[2]))

    for mocap in (*index.light_mocap, *index.target_mocap):
        if mocap >= 0:  # a target's own lights ride on the target
            d.mocap_pos[mocap] = place(d.mocap_pos[mocap])
    paths = [tuple((t, place(q)) for t, q in p) if p else p for p in paths]
    return paths, turn


def _result(state: loop_py.LoopState, steps: int, dt: float) -> RolloutResult:
    f = state.n_frames
    r = state.rec
    failure = None
    fail_step = None
    if state.fail_code:
        fail_step = state.fail_step
        failure = _failure_text(state.fail_code, state.fail_index, state.fail_value,
                                fail_step, dt)
    return RolloutResult(
        times=r["time"][:f], xpos=r["xpos"][:f], xquat=r["xquat"][:f], com=r["com"][:f],
        controls=r["ctrl"][:f], muscle_signals=r["muscle"][:f],
        receptor_signals=r["receptor"][:f], outputs=r["out"][:f], winners=r["winner"][:f],
        light_positions=r["light"][:f], floor_force=r["floor"][:f],
        floor_total=r["floor_total"][:f], floor_mean=r["floor_mean"][:f],
        floor_peak=r["floor_peak"][:f],
        target_force=r["target"][:f],
        target_touch=state.target_touch[: state.n_targets].copy(),
        destroyed_step=None if state.destroyed_step < 0 else state.destroyed_step,
        impact_step=None if state.impact_step < 0 else state.impact_step,
        impact_com=None if state.impact_step < 0
        else state.acc[loop_py.ACC_IMPACT : loop_py.ACC_IMPACT + 3].copy(),
        muscle_work=float(state.acc[loop_py.ACC_WORK]),
        max_speed=float(state.acc[loop_py.ACC_MAXSPEED]),
        max_floor_force=float(state.acc[loop_py.ACC_MAXFLOOR]),
        settled_com=state.acc[loop_py.ACC_COM : loop_py.ACC_COM + 3].copy(),
        steps=steps, timestep=dt, failure=failure, failure_step=fail_step,
    )
