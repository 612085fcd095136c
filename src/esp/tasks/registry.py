"""The task registry: every fitness task by name (paper section 4: one task per skill).

A task turns its parameters into scenarios (a scene, a duration, a start pose), and
rollouts of those scenarios into one fitness. Tasks register with `@register_task`;
tests run over the whole registry, so a new task is tested the day it is added.
"""

from __future__ import annotations

import dataclasses
import math
from abc import ABC, abstractmethod
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from esp.errors import InputError
from esp.sim.rollout import Arrival, Facing
from esp.sim.world import Scene


@dataclass(frozen=True, kw_only=True)
class Scenario:
    """One test of a task: the scene, how long to run, and where the light goes.

    settle: seconds the creature runs before measurement starts (it lands and
      stops bouncing; nothing it gains then counts). duration: measured seconds.
    light_paths: per light, (time s, position) waypoints, linearly interpolated.
    impact_ratio: a measured step whose creature-ground force (the floor's and any
      disc's) reaches this many body weights is a ground impact
      (RolloutResult.impact_step); 0 detects none.
    facing: lay the scene out again from the creature's locomotion heading when
      measurement starts (esp.sim.rollout.Facing; the light tasks set it).
    settle_drive: brain node id -> value held while settling in place of what the
      caller drives, which runs free until measurement starts (STRIKE's lead-in: a walk
      with one skill, twins included, before the measured skill or the twin's hold).
    settle_until: end settling early on arriving at a light (esp.sim.rollout.Arrival;
      STRIKE's walk to its light): measurement starts there, for `duration`.
    """

    name: str
    scene: Scene
    duration: float
    settle: float = 1.0
    light_paths: tuple[tuple[tuple[float, tuple[float, float, float]], ...], ...] = ()
    info: Mapping[str, float] = field(default_factory=dict)
    impact_ratio: float = 0.0
    facing: Facing | None = None
    settle_drive: Mapping[int, float] | None = None
    settle_until: Arrival | None = None


def training_frictions(spread: float, floors: int = 3) -> tuple[float, ...]:
    """Floor friction coefficients a body skill trains on: 1, and with a spread s > 0
    also `floors` - 1 more, spaced evenly in ratio from 1 / (1 + s) to 1 + s (3 floors:
    1 / (1 + s) and 1 + s, a slipperier and a grippier one). A floor count of 5 adds
    (1 + s)^(+-1/2): a skill whose way of turning flips from one floor to the next (seed
    3's RIGHT TURN turned the other way on held-out floors 0.6 and 1.25) has more
    chances to show it in training."""
    if spread <= 0:
        return (1.0,)
    if floors < 3 or floors % 2 == 0:
        raise ValueError(f"floors must be an odd number of at least 3, not {floors}")
    half = floors // 2
    ratios = [(1.0 + spread) ** (k / half) for k in range(-half, half + 1) if k != 0]
    return (1.0, *(round(r, 3) for r in ratios))


def flat_ground(params) -> list[Scenario]:
    """The scenarios of a task on empty flat ground: `params.duration` measured seconds
    after `params.settle`, on each floor of training_frictions(params.friction_spread,
    params.floors)
    (one floor, friction 1, for a task without that parameter). A gait tuned to a single
    floor is a brittle skill: held-out tests use other floors (esp.method.assess)."""
    spread = float(getattr(params, "friction_spread", 0.0))
    floors = int(getattr(params, "floors", 3))
    return [Scenario(name="flat" if friction == 1.0 else f"floor friction {friction:g}",
                     scene=Scene(floor_friction=friction), duration=params.duration,
                     settle=params.settle)
            for friction in training_frictions(spread, floors)]


