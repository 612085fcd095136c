"""Held-out assessment of a creature's learned skills (paper section 4: each skill of the
syllabus, tested as the paper's demonstrations do, by switching it on as a unit).

Every learned skill is run with its sigma node held at 1 (the top skill's sigma drives
the whole brain above it) on scenarios that training never used: light headings and
distances between and beyond the training ones, angles jittered by the assessment seed,
floors of other friction, moving lights on other curves, and both target kinds at every
direction. Each scenario is scored by the skill's own task, twins included, and judged
by a success criterion a person watching would agree with (CRITERIA; docs/assess.md).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import partial

import numpy as np

from esp.errors import InputError
from esp.genome.types import Genome
from esp.method.control import evaluate_driven
from esp.sim.world import Scene
from esp.tasks.evaluate import EvalRequest, Evaluation
from esp.tasks.fight import FightParams, dark_scenario, target_scenario
from esp.tasks.light import light_scenarios, moving_light
from esp.tasks.registry import Scenario, get_task
from esp.tasks.strike import with_lead_light
from esp.tasks.turning import with_walk


@dataclass(frozen=True, kw_only=True)
class Criterion:
    """text: the criterion in words; test: scenario figures -> success."""

    text: str
    test: object


def _reached(info, key, limit):
    value = info.get(key)
    return value is not None and value <= limit


IMPACT = FightParams().impact_ratio  # body weights: ATTACK's "sufficiently strong"
MARGIN = FightParams().impact_margin  # ... and this much above the creature's gaits


def _aimed(i: dict) -> bool:
    """Aimed within 5 s and still aimed at the end: a turn that sweeps past the heading
    and goes on (a spin), or a start already aimed that turns off it, is not aiming."""
    return _reached(i, "seconds_to_aim", 5.0) and i["final_error_deg"] < 30.0


def _counted_blow(i: dict) -> bool:
    level = max(IMPACT, i.get("gait_body_weights", 0.0) + MARGIN)
    blow = i["weakest_blow_body_weights"]
    return blow >= level and blow >= i["passive_body_weights"] + 1.0

CRITERIA: dict[str, Criterion] = {
    "forward": Criterion(text="travels at least 1 body length per second",
                         test=lambda i: i["body_lengths_per_second"] >= 1.0),
    "left_turn": Criterion(
        text="turns at least a quarter turn counter-clockwise while staying within one "
             "body length", test=lambda i: i["rotation"] >= math.pi / 2
        and i["drift_body_lengths"] <= 1.0),
    "right_turn": Criterion(
        text="turns at least a quarter turn clockwise while staying within one body length",
        test=lambda i: i["rotation"] >= math.pi / 2 and i["drift_body_lengths"] <= 1.0),
    "turn_to_light": Criterion(
        text="heading error under 30 degrees within 5 s and at the end", test=_aimed),
    "turn_from_light": Criterion(
        text="heading error from straight away under 30 degrees within 5 s and at the end",
        test=_aimed),
    "move_to_light": Criterion(text="comes within one body length of the light",
                               test=lambda i: i["closest_body_lengths"] <= 1.0),
    "strike": Criterion(
        text=f"a blow ATTACK counts (at least {IMPACT:g} body weights over 50 ms, and "
             f"{MARGIN:g} more than its gaits press) in every part of the trial the task "
             "asks one in (`blows`), 1 body weight more than its twins produce",
        test=_counted_blow),
    "attack": Criterion(
        text="first strong impact within one body length of the target; none in the dark",
        test=lambda i: (not i["impact"]) if i.get("dark")
        else _reached(i, "impact_body_lengths", 1.0)),
    "retreat": Criterion(text="ends at least 3 body lengths further away, never touched",
                         test=lambda i: i["final_gain_body_lengths"] >= 3.0
                         and not i["destroyed"]),
    "fight_or_flight": Criterion(
        text="at each direction: attacks the vulnerable disc (first strong impact within "
             "one body length) and never touches the dangerous stack",
        test=lambda i: (not i["destroyed"]) if i.get("final_gain_body_lengths") is not None
        else _reached(i, "impact_body_lengths", 1.0)),
}

# Skill names of the built-in syllabi and the task each one learned.
PAPER_TASKS = {
    "FORWARD LOCOMOTION": "forward", "LEFT TURN": "left_turn", "RIGHT TURN": "right_turn",
    "TURN TO LIGHT": "turn_to_light", "MOVE TO LIGHT": "move_to_light", "STRIKE": "strike",
    "ATTACK": "attack", "TURN FROM LIGHT": "turn_from_light", "RETREAT": "retreat",
    "FIGHT OR FLIGHT": "fight_or_flight",
}


def trial_successes(task: str, scene_successes: Sequence[bool]) -> list[bool]:
    """Per trial, whether it succeeded, from the per-scene verdicts in the task's order:
    FIGHT OR FLIGHT's trial is a direction, its disc scene and its stack scene both right."""
    if task == "fight_or_flight":
        return [all(scene_successes[k:k + 2]) for k in range(0, len(scene_successes), 2)]
    return list(scene_successes)


