"""Syllabus files (paper section 3.1): an ordered sequence of skills, each a fitness task.

A syllabus is TOML (docs/method.md has the full format):

    name = "turns"
    pandemonium = [["LEFT TURN", "RIGHT TURN"]]
    [defaults]                       # evolution settings shared by every skill
    population = 100
    [[skill]]
    name = "LEFT TURN"
    task = "left_turn"               # a registered task (esp.tasks.registry)
    uses = ["FORWARD LOCOMOTION"]    # earlier skills it builds on (figure 5's edges)
    params = { duration = 10.0 }     # the task's parameters
    allow = { muscles = true }       # what evolution may add: muscles, photoreceptors, body
    evolution = { generations = 40, target_fitness = 0.3 }   # settings for this stage
    attempts = 2                     # independent tries while the target is missed
    target_success = 0.8             # ... or while the champion passes fewer of the
                                     # common set's trials by the assessment's criterion
    success_before_stop = false      # true: reaching the fitness target ends an attempt
                                     # only once its champion passes target_success too
    hall_of_fame = 25                # the champion is the best by that criterion of the
                                     # last 25 generations' bests (esp.method.attempts)
    copies = ["FORWARD LOCOMOTION"]  # earlier skills half of generation 0 starts from,
                                     # as unlocked copies (esp.method.encapsulate.copy_skill)
    swapped_copies = []              # the same, the copy's wires into the two mirror-image
                                     # skills the stage uses swapped (TURN FROM LIGHT)
    restart_on_takeover = false      # true: the skill's oscillators, delays and derivatives
                                     # start again whenever its sigma node turns on
    ceiling_check = false            # true: target_success asks no more than the skills it
                                     # uses pass alone (a skill that only chooses between
                                     # them; esp.method.attempts)

Loading validates everything before anything runs and explains each mistake with the
file, the skill and the key (esp.errors.InputError).
"""

from __future__ import annotations

import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from esp.errors import InputError
from esp.evolve.settings import EvolutionSettings, settings_from_dict, settings_to_dict
from esp.tasks.registry import get_task, load_plugins

_TOP_KEYS = {"name", "description", "defaults", "skill", "pandemonium"}
_SKILL_KEYS = {"name", "task", "uses", "params", "allow", "evolution", "attempts", "copies",
               "swapped_copies", "target_success", "hall_of_fame", "restart_on_takeover",
               "success_before_stop", "ceiling_check"}
_ALLOW_KEYS = ("muscles", "photoreceptors", "body", "muscle_sigmas")
# Settings a skill may not set in `evolution`: they come from `task` and `params`, or
# (workers, executor) never change results and belong to the command line.
_NOT_EVOLUTION = {"task", "task_params", "workers", "executor", "address"}


@dataclass(frozen=True, kw_only=True)
class Allow:
    """What evolution may add or change in a stage besides brain nodes (which it always
    may). body: segments and joints (first skill only: they are locked after it).
    muscle_sigmas: new wires may join the muscle sigma nodes (act on the muscles
    directly); false: only through the skills the stage uses."""

    muscles: bool = False
    photoreceptors: bool = False
    body: bool = False
    muscle_sigmas: bool = True


@dataclass(frozen=True, kw_only=True)
class SkillSpec:
    """One skill of the syllabus; `evolution` holds this stage's setting overrides."""

    name: str
    task: str
    params: Mapping[str, Any] = field(default_factory=dict)
    uses: tuple[str, ...] = ()
    allow: Allow = field(default_factory=Allow)
    evolution: Mapping[str, Any] = field(default_factory=dict)
    attempts: int = 1
    copies: tuple[str, ...] = ()
    swapped_copies: tuple[str, ...] = ()
    target_success: float | None = None
    hall_of_fame: int | None = None
    restart_on_takeover: bool = False
    success_before_stop: bool = False
    ceiling_check: bool = False


