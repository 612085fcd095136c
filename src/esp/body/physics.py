"""Physics settings shared by model building and the rollout (paper section 2.1).

The paper simulates in PhysX; here MuJoCo stands in. One frozen settings object holds
every physical constant a model is built with, so a run's resolved settings record
exactly the world its creatures lived in. docs/physics.md explains each choice.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, kw_only=True)
class PhysicsSettings:
    """Physical constants of the simulated world.

    timestep: physics step in seconds; the brain steps once per physics step.
    integrator: MuJoCo integrator name ("implicitfast", "implicit", "Euler", "RK4").
    iterations: constraint solver iterations per step (MuJoCo `iterations`).
    ls_iterations: line-search iterations per solver iteration (MuJoCo `ls_iterations`).
    gravity: (x, y, z) acceleration in m/s^2.
    muscle_damping: muscle damping ratio s in seconds; a muscle's damping is s times its
      current stiffness (N s/m per N/m).
    joint_damping: passive damping on every creature joint degree of freedom, N m s/rad
      (hinges) or N s/m (slides).
    armature: rotor inertia added to every creature joint dof, kg m^2 (or kg for slides);
      keeps light segments on stiff muscles stable.
    muscle_rest_ratio: an active muscle pulls towards this fraction of its length in the
      expressed pose. At 1.0 every muscle rests exactly at the expressed pose, so
      antagonist muscles only change how stiffly the pose is held and the creature
      cannot move it (measured: no locomotion at all); below 1.0 activation contracts,
      and the balance of antagonists' activations sets the joint angle.
    rolling_friction: rolling resistance of the floor contact, m (MuJoCo's third friction
      coefficient, with condim 6). Without it a wheel-like body set rolling by its own
      fall rolls on forever for free.
    torsional_friction: spin resistance of the floor contact, m.
    drop_height: gap in metres between the creature's lowest point and the floor when the
      model is built (the rollout lets it settle before measuring).
    light_falloff: distance in metres at which a light's signal falls to half.
    speed_cap: speed in m/s of any segment above which the creature counts as flung or
      exploded (a failure, not a fitness).
    """

    timestep: float = 0.005
    integrator: str = "implicitfast"
    iterations: int = 30
    ls_iterations: int = 10
    gravity: tuple[float, float, float] = (0.0, 0.0, -9.81)
    muscle_damping: float = 0.05
    joint_damping: float = 0.01
    armature: float = 0.002
    muscle_rest_ratio: float = 0.6
    rolling_friction: float = 0.005
    torsional_friction: float = 0.005
    drop_height: float = 0.02
    light_falloff: float = 3.0
    speed_cap: float = 20.0


DEFAULT_PHYSICS = PhysicsSettings()
