"""Viewer scene defaults. Scene files themselves are esp.sim.scenefile (docs/scene.md)."""

# Where a creature with photoreceptors finds a light when its task's scene has none (m).
DEFAULT_LIGHT = (1.2, 0.8, 0.15)
