"""Collect a finished syllabus run for the zoo: every stage's champion as it went on
(encapsulated), the final creature, and their held-out assessment (esp.method.assess).

`esp collect RUN --out DIR` writes
    DIR/NN-skill.json   the encapsulated champion of stage NN (knows skills 1..NN)
    DIR/final.json      the final creature (the last stage's champion)
    DIR/assess.json     the assessment of each champion's own skill and of the final
                        creature's every skill
    DIR/README.md       the run, its wall time, a per-stage table and the assessment
A skill the run's start creature already had (`esp evolve --start`) has no attempts; its
champion is the start creature, unless `--earlier DIR` names the folder `esp collect`
wrote for the run that creature came from: then those stages are that run's, champion,
attempts and all (the start creature must be one of DIR's files, so the lineage holds).
`--so-far` collects a run that has not finished, paused or still running: the stages
learned so far, in syllabus order up to the first without an encapsulated champion,
final.json the last of them, so a line can go on elsewhere from it (`esp evolve
--start DIR/final.json`, with the same seed and syllabus: the same stage seeds) and a
machine lost mid-run loses only the stage it was in.
Small files only: no database, no traces. A champion's own skill and the same skill in
the final creature behave identically (later skills are silent with their sigma nodes
at 0), so the per-stage rows and the final table agree; both are written so each file
carries its own figures.
"""

from __future__ import annotations

import json
from pathlib import Path

from esp.errors import InputError, RunError
from esp.genome.codec import genome_from_dict, save_genome
from esp.method.assess import assess, table
from esp.method.attempts import attempt_champion, generation_best
from esp.method.runner import (
    KIND,
    champion_request,
    encapsulated_champion,
    encapsulated_row,
    known_skills,
    plan_from_dict,
    slug,
    stage_name,
    stage_settings,
)
from esp.store.db import RunStore


def stage_records(store: RunStore, plan, so_far: bool = False) -> list[dict]:
    """Per skill: the attempts run, the generations of each, the training best, the
    encapsulated champion (genome and fitness with its sigma at 1). With `so_far`, the
    skills up to the first with no encapsulated champion yet (RunError if none has
    one)."""
    rows = {s["name"]: s["id"] for s in store.stages()}
    given = known_skills(plan)
    out = []
    for i, skill in enumerate(plan.syllabus.skills):
        if skill.name in given:
            out.append(_given(plan, i))
            continue
        attempts = []
        for a in range(1, skill.attempts + 1):
            sid = rows.get(stage_name(skill.name, a))
            if sid is None:
                continue
            gens = store.generations(sid)
            attempts.append({"stage": stage_name(skill.name, a), "generations": len(gens),
                             "best": max((g.best for g in gens), default=0.0),
                             "seconds": sum(g.wall_time for g in gens), "id": sid,
                             "attempt": a})
        chosen = next((a for a in attempts if store.champion(a["id"], "encapsulated")),
                      None)
        if chosen is None and so_far and out:
            break
        if chosen is None:
            raise RunError(f"{store.folder}: stage {skill.name!r} has no encapsulated "
                           "champion yet (esp resume the run first)")
        generation, row = store.champion(chosen["id"], "encapsulated")
        # the parameters its encapsulated fitness was measured with (overrides, shaping)
        params = stage_settings(plan, i, chosen["attempt"]).params_at(generation)
        out.append({"skill": skill.name, "task": skill.task, "params": params,
                    "target": stage_settings(plan, i, 1).target_fitness,
                    "attempts": attempts,
                    "chosen": chosen["stage"], "fitness": row.fitness, "genome": row.genome})
    return out


