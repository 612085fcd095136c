"""The scene a creature lives in: floor, lights and targets (paper sections 2.4 and 4).

Plain frozen data; esp.body.mjcf adds it to the MuJoCo model. New kinds of object are
further tuple fields with empty defaults, so every existing scene stays valid.

Targets (section 4.10). A target is a real simulated object that is perceived as a point
light (section 4.4: "a target (which is perceived as a point light source)"): every disc
carries a light at its centre.
- kind "disc", vulnerable: one flat disc lying on the ground;
- kind "stack", dangerous: a vertical stack of three such discs threaded on an axle,
  `STACK_SPACING` apart, spun about the vertical by MuJoCo itself (a hinge and a
  bias-only velocity actuator). Touching it destroys the creature.
A photoreceptor tells them apart because the stack's three lights make it three times as
bright at the same distance and its light comes from higher up (docs/physics.md,
"Telling the targets apart").
"""

from __future__ import annotations

from dataclasses import dataclass

TARGET_KINDS = ("disc", "stack")
DISC_RADIUS = 0.15  # m
DISC_HALF_THICKNESS = 0.02  # m
DISC_LIFT = 0.001  # m: gap under the lowest disc, so a target never touches the floor
STACK_SPACING = 0.2  # m between the centres of neighbouring discs of a stack
SPIN_RATE = 3.0  # rad/s, the stack's turning speed


@dataclass(frozen=True, kw_only=True)
class Light:
    """A point light. position: world (x, y, z) in m; strength: dimensionless signal
    scale (a facing receptor at zero distance reads `strength`, clipped to 1)."""

    position: tuple[float, float, float]
    strength: float = 1.0


@dataclass(frozen=True, kw_only=True)
class Target:
    """A target on the floor. kind: "disc" (vulnerable) or "stack" (dangerous, destroys a
    creature that touches it); position: (x, y) of its centre on the floor in m;
    strength: the strength of each disc's light."""

    kind: str
    position: tuple[float, float]
    strength: float = 1.0

    def __post_init__(self):
        if self.kind not in TARGET_KINDS:
            raise ValueError(f"unknown target kind {self.kind!r} (known: disc, stack)")

    @property
    def lethal(self) -> bool:
        return self.kind == "stack"

    @property
    def n_discs(self) -> int:
        return 3 if self.kind == "stack" else 1

    def disc_heights(self) -> tuple[float, ...]:
        """Height (m) of each disc's centre above the floor, lowest first."""
        base = DISC_LIFT + DISC_HALF_THICKNESS
        return tuple(base + k * STACK_SPACING for k in range(self.n_discs))

    def lights(self) -> tuple[Light, ...]:
        """The lights it carries: one at the centre of each disc."""
        x, y = self.position
        return tuple(Light(position=(x, y, z), strength=self.strength)
                     for z in self.disc_heights())


@dataclass(frozen=True, kw_only=True)
class Scene:
    """lights: free point lights; targets: discs and stacks (each carrying its own
    lights); floor_friction: the floor's sliding friction coefficient (MuJoCo combines
    it with a segment's by taking the larger)."""

    lights: tuple[Light, ...] = ()
    floor_friction: float = 1.0
    targets: tuple[Target, ...] = ()

    @property
    def all_lights(self) -> tuple[Light, ...]:
        """Every light a photoreceptor sees: the free lights, then each target's in
        target order (model bodies light0, light1, ... in this order)."""
        out = list(self.lights)
        for target in self.targets:
            out.extend(target.lights())
        return tuple(out)

    def layout(self) -> tuple:
        """What fixes the MuJoCo model's scene objects (positions are set per rollout):
        scenes with the same layout can share one built model."""
        return (len(self.lights), tuple(t.kind for t in self.targets), self.floor_friction)