@dataclass(frozen=True, kw_only=True)
class Syllabus:
    """Skills in learning order, pandemonium groups of skill names, shared settings."""

    name: str
    skills: tuple[SkillSpec, ...]
    pandemonium: tuple[tuple[str, ...], ...] = ()
    defaults: Mapping[str, Any] = field(default_factory=dict)
    description: str = ""
    source: str = "<syllabus>"

    def skill(self, name: str) -> SkillSpec:
        for s in self.skills:
            if s.name == name:
                return s
        raise KeyError(name)

    def groups_of(self, name: str) -> tuple[tuple[str, ...], ...]:
        """The pandemonium groups skill `name` belongs to."""
        return tuple(g for g in self.pandemonium if name in g)

    def settings_for(self, skill: SkillSpec, base: EvolutionSettings | None = None,
                     overrides: Mapping[str, Any] | None = None) -> EvolutionSettings:
        """The stage's settings: base, then [defaults], then the skill's `evolution`, its
        task and params, then `overrides` (command-line flags; `task_params` there are
        merged into the skill's params)."""
        merged = settings_to_dict(base or EvolutionSettings())
        merged.update(self.defaults)
        merged.update(skill.evolution)
        merged["task"] = skill.task
        merged["task_params"] = dict(skill.params)
        extra = dict(overrides or {})
        params = extra.pop("task_params", {})
        merged.update(extra)
        merged["task_params"].update(params)
        settings = settings_from_dict(merged, f"{self.source}: skill {skill.name!r}")
        get_task(skill.task, self.source).parse_params(
            settings.task_params, f"{self.source}: skill {skill.name!r}: params")
        return settings


def syllabus_to_dict(s: Syllabus) -> dict:
    """The TOML-shaped document `syllabus_from_dict` reads back (an unset
    target_success or hall_of_fame is left out, as a TOML file leaves it)."""
    def skill(k: SkillSpec) -> dict:
        out = {"name": k.name, "task": k.task, "uses": list(k.uses), "params": dict(k.params),
               "evolution": dict(k.evolution), "attempts": k.attempts,
               "copies": list(k.copies), "swapped_copies": list(k.swapped_copies),
               "allow": {a: getattr(k.allow, a) for a in _ALLOW_KEYS}}
        if k.target_success is not None:
            out["target_success"] = k.target_success
        if k.hall_of_fame is not None:
            out["hall_of_fame"] = k.hall_of_fame
        if k.restart_on_takeover:
            out["restart_on_takeover"] = True
        if k.success_before_stop:
            out["success_before_stop"] = True
        if k.ceiling_check:
            out["ceiling_check"] = True
        return out

    return {"name": s.name, "description": s.description, "defaults": dict(s.defaults),
            "pandemonium": [list(g) for g in s.pandemonium],
            "skill": [skill(k) for k in s.skills]}


def builtin_names() -> list[str]:
    return sorted(p.name[:-5] for p in resources.files("esp.syllabi").iterdir()
                  if p.name.endswith(".toml"))


def load_syllabus(name_or_path: str | Path, plugins: Sequence[str] = ()) -> Syllabus:
    """A built-in syllabus by name (`turns`), else a TOML file; plugins are imported first
    so their tasks can be named."""
    load_plugins(plugins)
    text_name = str(name_or_path)
    path = Path(name_or_path)
    if not path.exists() and text_name in builtin_names():
        source = f"<built-in syllabus {text_name}>"
        text = resources.files("esp.syllabi").joinpath(f"{text_name}.toml").read_text("utf-8")
    else:
        source = text_name
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as err:
            known = ", ".join(builtin_names())
            raise InputError(source, "", f"cannot read syllabus file: {err.strerror} "
                             f"(built-in syllabi: {known})") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise InputError(source, "", f"not valid TOML: {err}") from None
    return syllabus_from_dict(data, source)


def _where(name: str) -> str:
    return f"skill {name!r}"


