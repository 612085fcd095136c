"""Targets (paper section 4.10): real simulated discs and spinning stacks, their contacts
in the closed loop (native and Python bit-identical), destruction by the dangerous stack,
ground impacts, and how a pair of photoreceptors tells the two kinds apart."""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from esp.body.express import express
from esp.body.mjcf import build_model
from esp.brain.compile import compile_brain
from esp.brain.nodes import default_params
from esp.genome.sync import normalize
from esp.genome.types import BrainNode, Genome, Joint, Muscle, Photoreceptor, Segment
from esp.sim.rollout import RolloutConfig, impact_window_steps, rollout
from esp.sim.world import SPIN_RATE, Light, Scene, Target

FIELDS = ("times", "xpos", "xquat", "com", "controls", "receptor_signals", "outputs",
          "light_positions", "floor_force", "floor_total", "floor_mean", "floor_peak",
          "target_force", "target_touch")


def box(eyes: tuple = ()) -> Genome:
    seg = Segment(id=1, shape="box", size=(0.15, 0.1, 0.05), density=600.0, friction=1.0)
    receptors = tuple(Photoreceptor(id=10 + k, segment=1, direction=d)
                      for k, d in enumerate(eyes))
    return normalize(Genome(root=1, segments=(seg,), photoreceptors=receptors))


def paddler() -> Genome:
    """A box with a hinged paddle flapped by a sinusoid: it moves, so contacts change."""
    body = Segment(id=1, shape="box", size=(0.15, 0.1, 0.05), density=1000.0, friction=1.0)
    paddle = Segment(id=2, shape="box", size=(0.1, 0.08, 0.03), density=1000.0, friction=1.0)
    hinge = Joint(id=3, parent=1, child=2, type="revolute", anchor=(1.0, 0.0, 0.0),
                  orientation=(math.pi / 2, 0.0, 0.0))
    top = Muscle(id=4, joint=3, parent_point=(0.6, 0.0, 1.0), child_point=(0.0, 0.0, 1.0),
                 strength=2500.0)
    bottom = Muscle(id=5, joint=3, parent_point=(0.6, 0.0, -1.0),
                    child_point=(0.0, 0.0, -1.0), strength=2500.0)
    osc = BrainNode(id=6, type="sinusoidal",
                    params={**default_params("sinusoidal"), "frequency": 2.0})
    inv = BrainNode(id=7, type="complement", inputs=(6,))
    g = normalize(Genome(root=1, segments=(body, paddle), joints=(hinge,),
                         muscles=(top, bottom), brain=(osc, inv)))
    brain = tuple(dataclasses.replace(n, inputs=(6 if n.ref.gene == 4 else 7,))
                  if n.type == "muscle" else n for n in g.brain)
    return dataclasses.replace(g, brain=brain)


def run(genome, scene, backend="native", **config):
    plan = express(genome)
    built = build_model(plan, scene)
    spec = compile_brain(genome, [m.ref for m in plan.muscles], [r.ref for r in plan.receptors])
    cfg = RolloutConfig(**{"duration": 1.0, "settle": 0.2, "record_every": 2, **config})
    return built, rollout(built, spec, scene, cfg, backend=backend)


def test_targets_are_named_model_parts_and_the_stack_spins_by_itself():
    scene = Scene(targets=(Target(kind="disc", position=(2.0, 0.0)),
                           Target(kind="stack", position=(-2.0, 1.0))))
    built, _ = run(box(), scene)
    m = built.model
    names = [m.geom(i).name for i in range(m.ngeom)]
    assert {"target0_disc0", "target1_disc0", "target1_disc1", "target1_disc2",
            "target1_axle"} <= set(names)
    assert len(built.target_mocap) == 2 and (built.target_mocap >= 0).all()
    # four target lights after the (zero) free lights, at the discs' centres
    d = mujoco.MjData(m)
    d.mocap_pos[built.target_mocap[1]] = (-2.0, 1.0, 0.0)
    for _ in range(400):
        mujoco.mj_step(m, d)
    lights = [d.xpos[m.body(f"light{i}").id].copy() for i in range(4)]
    assert np.allclose(lights[0][:2], (2.0, 0.0))
    assert np.allclose(lights[1][:2], (-2.0, 1.0))
    assert [round(p[2], 3) for p in lights[1:]] == [0.021, 0.221, 0.421]
    hinge = m.joint("target1_spin")
    assert d.qvel[hinge.dofadr[0]] == pytest.approx(SPIN_RATE, rel=1e-3)
    # a target never touches the floor: no contact other than the creature's
    assert all("target" not in m.geom(c.geom1).name + m.geom(c.geom2).name
               for c in d.contact[: d.ncon])


