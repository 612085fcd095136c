"""A creature as it was before it learned a skill: `forget(genome, skill)`.

A finished syllabus creature holds every stage's champion inside it, because a stage
only ever adds to the creature before it (esp.method.encapsulate: what is there is
locked). So the creature a later stage started from can be cut back out of it, and
that stage and the ones after it run again (`esp forget`, then `esp evolve --start`)
without the run database that produced it.

What a stage added is told apart by id: ids are unique genome-wide and always new
(`Genome.next_id`), so every gene a stage added, and every node its encapsulation
made, has a larger id than anything the creature had when the stage began. That
creature's largest id is the last node the previous skill's encapsulation made: its
sigma node, its gates (recorded with the skill), or a muscle's sigma node put in front
of a muscle then (between that sigma node and the next skill's).

The gait peak is measured when the first strike stage starts (esp.method.runner);
the caller says whether the forgotten skills include that stage (`esp forget` reads
it from the syllabus).
"""

from __future__ import annotations

from dataclasses import replace

from esp.errors import InputError
from esp.genome.types import Genome


def forget(genome: Genome, skill: str, source: str = "<genome>",
           clear_gait_peak: bool = False) -> Genome:
    """The creature `genome` was before it learned `skill`: that skill and every later
    one removed with everything their stages added (module docstring)."""
    names = [k.name for k in genome.skills]
    if skill not in names:
        known = ", ".join(repr(n) for n in names) or "none"
        raise InputError(source, "skills", f"the creature has no skill {skill!r} "
                         f"(learned: {known})")
    index = names.index(skill)
    if index == 0:
        raise InputError(source, "skills", f"{skill!r} is the creature's first skill: its "
                         "body evolved with it, so there is no creature before it to keep")
    last_id = _last_id_before(genome, index)
    kept = {e.id for group in (genome.segments, genome.joints, genome.muscles,
                               genome.photoreceptors, genome.brain)
            for e in group if e.id <= last_id}
    brain = tuple(replace(n, inputs=tuple(i for i in n.inputs if i in kept))
                  for n in genome.brain if n.id in kept)
    skills = genome.skills[:index]
    learned = {k.name for k in skills}
    groups = tuple(tuple(x for x in g if x in learned) for g in genome.pandemonium)
    return replace(
        genome, brain=brain, skills=skills,
        pandemonium=tuple(g for g in groups if len(g) >= 2),
        segments=tuple(e for e in genome.segments if e.id in kept),
        joints=tuple(e for e in genome.joints if e.id in kept),
        muscles=tuple(e for e in genome.muscles if e.id in kept),
        photoreceptors=tuple(e for e in genome.photoreceptors if e.id in kept),
        gait_peak=None if clear_gait_peak else genome.gait_peak)


def _last_id_before(genome: Genome, index: int) -> int:
    """The largest id the creature had when skill number `index` began to be learned."""
    previous, forgotten = genome.skills[index - 1], genome.skills[index]
    fronts = [i for i in genome.muscle_sigma_ids() if previous.sigma < i < forgotten.sigma]
    return max([previous.sigma, *previous.nodes, *fronts])