def syllabus_from_dict(data: Any, source: str = "<syllabus>") -> Syllabus:
    """Validate a syllabus document; InputError(source, field, reason) on any mistake."""
    def bad(fld: str, reason: str):
        raise InputError(source, fld, reason)

    if not isinstance(data, Mapping):
        bad("", "a syllabus must be a table")
    for key in data:
        if key not in _TOP_KEYS:
            bad(key, f"unknown key (known: {', '.join(sorted(_TOP_KEYS))})")
    raw_skills = data.get("skill")
    if not isinstance(raw_skills, list) or not raw_skills:
        bad("skill", "a syllabus needs at least one [[skill]] table")
    defaults = data.get("defaults", {})
    if not isinstance(defaults, Mapping):
        bad("defaults", "expected a table of evolution settings")
    for key in defaults:
        if key in _NOT_EVOLUTION:
            bad(f"defaults.{key}", "not a syllabus setting (set per skill or on the command "
                "line)")
    skills = [_skill(raw, i, source, i == 0) for i, raw in enumerate(raw_skills)]
    names = [s.name for s in skills]
    for i, name in enumerate(names):
        if name in names[:i]:
            bad(f"skill[{i}].name", f"two skills are named {name!r}")
    _check_uses(skills, source)
    _check_lead_ins(skills, source)
    _check_swaps(skills, source)
    groups = _pandemonium(data.get("pandemonium", []), names, source)
    name = data.get("name", Path(source).stem)
    if not isinstance(name, str) or not name:
        bad("name", "expected a non-empty string")
    description = data.get("description", "")
    if not isinstance(description, str):
        bad("description", "expected a string")
    syllabus = Syllabus(name=name, skills=tuple(skills), pandemonium=groups,
                        defaults=dict(defaults), description=description, source=source)
    # Check every number now: a bad one fails here, before any stage runs.
    base = settings_to_dict(EvolutionSettings())
    _settings(base | dict(defaults), source, "defaults")
    for skill in skills:
        where = _where(skill.name)
        _settings(base | dict(defaults) | dict(skill.evolution), source, f"{where}.evolution")
        try:
            get_task(skill.task, source).parse_params(skill.params, source)
        except InputError as err:
            raise InputError(source, f"{where}.params.{err.field}", err.reason) from None
        except TypeError as err:
            raise InputError(source, f"{where}.params", str(err)) from None
    return syllabus


def _settings(values: dict, source: str, prefix: str) -> None:
    try:
        settings_from_dict(values, source)
    except InputError as err:
        raise InputError(source, f"{prefix}.{err.field}", err.reason) from None


