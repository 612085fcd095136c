"""Syllabus files (paper section 3.1): the built-in ones load, and every mistake is
explained with the file, the skill and the key before anything runs."""

from __future__ import annotations

import pytest

from esp.errors import InputError
from esp.method.graph import levels, syllabus_svg, syllabus_text
from esp.method.syllabus import builtin_names, load_syllabus

GOOD = '''
name = "demo"
pandemonium = [["L", "R"]]
[[skill]]
name = "F"
task = "forward"
[[skill]]
name = "L"
task = "left_turn"
uses = ["F"]
[[skill]]
name = "R"
task = "right_turn"
uses = ["F"]
'''


def write(tmp_path, text):
    path = tmp_path / "s.toml"
    path.write_text(text)
    return path


def test_turns_is_forward_then_left_and_right_turn_in_pandemonium():
    s = load_syllabus("turns")
    assert "turns" in builtin_names()
    assert [k.name for k in s.skills] == ["FORWARD LOCOMOTION", "LEFT TURN", "RIGHT TURN"]
    assert [k.task for k in s.skills] == ["forward", "left_turn", "right_turn"]
    assert s.pandemonium == (("LEFT TURN", "RIGHT TURN"),)
    assert s.skills[0].allow.body and not s.skills[1].allow.body
    assert s.skills[1].allow.muscles
    assert s.settings_for(s.skills[1]).task == "left_turn"


def test_text_and_svg_show_order_dependencies_and_pandemonium(tmp_path):
    s = load_syllabus(write(tmp_path, GOOD))
    assert levels(s) == {"F": 0, "L": 1, "R": 1}
    text = syllabus_text(s)
    assert "1. F" in text and "L uses F" in text and "L <-> R" in text
    svg = syllabus_svg(s)
    assert svg.count('class="skill"') == 3 and svg.count('class="use"') == 2
    assert svg.count('class="pandemonium"') == 1 and "stroke-dasharray" in svg


@pytest.mark.parametrize("edit,field,words", [
    (('task = "left_turn"', 'task = "moonwalk"'), "skill 'L'.task", "unknown task"),
    (('uses = ["F"]\n[[skill]]\nname = "R"', 'uses = ["R"]\n[[skill]]\nname = "R"'),
     "skill 'L'.uses", "not learned before"),
    (('name = "F"\ntask = "forward"', 'name = "F"\ntask = "forward"\nuses = ["L"]'),
     "skill 'L'.uses", "dependency cycle: F uses L uses F"),
    (('uses = ["F"]\n[[skill]]\nname = "R"', 'uses = ["G"]\n[[skill]]\nname = "R"'),
     "skill 'L'.uses", "no skill is named 'G'"),
    (('[["L", "R"]]', '[["L", "Q"]]'), "pandemonium[0][1]", "no skill is named 'Q'"),
    (('task = "right_turn"', 'task = "right_turn"\nevolution = { population = -4 }'),
     "skill 'R'.evolution.population", "at least 2"),
    (('task = "right_turn"', 'task = "right_turn"\nparams = { duration = "long" }'),
     "skill 'R'.params.duration", "number"),
    (('task = "right_turn"', 'task = "right_turn"\nparams = { speed = 3 }'),
     "skill 'R'.params.speed", "unknown parameter"),
    (('task = "right_turn"', 'task = "right_turn"\ncolour = "red"'),
     "skill 'R'.colour", "unknown key"),
    (('task = "right_turn"', 'task = "right_turn"\nattempts = 0'),
     "skill 'R'.attempts", ">= 1"),
    (('task = "right_turn"', 'task = "right_turn"\nallow = { body = true }'),
     "skill 'R'.allow.body", "only the first skill"),
    (('task = "right_turn"\nuses = ["F"]',
      'task = "right_turn"\nallow = { muscle_sigmas = false }'),
     "skill 'R'.allow.muscle_sigmas", "no way to act"),
    (('task = "right_turn"', 'task = "right_turn"\nallow = { muscle_sigmas = "no" }'),
     "skill 'R'.allow.muscle_sigmas", "true or false"),
    (('name = "demo"', 'name = "demo"\nsteps = 3'), "steps", "unknown key"),
    (('task = "right_turn"', 'task = "right_turn"\ncopies = ["R"]'),
     "skill 'R'.copies", "not a skill learned before it"),
    (('task = "right_turn"', 'task = "right_turn"\ncopies = "F"'),
     "skill 'R'.copies", "a list of skill names"),
    (('task = "right_turn"', 'task = "right_turn"\nswapped_copies = ["F"]'),
     "skill 'R'.swapped_copies", "mirror each other"),
    (('task = "right_turn"', 'task = "right_turn"\nswapped_copies = ["Q"]'),
     "skill 'R'.swapped_copies", "not a skill learned before it"),
    (('task = "right_turn"', 'task = "strike"\nparams = { lead_in = 0.6 }'),
     "skill 'R'.params.lead_in", "walks with 'FORWARD LOCOMOTION', which is not learned"),
    (('task = "right_turn"', 'task = "strike"\nparams = { lead_in = 0.6, lead_light = 2.5 }'),
     "skill 'R'.params.lead_light", "walks with 'MOVE TO LIGHT', which is not learned"),
])
def test_every_mistake_names_file_skill_and_key(tmp_path, edit, field, words):
    old, new = edit
    assert old in GOOD
    path = write(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(InputError) as err:
        load_syllabus(path)
    assert err.value.source == str(path)
    assert err.value.field == field
    assert words in err.value.reason


def test_copies_name_earlier_skills_and_survive_the_round_trip(tmp_path):
    from esp.method.syllabus import syllabus_from_dict, syllabus_to_dict

    s = load_syllabus(write(tmp_path, GOOD.replace(
        'task = "right_turn"', 'task = "right_turn"\ncopies = ["F"]', 1)))
    assert [k.copies for k in s.skills] == [(), (), ("F",)]
    assert syllabus_from_dict(syllabus_to_dict(s), "again").skills == s.skills


def test_a_missing_file_lists_the_built_in_syllabi(tmp_path):
    with pytest.raises(InputError, match="built-in syllabi: .*turns"):
        load_syllabus(tmp_path / "nope.toml")


def test_the_paper_fight_or_flight_acts_only_through_attack_and_retreat():
    from esp.method.syllabus import syllabus_from_dict, syllabus_to_dict

    s = load_syllabus("paper")
    kept_off = [k.name for k in s.skills if not k.allow.muscle_sigmas]
    assert kept_off == ["FIGHT OR FLIGHT"]
    assert [k.name for k in s.skills if k.ceiling_check] == ["FIGHT OR FLIGHT"]
    assert syllabus_from_dict(syllabus_to_dict(s), "again").skills == s.skills
    # a run saved before the keys existed reads them as open and off
    saved = syllabus_to_dict(s)
    for skill in saved["skill"]:
        skill["allow"].pop("muscle_sigmas")
        skill.pop("ceiling_check", None)
    assert all(k.allow.muscle_sigmas for k in syllabus_from_dict(saved, "old").skills)
