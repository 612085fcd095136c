"""A syllabus run's later stages under another syllabus (`esp resume RUN --syllabus FILE`).

A whole `paper` run outlasts a session, and the method improves meanwhile: a run begun
with one syllabus can take another for the stages it has not begun. Every skill it has
begun (or whose stage came with its start creature) must stay exactly as the run has
it, and so must the pandemonium groups: what the run has already evolved and
encapsulated was made under them. The changes a begun stage may take, while it has not
yet picked the attempt it goes on with, are more `attempts` and `ceiling_check` turned
on (its check then asks no more than its used skills pass alone): either leaves every
generation evolved so far as it is. The amended plan
is written back to the run's settings, with a record of each amendment, so later
resumes go on under it.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import replace

from esp.errors import InputError
from esp.evolve.settings import settings_to_dict
from esp.method.runner import RunPlan, known_skills, plan_to_dict, stage_settings
from esp.method.syllabus import Syllabus, syllabus_to_dict
from esp.store.db import RunStore


def begun_skills(plan: RunPlan, store: RunStore) -> tuple[str, ...]:
    """The run's skills up to the last one it has begun a stage of (or that its start
    creature came with), in learning order."""
    begun = {s["name"].split(" (attempt ")[0] for s in store.stages()} | set(known_skills(plan))
    names = [k.name for k in plan.syllabus.skills]
    last = max((i for i, n in enumerate(names) if n in begun), default=-1)
    return tuple(names[:last + 1])


def more_attempts_allowed(had: int, wants: int, skill: str, store: RunStore) -> bool:
    """A begun stage may be given more attempts while none of its attempts has been
    picked: the attempts run so far stay exactly as they are (each has its own seeds),
    and the choice between them is still to come. A skill the start creature came with
    has no stage to add to."""
    return wants > had and unpicked(skill, store)


def unpicked(skill: str, store: RunStore) -> bool:
    """Whether the run has begun a stage of `skill` and picked none of its attempts."""
    ids = [s["id"] for s in store.stages()
           if s["name"] == skill or s["name"].startswith(f"{skill} (attempt ")]
    return bool(ids) and all(store.champion(i, "picked") is None for i in ids)


def amend_plan(plan: RunPlan, syllabus: Syllabus, store: RunStore) -> RunPlan:
    """`plan` with `syllabus` for the stages the run has not begun (InputError naming
    the syllabus file and what differs if a begun stage would change)."""
    source = syllabus.source
    begun = begun_skills(plan, store)
    new = replace(plan, syllabus=syllabus)
    old_skills = syllabus_to_dict(plan.syllabus)["skill"]
    new_skills = syllabus_to_dict(syllabus)["skill"]
    for i, name in enumerate(begun):
        if i >= len(new_skills) or new_skills[i]["name"] != name:
            have = new_skills[i]["name"] if i < len(new_skills) else "nothing"
            raise InputError(source, f"skill {i + 1}", f"the run has begun {name!r} there; "
                             f"this syllabus has {have!r}")
        changed = sorted(k for k in old_skills[i].keys() | new_skills[i].keys()
                         if old_skills[i].get(k) != new_skills[i].get(k))
        had, wants = plan.syllabus.skills[i].attempts, syllabus.skills[i].attempts
        if changed and set(changed) <= {"attempts", "ceiling_check"}:
            if "attempts" in changed and not more_attempts_allowed(had, wants, name, store):
                raise InputError(source, f"skill {name!r}", f"the run has begun this stage "
                                 f"with {had} attempts; it may only take more, and only "
                                 "before it has picked the attempt it goes on with")
            if "ceiling_check" in changed and not (syllabus.skills[i].ceiling_check
                                                   and unpicked(name, store)):
                raise InputError(source, f"skill {name!r}", "the run has begun this stage; "
                                 "it may only turn ceiling_check on, and only before it "
                                 "has picked the attempt it goes on with")
        elif changed:
            raise InputError(source, f"skill {name!r}", "the run has begun this stage, so it "
                             f"must stay as the run has it ({', '.join(changed)} differ)")
        for attempt in range(1, plan.syllabus.skills[i].attempts + 1):
            was = settings_to_dict(stage_settings(plan, i, attempt))
            now = settings_to_dict(stage_settings(new, i, attempt))
            if was != now:
                keys = sorted(k for k in was if was[k] != now.get(k))
                raise InputError(source, "defaults", f"they change the begun stage "
                                 f"{name!r} ({', '.join(keys)} differ)")
    if syllabus.pandemonium != plan.syllabus.pandemonium:
        raise InputError(source, "pandemonium", "the run's skills were encapsulated under "
                         "its pandemonium groups; they must stay the same")
    for i in range(len(syllabus.skills)):
        stage_settings(new, i, 1)  # every stage resolves before anything is written
    return new


def fingerprint(syllabus: Syllabus) -> str:
    """A short hash of a syllabus's content: a built-in one keeps its name when it
    changes, so the record says which version a run went on with."""
    text = json.dumps(syllabus_to_dict(syllabus), sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def write_amendment(store: RunStore, old: RunPlan, new: RunPlan) -> None:
    """Store `new` as the run's plan, keeping the list of amendments made so far."""
    settings = plan_to_dict(new)
    record = store.settings().get("amendments", [])
    settings["amendments"] = [*record, {
        "source": new.syllabus.source, "content": fingerprint(new.syllabus),
        "was": old.syllabus.source, "was_content": fingerprint(old.syllabus),
        "after": list(begun_skills(old, store))}]
    store.replace_settings(settings)
