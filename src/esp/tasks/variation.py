"""Scenario variation: a new version of a task's training scenes every generation.

A task trains on a few fixed scenes (MOVE TO LIGHT's five lights, ATTACK's four discs),
and a creature evolved against exactly those can fit them and nothing else: seed 1's
FIGHT OR FLIGHT reached its target on its four training directions and passed none of
the eight held-out ones (docs/results.md). With variation on
(EvolutionSettings.vary_angle, vary_distance), every training scene's lights, light
paths and targets are turned about the creature's start by an angle drawn from
[-angle, +angle] degrees and carried out or in by a factor from [1 - distance,
1 + distance], one draw per scene and generation, the same for every individual of that
generation (the loop gives each generation its own request seed), so individuals still
compete on equal scenes while no scene stays the same long enough to be learnt by heart.
Scenes that share a direction (FIGHT OR FLIGHT's disc and stack at one angle) share a
draw, so the pair stays a pair. Scenes without lights or targets (the body skills, the
dark scene) are left as they are. Held-out scenarios are never varied.

Measured (docs/results.md, "Scenario variation"): seed 1's MOVE TO LIGHT reached 35 of 36
held-out lights varied against 28 of 36 on fixed scenes; TURN TO LIGHT, TURN FROM LIGHT
and RETREAT did worse varied, and so did ATTACK while its switch eyes looked any way;
with a switch eye that looks down, seed 1's ATTACK passed 15 of 27 held-out scenes varied
against 10 of 27 fixed; and once TURN TO LIGHT started from steering networks, seeds 1,
4 and 5 passed 29, 35 and 33 of 36 held-out lights varied against 23, 18 and 28 fixed.
So the paper syllabus varies TURN TO LIGHT's, MOVE TO LIGHT's and ATTACK's scenes.
A scene with a lead-in walk (STRIKE's, a turn's `lead_in`) can instead walk longer
by its own draw from [0, vary_lead_in] s: the paper syllabus does so for STRIKE and the two
turns, which otherwise fit the state a few fixed walks leave the gait in. With
vary_friction f, every scene's floor friction is also multiplied by its own factor
(1 + f)^u, u drawn from [-1, 1]: a skill trained on a few fixed floors can fit them
(seed 5's FORWARD LOCOMOTION walked 1.35 body lengths a second on floor 0.8 and 0.35 to
0.59 on the held-out floors around it), and a varied stage's champion is then also
picked on fresh floors. With vary_friction 0.25 the same seed's FORWARD passed 4 of 4
held-out floors (1 of 4 on fixed floors), and seed 4's 4 of 4 (0 of 4 before), so the
paper syllabus varies FORWARD LOCOMOTION's floors (not STRIKE's: no gain there).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np

from esp.tasks.light import turn_point
from esp.tasks.registry import Scenario


def vary_scenarios(scenarios: Sequence[Scenario], rng: np.random.Generator,
                   angle_deg: float, distance: float, lead_in: float = 0.0,
                   friction: float = 0.0) -> list[Scenario]:
    """Each scenario turned and scaled by its direction's draw, its walk made longer and
    its floor's friction changed by its own (module docstring); its info gains
    `varied_angle` (degrees) and `varied_scale`, `varied_lead_in` (seconds),
    `varied_friction` (the factor)."""
    draws: dict[tuple, tuple[float, float]] = {}
    out = []
    for index, sc in enumerate(scenarios):
        if friction > 0:
            sc = _on_other_floor(sc, (1.0 + friction) ** (2.0 * float(rng.random()) - 1.0))
        if lead_in > 0 and sc.info.get("lead_in"):
            sc = _walked_longer(sc, lead_in * float(rng.random()))
        if not sc.scene.lights and not sc.scene.targets:
            out.append(sc)
            continue
        # a direction's scenes (a disc and a stack) pair up; a moving light is its own
        key = (sc.info["angle"], sc.info.get("distance"), sc.info.get("moving")) \
            if "angle" in sc.info else (index,)
        if key not in draws:
            u = rng.random(2)
            draws[key] = (angle_deg * (2.0 * u[0] - 1.0), 1.0 + distance * (2.0 * u[1] - 1.0))
        turn, scale = draws[key]
        out.append(_moved(sc, math.radians(turn), scale, turn))
    return out


def _on_other_floor(sc: Scenario, factor: float) -> Scenario:
    """`sc` on a floor of `factor` times its friction."""
    friction = sc.scene.floor_friction * factor
    return dataclasses.replace(sc, name=f"{sc.name}, floor x{factor:.3f}",
                               scene=dataclasses.replace(sc.scene, floor_friction=friction),
                               info={**sc.info, "varied_friction": factor})


def _walked_longer(sc: Scenario, extra: float) -> Scenario:
    """`sc` with its lead-in walk `extra` seconds longer (measurement starts later)."""
    return dataclasses.replace(sc, name=f"{sc.name} + {extra:.2f} s", settle=sc.settle + extra,
                               info={**sc.info, "lead_in": sc.info["lead_in"] + extra,
                                     "varied_lead_in": extra})


def _moved(sc: Scenario, turn: float, scale: float, turn_deg: float) -> Scenario:
    def at(p):
        return turn_point((scale * p[0], scale * p[1], *p[2:]), turn)

    scene = dataclasses.replace(
        sc.scene,
        lights=tuple(dataclasses.replace(lt, position=at(lt.position)) for lt in sc.scene.lights),
        targets=tuple(dataclasses.replace(t, position=at(t.position)) for t in sc.scene.targets))
    paths = tuple(None if p is None else tuple((t, at(q)) for t, q in p)
                  for p in sc.light_paths)
    return dataclasses.replace(sc, scene=scene, light_paths=paths,
                               info={**sc.info, "varied_angle": turn_deg,
                                     "varied_scale": scale})