def success_rate(task: str, ev) -> float | None:
    """The share of an evaluation's trials that meet the task's criterion (0 for a failed
    or lost evaluation); None for a task without one (a plugin's)."""
    criterion = CRITERIA.get(task)
    if criterion is None:
        return None
    if not isinstance(ev, Evaluation) or ev.failure:
        return 0.0
    trials = trial_successes(task, [bool(criterion.test(r))
                                    for r in ev.details.get("scenarios", [])])
    return sum(trials) / len(trials) if trials else 0.0


def _jitter(rng: np.random.Generator, angles, spread: float = 5.0) -> list[float]:
    return [round(float(a + rng.uniform(-spread, spread)), 1) for a in angles]


# Floors the body skills never trained on (training: friction 1, and with the paper
# syllabus's friction_spread 0.4 also 0.714 and 1.4), slipperier and grippier.
HELD_OUT_FRICTIONS = (0.6, 0.8, 1.25, 1.5)
# The targets each target task meets at every direction, in this order.
TARGET_KINDS = {"attack": ("disc",), "retreat": ("stack",), "fight_or_flight": ("disc", "stack")}
# A STRIKE from a walk is also tested after walks of this many seconds and 2, 4 and 6
# more: in ATTACK the strike takes over after seconds of approach, not one.
LONG_WALK = 2.5


BODY_TASKS = ("forward", "left_turn", "right_turn", "strike")


def floor_scenarios(task: str, params, frictions: Sequence[float]) -> list[Scenario]:
    """A body skill's trials on floors of these frictions; with `lead_in`, a turn's
    floors again after walks between and beyond training's, a STRIKE's after such walks
    and then after walks as long as ATTACK's approach (four walk lengths, in turn, when
    there are more floors than four)."""
    sc = [Scenario(name=f"floor friction {friction:g}", scene=Scene(floor_friction=friction),
                   duration=params.duration, settle=params.settle) for friction in frictions]
    if task in ("left_turn", "right_turn") and params.lead_in > 0:
        sc += [with_walk(s, params.lead_in * (k % 4 + 0.5) / 2.0)
               for k, s in enumerate(list(sc))]
    if task == "strike" and params.lead_in > 0:
        # lights, with lead_light, between the trained directions
        lit = [with_lead_light(s, params, 360.0 * (k + 0.5) / len(sc))
               for k, s in enumerate(sc)]
        sc = [with_walk(s, params.lead_in * (1.0 + (k + 0.5) / len(sc)))
              for k, s in enumerate(lit)] + [
              with_walk(s, LONG_WALK + 2.0 * (k % 4)) for k, s in enumerate(lit)]
    return sc