def _given(plan, i: int) -> dict:
    """The record of a skill the run's start creature already had: no attempts here, the
    start creature as its champion (it knows every given skill)."""
    from esp.method.control import evaluate_driven
    from esp.tasks.evaluate import EvalRequest

    skill = plan.syllabus.skills[i]
    settings = stage_settings(plan, i, 1)
    params = settings.params_at(settings.generations)
    genome = genome_from_dict(dict(plan.start), "the start creature")
    fitness = evaluate_driven(genome, EvalRequest(task=skill.task, params=params),
                              {skill.name: 1.0}).fitness
    return {"skill": skill.name, "task": skill.task, "params": params,
            "target": stage_settings(plan, i, 1).target_fitness, "attempts": [],
            "chosen": "start creature", "fitness": fitness, "genome": dict(plan.start)}


def run_plan(folder: Path):
    """The RunPlan a syllabus run was started with (RunError if it is not one)."""
    with RunStore.open(folder, write=False) as store:
        if store.kind() != KIND:
            raise RunError(f"{folder}: not a syllabus run")
        return plan_from_dict(store.settings(), str(folder / "run.db"))


def stage_creature(folder: Path, skill: str, attempt: int | None = None,
                   generation: int | None = None):
    """(the creature as a syllabus run, finished or not, had it once it learned `skill`,
    what it is in words): that stage's encapsulated champion; the start creature if it
    came with the skill; while the stage still runs, the best of its latest attempt so
    far, encapsulated as the runner will (InputError naming the run when the stage has
    not begun, saying which skills it has learned so far). With `attempt`, that
    attempt's champion (esp.method.attempts.attempt_champion: its fame pick, else the
    loop's best, so far if it still runs), encapsulated the same way; with `generation`
    as well, that attempt's fittest individual of that generation instead (to see which
    of a stage's generations carry over to held-out scenes)."""
    plan = run_plan(folder)
    specs = {k.name: k for k in plan.syllabus.skills}
    if skill not in specs:
        raise InputError(str(folder), "--stage", f"the run's syllabus has no skill {skill!r}; "
                         f"it has {', '.join(specs)}")
    given = known_skills(plan)
    if skill in given and attempt is None:
        return (genome_from_dict(dict(plan.start), f"{folder}: the start creature"),
                "the run's start creature, which came with it")
    spec = specs[skill]
    with RunStore.open(folder, write=False) as store:
        stages = store.stages()
        rows = {s["name"]: s["id"] for s in stages}
        done_names = {s["name"] for s in stages if s["finished"]}
        finished = {a: stage_name(skill, a) in done_names for a in range(1, spec.attempts + 1)}

        done = encapsulated_row(store, spec)
        running = [(a, attempt_champion(store, rows[stage_name(skill, a)]))
                   for a in range(1, spec.attempts + 1) if stage_name(skill, a) in rows]
        running = [(a, c) for a, c in running if c is not None]
        if generation is not None and attempt is not None and stage_name(skill, attempt) in rows:
            row = generation_best(store, rows[stage_name(skill, attempt)], generation)
            if row is None:
                raise InputError(str(folder), "--generation", f"{stage_name(skill, attempt)!r}"
                                 f" has no generation {generation} recorded")
            running = [(attempt, (generation, row))]
        learned = [n for n, s in specs.items() if n in given or encapsulated_row(store, s)]
    asked, picked_generation = attempt is not None, generation is not None
    if asked:
        chosen = [(a, c) for a, c in running if a == attempt]
        if not chosen:
            raise InputError(str(folder), "--attempt", f"{skill!r} has no attempt {attempt} "
                             f"with a champion; begun: {[a for a, _ in running] or 'none'}")
        running, done = chosen, None
    if done is not None:
        return (genome_from_dict(done.genome, f"{folder}: {skill}'s champion"),
                f"{skill}'s encapsulated champion")
    if not running:
        raise InputError(str(folder), "--stage", f"stage {skill!r} has not begun; learned "
                         f"so far: {', '.join(learned) or 'none'}")
    attempt, (generation, row) = running[-1]
    index = list(specs).index(skill)
    settings = stage_settings(plan, index, attempt)
    genome = encapsulated_champion(row.genome, spec, plan.syllabus,
                                   champion_request(settings, generation))
    which = "the champion" if asked and finished[attempt] else "the best so far"
    which = "the fittest individual" if picked_generation else which
    return genome, (f"{which} of {stage_name(skill, attempt)!r} (generation "
                    f"{generation}, fitness {row.fitness:.3f}), encapsulated here")


