"""Evolution settings (paper section 2.1): population, selection, variation, shaping.

One frozen dataclass declares every option once. TOML loading, the JSON copy saved with
each run, and the `esp evolve` command-line flags are all derived from its fields, so a
new option is one new field (with its help text in the field metadata).
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Mapping
from dataclasses import MISSING, dataclass, field, fields
from pathlib import Path
from typing import Any

from esp.errors import InputError
from esp.genome.mutate import MutationRates

SELECTIONS = ("rank", "proportional")
EXECUTORS = ("process", "serial", "ray")
# Shares of a seeded generation 0 given a ready-made network instead of a mutation, in
# the order they are laid out from the end of the generation (esp.evolve.population).
SEEDED_NETWORKS = ("fresh_networks", "switch_networks", "steering_networks",
                   "approach_networks")
# Options that decide only where and how fast evaluations run, never the results: a run
# may be resumed with other values.
RUNTIME_ONLY = frozenset({"workers", "executor", "address"})


def _opt(default: Any, help: str, **kw: Any) -> Any:
    # The help text lives next to the field so docs, TOML errors and CLI flags share it.
    if callable(default) and not isinstance(default, int | float | str | bool):
        return field(default_factory=default, metadata={"help": help, **kw})
    return field(default=default, metadata={"help": help, **kw})


@dataclass(frozen=True, kw_only=True)
class ShapingStage:
    """From generation `from_generation` on, evaluate with the task parameters updated by
    `params` (later stages override earlier ones; the base is EvolutionSettings.task_params).
    """

    from_generation: int
    params: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True, kw_only=True)
class EvolutionSettings:
    """Everything that decides the results of one evolution; see each field's help text
    (units included). The RUNTIME_ONLY options (workers, executor, address) never change
    results, only speed."""

    task: str = _opt("forward", "registered task to evolve for (see esp.tasks.registry)",
                     cli=True)
    task_params: Mapping[str, Any] = _opt(dict, "task parameters (task defaults if omitted)")
    population: int = _opt(100, "individuals per generation", cli=True)
    generations: int = _opt(60, "generations to run, generation 0 included", cli=True)
    elite: int = _opt(3, "best individuals copied unchanged into the next generation", cli=True)
    initial_factor: int = _opt(
        1, "generation 0 holds population x this many random creatures", cli=True)
    fresh_networks: float = _opt(
        0.0, "of a generation 0 grown from seed genomes (a later ESP stage), the fraction "
        "that is a seed given a random network of new nodes driving every muscle "
        "(esp.genome.random.random_skill_network) instead of a mutant of it", cli=True)
    switch_networks: float = _opt(
        0.0, "of a generation 0 grown from seed genomes for a stage that uses two skills, "
        "the fraction that is a seed given a random switch between them (an eye, a "
        "threshold, maybe a latch; esp.genome.switch) instead of a mutant of it", cli=True)
    switch_eye_pitch_min: float | None = _opt(
        None, "degrees above the horizontal (negative: below): a switch network's new eye "
        "looks at least this far up, at a random heading (default: any direction; "
        "esp.genome.switch)", cli=True)
    switch_eye_pitch_max: float | None = _opt(
        None, "degrees: ... and at most this far (set both or neither)", cli=True)
    switch_eye_side_min: float | None = _opt(
        None, "degrees: with switch_eye_pitch_min/_max, a switch network has two new eyes "
        "at that pitch, at least this far either side of the locomotion heading, and "
        "switches when either reads over its level (default: one eye at a random "
        "heading)", cli=True)
    switch_eye_side_max: float | None = _opt(
        None, "degrees: ... and at most this far (set both or neither)", cli=True)
    switch_level_min: float = _opt(
        0.05, "a switch network's threshold on its eye is at least this", cli=True)
    switch_level_max: float = _opt(
        0.95, "... and at most this (drawn between the two)", cli=True)
    switch_latched: float = _opt(
        0.5, "the chance that a switch network latches (holds its eye's first reading "
        "over the level from then on)", cli=True)
    switch_to_second: float = _opt(
        0.5, "the chance that a switch network runs the first skill the stage uses until "
        "its eye reads over the level, then the second (else the other way round)",
        cli=True)
    steering_networks: float = _opt(
        0.0, "of a generation 0 grown from seed genomes for a stage that uses two skills "
        "and may grow eyes, the fraction that is a seed given a random steering network "
        "between them (two mirrored eyes, each side's brighter reading over a threshold "
        "into one skill; esp.genome.steer) instead of a mutant of it", cli=True)
    steering_side_min: float = _opt(
        30.0, "degrees: a steering network's two eyes look at least this far either side "
        "of the locomotion heading (over 90: behind the creature)", cli=True)
    steering_side_max: float = _opt(
        120.0, "degrees: ... and at most this far (drawn between the two)", cli=True)
    approach_networks: float = _opt(
        0.0, "of a generation 0 grown from seed genomes for a stage that uses two skills "
        "and may grow eyes, the fraction that is a seed given a random approach network "
        "(two mirrored eyes; the first skill runs while the light is off to one side or "
        "out of sight, the second otherwise; esp.genome.approach) instead of a mutant of "
        "it", cli=True)
    approach_side_min: float = _opt(
        15.0, "degrees: an approach network's two eyes look at least this far either side "
        "of the locomotion heading (over 90: behind the creature, for walking away)",
        cli=True)
    approach_side_max: float = _opt(
        60.0, "degrees: ... and at most this far (drawn between the two)", cli=True)
    vary_angle: float = _opt(
        0.0, "degrees: every generation turns each training scene's lights and targets "
        "about the creature's start by its own angle drawn from [-this, +this], the same "
        "for every individual of the generation (esp.tasks.variation)", cli=True)
    vary_distance: float = _opt(
        0.0, "every generation carries each training scene's lights and targets out or in "
        "by its own factor drawn from [1 - this, 1 + this] (esp.tasks.variation)", cli=True)
    vary_lead_in: float = _opt(
        0.0, "seconds: every generation makes each training scene's lead-in walk (STRIKE's "
        "or a turn's lead_in) longer by its own draw from [0, this] (esp.tasks.variation)",
        cli=True)
    vary_friction: float = _opt(
        0.0, "every generation multiplies each training scene's floor friction by its own "
        "factor drawn from [1 / (1 + this), 1 + this], even in ratio (esp.tasks.variation)",
        cli=True)
    validate_angle: float = _opt(
        0.0, "degrees: a stage whose scenes are not varied picks its champion the way a "
        "varied stage does, of the last generation's five best the best mean over the "
        "task's own scenes and two draws turned by up to this (esp.evolve.loop._validated); "
        "a varied stage's draws turn by the larger of this and vary_angle", cli=True)
    validate_distance: float = _opt(
        0.0, "the validation draws also carry lights and targets by a factor from "
        "[1 - this, 1 + this] (a varied stage's: the larger of this and vary_distance)",
        cli=True)
    validate_friction: float = _opt(
        0.0, "the validation draws (the champion pick and which attempt goes on) also "
        "multiply each floor's friction by a factor (1 + this)^u, u drawn from [-1, 1]; "
        "the stage's own floors stay as they are (a turn fitted to three floors does "
        "not win by that alone)", cli=True)
    validation_draws: int = _opt(
        3, "scene sets each champion candidate is scored on when a pick is validated: the "
        "task's own and this many - 1 fresh draws (esp.evolve.loop._validated)", cli=True)
    choice_draws: int = _opt(
        6, "fresh draws of the validation variation, besides the task's own scenes, in "
        "the set an ESP skill's attempts are compared on and its hall-of-fame candidates "
        "are scored on (esp.method.attempts)", cli=True)
    selection: str = _opt("rank", "parent selection: 'rank' or 'proportional'", cli=True)
    survivors: float = _opt(
        0.25, "fraction of each generation, best first, that may become parents", cli=True)
    crossover_rate: float = _opt(0.2, "probability an offspring comes from crossover", cli=True)
    graft_rate: float = _opt(0.1, "probability an offspring comes from grafting", cli=True)
    mutation: MutationRates = _opt(MutationRates, "mutation rates (see esp.genome.mutate)")
    seed: int = _opt(0, "run seed; same seed and settings give identical results", cli=True)
    workers: int | None = _opt(None, "evaluation worker processes (default: all cores)",
                               cli=True)
    executor: str = _opt("process", "where evaluations run: 'process' (local worker "
                         "processes, serial for one worker), 'serial' or 'ray'", cli=True)
    address: str | None = _opt(None, "Ray cluster to join, HOST:PORT (executor 'ray'; "
                               "default: RAY_ADDRESS, else a local Ray instance)", cli=True)
    target_fitness: float | None = _opt(
        None, "stop early once the best fitness reaches this (default: never); under "
        "scenario variation once the validated champion does too", cli=True)
    stall_generations: int = _opt(
        0, "end the stage early once its best fitness under the final task parameters "
        "has not risen for this many generations (0: never; not with scenario variation); "
        "an ESP stage with attempts left then starts its next attempt", cli=True)
    shaping: tuple[ShapingStage, ...] = _opt(
        tuple, "fitness schedule: task parameter overrides from a generation on")

    def params_at(self, generation: int) -> dict[str, Any]:
        """Task parameters in force at `generation` (base params plus shaping overrides)."""
        params = dict(self.task_params)
        for stage in sorted(self.shaping, key=lambda s: s.from_generation):
            if stage.from_generation <= generation:
                params.update(stage.params)
        return params

    @property
    def variation(self) -> tuple[float, float, float, float]:
        """(vary_angle, vary_distance, vary_lead_in, vary_friction): what
        EvalRequest.variation takes."""
        return (self.vary_angle, self.vary_distance, self.vary_lead_in, self.vary_friction)

    @property
    def validation(self) -> tuple[float, float, float, float]:
        """The variation a finished stage's champion is picked on: the stage's own when
        it is varied, else (validate_angle, validate_distance, 0, 0); its lights and
        targets turned and carried by at least validate_angle and validate_distance, its
        floors' friction varied by at least validate_friction (a check wider than
        training, as held-out scenes are: MOVE TO LIGHT's held-out lights lie 1.4 times
        as far); zeros: no pick, the last generation's best is the champion."""
        angle, distance, lead_in, friction = (
            self.variation if any(self.variation) else (0.0, 0.0, 0.0, 0.0))
        return (max(angle, self.validate_angle), max(distance, self.validate_distance),
                lead_in, max(friction, self.validate_friction))