def heldout_scenarios(task: str, params, seed: int) -> list[Scenario]:
    """Scenarios of `task` that its training never ran (docs/assess.md lists them)."""
    rng = np.random.default_rng(np.random.SeedSequence([seed, 0xA55E55]))
    sc: list[Scenario] = []
    if task in BODY_TASKS:
        sc = floor_scenarios(task, params, HELD_OUT_FRICTIONS)
    elif task in ("turn_to_light", "turn_from_light"):
        angles = (20.0, -20.0, 90.0, -90.0, 165.0, -165.0) if task == "turn_to_light" else (
            5.0, -5.0, 45.0, -45.0, 110.0, -110.0, 180.0)
        for d in (params.distance * 0.5, params.distance * 1.5):
            sc += light_scenarios(params, _jitter(rng, angles), distance=d, prefix="held-out")
    elif task == "move_to_light":
        for d in (params.distance * 0.6, params.distance * 1.4):
            sc += light_scenarios(params, _jitter(rng, (36.0, -36.0, 108.0, -108.0, 180.0)),
                                  distance=d, prefix="held-out")
        sc.append(moving_light(params, start_angle=-30.0, sweep=-100.0))
        sc.append(moving_light(params, start_angle=40.0, sweep=130.0, distance=1.2
                               * params.distance))
    elif task in ("attack", "retreat", "fight_or_flight"):
        angles = {"attack": (45.0, -45.0, 135.0, -135.0),
                  "retreat": (10.0, -10.0, 35.0, -35.0, 90.0, -90.0, 180.0),
                  "fight_or_flight": (45.0, -45.0, 135.0, -135.0)}[task]
        kinds = TARGET_KINDS[task]
        for d in (params.distance * 0.6, params.distance * 1.4):
            for a in _jitter(rng, angles):
                sc += [target_scenario(params, k, a, distance=d) for k in kinds]
        if task == "attack":
            sc.append(dark_scenario(params, name="held-out no light"))
    else:
        sc = list(get_task(task).scenarios(params, rng))  # a plugin task: its own, re-seeded
    return sc


# The sweep (`esp assess --sweep`): bearings every 360 / SWEEP_BEARINGS degrees, offset
# by half a step so that none is a training direction, at SWEEP_DISTANCES times the
# task's distance. The held-out set's few bearings, jittered by 5 degrees, meet nearly
# the same scenes at every seed: two of seed 4's FIGHT OR FLIGHT creatures passed 20 and
# 11 of 24 held-out directions, and 25 and 39 of 51 on a grid like this one
# (docs/results.md).
SWEEP_BEARINGS = 16
SWEEP_DISTANCES = (0.6, 1.0, 1.4)
SWEEP_TASKS = ("turn_to_light", "turn_from_light", "move_to_light", "attack", "retreat",
               "fight_or_flight")
# The body skills' sweep: SWEEP_FLOORS floors in even ratio across the held-out span,
# its ends included. The held-out set's four floors are the same at every seed, and one
# floor decides a quarter of FORWARD's figure: seed 13's FORWARD made 1.2 to 1.78 body
# lengths per second on 12 of 13 floors from friction 1 to 2 and 0.41 on 1.5 alone.
SWEEP_FLOORS = 12
SWEEP_FRICTIONS = tuple(round(float(f), 3) for f in np.geomspace(
    HELD_OUT_FRICTIONS[0], HELD_OUT_FRICTIONS[-1], SWEEP_FLOORS))


def sweep_scenarios(task: str, params, seed: int = 1) -> list[Scenario]:
    """A light or target task's scenes at every SWEEP_BEARINGS bearing and
    SWEEP_DISTANCES distance (with MOVE TO LIGHT's two moving lights and ATTACK's dark
    scene, as held out), a body skill's on every SWEEP_FRICTIONS floor (with its walks,
    as held out); the same at every seed. Other tasks: their held-out scenarios."""
    if task in BODY_TASKS:
        return floor_scenarios(task, params, SWEEP_FRICTIONS)
    if task not in SWEEP_TASKS:
        return heldout_scenarios(task, params, seed)
    step = 360.0 / SWEEP_BEARINGS
    bearings = [step * (k + 0.5) - 180.0 for k in range(SWEEP_BEARINGS)]
    sc: list[Scenario] = []
    for factor in SWEEP_DISTANCES:
        d = params.distance * factor
        if task in TARGET_KINDS:
            sc += [target_scenario(params, k, a, distance=d) for a in bearings
                   for k in TARGET_KINDS[task]]
        else:
            sc += light_scenarios(params, bearings, distance=d, prefix="sweep")
    held = heldout_scenarios(task, params, seed)
    sc += [s for s in held if s.name.startswith(("moving light", "held-out no light"))]
    return sc


