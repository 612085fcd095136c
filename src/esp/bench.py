"""The step benchmark: closed-loop creature step against raw MuJoCo stepping.

Both run on the same compiled model for the same number of steps in one process: raw
stepping is `mj_step(m, d, nstep=N)` with fixed controls; the closed loop is the rollout
(photoreceptor ray casts, brain, muscles, physics). `step_ratio` = closed-loop time /
raw time (target <= 1.25). The Python reference loop is timed on fewer steps and
reported as its own ratio. The reference creature has 10 segments, 8 muscles,
4 photoreceptors, 40 brain nodes and 1 light.
"""

from __future__ import annotations

import platform
import time

import mujoco
import numpy as np

from esp.body.express import express
from esp.body.mjcf import build_model
from esp.brain.compile import BrainSpec, compile_brain
from esp.genome.random import random_params
from esp.genome.sync import normalize
from esp.genome.types import BrainNode, Genome, Joint, Muscle, Photoreceptor, Segment
from esp.sim import native
from esp.sim.rollout import RolloutConfig, rollout
from esp.sim.world import Light, Scene

INTERNAL = ("sinusoidal", "sum", "multiply", "scale", "switch", "delay", "derivative",
            "threshold", "difference", "complement")


def reference_genome(rng: np.random.Generator) -> Genome:
    """Body with two 3-deep legs and a 3-deep tail (10 segments), 8 muscles, 4 eyes."""
    box = dict(shape="box", density=600.0, friction=1.0)
    segs = (Segment(id=1, size=(0.15, 0.08, 0.05), **box),
            Segment(id=2, size=(0.08, 0.03, 0.03), recursive_limit=3, **box),
            Segment(id=3, size=(0.07, 0.03, 0.03), recursive_limit=3, **box))
    hinge = dict(type="revolute", orientation=(0.0, 0.0, 0.0))
    joints = (Joint(id=10, parent=1, child=2, anchor=(0.0, 1.0, 0.0), **hinge),
              Joint(id=11, parent=1, child=2, anchor=(0.0, 1.0, 0.0), reflect=True, **hinge),
              Joint(id=12, parent=2, child=2, anchor=(1.0, 0.0, 0.0), scale=0.9, **hinge),
              Joint(id=13, parent=1, child=3, anchor=(-1.0, 0.0, 0.0), **hinge),
              Joint(id=14, parent=3, child=3, anchor=(-1.0, 0.0, 0.0), **hinge))
    muscles = (Muscle(id=20, joint=10, parent_point=(0.5, 1.0, 1.0),
                      child_point=(-1.0, 0.0, 1.0), strength=60.0),
               Muscle(id=21, joint=10, parent_point=(0.5, 1.0, -1.0),
                      child_point=(-1.0, 0.0, -1.0), strength=60.0),
               Muscle(id=23, joint=11, parent_point=(0.5, 1.0, 1.0),
                      child_point=(-1.0, 0.0, 1.0), strength=60.0),
               Muscle(id=24, joint=11, parent_point=(0.5, 1.0, -1.0),
                      child_point=(-1.0, 0.0, -1.0), strength=60.0),
               Muscle(id=22, joint=12, parent_point=(0.8, 0.0, 1.0),
                      child_point=(-0.8, 0.0, 1.0), strength=40.0))
    eyes = tuple(Photoreceptor(id=30 + i, segment=1, direction=d) for i, d in
                 enumerate([(1.0, 0.0, 0.3), (-1.0, 0.0, 0.3), (0.0, 1.0, 0.3), (0.0, -1.0, 0.3)]))
    brain = []
    for i in range(20):
        t = INTERNAL[i % len(INTERNAL)]
        inputs = tuple(int(x) for x in rng.integers(100, 120, size=3))
        brain.append(BrainNode(id=100 + i, type=t, params=random_params(rng, t), inputs=inputs))
    genome = Genome(root=1, segments=segs, joints=joints, muscles=muscles, photoreceptors=eyes,
                    brain=tuple(brain))
    return normalize(genome)


def reference_creature(seed: int = 0):
    """(genome, built, brain spec, scene) of the benchmark creature."""
    genome = reference_genome(np.random.default_rng(seed))
    plan = express(genome)
    scene = Scene(lights=(Light(position=(1.5, 0.5, 0.4)),))
    built = build_model(plan, scene)
    spec = compile_brain(genome, [m.ref for m in plan.muscles], [r.ref for r in plan.receptors])
    return genome, built, spec, scene


def _raw_seconds(model: mujoco.MjModel, steps: int) -> float:
    d = mujoco.MjData(model)
    d.ctrl[:] = 0.5
    start = time.perf_counter()
    mujoco.mj_step(model, d, nstep=steps)
    return time.perf_counter() - start


def _loop_seconds(built, spec: BrainSpec, scene: Scene, steps: int, backend: str) -> float:
    dt = built.model.opt.timestep
    config = RolloutConfig(duration=steps * dt, settle=0.0, record_every=max(1, steps // 10))
    start = time.perf_counter()
    result = rollout(built, spec, scene, config, backend=backend)
    elapsed = time.perf_counter() - start
    if result.failure:
        raise RuntimeError(f"benchmark creature failed: {result.failure}")
    return elapsed


def run_bench(steps: int = 20000, python_steps: int = 2000, repeats: int = 3,
              seed: int = 0) -> dict:
    """Measure raw vs closed-loop stepping; best of `repeats` for each."""
    genome, built, spec, scene = reference_creature(seed)
    m = built.model
    native.load()
    # warm up both paths once (library load, caches)
    _raw_seconds(m, 200)
    _loop_seconds(built, spec, scene, 200, "native")
    raw = min(_raw_seconds(m, steps) for _ in range(repeats))
    loop = min(_loop_seconds(built, spec, scene, steps, "native") for _ in range(repeats))
    raw_py = min(_raw_seconds(m, python_steps) for _ in range(repeats))
    py = _loop_seconds(built, spec, scene, python_steps, "python")
    plan = built.plan
    return {
        "creature": {"segments": len(plan.segments), "muscles": len(plan.muscles),
                     "photoreceptors": len(plan.receptors), "brain_nodes": spec.n_nodes,
                     "lights": len(scene.lights), "timestep": m.opt.timestep},
        "steps": steps,
        "raw_steps_per_s": steps / raw,
        "loop_steps_per_s": steps / loop,
        "step_ratio": loop / raw,
        "python_steps_per_s": python_steps / py,
        "python_step_ratio": py / raw_py,
        "native": native.load() is not None,
        "mujoco": mujoco.__version__,
        "machine": f"{platform.machine()} {platform.processor() or platform.platform()}",
    }
