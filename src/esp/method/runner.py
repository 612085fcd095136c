"""The stage-by-stage ESP runner (paper sections 3 and 4, human selection of section 5).

Each syllabus skill is one stage: a full evolution (esp.evolve.loop.evolve) whose
generation 0 is the previous stage's chosen creature plus mutants of it made under the
stage's Permissions (the first stage starts from random creatures, or from a given
one). A stage with a target fitness that it misses (or, with `target_success`, whose
champion fails too many trials by the assessment's criterion) is tried again, as a fresh
evolution with its own seed, up to `attempts` times, unless, with `target_success`, its
champion passes every trial of the common set; if every attempt misses, the best
attempt goes on, compared with the others on one common set of scenes
(esp.method.attempts). Its
champion (or, with pick "ask", the candidate a person picks with `esp pick`) is
encapsulated (esp.method.encapsulate) and seeds the next stage. After the first skill
whose task is `forward`, the locomotion direction is measured (esp.method.control).

Everything lives in the run database, so `esp resume` continues from any point, mid-stage
included. Stage rows are named after the skill ("LEFT TURN", then "LEFT TURN (attempt 2)",
...). Champions per stage row: "best" (the loop's), "fame" (with `hall_of_fame`: the
attempt's champion from its last generations' bests, esp.method.attempts), "picked"
(chosen to go on), "encapsulated" (after encapsulation, with its fitness measured
with its sigma held at 1), and on attempt 1 of a skill with `ceiling_check` "ceiling"
(the start creature, its figure the share its used skills pass alone).
Attempt a of skill i evolves with seed SeedSequence([run seed, i, a]).
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

from esp.errors import RunError
from esp.evolve.loop import evolve
from esp.evolve.population import Variation, eval_seed
from esp.evolve.settings import EvolutionSettings, settings_from_dict, settings_to_dict
from esp.genome.codec import genome_from_dict, genome_to_dict, save_genome
from esp.genome.mutate import Permissions
from esp.genome.types import Genome
from esp.method.attempts import (
    attempt_champion,
    chosen_attempt,
    common_set_figures,
    fame_champion,
    passes_check,
    success_check,
    uses_ceiling,
)
from esp.method.control import evaluate_driven, measure_gait_peak, measure_locomotion_direction
from esp.method.encapsulate import copy_skill, encapsulate
from esp.method.syllabus import (
    SkillSpec,
    Syllabus,
    mirrored_uses,
    syllabus_from_dict,
    syllabus_to_dict,
)
from esp.store.db import RunStore, kill_point
from esp.tasks.evaluate import EvalRequest, evaluate
from esp.tasks.registry import load_plugins

KIND = "esp"
PICKS = ("best", "ask")


@dataclass(frozen=True, kw_only=True)
class RunPlan:
    """Everything a syllabus run needs, saved as the run's settings so `esp resume` needs
    nothing else. base: settings under the syllabus (a --settings file); overrides:
    command-line settings over every stage; candidates: how many to offer with pick ask;
    start: a genome document the first stage evolves from, instead of random creatures; if
    it already has encapsulated skills (the syllabus's first ones), those stages are
    skipped and the run goes on from the next."""

    syllabus: Syllabus
    base: Mapping[str, Any] = field(default_factory=dict)
    overrides: Mapping[str, Any] = field(default_factory=dict)
    pick: str = "best"
    candidates: int = 5
    plugins: tuple[str, ...] = ()
    start: Mapping[str, Any] | None = None


def plan_to_dict(plan: RunPlan) -> dict:
    return {"syllabus": syllabus_to_dict(plan.syllabus), "source": plan.syllabus.source,
            "base": dict(plan.base), "overrides": dict(plan.overrides), "pick": plan.pick,
            "candidates": plan.candidates, "plugins": list(plan.plugins),
            "start": plan.start}


def plan_from_dict(data: Mapping[str, Any], source: str) -> RunPlan:
    load_plugins(data.get("plugins", []), source)
    syllabus = syllabus_from_dict(data["syllabus"], data.get("source", source))
    return RunPlan(syllabus=syllabus, base=data["base"], overrides=data["overrides"],
                   pick=data["pick"], candidates=int(data["candidates"]),
                   plugins=tuple(data.get("plugins", [])), start=data.get("start"))


def stage_name(skill: str, attempt: int) -> str:
    return skill if attempt == 1 else f"{skill} (attempt {attempt})"


def stage_settings(plan: RunPlan, index: int, attempt: int) -> EvolutionSettings:
    """The resolved settings of attempt `attempt` of skill `index`."""
    skill = plan.syllabus.skills[index]
    base = settings_from_dict(plan.base, "<run base settings>") if plan.base else None
    s = plan.syllabus.settings_for(skill, base, plan.overrides)
    state = np.random.SeedSequence([s.seed, index, attempt]).generate_state(2, np.uint32)
    return replace(s, seed=int((int(state[0]) << 31) ^ int(state[1])) % (2**63))


def permissions(skill: SkillSpec, syllabus: Syllabus) -> Permissions:
    """What the stage of `skill` may evolve; `mirrored` names two used skills whose tasks
    are mirror images (esp.tasks.registry.Task.mirror)."""
    mirrored = mirrored_uses(skill, syllabus.skills)
    return Permissions(body=skill.allow.body, muscles=skill.allow.muscles,
                       photoreceptors=skill.allow.photoreceptors, uses=tuple(skill.uses),
                       mirrored=mirrored, muscle_sigmas=skill.allow.muscle_sigmas)


def _rivals(syllabus: Syllabus, name: str) -> tuple[str, ...] | None:
    """The skills in a pandemonium group with `name`, or None if it is in none."""
    out = [k for group in syllabus.pandemonium if name in group for k in group if k != name]
    return tuple(out) or None


def _users(plan: RunPlan, name: str) -> tuple[tuple[str, dict], ...]:
    """(task, params) of every later skill that uses `name` (ATTACK uses STRIKE)."""
    return tuple((k.task, stage_settings(plan, j, 1).params_at(0))
                 for j, k in enumerate(plan.syllabus.skills) if name in k.uses)


def _with_gait_peak(doc: dict, settings: EvolutionSettings,
                    gaits: Sequence[str] | None = None,
                    scenes: Sequence[tuple[str, dict]] = ()) -> dict:
    """The STRIKE stage's start creature with its gait peak measured (once: a resumed
    run finds it already there), so STRIKE and ATTACK ask for blows above what it walks
    with. `gaits`: the skills a strike must stand out from, STRIKE's pandemonium rivals
    (MOVE TO LIGHT in the paper syllabus: ATTACK approaches with it); default all.
    `scenes`: (task, params) of the skills that use the strike (`_users`): seed 2's
    softer MOVE TO LIGHT pressed 3.47 body weights on STRIKE's dark floors and 4.15 walking
    at ATTACK's disc, so a level from the dark alone let approach steps count as blows."""
    genome = genome_from_dict(doc, "<run>")
    if genome.gait_peak is not None or not genome.skills:
        return doc
    peak = measure_gait_peak(genome, settings.params_at(0), eval_seed(settings.seed), gaits,
                             scenes)
    if peak is None:
        return doc
    return json.loads(json.dumps(genome_to_dict(replace(genome, gait_peak=peak)),
                                 sort_keys=True))


