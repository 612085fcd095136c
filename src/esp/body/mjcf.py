"""Body plan plus scene to a MuJoCo model, and MJCF export (paper sections 2.2 to 2.5).

Built with `mujoco.MjSpec`; every name follows the table in docs/architecture.md
("MuJoCo names"). Muscles are MuJoCo's own parts (section 2.5): a spatial tendon
between two sites and a `general` actuator whose affine gain makes it a spring of
stiffness u * strength pulling towards a fixed fraction of its expressed length (see
PhysicsSettings.muscle_rest_ratio), with damping proportional to
that stiffness, so no Python code applies forces per step.

Adjacent segments collide (MuJoCo's parent filter is off), so joint limits come from
the body's own shape as in the paper; pairs already interpenetrating in the expressed
pose are excluded so no energy comes from the overlap. Auto-reset is off so divergence
stays visible to the rollout.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from esp.body import shapes
from esp.body.express import BodyPlan, mat_to_quat
from esp.body.physics import DEFAULT_PHYSICS, PhysicsSettings
from esp.errors import ExpressionError, InputError
from esp.sim.world import DISC_HALF_THICKNESS, DISC_LIFT, DISC_RADIUS, SPIN_RATE, Scene

# Depth (m) beyond which a pair touching in the expressed pose counts as interpenetrating.
PENETRATION_TOLERANCE = 0.003
SEGMENT_GROUP = 1  # geom group of segments (rays see groups 0-2)
LIGHT_GROUP = 3  # geom group of light markers (invisible to rays, never collide)
TARGET_GROUP = 4  # geom group of targets: they collide, but rays pass (their lights shine)
TARGET_DENSITY = 300.0  # kg/m^3 of a target's discs
SPIN_GAIN = 5.0  # N m s/rad: the stack's velocity servo, force = SPIN_GAIN * (rate - w)

_INTEGRATORS = {
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
    "Euler": mujoco.mjtIntegrator.mjINT_EULER,
    "RK4": mujoco.mjtIntegrator.mjINT_RK4,
}
_TRUE = mujoco.mjtLimited.mjLIMITED_TRUE


@dataclass(frozen=True, kw_only=True, eq=False)
class BuiltModel:
    """A compiled creature in its scene, with the ids the rollout needs (plan order).

    excluded: pairs of segment instance indices given a contact exclusion because they
    interpenetrate in the expressed pose.
    """

    model: mujoco.MjModel
    spec: mujoco.MjSpec
    plan: BodyPlan
    scene: Scene
    physics: PhysicsSettings
    root_body: int
    segment_bodies: np.ndarray
    segment_geoms: np.ndarray
    actuators: np.ndarray
    tendons: np.ndarray
    receptor_sites: np.ndarray
    receptor_bodies: np.ndarray
    light_mocap: np.ndarray
    floor_geom: int
    excluded: tuple[tuple[int, int], ...]
    target_mocap: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int32))

    def mjcf_xml(self) -> str:
        """The model as MJCF text (loads with mujoco.MjModel.from_xml_string)."""
        return self.spec.to_xml()


def _quat_z_to(v) -> tuple[float, float, float, float]:
    """Quaternion of the minimal rotation taking local +z to the unit vector v."""
    z = np.array([0.0, 0.0, 1.0])
    v = shapes.unit(v)
    c = float(z @ v)
    if c < -1.0 + 1e-9:
        return (0.0, 1.0, 0.0, 0.0)
    q = np.array([1.0 + c, *np.cross(z, v)])
    return tuple(float(x) for x in q / np.linalg.norm(q))


def _option(spec: mujoco.MjSpec, physics: PhysicsSettings) -> None:
    if physics.integrator not in _INTEGRATORS:
        raise InputError(
            "<physics>",
            "integrator",
            f"unknown integrator {physics.integrator!r}; choose one of {sorted(_INTEGRATORS)}",
        )
    opt = spec.option
    opt.timestep = physics.timestep
    opt.integrator = _INTEGRATORS[physics.integrator]
    opt.iterations = physics.iterations
    opt.ls_iterations = physics.ls_iterations
    opt.gravity = list(physics.gravity)
    opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_FILTERPARENT)
    opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_AUTORESET)


def _placement(plan: BodyPlan, physics: PhysicsSettings) -> np.ndarray:
    """World offset of the expressed pose: mass centre over x = y = 0, lowest point
    `drop_height` above the floor."""
    masses = np.array([shapes.mass(s.shape, s.size, s.density) for s in plan.segments])
    centres = np.array([s.position for s in plan.segments])
    com = masses @ centres / masses.sum()
    return np.array([-com[0], -com[1], physics.drop_height - plan.lowest_point])


def _build_spec(plan: BodyPlan, scene: Scene, physics: PhysicsSettings) -> mujoco.MjSpec:
    spec = mujoco.MjSpec()
    spec.modelname = "creature"
    _option(spec, physics)
    world = spec.worldbody
    world.add_light(
        name="sun", pos=[0, 0, 4], dir=[0, 0, -1], type=int(mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)
    )
    world.add_geom(
        name="floor",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[0, 0, 0.05],
        friction=[scene.floor_friction, physics.torsional_friction, physics.rolling_friction],
        # condim 6: sliding, torsional and rolling friction all act on floor contacts.
        condim=6,
        rgba=[0.55, 0.6, 0.65, 1],
        group=0,
    )
    offset = _placement(plan, physics)
    bodies: list = []
    for s in plan.segments:
        shapes.check_size(s.shape, s.size)
        rot = s.rotation_matrix
        if s.parent is None:
            body = world.add_body(
                name=f"seg{s.index}", pos=list(np.asarray(s.position) + offset), quat=list(s.quat)
            )
            body.add_freejoint(name="root")
        else:
            p = plan.segments[s.parent]
            prot = p.rotation_matrix
            rel_pos = prot.T @ (np.asarray(s.position) - np.asarray(p.position))
            body = bodies[s.parent].add_body(
                name=f"seg{s.index}", pos=list(rel_pos), quat=list(mat_to_quat(prot.T @ rot))
            )
            _add_joint(body, s, physics)
        gtype, gsize = shapes.mj_geom(s.shape, s.size)
        body.add_geom(
            name=f"seg{s.index}",
            type=gtype,
            size=list(gsize),
            density=s.density,
            friction=[s.friction, 0.005, 0.0001],
            group=SEGMENT_GROUP,
            rgba=[0.85, 0.55, 0.3, 1],
        )
        bodies.append(body)

    for j, m in enumerate(plan.muscles):
        bodies[m.parent].add_site(name=f"muscle{j}_a", pos=list(m.parent_point), size=[0.005, 0, 0])
        bodies[m.child].add_site(name=f"muscle{j}_b", pos=list(m.child_point), size=[0.005, 0, 0])
        tendon = spec.add_tendon(name=f"muscle{j}", width=0.004, rgba=[0.8, 0.1, 0.1, 1])
        tendon.wrap_site(f"muscle{j}_a")
        tendon.wrap_site(f"muscle{j}_b")
        k = m.strength
        gain = np.zeros(10)
        # force = u * (k * r * rest - k * L - k * s * dL/dt): a spring of stiffness u * k
        # pulling towards r times the expressed length (r = muscle_rest_ratio).
        gain[:3] = [k * physics.muscle_rest_ratio * m.rest_length, -k, -k * physics.muscle_damping]
        spec.add_actuator(
            name=f"muscle{j}",
            trntype=mujoco.mjtTrn.mjTRN_TENDON,
            target=f"muscle{j}",
            gaintype=mujoco.mjtGain.mjGAIN_AFFINE,
            biastype=mujoco.mjtBias.mjBIAS_NONE,
            gainprm=list(gain),
            ctrlrange=[0.0, 1.0],
            ctrllimited=_TRUE,
        )

    for k, r in enumerate(plan.receptors):
        bodies[r.segment].add_site(
            name=f"eye{k}",
            pos=list(r.position),
            quat=list(_quat_z_to(r.facing)),
            size=[0.008, 0, 0],
            rgba=[0.1, 0.3, 0.9, 1],
        )

    for i, light in enumerate(scene.lights):
        lb = world.add_body(name=f"light{i}", mocap=True, pos=list(light.position))
        _light_marker(lb, i)
    _add_targets(spec, scene)
    return spec


def _light_marker(body, i: int) -> None:
    body.add_geom(
        name=f"light{i}",
        type=mujoco.mjtGeom.mjGEOM_SPHERE,
        size=[0.04, 0, 0],
        contype=0,
        conaffinity=0,
        group=LIGHT_GROUP,
        rgba=[1.0, 0.9, 0.2, 1],
    )


def _add_targets(spec: mujoco.MjSpec, scene: Scene) -> None:
    """Targets (docs/architecture.md names): mocap body `target{t}` on the floor; a disc's
    geom `target{t}_disc0` sits on it; a stack's discs `target{t}_disc{k}` and axle
    `target{t}_axle` sit on child body `target{t}_spin`, turned by hinge and actuator
    `target{t}_spin` (bias-only velocity servo, so no Python runs per step). Each disc's
    light is body `light{l}` (after the free lights) on the non-spinning mocap body."""
    world = spec.worldbody
    light = len(scene.lights)
    cyl = mujoco.mjtGeom.mjGEOM_CYLINDER
    for t, target in enumerate(scene.targets):
        x, y = target.position
        base = world.add_body(name=f"target{t}", mocap=True, pos=[x, y, 0.0])
        heights = target.disc_heights()
        holder = base
        colour = [0.2, 0.75, 0.3, 1] if not target.lethal else [0.85, 0.15, 0.15, 1]
        if target.lethal:
            holder = base.add_body(name=f"target{t}_spin")
            holder.add_joint(name=f"target{t}_spin", type=mujoco.mjtJoint.mjJNT_HINGE,
                             axis=[0, 0, 1])
            half = (heights[-1] + DISC_HALF_THICKNESS - DISC_LIFT) / 2
            holder.add_geom(name=f"target{t}_axle", type=cyl, size=[0.02, half, 0],
                            pos=[0, 0, DISC_LIFT + half], density=TARGET_DENSITY,
                            group=TARGET_GROUP, rgba=[0.3, 0.3, 0.3, 1])
            spec.add_actuator(
                name=f"target{t}_spin", trntype=mujoco.mjtTrn.mjTRN_JOINT,
                target=f"target{t}_spin", gaintype=mujoco.mjtGain.mjGAIN_FIXED,
                gainprm=[0.0] + [0.0] * 9, biastype=mujoco.mjtBias.mjBIAS_AFFINE,
                biasprm=[SPIN_GAIN * SPIN_RATE, 0.0, -SPIN_GAIN] + [0.0] * 7)
        for k, z in enumerate(heights):
            holder.add_geom(name=f"target{t}_disc{k}", type=cyl,
                            size=[DISC_RADIUS, DISC_HALF_THICKNESS, 0], pos=[0, 0, z],
                            density=TARGET_DENSITY, group=TARGET_GROUP,
                            rgba=colour if k % 2 == 0 else [1, 1, 1, 1])
            lb = base.add_body(name=f"light{light}", pos=[0, 0, z])
            _light_marker(lb, light)
            light += 1


def _add_joint(body, s, physics: PhysicsSettings) -> None:
    kind = s.joint_type
    common = dict(
        pos=list(s.joint_anchor), damping=physics.joint_damping, armature=physics.armature
    )
    hinge, slide = mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE
    if kind == "fixed":
        return
    if kind == "revolute":
        body.add_joint(name=f"joint{s.index}", type=hinge, axis=list(s.joint_axis), **common)
    elif kind == "spherical":
        body.add_joint(name=f"joint{s.index}", type=mujoco.mjtJoint.mjJNT_BALL, **common)
    elif kind in ("prismatic", "cylindrical"):
        name = f"joint{s.index}" if kind == "prismatic" else f"joint{s.index}_slide"
        body.add_joint(
            name=name,
            type=slide,
            axis=list(s.joint_axis),
            range=list(s.slide_range),
            limited=_TRUE,
            **common,
        )
        if kind == "cylindrical":
            body.add_joint(
                name=f"joint{s.index}_hinge", type=hinge, axis=list(s.joint_axis), **common
            )
    else:
        raise ExpressionError(f"segment {s.index}: unknown joint type {kind!r}")


def _compile(spec: mujoco.MjSpec) -> mujoco.MjModel:
    try:
        return spec.compile()
    except ValueError as err:
        raise ExpressionError(f"MuJoCo cannot compile the creature: {err}") from err


def _penetrating_pairs(model: mujoco.MjModel, n_segments: int) -> set[tuple[int, int]]:
    """Segment instance pairs in contact deeper than the tolerance at t = 0."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    seg_of_body = {model.body(f"seg{i}").id: i for i in range(n_segments)}
    pairs = set()
    for c in data.contact[: data.ncon]:
        a = seg_of_body.get(int(model.geom_bodyid[c.geom1]))
        b = seg_of_body.get(int(model.geom_bodyid[c.geom2]))
        if a is not None and b is not None and c.dist < -PENETRATION_TOLERANCE:
            pairs.add((min(a, b), max(a, b)))
    return pairs


