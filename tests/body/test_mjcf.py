"""MuJoCo model building and MJCF export (esp.body.mjcf), on real MuJoCo."""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np
import pytest
from body_genomes import box, capsule, edge, mirrored_pair, two_segments

from esp.body import shapes
from esp.body.express import express
from esp.body.mjcf import PENETRATION_TOLERANCE, build_model, export_mjcf
from esp.body.physics import PhysicsSettings
from esp.errors import ExpressionError, InputError
from esp.genome.types import Genome, Muscle
from esp.sim.world import Light, Scene

DOFS = {"fixed": 0, "revolute": 1, "prismatic": 1, "cylindrical": 2, "spherical": 3}
JOINT_NAMES = {
    "fixed": [],
    "revolute": ["joint1"],
    "prismatic": ["joint1"],
    "cylindrical": ["joint1_slide", "joint1_hinge"],
    "spherical": ["joint1"],
}


def _forward(built):
    data = mujoco.MjData(built.model)
    mujoco.mj_forward(built.model, data)
    return data


@pytest.mark.parametrize("joint_type", sorted(DOFS))
def test_every_joint_type_yields_its_degrees_of_freedom(joint_type):
    built = build_model(express(two_segments(joint_type)), Scene())
    model = built.model
    assert model.nv == 6 + DOFS[joint_type]  # 6 for the free root
    names = [model.joint(i).name for i in range(model.njnt)]
    assert names == ["root", *JOINT_NAMES[joint_type]]


def test_names_and_index_arrays_follow_the_contract():
    scene = Scene(lights=(Light(position=(1.0, 0.5, 0.8)), Light(position=(-1.0, 0.0, 0.3))))
    built = build_model(express(mirrored_pair()), scene)
    m = built.model
    for i in range(3):
        assert m.body(f"seg{i}").id == built.segment_bodies[i]
        assert m.geom(f"seg{i}").id == built.segment_geoms[i]
        assert m.geom_group[built.segment_geoms[i]] in (0, 1, 2)
    for j in range(2):
        assert m.actuator(f"muscle{j}").id == built.actuators[j]
        assert m.tendon(f"muscle{j}").id == built.tendons[j]
        m.site(f"muscle{j}_a"), m.site(f"muscle{j}_b")
    assert list(built.receptor_bodies) == [m.body("seg1").id, m.body("seg2").id]
    assert built.root_body == m.body("seg0").id and m.geom("floor").id == built.floor_geom
    data = _forward(built)
    for i, light in enumerate(scene.lights):
        lb = m.body(f"light{i}")
        assert m.body_mocapid[lb.id] == built.light_mocap[i]
        assert np.allclose(data.mocap_pos[built.light_mocap[i]], light.position)
        g = m.geom(f"light{i}").id
        assert m.geom_group[g] == 3 and m.geom_contype[g] == 0 and m.geom_conaffinity[g] == 0
    flags = m.opt.disableflags
    assert flags & mujoco.mjtDisableBit.mjDSBL_FILTERPARENT
    assert flags & mujoco.mjtDisableBit.mjDSBL_AUTORESET


def test_receptor_site_z_axis_is_the_facing():
    plan = express(mirrored_pair())
    built = build_model(plan, Scene())
    data = _forward(built)
    for k, r in enumerate(plan.receptors):
        seg = plan.segments[r.segment]
        # The built pose differs from the expressed one by a translation only.
        assert np.allclose(
            data.site_xmat[built.receptor_sites[k]].reshape(3, 3)[:, 2],
            seg.rotation_matrix @ r.facing,
        )


def test_creature_is_placed_at_drop_height_centred_on_the_origin():
    physics = PhysicsSettings(drop_height=0.05)
    built = build_model(express(mirrored_pair()), Scene(), physics)
    data = _forward(built)
    # Lowest point over all segment geoms, from MuJoCo's own world frames.
    lowest = np.inf
    for i, seg in enumerate(built.plan.segments):
        g = built.segment_geoms[i]
        zaxis = data.geom_xmat[g].reshape(3, 3).T @ [0, 0, 1]
        lowest = min(lowest, data.geom_xpos[g][2] - shapes.extent_along(seg.shape, seg.size, zaxis))
    assert np.isclose(lowest, 0.05)
    assert np.allclose(data.subtree_com[built.root_body][:2], 0.0, atol=1e-9)
    assert data.ncon == 0


def test_muscle_rest_length_equals_site_distance_in_the_built_model():
    built = build_model(express(mirrored_pair()), Scene())
    data = _forward(built)
    for j, muscle in enumerate(built.plan.muscles):
        a, b = data.site(f"muscle{j}_a").xpos, data.site(f"muscle{j}_b").xpos
        assert np.isclose(np.linalg.norm(b - a), muscle.rest_length, rtol=1e-9)
        assert np.isclose(data.ten_length[built.tendons[j]], muscle.rest_length, rtol=1e-9)