def known_skills(plan: RunPlan) -> tuple[str, ...]:
    """The syllabus skills the start creature already has, which the run takes as learned
    (RunError unless they are the syllabus's first ones, in order). Skills of other names
    stay in the creature as they are, like any locked part."""
    if plan.start is None:
        return ()
    order = tuple(k.name for k in plan.syllabus.skills)
    have = tuple(k["name"] for k in plan.start.get("skills", ()) if k["name"] in order)
    if have != order[:len(have)]:
        raise RunError(f"the start creature knows {', '.join(have)}; a syllabus run can "
                       f"only start from a creature that learned its first skills, in "
                       f"order ({', '.join(order[:max(1, len(have))])})")
    return have


def create_run(folder: str | Path, plan: RunPlan) -> RunStore:
    """A new syllabus run; every stage's settings are resolved first, so a bad value
    leaves nothing on disk."""
    if plan.pick not in PICKS:
        raise RunError(f"pick must be one of {', '.join(PICKS)}")
    if len(known_skills(plan)) == len(plan.syllabus.skills):
        raise RunError("the start creature already knows every skill of the syllabus")
    for i in range(len(plan.syllabus.skills)):
        stage_settings(plan, i, 1)
    return RunStore.create(folder, plan_to_dict(plan), kind=KIND)


@dataclass(frozen=True)
class PluginEvaluate:
    """esp.tasks.evaluate.evaluate after importing plugin modules (picklable, so worker
    processes of any executor register the plugin tasks too)."""

    plugins: tuple[str, ...]

    def __call__(self, genome_json: dict, request: EvalRequest):
        load_plugins(self.plugins)
        return evaluate(genome_json, request)


