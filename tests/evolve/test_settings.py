"""Evolution settings: TOML loading, clear errors, round trip, shaping schedule."""

import pytest

from esp.errors import InputError
from esp.evolve.settings import (
    EvolutionSettings,
    load_settings,
    settings_from_dict,
    settings_to_dict,
    with_overrides,
)


def write(tmp_path, text):
    path = tmp_path / "settings.toml"
    path.write_text(text)
    return path


def test_toml_file_sets_every_kind_of_option(tmp_path):
    path = write(tmp_path, """
population = 12
selection = "proportional"
target_fitness = 0.8
task_params = { duration = 2.0 }
[mutation]
add_node = 0.3
[[shaping]]
from_generation = 5
params = { duration = 4.0 }
""")
    s = load_settings(path)
    assert s.population == 12 and s.selection == "proportional"
    assert s.target_fitness == 0.8
    assert s.mutation.add_node == 0.3
    assert s.params_at(4) == {"duration": 2.0}
    assert s.params_at(5) == {"duration": 4.0}


def test_round_trip_through_dict_is_exact():
    s = settings_from_dict({"population": 9, "seed": 7, "target_fitness": 0.5,
                            "shaping": [{"from_generation": 2, "params": {"step": 0.1}}]})
    assert settings_from_dict(settings_to_dict(s)) == s


@pytest.mark.parametrize("text, field, reason", [
    ("populaton = 5", "populaton", "unknown setting"),
    ("population = 'ten'", "population", "expected an integer"),
    ("population = true", "population", "boolean"),
    ("population = 1", "population", "at least 2"),
    ("elite = 500", "elite", "[0, population)"),
    ("selection = 'tournament'", "selection", "must be one of"),
    ("crossover_rate = 1.5", "crossover_rate", "[0, 1]"),
    ("fresh_networks = -0.1", "fresh_networks", "[0, 1]"),
    ("fresh_networks = 0.6\nswitch_networks = 0.6", "switch_networks", "1 - fresh_networks"),
    ("switch_networks = 0.5\nsteering_networks = 0.6", "steering_networks",
     "1 - fresh_networks - switch_networks"),
    ("steering_side_min = 130.0\nsteering_side_max = 100.0", "steering_side_min",
     "0 < min <= max < 180"),
    ("approach_side_min = 0.0", "approach_side_min", "0 < min <= max < 180"),
    ("approach_side_min = 150.0\napproach_side_max = 180.0", "approach_side_min",
     "0 < min <= max < 180"),
    ("switch_eye_pitch_min = -60.0", "switch_eye_pitch_min", "or neither"),
    ("switch_eye_pitch_min = -30.0\nswitch_eye_pitch_max = -60.0", "switch_eye_pitch_min",
     "-90 <= min <= max <= 90"),
    ("switch_eye_side_min = 45.0", "switch_eye_side_min", "or neither"),
    ("switch_eye_side_min = 60.0\nswitch_eye_side_max = 200.0", "switch_eye_side_min",
     "0 <= min <= max <= 180"),
    ("switch_eye_side_min = 45.0\nswitch_eye_side_max = 60.0", "switch_eye_side_min",
     "need a pitch"),
    ("switch_level_min = 0.9\nswitch_level_max = 0.5", "switch_level_min",
     "0 <= min <= max <= 1"),
    ("steering_networks = 0.5\napproach_networks = 0.6", "approach_networks",
     "1 - fresh_networks - switch_networks - steering_networks"),
    ("target_fitness = nan", "target_fitness", "finite"),
    ("stall_generations = -1", "stall_generations", "0 (never) or more"),
    ("validation_draws = 0", "validation_draws", "[1, 50]"),
    ("choice_draws = 51", "choice_draws", "[1, 50]"),
    ("stall_generations = 5\nvary_angle = 30.0", "stall_generations", "do not compare"),
    ("stall_generations = 5\nvary_friction = 0.3", "stall_generations", "do not compare"),
    ("vary_friction = 1.5", "vary_friction", "[0, 1]"),
    ("[mutation]\nadd_nod = 0.1", "mutation.add_nod", "unknown mutation rate"),
    ("[mutation]\nadd_node = 2.0", "mutation.add_node", "probability"),
    ("[[shaping]]\nparams = {}", "shaping[0].from_generation", "missing"),
    ("[[shaping]]\nfrom_generation = 3\n[[shaping]]\nfrom_generation = 1",
     "shaping", "increase"),
])
def test_bad_settings_name_file_field_and_reason(tmp_path, text, field, reason):
    path = write(tmp_path, text)
    with pytest.raises(InputError) as err:
        load_settings(path)
    assert err.value.source == str(path)
    assert err.value.field == field
    assert reason in err.value.reason


def test_broken_toml_is_an_input_error(tmp_path):
    path = write(tmp_path, "population = [")
    with pytest.raises(InputError, match="not valid TOML"):
        load_settings(path)


def test_overrides_win_over_file_values(tmp_path):
    path = write(tmp_path, "population = 12\nseed = 3")
    s = with_overrides(load_settings(path), {"population": 20})
    assert (s.population, s.seed) == (20, 3)


def test_defaults_are_valid():
    s = EvolutionSettings()
    assert settings_from_dict(settings_to_dict(s)) == s


def test_validation_is_the_stage_variation_widened_by_the_validate_settings():
    varied = EvolutionSettings(vary_angle=36.0, vary_distance=0.3, vary_friction=0.1)
    assert varied.validation == (36.0, 0.3, 0.0, 0.1)
    # a check that asks for lights farther than training carries them (MOVE TO LIGHT)
    wider = EvolutionSettings(vary_angle=36.0, vary_distance=0.3, validate_distance=0.45,
                              validate_angle=10.0, validate_friction=0.25)
    assert wider.validation == (36.0, 0.45, 0.0, 0.25)
    fixed = EvolutionSettings(validate_angle=30.0, validate_distance=0.2)
    assert fixed.validation == (30.0, 0.2, 0.0, 0.0)
    assert not any(EvolutionSettings().validation)