def assess_skill(genome: Genome, skill: str, task: str, params: Mapping, seed: int,
                 sweep: bool = False) -> dict:
    """One skill's held-out table row and its per-scenario results (with `sweep`, on
    sweep_scenarios instead)."""
    spec = get_task(task)
    parsed = spec.parse_params(dict(params), f"skill {skill!r}: params")
    scenarios = (sweep_scenarios if sweep else heldout_scenarios)(task, parsed, seed)
    request = EvalRequest(task=task, params=dict(params), seed=seed)
    ev = evaluate_driven(genome, request, {skill: 1.0}, scenarios=scenarios)
    criterion = CRITERIA.get(task)
    rows = []
    for figures in ev.details.get("scenarios", []):
        ok = bool(criterion.test(figures)) if criterion and not ev.failure else False
        rows.append({"scenario": figures["scenario"], "score": figures["score"],
                     "success": ok, "figures": _plain({k: v for k, v in figures.items()
                                                       if k not in ("scenario", "score")})})
    trials = trial_successes(task, [r["success"] for r in rows])
    n = len(trials) if not ev.failure else len(scenarios)
    return {"skill": skill, "task": task, "params": dict(params), "failure": ev.failure,
            "criterion": criterion.text if criterion else "none (a plugin task)",
            "trials": n, "successes": int(sum(trials)),
            "success_rate": (sum(trials) / n) if n else 0.0,
            "mean_score": float(np.mean([r["score"] for r in rows])) if rows else 0.0,
            "results": rows}