def option_fields() -> list:
    """The fields exposed as command-line flags (scalar options)."""
    return [f for f in fields(EvolutionSettings) if f.metadata.get("cli")]


def settings_to_dict(settings: EvolutionSettings) -> dict[str, Any]:
    """A JSON/TOML-able dict; None values are left out (TOML has no null)."""
    out: dict[str, Any] = {}
    for f in fields(EvolutionSettings):
        value = getattr(settings, f.name)
        if value is None:
            continue
        if f.name == "mutation":
            value = {m.name: getattr(value, m.name) for m in fields(value)}
        elif f.name == "shaping":
            value = [{"from_generation": s.from_generation, "params": dict(s.params)}
                     for s in value]
        elif f.name == "task_params":
            value = dict(value)
        out[f.name] = value
    return out


def settings_from_dict(data: Mapping[str, Any], source: str = "<settings>") -> EvolutionSettings:
    """Validate a dict (from TOML, JSON or the CLI) into settings; InputError on any mistake."""
    if not isinstance(data, Mapping):
        raise InputError(source, "", "settings must be a table")
    known = {f.name: f for f in fields(EvolutionSettings)}
    values: dict[str, Any] = {}
    for key, value in data.items():
        if key not in known:
            raise InputError(source, key, f"unknown setting (known: {', '.join(known)})")
        if key == "mutation":
            values[key] = _mutation(value, source)
        elif key == "shaping":
            values[key] = _shaping(value, source)
        elif key == "task_params":
            values[key] = _table(value, source, key)
        else:
            values[key] = _scalar(known[key], value, source)
    settings = EvolutionSettings(**values)
    _check(settings, source)
    return settings