@dataclass(frozen=True)
class PandemoniumEvaluate:
    """Evaluation of a stage whose skill competes in a pandemonium group (paper 3.3): the
    candidate is encapsulated first and evaluated with its sigma at 1, so the group is in
    force while the skill is learned. What is selected is then exactly what is kept: a
    skill that leans on a rival's sigma node (say RIGHT TURN driving LEFT TURN's) would
    otherwise lose to that rival, and its behaviour, the moment it is encapsulated.
    Picklable, like PluginEvaluate."""

    skill: str
    groups: tuple[tuple[str, ...], ...]
    plugins: tuple[str, ...] = ()
    restart_on_takeover: bool = False

    def __call__(self, genome_json: dict, request: EvalRequest):
        from esp.errors import EspError
        from esp.method.control import drive_nodes
        from esp.tasks.evaluate import Evaluation, evaluate_genome

        load_plugins(self.plugins)
        try:
            genome = genome_from_dict(genome_json)
        except EspError as err:
            return Evaluation(0.0, f"invalid genome: {err}", {})
        enc = encapsulate(genome, self.skill, self.groups,
                          restart_on_takeover=self.restart_on_takeover)
        return evaluate_genome(enc, request, drive=drive_nodes(enc, {self.skill: 1.0}))


@dataclass(frozen=True)
class SkillAlone:
    """The creature evaluated with one skill's sigma node held at 1 (the others as their
    wires set them, unwired ones at 0): what a used skill does alone, for a stage's
    `ceiling_check`. Picklable, like PluginEvaluate."""

    skill: str
    plugins: tuple[str, ...] = ()

    def __call__(self, genome_json: dict, request: EvalRequest):
        load_plugins(self.plugins)
        return evaluate_driven(genome_from_dict(genome_json, "<run>"), request,
                               {self.skill: 1.0})


def stage_target_success(store: RunStore, plan: RunPlan, index: int, seed_doc: dict | None,
                         executor) -> float | None:
    """The share of the common set skill `index`'s check asks: its target_success, or
    with `ceiling_check` no more than its used skills pass alone (esp.method.attempts),
    measured once and kept as attempt 1's "ceiling" champion (the start creature)."""
    skill = plan.syllabus.skills[index]
    if not skill.ceiling_check or seed_doc is None:
        return skill.target_success
    stage_id = store.stage(stage_name(skill.name, 1),
                           settings_to_dict(stage_settings(plan, index, 1)))
    kept = store.champion(stage_id, "ceiling")
    if kept is None:
        share = uses_ceiling(seed_doc, stage_settings(plan, index, 0), executor,
                             [SkillAlone(u, tuple(plan.plugins)) for u in skill.uses])
        store.set_champion(stage_id, "ceiling", 0, -1, seed_doc, share)
        kept = store.champion(stage_id, "ceiling")
    return min(skill.target_success, kept[1].fitness)


def _stage_seeds(seed_doc: dict | None, skill: SkillSpec,
                 syllabus: Syllabus) -> list[dict] | None:
    """Generation 0's seed genomes: the creature so far, and for each skill the stage
    `copies`, the creature with an unlocked copy of that skill's nodes, and for each it
    `swapped_copies`, one whose copy swaps the stage's two mirror-image used skills
    (generation 0 is then the seeds and mutants of each in turn)."""
    if seed_doc is None:
        return None
    seeds = [seed_doc]
    if skill.copies or skill.swapped_copies:
        genome = genome_from_dict(seed_doc, "<run>")
        swap = mirrored_uses(skill, syllabus.skills)
        copies = [copy_skill(genome, name) for name in skill.copies]
        copies += [copy_skill(genome, name, swap) for name in skill.swapped_copies]
        seeds += [json.loads(json.dumps(genome_to_dict(c), sort_keys=True)) for c in copies]
    return seeds


def stage_evaluate(skill: SkillSpec, syllabus: Syllabus, plugins: tuple[str, ...]):
    """The evaluation function a stage's evolution uses (see PandemoniumEvaluate; a skill
    that restarts on takeover is also learned encapsulated, so its restart is in force)."""
    groups = tuple(tuple(g) for g in syllabus.pandemonium)
    if skill.restart_on_takeover or any(skill.name in g for g in groups):
        return PandemoniumEvaluate(skill.name, groups, tuple(plugins),
                                   skill.restart_on_takeover)
    return PluginEvaluate(tuple(plugins)) if plugins else evaluate