class Task(ABC):
    """A fitness task. Subclasses set `name` and `Params` (a frozen kw_only dataclass
    whose fields, with units in its docstring, are the task's parameters)."""

    name: ClassVar[str]
    Params: ClassVar[type]
    # Twin rollouts (esp.tasks.twins) each scenario also gets, passed to `score`.
    twins: ClassVar[tuple[str, ...]] = ()
    # The task that is this one's mirror image (left_turn / right_turn): a stage that
    # uses skills of both gets its new eyes in mirrored pairs (esp.genome.mutate).
    mirror: ClassVar[str | None] = None

    def parse_params(self, values: Mapping[str, Any], source: str = "<task params>"):
        """Params from a plain mapping, with a clear error for unknown or bad values."""
        known = {f.name: f for f in dataclasses.fields(self.Params)}
        for key, value in values.items():
            if key not in known:
                raise InputError(source, key, f"unknown parameter of task '{self.name}' "
                                 f"(known: {', '.join(sorted(known))})")
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise InputError(source, key, f"must be a number, got {value!r}")
            if not math.isfinite(value):
                raise InputError(source, key, "must be finite")
        params = self.Params(**values)
        for name in known:
            if getattr(params, name) < 0:
                raise InputError(source, name, "must not be negative")
        floors = getattr(params, "floors", 3)
        if floors != int(floors) or floors < 3 or int(floors) % 2 == 0:
            raise InputError(source, "floors", f"must be an odd whole number of at least 3, "
                             f"got {floors!r}")
        directions = getattr(params, "directions", 4)
        if directions != int(directions) or directions < 1:
            raise InputError(source, "directions", f"must be a whole number of at least 1, "
                             f"got {directions!r}")
        return params

    @abstractmethod
    def scenarios(self, params, rng: np.random.Generator) -> Sequence[Scenario]:
        """The scenarios one evaluation runs (all share one scene layout)."""

    def adapt(self, params, scenarios: Sequence[Scenario], genome, plan) -> Sequence[Scenario]:
        """The scenarios for this creature (e.g. the light placed relative to its
        locomotion direction, esp.tasks.light); unchanged unless a task says otherwise."""
        return scenarios

    def needs_twins(self, params, scenario: Scenario, result) -> bool:
        """Whether this rollout could score at all once its twins are subtracted; a task
        may say no (e.g. a creature that did not even move) and save the twin rollouts,
        and `score` then gets no twins and must score it as nothing."""
        return True

    @abstractmethod
    def score(self, params, scenario: Scenario, result, built, twins: Mapping | None = None
              ) -> tuple[float, dict]:
        """Score of one scenario's rollout, and figures worth recording. `twins` maps each
        twin the task asked for (see esp.tasks.twins) to its rollout."""

    def combine(self, params, scores: Sequence[float]) -> float:
        """One fitness from the scenario scores; the mean unless a task says otherwise."""
        return float(np.mean(scores)) if len(scores) else 0.0


_TASKS: dict[str, Task] = {}


def register_task(cls: type[Task]) -> type[Task]:
    """Class decorator adding a task to the registry under its `name`."""
    if cls.name in _TASKS:
        raise ValueError(f"task '{cls.name}' registered twice")
    _TASKS[cls.name] = cls()
    return cls


_ENTRY_POINTS_LOADED = False


def _load_builtin() -> None:
    # Imported for their registration side effect.
    from esp.tasks import fight, light, locomotion, strike, turning  # noqa: F401

    global _ENTRY_POINTS_LOADED
    if not _ENTRY_POINTS_LOADED:
        _ENTRY_POINTS_LOADED = True
        from importlib.metadata import entry_points

        # Installed packages add tasks through the `esp.tasks` entry point group.
        for ep in entry_points(group="esp.tasks"):
            ep.load()


def load_plugins(modules: Sequence[str], source: str = "--plugin") -> None:
    """Import user modules that register tasks with `register_task` (importing twice is
    harmless: Python imports a module once)."""
    import importlib

    for name in modules:
        try:
            importlib.import_module(name)
        except ImportError as err:
            raise InputError(source, name, f"cannot import plugin module: {err}") from None


def get_task(name: str, source: str = "<argument>") -> Task:
    _load_builtin()
    if name not in _TASKS:
        known = ", ".join(task_names())
        raise InputError(source, "task", f"unknown task '{name}' (known: {known})")
    return _TASKS[name]


def task_names() -> list[str]:
    _load_builtin()
    return sorted(_TASKS)


def body_weight(built) -> float:
    """The creature's weight, N."""
    gravity = float(np.linalg.norm(built.model.opt.gravity))
    return float(built.model.body_subtreemass[built.root_body]) * gravity


def press_scale(result, built, max_press: float) -> tuple[float, float]:
    """(score factor, peak) of a gait task's `max_press` cap: peak is the hardest floor
    force over 50 ms while measured, in body weights; the factor is min(1, max_press /
    peak), or 1 with no cap (max_press 0). A softer gait keeps its score, so a blow can
    later stand out from its steps (ATTACK's impact level sits above them)."""
    peak = float(result.max_floor_force) / body_weight(built)
    if max_press > 0 and peak > max_press:
        return max_press / peak, peak
    return 1.0, peak
