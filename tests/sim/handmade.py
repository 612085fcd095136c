"""Hand-written MJCF test creatures that follow the names in docs/architecture.md."""

from __future__ import annotations

import mujoco


def chain_xml(
    segments: int = 3,
    lights: tuple[tuple[float, float, float], ...] = ((1.0, 0.0, 0.2),),
    eyes: tuple[tuple[int, tuple[float, float, float], tuple[float, float, float]], ...] = (
        (0, (0.1, 0.0, 0.0), (1.0, 0.0, 0.0)),
    ),
    strength: float = 50.0,
    density: float = 500.0,
    obstacle: tuple[float, float, float] | None = None,
    height: float = 0.06,
    timestep: float = 0.005,
    integrator: str = "implicitfast",
) -> str:
    """A chain of boxes along +x joined by y hinges, two antagonist muscles per joint
    (top and bottom), eyes as (segment, local position, facing), mocap lights, an optional
    box obstacle centred at `obstacle`."""
    half = 0.1
    light_xml = "".join(
        f'<body name="light{i}" mocap="true" pos="{p[0]} {p[1]} {p[2]}">'
        f'<geom name="light{i}" type="sphere" size="0.03" group="3" contype="0" '
        f'conaffinity="0"/></body>'
        for i, p in enumerate(lights)
    )
    box = ""
    if obstacle is not None:
        ox, oy, oz = obstacle
        box = f'<geom name="wall" type="box" size="0.02 0.3 0.3" pos="{ox} {oy} {oz}"/>'

    def eye_sites(seg: int) -> str:
        return "".join(
            f'<site name="eye{k}" pos="{p[0]} {p[1]} {p[2]}" zaxis="{f[0]} {f[1]} {f[2]}"/>'
            for k, (s, p, f) in enumerate(eyes) if s == seg
        )

    body = ""
    for i in reversed(range(segments)):
        sites = eye_sites(i)
        if i > 0:
            j0, j1 = 2 * (i - 1), 2 * (i - 1) + 1
            sites += (f'<site name="muscle{j0}_b" pos="{-half + 0.03} 0 0.04"/>'
                      f'<site name="muscle{j1}_b" pos="{-half + 0.03} 0 -0.04"/>')
        if i < segments - 1:
            j0, j1 = 2 * i, 2 * i + 1
            sites += (f'<site name="muscle{j0}_a" pos="{half - 0.03} 0 0.04"/>'
                      f'<site name="muscle{j1}_a" pos="{half - 0.03} 0 -0.04"/>')
        joint = ('<freejoint name="root"/>' if i == 0 else
                 f'<joint name="joint{i}" type="hinge" axis="0 1 0" pos="{-half - 0.01} 0 0" '
                 f'damping="0.01" armature="0.002"/>')
        pos = f"0 0 {height}" if i == 0 else f"{2 * half + 0.02} 0 0"
        body = (f'<body name="seg{i}" pos="{pos}">{joint}'
                f'<geom name="seg{i}" type="box" size="{half} 0.05 0.05" density="{density}"/>'
                f"{sites}{body}</body>")
    n_mus = 2 * (segments - 1)
    tendons = "".join(
        f'<spatial name="muscle{j}"><site site="muscle{j}_a"/><site site="muscle{j}_b"/>'
        f"</spatial>" for j in range(n_mus)
    )
    return f"""<mujoco>
  <option timestep="{timestep}" integrator="{integrator}"/>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    {box}{light_xml}{body}
  </worldbody>
  <tendon>{tendons}</tendon>
</mujoco>"""


def chain_model(strength: float = 50.0, **kw) -> mujoco.MjModel:
    """The chain with muscle actuators: force = u * k * (rest - L) - u * k * 0.05 * dL/dt."""
    model = mujoco.MjModel.from_xml_string(chain_xml(strength=strength, **kw))
    spec = mujoco.MjSpec.from_string(chain_xml(strength=strength, **kw))
    for j in range(model.ntendon):
        rest = float(model.tendon_length0[j])
        act = spec.add_actuator(name=f"muscle{j}", target=f"muscle{j}",
                                trntype=mujoco.mjtTrn.mjTRN_TENDON)
        act.gaintype = mujoco.mjtGain.mjGAIN_AFFINE
        act.gainprm[:3] = [strength * rest, -strength, -strength * 0.05]
        act.biastype = mujoco.mjtBias.mjBIAS_NONE
        act.ctrllimited = 1
        act.ctrlrange = [0.0, 1.0]
    return spec.compile()


def random_brain_genome(rng, n_muscles: int, n_receptors: int, n_internal: int = 20):
    """A genome (one segment gene) with a random brain bound to hand-made phenotype refs;
    returns (genome, muscle_refs, receptor_refs)."""
    from esp.brain.nodes import INTERNAL_TYPES
    from esp.genome.random import random_params
    from esp.genome.types import BrainNode, Genome, Ref, Segment

    muscles = [Ref(kind="muscle", gene=1000, instance=j) for j in range(n_muscles)]
    receptors = [Ref(kind="photoreceptor", gene=2000, instance=k) for k in range(n_receptors)]
    nodes = [BrainNode(id=1 + j, type="muscle_length", ref=r) for j, r in enumerate(muscles)]
    nodes += [BrainNode(id=100 + k, type="photoreceptor", ref=r) for k, r in enumerate(receptors)]
    ids = [n.id for n in nodes] + [300 + i for i in range(n_internal)]
    for i in range(n_internal):
        t = str(rng.choice(INTERNAL_TYPES))
        k = int(rng.integers(0, 4))
        inputs = tuple(int(x) for x in rng.choice(ids, size=k))
        nodes.append(BrainNode(id=300 + i, type=t, params=random_params(rng, t), inputs=inputs))
    for j, r in enumerate(muscles):
        src = int(rng.choice(ids))
        nodes.append(BrainNode(id=500 + j, type="muscle", ref=r, inputs=(src,)))
    seg = Segment(id=1, shape="box", size=(0.1, 0.05, 0.05), density=500.0, friction=1.0)
    return Genome(root=1, segments=(seg,), brain=tuple(nodes)), muscles, receptors