def test_touching_the_disc_is_recorded_with_its_force_and_first_step():
    scene = Scene(targets=(Target(kind="disc", position=(0.25, 0.0)),
                           Target(kind="disc", position=(3.0, 0.0))))
    _, res = run(box(), scene)
    assert res.failure is None and not res.destroyed
    assert res.target_touch[0] >= 0 and res.target_touch[1] == -1
    assert res.target_force[:, 0].max() > 0.0 and res.target_force[:, 1].max() == 0.0
    assert res.steps == int(round(1.2 / res.timestep))


def test_a_disc_is_ground_so_a_body_resting_on_it_presses_its_whole_weight():
    # One end of the box lies on the disc, the other on the floor: the ground force is
    # both, so a blow on the disc counts as a ground impact there (docs/physics.md).
    built, res = run(box(), Scene(targets=(Target(kind="disc", position=(0.25, 0.0)),)),
                     duration=2.0)
    weight = float(built.model.body_subtreemass[built.root_body]) * 9.81
    assert res.failure is None and res.target_force[-1, 0] > 0.2 * weight
    assert res.floor_total[-1] == pytest.approx(weight, rel=0.05)
    assert np.allclose(res.floor_force.sum(axis=1), res.floor_total)
    # the same box on the floor alone presses the same weight
    _, bare = run(box(), Scene(), duration=2.0)
    assert bare.floor_total[-1] == pytest.approx(weight, rel=0.05)


def test_touching_the_dangerous_stack_destroys_the_creature_and_ends_the_rollout():
    scene = Scene(targets=(Target(kind="stack", position=(0.25, 0.0)),))
    _, res = run(box(), scene)
    assert res.failure is None  # destroyed is an outcome for the task, not a physics fault
    assert res.destroyed and res.destroyed_step == res.target_touch[0]
    assert res.steps == res.destroyed_step + 1 < int(round(1.2 / res.timestep))


def test_a_stack_out_of_reach_leaves_the_creature_alone():
    _, res = run(box(), Scene(targets=(Target(kind="stack", position=(2.0, 0.0)),)))
    assert not res.destroyed and res.target_touch[0] == -1


@pytest.mark.parametrize("position", [(0.3, 0.05), (-0.35, 0.0), (3.0, 0.0)])
@pytest.mark.parametrize("kind", ["disc", "stack"])
def test_native_matches_python_with_targets_lights_and_impacts(kind, position):
    scene = Scene(lights=(Light(position=(1.0, 0.5, 0.2)),),
                  targets=(Target(kind=kind, position=position),))
    g = paddler()
    _, a = run(g, scene, "native", impact_force=20.0, duration=1.5)
    _, b = run(g, scene, "python", impact_force=20.0, duration=1.5)
    for name in FIELDS:
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    assert (a.steps, a.destroyed_step, a.impact_step, a.failure) == (
        b.steps, b.destroyed_step, b.impact_step, b.failure)
    assert np.array_equal(a.impact_com, b.impact_com) if a.impact_com is not None else True


def windowed(floor_total: np.ndarray, timestep: float) -> np.ndarray:
    """Per step, the floor force averaged over the last IMPACT_WINDOW (zeros before 0)."""
    w = impact_window_steps(timestep)
    padded = np.concatenate([np.zeros(w - 1), floor_total])
    return np.array([padded[i:i + w].sum() / w for i in range(len(floor_total))])


