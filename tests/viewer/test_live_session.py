"""The viewer's live session runs the creature a rollout runs: same loop, same schedule
of held skills, so what a person watches live is what the tasks and `esp assess` score."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from viewer_support import ZOO

from esp.body.express import express
from esp.body.mjcf import build_model
from esp.brain.compile import compile_brain
from esp.genome.codec import load_genome
from esp.sim.rollout import RolloutConfig, rollout
from esp.viewer.live import CHUNK_STEPS, LiveSession

# Skill B of this two-skill creature (a random body, mutated hard after A was
# encapsulated) wires back into A's sigma node: held, A's sigma must be computed before
# its readers, which the unheld schedule does not do (esp.brain.compile.holding).
CYCLE = load_genome(Path(__file__).parent / "data" / "sigma_cycle.json")
PAPER_FINAL = load_genome(ZOO / "paper-s1" / "final.json")


def spec_of(genome):
    plan = express(genome)
    return plan, compile_brain(genome, [m.ref for m in plan.muscles],
                               [r.ref for r in plan.receptors])


def rollout_outputs(genome, scene, drive: dict[int, float], seconds: float,
                    backend: str = "native") -> np.ndarray:
    plan, brain = spec_of(genome)
    config = RolloutConfig(duration=seconds, settle=0.0, record_every=CHUNK_STEPS, drive=drive)
    result = rollout(build_model(plan, scene), brain, scene, config, backend=backend)
    assert result.failure is None
    return np.asarray(result.outputs)


def live_outputs(genome, skill: str, chunks: int, backend: str = "native"
                 ) -> tuple[LiveSession, np.ndarray]:
    session = LiveSession(genome, backend=backend)
    session.set_drive(skill, 1.0)
    out = []
    for _ in range(chunks):
        session.advance(CHUNK_STEPS * session.dt)
        out.append(session.state.rec["out"][0].copy())
    return session, np.asarray(out)


def test_the_cycle_creature_really_reorders_its_nodes_when_a_skill_is_held():
    _, spec = spec_of(CYCLE)
    held = spec.holding([spec.row(CYCLE.skills[0].sigma)])
    assert not np.array_equal(held.immediate_rows, spec.immediate_rows)


@pytest.mark.parametrize(("genome", "skill"), [
    (CYCLE, "A"), (CYCLE, "B"), (PAPER_FINAL, "FORWARD LOCOMOTION"),
    (PAPER_FINAL, "STRIKE")])
def test_a_held_skill_moves_the_live_creature_as_it_moves_in_a_rollout(genome, skill):
    sigma = {s.name: s.sigma for s in genome.skills}[skill]
    session, live = live_outputs(genome, skill, 20)
    expected = rollout_outputs(genome, session.scene, {sigma: 1.0},
                               20 * CHUNK_STEPS * session.dt)
    assert np.array_equal(live, expected[: len(live)])


def test_the_python_twin_live_session_holds_skills_the_same_way():
    session, live = live_outputs(CYCLE, "A", 6, backend="python")
    expected = rollout_outputs(CYCLE, session.scene, {CYCLE.skills[0].sigma: 1.0},
                               6 * CHUNK_STEPS * session.dt, backend="python")
    assert np.array_equal(live, expected[: len(live)])
    session.set_drive("A", None)  # the running reference brain follows the new schedule
    assert session.state.brain.spec is session.state.spec


def test_releasing_a_skill_gives_back_the_free_running_schedule():
    session = LiveSession(CYCLE)
    free = session.state.spec.immediate_rows.copy()
    session.set_drive("A", 1.0)
    assert not np.array_equal(session.state.spec.immediate_rows, free)
    session.set_drive("A", None)
    assert np.array_equal(session.state.spec.immediate_rows, free)
