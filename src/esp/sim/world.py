"""The scene a creature lives in: floor and lights (paper sections 2.4 and 4).

Plain frozen data; esp.body.mjcf adds it to the MuJoCo model. Later tasks add targets
and obstacles here as further tuple fields with empty defaults, so every existing
scene stays valid.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, kw_only=True)
class Light:
    """A point light. position: world (x, y, z) in m; strength: dimensionless signal
    scale (a facing receptor at zero distance reads `strength`, clipped to 1)."""

    position: tuple[float, float, float]
    strength: float = 1.0


@dataclass(frozen=True, kw_only=True)
class Scene:
    """lights: every light in the world; floor_friction: the floor's sliding friction
    coefficient (MuJoCo combines it with a segment's by taking the larger)."""

    lights: tuple[Light, ...] = ()
    floor_friction: float = 1.0
