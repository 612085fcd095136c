"""The plain-Python reference brain (paper sections 2.3, 3.2 and 3.3).

A `ReferenceBrain` is the stateful instance of a stateless `BrainSpec`. One `step` is one
brain step, in this order:
1. synchronous update: every node but the immediate ones (sigma, gate) is computed by
   the formula in esp.brain.nodes from the previous step's outputs; sensor nodes output
   the current sensor reading (0 when unbound);
2. drive overrides of those nodes: listed rows are held at their value (clipped to
   [0, 1]);
3. immediate nodes, in `spec.immediate_rows` order, from this step's outputs; a driven
   one is then held at its value; after a pandemonium group's last member, the member
   whose sigma output is highest keeps it and every other member's becomes 0 (ties go to
   the member listed first; all 0: nobody wins, winner -1), before anything reads them.
Muscle (effector) node outputs are the actuator controls.

The native loop (esp/sim/native/loop.c) does the same in the same operation order and
must stay bit-identical to this module; tests compare the two.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from esp.brain.compile import BrainSpec
from esp.brain.nodes import NODE_TYPES, NodeState, clip

_BY_CODE = {t.code: t for t in NODE_TYPES.values()}
_SENSOR_CODES = {t.code for t in NODE_TYPES.values() if t.sensor}


class ReferenceBrain:
    """Brain state plus the step function. `timestep` is the physics timestep in s."""

    def __init__(self, spec: BrainSpec, timestep: float):
        self.spec = spec
        self.timestep = float(timestep)
        self._types = [_BY_CODE[int(c)] for c in spec.types]
        self._params = [
            {name: float(spec.params[i, k]) for k, name in enumerate(t.params)}
            for i, t in enumerate(self._types)
        ]
        self._inputs = [
            [int(r) for r in spec.input_index[spec.input_start[i] : spec.input_start[i + 1]]]
            for i in range(spec.n_nodes)
        ]
        self._groups = [
            [int(r) for r in spec.group_member[spec.group_start[g] : spec.group_start[g + 1]]]
            for g in range(spec.n_groups)
        ]
        clock = spec.clock_sigma if spec.clock_sigma is not None else ()
        self._restarts = {int(r): [i for i, c in enumerate(clock) if int(c) == int(r)]
                          for r in (spec.restart_sigmas if spec.restart_sigmas is not None
                                    else ())}
        self.reset()

    def reset(self) -> None:
        n = self.spec.n_nodes
        self.outputs: list[float] = [0.0] * n
        self.states = [NodeState() for _ in range(n)]
        self.winners: list[int] = [-1] * self.spec.n_groups
        self.clock_origin: list[int] = [0] * n
        # a restarting sigma node counts as on before the first step: one driven from
        # the start keeps the rollout's clock
        self.sigma_on: dict[int, bool] = dict.fromkeys(self._restarts, True)

    def step(
        self,
        step_index: int,
        muscle_signals: Sequence[float],
        receptor_signals: Sequence[float],
        overrides: Mapping[int, float] | None = None,
    ) -> list[float]:
        """Advance one brain step at time step_index * timestep; returns all outputs.

        muscle_signals[j] / receptor_signals[k]: the current sensor readings in plan order.
        overrides: row -> held value.
        """
        spec = self.spec
        t = step_index * self.timestep
        origin = self.clock_origin
        prev = self.outputs
        new = [0.0] * spec.n_nodes
        for i, ntype in enumerate(self._types):
            if ntype.immediate:
                continue
            if ntype.code in _SENSOR_CODES:
                b = int(spec.sensor_index[i])
                src = muscle_signals if ntype.name == "muscle_length" else receptor_signals
                new[i] = float(src[b]) if b >= 0 else 0.0
                continue
            x = tuple(prev[r] if r >= 0 else 0.0 for r in self._inputs[i])
            new[i] = ntype.evaluate(x, self._params[i], self.states[i],
                                    (step_index - origin[i]) * self.timestep, self.timestep)
        overrides = overrides or {}
        for row, value in overrides.items():
            if not self._types[row].immediate:
                new[row] = clip(float(value))
        after, groups = spec.immediate_after, spec.immediate_groups
        for k, i in enumerate(spec.immediate_rows):
            i = int(i)
            x = tuple(new[r] if r >= 0 else 0.0 for r in self._inputs[i])
            new[i] = self._types[i].evaluate(x, self._params[i], self.states[i], t,
                                             self.timestep)
            if i in overrides:
                new[i] = clip(float(overrides[i]))
            for g in groups[after[k]:after[k + 1]]:
                self._settle(int(g), new)
        m = len(spec.immediate_rows)
        for g in groups[after[m]:after[m + 1]]:
            self._settle(int(g), new)
        self._restart(step_index, new)
        self.outputs = new
        return new

    def _restart(self, step_index: int, new: list[float]) -> None:
        """Takeover restarts (step 4 of the module docstring)."""
        for row, rows in self._restarts.items():
            on = new[row] > 0.0
            if on and not self.sigma_on[row]:
                for i in rows:
                    self.clock_origin[i] = step_index + 1
                    self.states[i] = NodeState()
            self.sigma_on[row] = on

    def _settle(self, g: int, new: list[float]) -> None:
        """Pandemonium in group g: the most active member alone keeps its output."""
        members = self._groups[g]
        best, best_value = -1, 0.0
        for pos, row in enumerate(members):
            # strict > : ties keep the member listed first; all-zero leaves no winner
            if row >= 0 and new[row] > best_value:
                best, best_value = pos, new[row]
        for pos, row in enumerate(members):
            if row >= 0 and pos != best:
                new[row] = 0.0
        self.winners[g] = best

    def controls(self) -> list[float]:
        """Actuator control per plan muscle: its effector node's output (0 if none)."""
        ctrl = [0.0] * self.spec.n_muscles
        for i, j in enumerate(self.spec.effector_index):
            if j >= 0:
                ctrl[int(j)] = self.outputs[i]
        return ctrl