def load_settings(path: str | Path, overrides: Mapping[str, Any] | None = None
                  ) -> EvolutionSettings:
    """Settings from a TOML file, with `overrides` (e.g. CLI flags) taking precedence."""
    path = Path(path)
    source = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise InputError(source, "", f"cannot read settings file: {err.strerror}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise InputError(source, "", f"not valid TOML: {err}") from None
    data.update(overrides or {})
    return settings_from_dict(data, source)


def with_overrides(settings: EvolutionSettings, overrides: Mapping[str, Any],
                   source: str = "<argument>") -> EvolutionSettings:
    """A copy of `settings` with validated overrides applied."""
    merged = settings_to_dict(settings)
    merged.update(overrides)
    return settings_from_dict(merged, source)


def _scalar(f, value: Any, source: str) -> Any:
    kind = f.type.replace(" | None", "")
    if value is None and "None" in f.type:
        return None
    # bool is an int subclass in Python; a boolean never means a count here.
    if isinstance(value, bool):
        raise InputError(source, f.name, f"expected {kind}, got a boolean")
    if kind == "int":
        if isinstance(value, float) and value.is_integer():
            value = int(value)
        if not isinstance(value, int):
            raise InputError(source, f.name, f"expected an integer, got {value!r}")
        return value
    if kind == "float":
        if not isinstance(value, int | float):
            raise InputError(source, f.name, f"expected a number, got {value!r}")
        if not math.isfinite(value):
            raise InputError(source, f.name, "must be a finite number")
        return float(value)
    if kind == "str":
        if not isinstance(value, str):
            raise InputError(source, f.name, f"expected a string, got {value!r}")
        return value
    raise InputError(source, f.name, f"unsupported value {value!r}")


def _table(value: Any, source: str, name: str) -> dict[str, Any]:
    if not isinstance(value, Mapping):
        raise InputError(source, name, "expected a table")
    for key, item in value.items():
        if isinstance(item, float) and not math.isfinite(item):
            raise InputError(source, f"{name}.{key}", "must be a finite number")
    return dict(value)


def _mutation(value: Any, source: str) -> MutationRates:
    table = _table(value, source, "mutation")
    known = {f.name: f for f in fields(MutationRates)}
    out: dict[str, Any] = {}
    for key, item in table.items():
        if key not in known:
            raise InputError(source, f"mutation.{key}",
                             f"unknown mutation rate (known: {', '.join(known)})")
        default = known[key].default
        if isinstance(item, bool) or not isinstance(item, int | float):
            raise InputError(source, f"mutation.{key}", f"expected a number, got {item!r}")
        if not math.isfinite(item) or item < 0:
            raise InputError(source, f"mutation.{key}", "must be a finite number >= 0")
        # Every rate is a probability except `scale` (a fraction of a parameter's range).
        if key != "scale" and item > 1:
            raise InputError(source, f"mutation.{key}", f"a probability must be <= 1, got {item}")
        out[key] = int(item) if isinstance(default, int) and float(item).is_integer() \
            else float(item)
    try:
        return MutationRates(**out)
    except (TypeError, ValueError) as err:
        raise InputError(source, "mutation", str(err)) from None


def _shaping(value: Any, source: str) -> tuple[ShapingStage, ...]:
    if not isinstance(value, list):
        raise InputError(source, "shaping", "expected an array of tables ([[shaping]])")
    stages = []
    for i, item in enumerate(value):
        where = f"shaping[{i}]"
        if not isinstance(item, Mapping):
            raise InputError(source, where, "expected a table")
        extra = set(item) - {"from_generation", "params"}
        if extra:
            raise InputError(source, f"{where}.{sorted(extra)[0]}",
                             "unknown key (known: from_generation, params)")
        start = item.get("from_generation", MISSING)
        if start is MISSING:
            raise InputError(source, f"{where}.from_generation", "missing")
        if isinstance(start, bool) or not isinstance(start, int) or start < 0:
            raise InputError(source, f"{where}.from_generation", "must be an integer >= 0")
        params = _table(item.get("params", {}), source, f"{where}.params")
        stages.append(ShapingStage(from_generation=start, params=params))
    starts = [s.from_generation for s in stages]
    if starts != sorted(set(starts)):
        raise InputError(source, "shaping", "from_generation values must increase strictly")
    return tuple(stages)


def _check(s: EvolutionSettings, source: str) -> None:
    def bad(name: str, reason: str) -> None:
        raise InputError(source, name, reason)

    if not s.task:
        bad("task", "must name a task")
    if s.population < 2:
        bad("population", f"must be at least 2, got {s.population}")
    if s.generations < 1:
        bad("generations", f"must be at least 1, got {s.generations}")
    if not 0 <= s.elite < s.population:
        bad("elite", f"must be in [0, population), got {s.elite}")
    if s.selection not in SELECTIONS:
        bad("selection", f"must be one of {', '.join(SELECTIONS)}, got {s.selection!r}")
    if not 1 <= s.initial_factor <= 100:
        bad("initial_factor", f"must be in [1, 100], got {s.initial_factor}")
    taken = 0.0
    for name in SEEDED_NETWORKS:
        share = getattr(s, name)
        if not 0.0 <= share <= 1.0 - taken:
            others = " - ".join(("1",) + SEEDED_NETWORKS[:SEEDED_NETWORKS.index(name)])
            bad(name, f"must be in [0, {others}], got {share}")
        taken += share
    if not 0.0 < s.steering_side_min <= s.steering_side_max < 180.0:
        bad("steering_side_min", "steering_side_min and steering_side_max must satisfy "
            f"0 < min <= max < 180, got {s.steering_side_min} and {s.steering_side_max}")
    if not 0.0 < s.approach_side_min <= s.approach_side_max < 180.0:
        bad("approach_side_min", "approach_side_min and approach_side_max must satisfy "
            f"0 < min <= max < 180, got {s.approach_side_min} and {s.approach_side_max}")
    pitch = (s.switch_eye_pitch_min, s.switch_eye_pitch_max)
    if (pitch[0] is None) != (pitch[1] is None) or (
            pitch[0] is not None and not -90.0 <= pitch[0] <= pitch[1] <= 90.0):
        bad("switch_eye_pitch_min", "switch_eye_pitch_min and switch_eye_pitch_max must "
            f"both be set, with -90 <= min <= max <= 90, or neither; got {pitch[0]} and "
            f"{pitch[1]}")
    sides = (s.switch_eye_side_min, s.switch_eye_side_max)
    if (sides[0] is None) != (sides[1] is None) or (
            sides[0] is not None and not 0.0 <= sides[0] <= sides[1] <= 180.0):
        bad("switch_eye_side_min", "switch_eye_side_min and switch_eye_side_max must "
            f"both be set, with 0 <= min <= max <= 180, or neither; got {sides[0]} and "
            f"{sides[1]}")
    if sides[0] is not None and pitch[0] is None:
        bad("switch_eye_side_min", "a switch network's two eyes need a pitch: set "
            "switch_eye_pitch_min and switch_eye_pitch_max too")
    if not 0.0 <= s.switch_level_min <= s.switch_level_max <= 1.0:
        bad("switch_level_min", "switch_level_min and switch_level_max must satisfy "
            f"0 <= min <= max <= 1, got {s.switch_level_min} and {s.switch_level_max}")
    for name in ("switch_latched", "switch_to_second"):
        if not 0.0 <= getattr(s, name) <= 1.0:
            bad(name, f"must be a chance in [0, 1], got {getattr(s, name)}")
    if s.stall_generations < 0:
        bad("stall_generations", f"must be 0 (never) or more, got {s.stall_generations}")
    if s.stall_generations and any(s.variation):
        # Each varied generation's best met its own draw: one lucky draw would stall it.
        bad("stall_generations", "cannot be used with vary_angle, vary_distance, "
            "vary_lead_in or vary_friction: each generation's best is scored on scenes of "
            "its own, so the bests of two generations do not compare")
    if not 0.0 <= s.vary_angle <= 180.0:
        bad("vary_angle", f"must be in [0, 180] degrees, got {s.vary_angle}")
    if not 0.0 <= s.vary_distance < 1.0:
        bad("vary_distance", f"must be in [0, 1), got {s.vary_distance}")
    if not 0.0 <= s.validate_angle <= 180.0:
        bad("validate_angle", f"must be in [0, 180] degrees, got {s.validate_angle}")
    if not 0.0 <= s.validate_distance < 1.0:
        bad("validate_distance", f"must be in [0, 1), got {s.validate_distance}")
    for name in ("vary_friction", "validate_friction"):
        if not 0.0 <= getattr(s, name) <= 1.0:
            bad(name, f"must be in [0, 1], got {getattr(s, name)}")
    for name in ("validation_draws", "choice_draws"):
        if not 1 <= getattr(s, name) <= 50:
            bad(name, f"must be in [1, 50], got {getattr(s, name)}")
    if not 0.0 <= s.vary_lead_in <= 60.0:
        bad("vary_lead_in", f"must be in [0, 60] seconds, got {s.vary_lead_in}")
    if not 0.0 < s.survivors <= 1.0:
        bad("survivors", f"must be in (0, 1], got {s.survivors}")
    for name in ("crossover_rate", "graft_rate"):
        if not 0.0 <= getattr(s, name) <= 1.0:
            bad(name, f"must be in [0, 1], got {getattr(s, name)}")
    if s.crossover_rate + s.graft_rate > 1.0:
        bad("graft_rate", "crossover_rate + graft_rate must not exceed 1")
    if not 0 <= s.seed < 2**63:
        bad("seed", f"must be in [0, 2^63), got {s.seed}")
    if s.workers is not None and s.workers < 1:
        bad("workers", f"must be at least 1, got {s.workers}")
    if s.executor not in EXECUTORS:
        bad("executor", f"must be one of {', '.join(EXECUTORS)}, got {s.executor!r}")
    if s.address is not None and s.executor != "ray":
        bad("address", "is only used with executor = 'ray'")