def _plain(value):
    """A scenario's figures as JSON can hold them: numbers as floats to 4 decimals (the
    report stays small; the score keeps every digit), a non-finite one (a distance never
    reached) as None."""
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_plain(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if value is None or isinstance(value, str):
        return value
    number = float(value)
    return round(number, 4) if math.isfinite(number) else None


def skill_tasks(genome: Genome, known: Mapping[str, tuple[str, Mapping]]) -> list[tuple]:
    """(skill, task, params) for each learned skill with a known task, learning order."""
    return [(k.name, *known[k.name]) for k in genome.skills if k.name in known]


def _assess_item(genome: Genome, seed: int, sweep: bool, item: tuple) -> dict:
    return assess_skill(genome, *item, seed, sweep)


def _lost_row(item: tuple, reason: str) -> dict:
    """A skill whose assessment's worker process died even alone: a recorded failure."""
    name, task, params = item
    criterion = CRITERIA.get(task)
    return {"skill": name, "task": task, "params": dict(params), "failure": reason,
            "criterion": criterion.text if criterion else "none (a plugin task)",
            "trials": 0, "successes": 0, "success_rate": 0.0, "mean_score": 0.0,
            "results": []}


def assess(genome: Genome, known: Mapping[str, tuple[str, Mapping]], *, seed: int = 1,
           overrides: Mapping | None = None, only: Sequence[str] = (),
           sweep: bool = False, executor=None) -> dict:
    """The held-out report of every learned skill, or of those named in `only`: `known`
    maps skill name -> (task, params); `overrides` are task parameters applied to every
    skill (e.g. duration); `sweep`: on sweep_scenarios instead of the held-out set;
    `executor` (esp.evolve.executors) spreads the skills over workers, with the same
    report whatever their number."""
    from esp.evolve.executors import Lost, SerialExecutor

    if not genome.skills:
        raise InputError("<genome>", "skills", "the creature has no learned skill to assess")
    learned = [k.name for k in genome.skills]
    for name in only:
        if name not in learned:
            raise InputError("<argument>", "--only", f"the creature has not learned "
                             f"{name!r}; it knows {', '.join(learned)}")
    items = []
    for name, task, params in skill_tasks(genome, known):
        if only and name not in only:
            continue
        merged = {**dict(params), **{k: v for k, v in dict(overrides or {}).items()
                                     if k in _param_names(task)}}
        get_task(task).parse_params(dict(merged), f"skill {name!r}: params")
        items.append((name, task, merged))
    done = (executor or SerialExecutor()).map(partial(_assess_item, genome, seed, sweep),
                                              items)
    skills = [_lost_row(item, r.reason) if isinstance(r, Lost) else r
              for item, r in zip(items, done, strict=True)]
    skipped = [k.name for k in genome.skills if k.name not in known
               and (not only or k.name in only)]
    return {"seed": seed, "sweep": sweep, "skills": skills, "not_assessed": skipped}


def _param_names(task: str) -> set[str]:
    import dataclasses

    return {f.name for f in dataclasses.fields(get_task(task).Params)}


def table(report: dict, scenarios: bool = False) -> str:
    """The report as text: one line per skill, with `scenarios` one more per scenario
    (its score, + for a success, and the figures the skill's criterion reads)."""
    lines = [f"sweep: light and target skills at {SWEEP_BEARINGS} bearings and "
             f"{len(SWEEP_DISTANCES)} distances, body skills on {SWEEP_FLOORS} floors"
             ] if report.get("sweep") else []
    lines.append(f"{'skill':<20} {'task':<16} {'trials':>6} {'success':>8} {'score':>7}  "
                 "criterion")
    for s in report["skills"]:
        rate = f"{100 * s['success_rate']:.0f}%"
        lines.append(f"{s['skill']:<20} {s['task']:<16} {s['trials']:>6} {rate:>8} "
                     f"{s['mean_score']:>7.3f}  {s['criterion']}"
                     + (f"  (failed: {s['failure']})" if s["failure"] else ""))
        if scenarios:
            lines += [f"    {r['score']:.3f} {'+' if r['success'] else '-'} {r['scenario']}"
                      + _key_figures(s["task"], r.get("figures", {}))
                      for r in s["results"]]
    for name in report["not_assessed"]:
        lines.append(f"{name:<20} not assessed: no task is known for this skill "
                     f"(give --skill '{name}=TASK')")
    return "\n".join(lines)


# Per task, the figures its success criterion reads (CRITERIA), shown by table(scenarios).
KEY_FIGURES = {
    "forward": ("body_lengths_per_second",),
    "left_turn": ("rotation", "drift_body_lengths"),
    "right_turn": ("rotation", "drift_body_lengths"),
    "turn_to_light": ("seconds_to_aim", "final_error_deg"),
    "turn_from_light": ("seconds_to_aim", "final_error_deg"),
    "move_to_light": ("closest_body_lengths",),
    "strike": ("weakest_blow_body_weights", "gait_body_weights", "passive_body_weights"),
    "attack": ("impact_body_lengths", "impact_level_body_weights"),
    "retreat": ("final_gain_body_lengths", "destroyed"),
    "fight_or_flight": ("impact_body_lengths", "final_gain_body_lengths", "destroyed"),
}


def _key_figures(task: str, figures: Mapping) -> str:
    shown = [(k, figures[k]) for k in KEY_FIGURES.get(task, ()) if k in figures]
    return "".join(f"  {k} {v:.2f}" if isinstance(v, float) else f"  {k} {v}"
                   for k, v in shown)


def with_task(known: Mapping, extra: Mapping[str, str]) -> dict:
    """`known` plus --skill NAME=TASK entries (task default parameters)."""
    out = dict(known)
    for name, task in extra.items():
        get_task(task, "--skill")
        out[name] = (task, {})
    return out


def paper_tasks() -> dict:
    """Skill name -> (task, params) from the built-in paper syllabus."""
    from esp.method.syllabus import load_syllabus

    syl = load_syllabus("paper")
    return {k.name: (k.task, dict(k.params)) for k in syl.skills} | {
        name: (task, {}) for name, task in PAPER_TASKS.items()
        if name not in {k.name for k in syl.skills}}