def build_model(
    plan: BodyPlan, scene: Scene, physics: PhysicsSettings = DEFAULT_PHYSICS
) -> BuiltModel:
    """Compile the creature and its scene; ExpressionError if MuJoCo refuses it."""
    spec = _build_spec(plan, scene, physics)
    model = _compile(spec)
    excluded = sorted(_penetrating_pairs(model, len(plan.segments)))
    if excluded:
        for a, b in excluded:
            spec.add_exclude(bodyname1=f"seg{a}", bodyname2=f"seg{b}")
        model = _compile(spec)

    def ids(kind: mujoco.mjtObj, names: list[str]) -> np.ndarray:
        return np.array([mujoco.mj_name2id(model, kind, n) for n in names], dtype=np.int32)

    n_seg, n_mus, n_rec = len(plan.segments), len(plan.muscles), len(plan.receptors)
    obj = mujoco.mjtObj
    receptor_sites = ids(obj.mjOBJ_SITE, [f"eye{k}" for k in range(n_rec)])
    light_bodies = ids(obj.mjOBJ_BODY, [f"light{i}" for i in range(len(scene.all_lights))])
    target_bodies = ids(obj.mjOBJ_BODY, [f"target{t}" for t in range(len(scene.targets))])
    segment_bodies = ids(obj.mjOBJ_BODY, [f"seg{i}" for i in range(n_seg)])
    return BuiltModel(
        model=model,
        spec=spec,
        plan=plan,
        scene=scene,
        physics=physics,
        root_body=int(segment_bodies[0]),
        segment_bodies=segment_bodies,
        segment_geoms=ids(obj.mjOBJ_GEOM, [f"seg{i}" for i in range(n_seg)]),
        actuators=ids(obj.mjOBJ_ACTUATOR, [f"muscle{j}" for j in range(n_mus)]),
        tendons=ids(obj.mjOBJ_TENDON, [f"muscle{j}" for j in range(n_mus)]),
        receptor_sites=receptor_sites,
        receptor_bodies=model.site_bodyid[receptor_sites].astype(np.int32),
        light_mocap=model.body_mocapid[light_bodies].astype(np.int32),
        floor_geom=mujoco.mj_name2id(model, obj.mjOBJ_GEOM, "floor"),
        excluded=tuple(excluded),
        target_mocap=model.body_mocapid[target_bodies].astype(np.int32),
    )


def export_mjcf(
    plan: BodyPlan, scene: Scene, path: str | Path, physics: PhysicsSettings = DEFAULT_PHYSICS
) -> Path:
    """Write the built model as MJCF (opens in `python -m mujoco.viewer`); returns path."""
    out = Path(path)
    out.write_text(build_model(plan, scene, physics).mjcf_xml())
    return out