def _skill(raw: Any, i: int, source: str, first: bool) -> SkillSpec:
    def bad(fld: str, reason: str):
        raise InputError(source, fld, reason)

    if not isinstance(raw, Mapping):
        bad(f"skill[{i}]", "expected a table")
    name = raw.get("name")
    if not isinstance(name, str) or not name.strip():
        bad(f"skill[{i}].name", "every skill needs a name (a non-empty string)")
    where = _where(name)
    for key in raw:
        if key not in _SKILL_KEYS:
            bad(f"{where}.{key}", f"unknown key (known: {', '.join(sorted(_SKILL_KEYS))})")
    task = raw.get("task")
    if not isinstance(task, str):
        bad(f"{where}.task", "every skill names its task (a string)")
    try:
        get_task(task, source)
    except InputError as err:
        bad(f"{where}.task", err.reason)
    uses = raw.get("uses", [])
    if not isinstance(uses, list) or not all(isinstance(u, str) for u in uses):
        bad(f"{where}.uses", "expected a list of skill names")
    params = raw.get("params", {})
    if not isinstance(params, Mapping):
        bad(f"{where}.params", "expected a table of task parameters")
    evolution = raw.get("evolution", {})
    if not isinstance(evolution, Mapping):
        bad(f"{where}.evolution", "expected a table of evolution settings")
    for key in evolution:
        if key in _NOT_EVOLUTION:
            bad(f"{where}.evolution.{key}", "not a stage setting here (the task comes from "
                "`task` and `params`; workers and executor from the command line)")
    attempts = raw.get("attempts", 1)
    if isinstance(attempts, bool) or not isinstance(attempts, int) or attempts < 1:
        bad(f"{where}.attempts", f"must be an integer >= 1, got {attempts!r}")
    target_success = raw.get("target_success")
    if target_success is not None and (isinstance(target_success, bool) or not isinstance(
            target_success, int | float) or not 0.0 < target_success <= 1.0):
        bad(f"{where}.target_success", f"must be a share of trials in (0, 1], got "
            f"{target_success!r}")
    fame = raw.get("hall_of_fame")
    if fame is not None and (isinstance(fame, bool) or not isinstance(fame, int) or fame < 1):
        bad(f"{where}.hall_of_fame", f"must be a number of generations >= 1, got {fame!r}")
    copies = raw.get("copies", [])
    if not isinstance(copies, list) or not all(isinstance(c, str) for c in copies):
        bad(f"{where}.copies", "expected a list of skill names")
    swapped = raw.get("swapped_copies", [])
    if not isinstance(swapped, list) or not all(isinstance(c, str) for c in swapped):
        bad(f"{where}.swapped_copies", "expected a list of skill names")
    restart = raw.get("restart_on_takeover", False)
    if not isinstance(restart, bool):
        bad(f"{where}.restart_on_takeover", f"expected true or false, got {restart!r}")
    before_stop = raw.get("success_before_stop", False)
    if not isinstance(before_stop, bool):
        bad(f"{where}.success_before_stop", f"expected true or false, got {before_stop!r}")
    if before_stop and target_success is None:
        bad(f"{where}.success_before_stop", "needs the skill's target_success")
    allow_raw = raw.get("allow", {})
    if not isinstance(allow_raw, Mapping):
        bad(f"{where}.allow", f"expected a table ({', '.join(_ALLOW_KEYS)})")
    values = {"muscles": first, "photoreceptors": False, "body": first, "muscle_sigmas": True}
    for key, value in allow_raw.items():
        if key not in _ALLOW_KEYS:
            bad(f"{where}.allow.{key}", f"unknown key (known: {', '.join(_ALLOW_KEYS)})")
        if not isinstance(value, bool):
            bad(f"{where}.allow.{key}", f"expected true or false, got {value!r}")
        values[key] = value
    if values["body"] and not first:
        bad(f"{where}.allow.body", "only the first skill may change the body: segments and "
            "joints are locked once it is encapsulated (section 3.2)")
    if not values["muscle_sigmas"] and not uses and not values["muscles"]:
        bad(f"{where}.allow.muscle_sigmas", "false leaves the skill no way to act: it uses "
            "no skill and may add no muscle")
    ceiling = raw.get("ceiling_check", False)
    if not isinstance(ceiling, bool):
        bad(f"{where}.ceiling_check", f"expected true or false, got {ceiling!r}")
    if ceiling and (target_success is None or not uses):
        bad(f"{where}.ceiling_check", "needs the skill's target_success and the skills it "
            "uses")
    if ceiling and (values["muscles"] or values["muscle_sigmas"]):
        bad(f"{where}.ceiling_check", "needs allow.muscles = false and allow.muscle_sigmas "
            "= false: a skill that may move muscles itself can do more than the skills it "
            "uses, so theirs is not its ceiling")
    return SkillSpec(name=name, task=task, params=dict(params), uses=tuple(uses),
                     allow=Allow(**values), evolution=dict(evolution), attempts=attempts,
                     copies=tuple(copies), swapped_copies=tuple(swapped),
                     target_success=None if target_success is None else float(target_success),
                     hall_of_fame=fame, restart_on_takeover=restart,
                     success_before_stop=before_stop, ceiling_check=ceiling)


