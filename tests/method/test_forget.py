"""`forget`: a finished creature cut back to the one a stage started from. The zoo's
paper runs hold every stage's champion beside the final creature, so each cut can be
checked gene for gene against the champion it must give back."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from esp.cli import main
from esp.errors import InputError
from esp.genome.codec import genome_to_dict, load_genome
from esp.method.forget import forget

ZOO = Path(__file__).resolve().parents[2] / "zoo"
# Collected runs whose stage files are each stage's own champion (zoo/paper-s2's first
# five are one start creature, so they are not).
RUNS = ["paper-s1", "paper-s3"]


def _stage_files(run: str) -> list[Path]:
    return sorted(p for p in (ZOO / run).glob("[0-9]*.json"))


@pytest.mark.parametrize("run", RUNS)
def test_forgetting_each_skill_gives_back_the_champion_of_the_stage_before(run):
    final = load_genome(ZOO / run / "final.json")
    files = _stage_files(run)
    names = [k.name for k in final.skills]
    for k in range(1, len(names)):
        # The gait peak is measured when STRIKE starts: gone with it and before.
        before = forget(final, names[k], clear_gait_peak=k <= names.index("STRIKE"))
        assert genome_to_dict(before) == genome_to_dict(load_genome(files[k - 1])), names[k]


def test_a_pandemonium_group_goes_with_a_forgotten_member():
    final = load_genome(ZOO / "paper-s1" / "final.json")
    before = forget(final, "RETREAT")
    assert len(before.brain) < len(final.brain)
    assert [k.name for k in before.skills] == [k.name for k in final.skills[:-2]]
    assert before.gait_peak == final.gait_peak
    assert ("ATTACK", "RETREAT") not in before.pandemonium


@pytest.mark.parametrize("skill, words", [("JUMP", "no skill 'JUMP'"),
                                          ("FORWARD LOCOMOTION", "first skill")])
def test_a_skill_that_cannot_be_forgotten_is_refused_by_name(skill, words):
    final = load_genome(ZOO / "paper-s1" / "final.json")
    with pytest.raises(InputError, match=words):
        forget(final, skill, "final.json")


def test_esp_forget_writes_the_earlier_creature_and_leaves_the_input(tmp_path, capsys):
    source = ZOO / "paper-s1" / "final.json"
    text = source.read_text()
    out = tmp_path / "before-strike.json"
    assert main(["forget", str(source), "STRIKE", "--out", str(out)]) == 0
    assert json.loads(out.read_text()) == json.loads(
        (ZOO / "paper-s1" / "05-move-to-light.json").read_text())
    assert source.read_text() == text
    assert "5 skills" in capsys.readouterr().out


def test_esp_forget_refuses_to_overwrite_its_input(tmp_path, capsys):
    copy = tmp_path / "final.json"
    copy.write_text((ZOO / "paper-s1" / "final.json").read_text())
    assert main(["forget", str(copy), "STRIKE", "--out", str(copy)]) == 2
    assert "out" in capsys.readouterr().err
    assert copy.read_text() == (ZOO / "paper-s1" / "final.json").read_text()