def test_an_impact_is_the_first_measured_step_whose_averaged_floor_force_reaches_it():
    g = box()
    built, res = run(g, Scene(), record_every=1, settle=0.0, duration=0.5)
    weight = float(built.model.body_subtreemass[built.root_body]) * 9.81
    mean = windowed(res.floor_total, res.timestep)
    assert np.isclose(res.max_floor_force, mean.max())
    assert np.allclose(res.floor_mean, mean)  # record_every 1: every step's average
    # every step's average belongs to one frame's peak, so frames one step in ten miss none
    _, sparse = run(g, Scene(), record_every=10, settle=0.0, duration=0.5)
    assert np.array_equal(sparse.floor_mean, res.floor_mean[::10])
    every = res.floor_mean
    assert sparse.floor_peak[0] == every[0]
    assert np.array_equal(sparse.floor_peak[1:],
                          [every[k - 9:k + 1].max() for k in range(10, len(every), 10)])
    assert sparse.floor_peak.max() > sparse.floor_mean.max()  # the landing fell between
    # a one-step contact spike is not an impact: the raw peak is above the averaged one
    assert res.floor_total.max() > res.max_floor_force
    # dropped from 2 cm it lands harder than its weight; measured from the first step
    _, hit = run(g, Scene(), record_every=1, settle=0.0, duration=0.5,
                 impact_force=1.2 * weight)
    assert hit.impact_step is not None
    frame = hit.impact_step  # record_every 1: frame f is step f
    assert mean[frame] >= 1.2 * weight and (mean[:frame] < 1.2 * weight).all()
    assert np.allclose(hit.impact_com[:2], hit.com[frame][:2], atol=1e-3)
    _, calm = run(g, Scene(), impact_force=1.01 * res.max_floor_force)
    assert calm.impact_step is None


UP = math.tan(math.radians(60.0))


@pytest.mark.parametrize("distance", [0.5, 1.0, 2.0, 3.0, 4.0])
def test_an_upward_eye_tells_the_stack_from_the_disc_at_every_distance(distance):
    # A level eye and one tilted 60 degrees up, both looking at the target. The stack's
    # three lights, the top one 0.42 m up, light the tilted eye above 0.5; the lone disc
    # on the ground never does (docs/physics.md, "Telling the targets apart").
    g = box(eyes=((1.0, 0.0, 0.0), (1.0, 0.0, UP)))
    seen = {}
    for kind in ("disc", "stack"):
        _, res = run(g, Scene(targets=(Target(kind=kind, position=(distance, 0.0)),)),
                     duration=0.05, settle=0.5)
        seen[kind] = res.receptor_signals[-1]
    assert seen["disc"][0] > 0.2 and seen["stack"][0] > 0.2  # both are seen
    assert seen["stack"][1] > 0.5 > seen["disc"][1]
    assert seen["stack"][1] / seen["stack"][0] > seen["disc"][1] / seen["disc"][0]


def test_scene_files_accept_targets_and_refuse_bad_ones(tmp_path):
    from esp.errors import InputError
    from esp.sim.scenefile import load_scene_file, scene_from_dict

    path = tmp_path / "s.toml"
    path.write_text('[[targets]]\nkind = "stack"\nposition = [3.0, 1.0]\n'
                    '[[targets]]\nkind = "disc"\nposition = [-1.0, 0.0]\nstrength = 0.5\n')
    scene = load_scene_file(path).scene
    assert scene.targets == (Target(kind="stack", position=(3.0, 1.0)),
                             Target(kind="disc", position=(-1.0, 0.0), strength=0.5))
    assert len(scene.all_lights) == 4
    for bad, field in [({"kind": "cube", "position": [0, 0]}, "targets[0].kind"),
                       ({"kind": "disc"}, "targets[0].position"),
                       ({"kind": "disc", "position": [0, 0, 0]}, "targets[0].position"),
                       ({"kind": "disc", "position": [0, 0], "size": 2}, "targets[0].size")]:
        with pytest.raises(InputError) as err:
            scene_from_dict({"schema": 1, "targets": [bad]}, "x.json")
        assert err.value.field == field