def _one_muscle() -> Genome:
    g = two_segments("revolute")
    return dataclasses.replace(
        g,
        muscles=(
            Muscle(id=9, joint=3, parent_point=(1, 1, 0), child_point=(-1, 1, 0), strength=500.0),
        ),
    )


def test_muscle_force_is_zero_at_rest_activation_and_pulls_a_stretched_muscle_back():
    physics = PhysicsSettings(gravity=(0, 0, 0))
    built = build_model(express(_one_muscle()), Scene(), physics)
    m, data = built.model, mujoco.MjData(built.model)
    hinge = m.joint("joint1").qposadr[0]
    rest = built.plan.muscles[0].rest_length
    # Find the hinge direction that stretches the muscle.
    for angle in (0.4, -0.4):
        mujoco.mj_resetData(m, data)
        data.qpos[hinge] = angle
        mujoco.mj_forward(m, data)
        if data.ten_length[0] > rest + 1e-3:
            break
    stretched = float(data.ten_length[0])
    assert stretched > rest + 1e-3
    data.ctrl[0] = 0.0
    mujoco.mj_forward(m, data)
    assert data.actuator_force[0] == 0.0
    data.ctrl[0] = 1.0
    mujoco.mj_forward(m, data)
    target = physics.muscle_rest_ratio * rest
    assert np.isclose(data.actuator_force[0], 500.0 * (target - stretched))
    assert data.actuator_force[0] < 0.0  # negative along the tendon: shortening
    for _ in range(40):
        mujoco.mj_step(m, data)
    assert data.ten_length[0] < stretched - 0.5 * (stretched - rest)


def test_muscle_force_at_half_activation_is_half_the_spring_force():
    built = build_model(express(_one_muscle()), Scene())
    data = mujoco.MjData(built.model)
    data.ctrl[0] = 0.5
    mujoco.mj_forward(built.model, data)
    rest = built.plan.muscles[0].rest_length
    expected = 0.5 * 500.0 * (built.physics.muscle_rest_ratio * rest - data.ten_length[0])
    assert np.isclose(data.actuator_force[0], expected)


def test_adjacent_segments_collide_so_shape_limits_the_joint():
    g = Genome(root=1, segments=(box(1), box(2, size=(0.08, 0.02, 0.02))), joints=(edge(3, 1, 2),))
    built = build_model(express(g), Scene())
    m, data = built.model, mujoco.MjData(built.model)
    data.qpos[m.joint("joint1").qposadr[0]] = 1.2
    mujoco.mj_forward(m, data)
    bodies = {
        tuple(sorted((m.geom_bodyid[c.geom1], m.geom_bodyid[c.geom2])))
        for c in data.contact[: data.ncon]
    }
    assert tuple(sorted(built.segment_bodies[:2])) in bodies


def test_pairs_penetrating_in_the_expressed_pose_are_excluded():
    # Two identical legs on the same anchor occupy the same space.
    g = Genome(
        root=1,
        segments=(box(1), capsule(2)),
        joints=(edge(3, 1, 2, anchor=(0, 1, 0)), edge(4, 1, 2, anchor=(0, 1, 0))),
    )
    built = build_model(express(g), Scene())
    assert built.excluded == ((1, 2),)
    data = _forward(built)
    assert all(c.dist >= -PENETRATION_TOLERANCE for c in data.contact[: data.ncon])
    assert "exclude" in built.mjcf_xml()


def test_exported_mjcf_loads_as_the_same_model(tmp_path):
    plan = express(mirrored_pair())
    scene = Scene(lights=(Light(position=(1.0, 0.0, 0.5)),))
    built = build_model(plan, scene)
    path = export_mjcf(plan, scene, tmp_path / "creature.xml")
    loaded = mujoco.MjModel.from_xml_path(str(path))
    for attr in ("nbody", "njnt", "nv", "ntendon", "nu", "nsite", "ngeom", "nmocap"):
        assert getattr(loaded, attr) == getattr(built.model, attr), attr
    assert np.allclose(loaded.qpos0, built.model.qpos0)
    assert np.allclose(loaded.actuator_gainprm, built.model.actuator_gainprm)
    assert loaded.opt.disableflags == built.model.opt.disableflags


def test_a_segment_with_a_bad_size_is_an_expression_error():
    plan = express(two_segments("revolute"))
    bad = dataclasses.replace(plan.segments[1], size=(0.0, 0.08, 0.0))
    with pytest.raises(ExpressionError, match="size"):
        build_model(dataclasses.replace(plan, segments=(plan.segments[0], bad)), Scene())


def test_a_model_mujoco_refuses_is_an_expression_error_with_its_message():
    plan = express(two_segments("revolute"))
    bad = dataclasses.replace(plan.segments[1], density=-1000.0)
    with pytest.raises(ExpressionError, match="MuJoCo.*density"):
        build_model(dataclasses.replace(plan, segments=(plan.segments[0], bad)), Scene())


def test_unknown_integrator_is_an_input_error():
    with pytest.raises(InputError, match="integrator"):
        build_model(express(two_segments("fixed")), Scene(), PhysicsSettings(integrator="leap"))
