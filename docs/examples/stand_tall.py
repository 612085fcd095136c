"""An example skill plugin (docs/tutorial-new-skill.md): STAND TALL rewards raising the
creature's centre of mass above where its muscle-slack twin rests."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from esp.sim.world import Scene
from esp.tasks.registry import Scenario, Task, register_task


@dataclass(frozen=True, kw_only=True)
class StandTallParams:
    """duration: measured seconds. settle: seconds before measurement. height: rise of
    the centre of mass, in m, that earns full marks."""

    duration: float = 5.0
    settle: float = 1.0
    height: float = 0.2


@register_task
class StandTall(Task):
    name = "stand_tall"
    Params = StandTallParams
    twins = ("slack",)

    def scenarios(self, params, rng: np.random.Generator):
        return [Scenario(name="flat", scene=Scene(), duration=params.duration,
                         settle=params.settle)]

    def score(self, params, scenario, result, built, twins=None):
        measured = result.times >= scenario.settle
        mean_height = float(result.com[measured, 2].mean())
        rest = float(twins["slack"].com[measured, 2].mean())
        rise = max(0.0, mean_height - rest)
        return min(1.0, rise / params.height), {"rise": rise}