@dataclass(frozen=True, kw_only=True)
class Outcome:
    """status: "finished" (final creature in RUN/final.json) or "paused" (waiting for
    `esp pick` on `waiting`)."""

    status: str
    final: Path | None = None
    waiting: str | None = None
    stages: tuple[dict, ...] = ()


def slug(name: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-") or "skill"


def candidates_dir(folder: Path, skill: str) -> Path:
    return folder / "picks" / slug(skill)


def run_syllabus(store: RunStore, plan: RunPlan, *, executor,
                 on_generation: Callable | None = None,
                 on_stage: Callable[[str, int], Any] | None = None) -> Outcome:
    """Run or continue every stage in order (module docstring)."""
    syllabus = plan.syllabus
    seed_doc: dict | None = dict(plan.start) if plan.start is not None else None
    summary = []
    given = known_skills(plan)
    for i, skill in enumerate(syllabus.skills):
        if skill.name in given:
            continue  # learned before this run: the start creature has it encapsulated
        done = encapsulated_row(store, skill)
        if done is not None:
            seed_doc = done.genome
            summary.append({"skill": skill.name, "fitness": done.fitness})
            continue
        if skill.task == "strike" and seed_doc is not None:
            seed_doc = _with_gait_peak(seed_doc, stage_settings(plan, i, 1),
                                       _rivals(syllabus, skill.name),
                                       _users(plan, skill.name))
        results, stage_ids = [], {}
        evaluate_fn = stage_evaluate(skill, syllabus, plan.plugins)
        common = stage_settings(plan, i, 0)  # the attempts' common set (esp.method.attempts)
        target_success = stage_target_success(store, plan, i, seed_doc, executor)
        for a in range(1, skill.attempts + 1):
            settings = stage_settings(plan, i, a)
            if on_stage is not None:
                on_stage(stage_name(skill.name, a), settings.generations)
            result = evolve(settings, executor=executor, evaluate_fn=evaluate_fn,
                            store=store, stage=stage_name(skill.name, a),
                            variation=Variation(permissions=permissions(skill, syllabus)),
                            seeds=_stage_seeds(seed_doc, skill, syllabus),
                            on_generation=on_generation,
                            accept=success_check(common, executor, evaluate_fn,
                                                 target_success)
                            if skill.success_before_stop else None)
            results.append((a, result))
            stage_ids[a] = store.stage(stage_name(skill.name, a), settings_to_dict(settings))
            # An attempt success_before_stop ended keeps the champion it accepted: that
            # one has passed the check's trials already, where a pick from its hall of
            # fame, made on other draws, need not (seed 14: 0.897 against 0.9).
            accepted = skill.success_before_stop and result.reached_target
            if skill.hall_of_fame and result.finished and not accepted:
                fame_champion(store, stage_ids[a], settings, executor, evaluate_fn,
                              skill.hall_of_fame)
            if settings.target_fitness is None or passes_check(
                    result.reached_target, target_success,
                    partial(common_set_figures, store, stage_ids[a], common, executor,
                            evaluate_fn, True)):
                break
        attempt = chosen_attempt(results, store=store, stage_ids=stage_ids, settings=common,
                                 executor=executor, evaluate_fn=evaluate_fn,
                                 target_success=target_success)
        settings = stage_settings(plan, i, attempt)
        stage_id = stage_ids[attempt]
        picked = store.champion(stage_id, "picked")
        if picked is None:
            if plan.pick == "ask":
                write_candidates(store, stage_id, skill, settings, plan.candidates)
                return Outcome(status="paused", waiting=skill.name, stages=tuple(summary))
            gen, best = attempt_champion(store, stage_id)
            store.set_champion(stage_id, "picked", gen, best.index, best.genome, best.fitness)
            picked = store.champion(stage_id, "picked")
        generation, row = picked
        kill_point("method.picked")
        request = champion_request(settings, generation)
        enc = encapsulated_champion(row.genome, skill, syllabus, request)
        after = evaluate_driven(enc, request, {skill.name: 1.0})
        kill_point("method.encapsulated")
        doc = json.loads(json.dumps(genome_to_dict(enc), sort_keys=True))
        store.set_champion(stage_id, "encapsulated", generation, row.index, doc,
                           after.fitness)
        seed_doc = doc
        summary.append({"skill": skill.name, "fitness": after.fitness})
        kill_point("method.between_stages")
    final = store.folder / "final.json"
    save_genome(genome_from_dict(seed_doc, str(final)), final)
    return Outcome(status="finished", final=final, stages=tuple(summary))


def champion_request(settings: EvolutionSettings, generation: int) -> EvalRequest:
    """The evaluation a stage champion of `generation` is encapsulated and scored with."""
    return EvalRequest(task=settings.task, params=settings.params_at(generation),
                       seed=eval_seed(settings.seed))


def encapsulated_champion(doc: Mapping[str, Any], skill: SkillSpec, syllabus: Syllabus,
                          request: EvalRequest) -> Genome:
    """A stage champion's genome document with its skill encapsulated (pandemonium groups
    as the syllabus says); a FORWARD LOCOMOTION champion also gets the locomotion
    direction it walks in, which the light tasks aim by."""
    enc = encapsulate(genome_from_dict(dict(doc), "<run>"), skill.name, syllabus.pandemonium,
                      restart_on_takeover=skill.restart_on_takeover)
    if skill.task == "forward" and enc.locomotion_direction is None:
        frame = measure_locomotion_direction(enc, skill.name, request.params, request.seed)
        if frame is not None:
            enc = replace(enc, locomotion_direction=frame[0], locomotion_axis=frame[1])
    return enc


def encapsulated_row(store: RunStore, skill: SkillSpec):
    """The encapsulated champion of whichever attempt at `skill` the run went on with, or
    None while no attempt has one."""
    rows = {s["name"]: s["id"] for s in store.stages()}
    for a in range(1, skill.attempts + 1):
        sid = rows.get(stage_name(skill.name, a))
        if sid is not None:
            found = store.champion(sid, "encapsulated")
            if found is not None:
                return found[1]
    return None


def write_candidates(store: RunStore, stage_id: int, skill: SkillSpec,
                     settings: EvolutionSettings, k: int) -> Path:
    """The top `k` distinct individuals of the stage's last generation: genome and trace
    files plus RUN/picks/<skill>/candidates.json listing them."""
    from esp.method.control import trace_document

    out = candidates_dir(store.folder, skill.name)
    listing = out / "candidates.json"
    if listing.exists():
        return listing
    out.mkdir(parents=True, exist_ok=True)
    last = store.last_generation(stage_id)
    rows = sorted(store.individuals(stage_id, last), key=lambda r: (-r.fitness, r.index))
    chosen, seen = [], set()
    for r in rows:
        key = json.dumps(r.genome, sort_keys=True)
        if key not in seen:
            seen.add(key)
            chosen.append(r)
        if len(chosen) == k:
            break
    request = EvalRequest(task=settings.task, params=settings.params_at(last),
                          seed=eval_seed(settings.seed))
    entries = []
    for n, r in enumerate(chosen):
        genome = genome_from_dict(r.genome, "<run>")
        save_genome(genome, out / f"candidate-{n}.json")
        trace = trace_document(genome, request, meta={"skill": skill.name, "candidate": n})
        (out / f"trace-{n}.json").write_text(json.dumps(trace, allow_nan=False))
        entries.append({"candidate": n, "index": r.index, "fitness": r.fitness,
                        "genome": f"candidate-{n}.json", "trace": f"trace-{n}.json"})
    tmp = listing.with_name("candidates.json.tmp")
    tmp.write_text(json.dumps({"skill": skill.name, "stage_id": stage_id, "generation": last,
                               "candidates": entries}, indent=2))
    tmp.replace(listing)
    return listing


def pick(store: RunStore, plan: RunPlan, skill_name: str, candidate: int) -> dict:
    """Record the person's choice of candidate for a paused stage."""
    try:
        skill = plan.syllabus.skill(skill_name)
    except KeyError:
        names = ", ".join(repr(s.name) for s in plan.syllabus.skills)
        raise RunError(f"{store.folder}: no skill {skill_name!r} (skills: {names})") from None
    listing = candidates_dir(store.folder, skill.name) / "candidates.json"
    if not listing.exists():
        raise RunError(f"{store.folder}: stage {skill.name!r} is not waiting for a pick")
    data = json.loads(listing.read_text())
    sid = data["stage_id"]
    if store.champion(sid, "picked") is not None:
        raise RunError(f"{store.folder}: a candidate was already picked for {skill.name!r}")
    entries = {e["candidate"]: e for e in data["candidates"]}
    if candidate not in entries:
        raise RunError(f"{store.folder}: no candidate {candidate} for {skill.name!r} "
                       f"(candidates: {', '.join(map(str, entries))})")
    e = entries[candidate]
    row = next(r for r in store.individuals(sid, data["generation"]) if r.index == e["index"])
    store.set_champion(sid, "picked", data["generation"], row.index, row.genome, row.fitness)
    return e