def finished_plan(folder: Path):
    """The RunPlan of a syllabus run that has written its final creature (RunError or
    InputError saying what is missing otherwise)."""
    plan = run_plan(folder)
    if not (folder / "final.json").exists():
        raise InputError(str(folder), "final.json", "the run has not finished its "
                         "syllabus yet (esp resume it first)")
    return plan


def earlier_stages(records: list[dict], plan, earlier: Path) -> list[dict]:
    """`records` with the stages the start creature came with taken from `earlier`, a
    folder `collect` wrote for the run the start creature came from (InputError naming
    the file and field when it is not that, or lacks one of them)."""
    from esp.genome.codec import genome_to_dict, load_genome

    path = earlier / "assess.json"
    try:
        stages = {s["skill"]: s for s in json.loads(path.read_text())["stages"]}
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise InputError(str(path), "stages", f"not a collected run's report: {err}") from err
    start = genome_to_dict(genome_from_dict(dict(plan.start), "the start creature"))
    out, lineage = [], False
    for rec in records:
        if rec["attempts"] or rec["chosen"] != "start creature":
            out.append(rec)
            continue
        stage = stages.get(rec["skill"])
        if stage is None or stage.get("task") != rec["task"]:
            raise InputError(str(path), "stages", f"no stage {rec['skill']!r} with task "
                             f"{rec['task']!r}: not the run the start creature came from")
        genome = load_genome(earlier / stage["file"])
        lineage = lineage or genome_to_dict(genome) == start
        out.append({k: v for k, v in stage.items() if k not in ("file", "assessment")}
                   | {"chosen": f"{stage['chosen']} ({earlier})",
                      "genome": genome_to_dict(genome)})
    if not lineage:
        raise InputError(str(earlier), "files", "none of its stage champions is this "
                         "run's start creature: not the run it came from")
    return out


def collect(folder: Path, out: Path, seed: int = 1, earlier: Path | None = None,
            sweep: bool = False, executor=None, so_far: bool = False) -> dict:
    """Write the zoo entry of a finished syllabus run (module docstring); returns the
    report written to assess.json. With `sweep` the final creature is also assessed on
    the sweep (esp.method.assess.sweep_scenarios), reported as `sweep`; `executor`
    spreads the final creature's skills over workers; with `so_far` the run need not
    have finished (its stages learned so far, reported as `so_far`)."""
    plan = run_plan(folder) if so_far else finished_plan(folder)
    with RunStore.open(folder, write=False) as store:
        records = stage_records(store, plan, so_far)
    if earlier is not None:
        records = earlier_stages(records, plan, earlier)
    known = {r["skill"]: (r["task"], r["params"]) for r in records}
    out.mkdir(parents=True, exist_ok=True)
    stages = []
    for n, rec in enumerate(records, 1):
        genome = genome_from_dict(rec["genome"], f"{folder} stage {rec['skill']!r}")
        name = f"{n:02d}-{slug(rec['skill'])}.json"
        save_genome(genome, out / name)
        own = assess(genome, {rec["skill"]: known[rec["skill"]]}, seed=seed)["skills"][0]
        stages.append({k: v for k, v in rec.items() if k != "genome"} | {
            "file": name, "assessment": own})
    final = genome_from_dict(records[-1]["genome"], str(folder))
    save_genome(final, out / "final.json")
    report = {"run": str(folder), "seed": seed, "plan": {
        "syllabus": plan.syllabus.name, "overrides": dict(plan.overrides)},
        "stages": stages, "final": assess(final, known, seed=seed, executor=executor)}
    if sweep:
        report["sweep"] = assess(final, known, seed=seed, sweep=True, executor=executor)
    if earlier is not None:
        report["earlier"] = str(earlier)
    if so_far:
        report["so_far"] = {"learned": len(records), "skills": len(plan.syllabus.skills)}
    (out / "assess.json").write_text(json.dumps(report, indent=1, allow_nan=False))
    (out / "README.md").write_text(readme(report))
    return report