def mirrored_uses(skill: SkillSpec, skills: Sequence[SkillSpec]) -> tuple[str, str] | None:
    """Two skills `skill` uses whose tasks are mirror images (LEFT TURN, RIGHT TURN)."""
    task_of = {k.name: k.task for k in skills}
    return next(((a, b) for a in skill.uses for b in skill.uses
                 if a in task_of and b in task_of
                 and get_task(task_of[a]).mirror == task_of[b]), None)


def _check_swaps(skills: list[SkillSpec], source: str) -> None:
    """A copy with swapped outputs swaps the two mirror-image skills the stage uses."""
    for s in skills:
        if s.swapped_copies and mirrored_uses(s, skills) is None:
            raise InputError(source, f"{_where(s.name)}.swapped_copies",
                             "a swapped copy swaps two used skills whose tasks mirror "
                             "each other (LEFT TURN and RIGHT TURN); this skill uses none")


def _check_lead_ins(skills: list[SkillSpec], source: str) -> None:
    """A STRIKE that starts from a walk needs the walking skill learned before it."""
    from esp.tasks.strike import LEAD_SKILL, LIGHT_LEAD_SKILL

    for i, s in enumerate(skills):
        if s.task != "strike" or float(s.params.get("lead_in", 0.0)) <= 0:
            continue
        lit = float(s.params.get("lead_light", 0.0)) > 0
        walker = LIGHT_LEAD_SKILL if lit else LEAD_SKILL
        if walker not in [k.name for k in skills[:i]]:
            key = "lead_light" if lit else "lead_in"
            raise InputError(source, f"{_where(s.name)}.params.{key}",
                             f"the lead-in walks with {walker!r}, which is not learned before "
                             f"this skill")


def _check_uses(skills: list[SkillSpec], source: str) -> None:
    names = [s.name for s in skills]
    graph = {s.name: s.uses for s in skills}
    for s in skills:
        for u in s.uses:
            if u not in graph:
                raise InputError(source, f"{_where(s.name)}.uses",
                                 f"no skill is named {u!r} (skills: {', '.join(names)})")
    # A cycle is reported as such before the (then unavoidable) ordering complaint.
    state: dict[str, int] = {}

    def visit(n: str, path: list[str]) -> None:
        state[n] = 1
        for u in graph[n]:
            if state.get(u) == 1:
                cycle = path[path.index(u):] + [u] if u in path else [n, u]
                raise InputError(source, f"{_where(n)}.uses",
                                 "dependency cycle: " + " uses ".join(cycle))
            if u not in state:
                visit(u, path + [u])
        state[n] = 2

    for n in names:
        if n not in state:
            visit(n, [n])
    for i, s in enumerate(skills):
        for u in s.uses:
            if u == s.name or names.index(u) > i:
                raise InputError(source, f"{_where(s.name)}.uses",
                                 f"uses {u!r}, which is not learned before it; list "
                                 f"{u!r} earlier in the file")
        for key, listed in (("copies", s.copies), ("swapped_copies", s.swapped_copies)):
            for c in listed:
                if c not in names[:i]:
                    raise InputError(source, f"{_where(s.name)}.{key}",
                                     f"copies {c!r}, which is not a skill learned before it")


def _pandemonium(raw: Any, names: list[str], source: str) -> tuple[tuple[str, ...], ...]:
    if not isinstance(raw, list):
        raise InputError(source, "pandemonium", "expected a list of groups of skill names")
    groups = []
    for i, group in enumerate(raw):
        fld = f"pandemonium[{i}]"
        if not isinstance(group, list) or not all(isinstance(x, str) for x in group):
            raise InputError(source, fld, "a group is a list of skill names")
        if len(group) < 2:
            raise InputError(source, fld, "a pandemonium group needs at least two skills")
        for k, x in enumerate(group):
            if x not in names:
                raise InputError(source, f"{fld}[{k}]", f"no skill is named {x!r} "
                                 f"(skills: {', '.join(names)})")
            if x in group[:k]:
                raise InputError(source, f"{fld}[{k}]", f"{x!r} is listed twice")
        groups.append(tuple(group))
    return tuple(groups)