def rescore(folder: Path) -> dict:
    """Score and assess the creatures of a folder `collect` wrote again, with today's
    tasks (after a task's definition changed): each stage champion's encapsulated
    fitness and own assessment, and the final creature's; the training figures stay as
    the run recorded them. Rewrites assess.json and README.md; returns the report."""
    from esp.genome.codec import load_genome
    from esp.method.control import evaluate_driven
    from esp.tasks.evaluate import EvalRequest

    path = folder / "assess.json"
    try:
        report = json.loads(path.read_text())
        stages = report["stages"]
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise InputError(str(path), "stages", f"not a collected run's report: {err}") from err
    known = {s["skill"]: (s["task"], dict(s["params"])) for s in stages}
    for s in stages:
        genome = load_genome(folder / s["file"])
        request = EvalRequest(task=s["task"], params=dict(s["params"]))
        s["fitness"] = evaluate_driven(genome, request, {s["skill"]: 1.0}).fitness
        s["assessment"] = assess(genome, {s["skill"]: known[s["skill"]]},
                                 seed=report["seed"])["skills"][0]
    final = load_genome(folder / "final.json")
    report["final"] = assess(final, known, seed=report["seed"])
    if report.get("sweep"):
        report["sweep"] = assess(final, known, seed=report["seed"], sweep=True)
    path.write_text(json.dumps(report, indent=1, allow_nan=False))
    (folder / "README.md").write_text(readme(report))
    return report


def readme(report: dict) -> str:
    seconds = sum(a["seconds"] for s in report["stages"] for a in s["attempts"])
    lines = [f"# {report['plan']['syllabus']} run {report['run']}", "",
             f"Settings over the syllabus: {json.dumps(report['plan']['overrides'])}; "
             f"evaluation time {seconds / 60:.1f} minutes (sum of generation wall times). "
             f"Assessment seed {report['seed']}.", ""]
    if report.get("so_far"):
        done = report["so_far"]
        lines += [f"Collected before the run finished (`esp collect --so-far`): the first "
                  f"{done['learned']} of its {done['skills']} skills; final.json is the "
                  "last of them, to go on from with `esp evolve --start`.", ""]
    lines += ["| stage | skill | attempts (generations) | training best | encapsulated | "
              "target | held-out success | mean score |", "|---|---|---|---|---|---|---|---|"]
    for n, s in enumerate(report["stages"], 1):
        a = s["assessment"]
        runs = " + ".join(str(x["generations"]) for x in s["attempts"]) or "start"
        best = max((f"{x['best']:.3f}" for x in s["attempts"]), default="-")
        target = "-" if s["target"] is None else f"{s['target']:g}"
        lines.append(f"| {n} [{s['file']}]({s['file']}) | {s['skill']} | "
                     f"{len(s['attempts'])} ({runs}) | {best} | {s['fitness']:.3f} | "
                     f"{target} | {a['successes']}/{a['trials']} | {a['mean_score']:.3f} |")
    if report.get("earlier"):
        lines += ["", f"The stages the run's start creature came with are those of the run "
                  f"collected in {report['earlier']} (`esp collect --earlier`)."]
    if any(not s["attempts"] for s in report["stages"]):
        lines += ["", "Stages with 0 attempts came with the run's start creature (`esp evolve "
                  "--start`): it had learned them before this run, and their file is it."]
    lines += ["", "Held-out assessment of the final creature (`esp assess`):", "", "```",
              table(report["final"]), "```", ""]
    if report.get("sweep"):
        lines += ["The final creature on the sweep (`esp assess --sweep`):", "", "```",
                  table(report["sweep"]), "```", ""]
    return "\n".join(lines)
