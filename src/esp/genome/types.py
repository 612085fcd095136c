"""The genome: plain, frozen data describing one whole creature (paper section 2).

Morphology is a directed graph as in Sims 1994: segments are nodes, joints are
edges; an edge may point back to its own parent (recursion) and several edges
may join the same pair. Muscles live on joint edges, photoreceptors on
segments; both are replicated with every expressed instance of their owner.
The brain is one global graph of nodes; its special nodes (muscle effectors,
muscle-length sensors, photoreceptor sensors) name the phenotype instance they
belong to with a `Ref`.

Every element carries a stable integer `id`; references use ids, never list
positions, so removing one element never shifts another's meaning.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

SCHEMA_VERSION = 1

Shape = Literal["box", "sphere", "capsule"]
SHAPES: tuple[str, ...] = ("box", "sphere", "capsule")

JointType = Literal["fixed", "revolute", "spherical", "prismatic", "cylindrical"]
JOINT_TYPES: tuple[str, ...] = ("fixed", "revolute", "spherical", "prismatic", "cylindrical")

Vec3 = tuple[float, float, float]


@dataclass(frozen=True, kw_only=True)
class Segment:
    """A body segment gene (a graph node).

    size: half-extents in metres. box: (x, y, z) half sizes; sphere: (radius, -, -);
    capsule: (radius, half-length of the axis along local z, -).
    density: kg/m^3. friction: sliding friction coefficient.
    recursive_limit: how many times this node may appear on one root-to-leaf path.
    """

    id: int
    shape: Shape
    size: Vec3
    density: float
    friction: float
    recursive_limit: int = 1
    locked: bool = False


@dataclass(frozen=True, kw_only=True)
class Joint:
    """A joint gene (a graph edge from `parent` segment gene to `child` segment gene).

    anchor: direction from the parent's centre (parent frame); where its ray leaves
      the parent's surface is the attachment point.
    orientation: XYZ Euler angles in radians of the child relative to the attachment
      frame (whose +x is the outward anchor direction).
    scale: factor applied to the child's size (compounds down the tree).
    reflect: mirror the child branch across the parent's local y = 0 plane.
    terminal_only: expressed only where the recursion along this path has ended.
    """

    id: int
    parent: int
    child: int
    type: JointType
    anchor: Vec3
    orientation: Vec3
    scale: float = 1.0
    reflect: bool = False
    terminal_only: bool = False
    locked: bool = False


@dataclass(frozen=True, kw_only=True)
class Muscle:
    """A muscle gene on a joint edge: a spring between a point on the parent and a point
    on the child of every expressed instance of that edge.

    parent_point / child_point: directions from each segment's centre (own frame);
      the attachment point is where that ray leaves the surface.
    strength: maximum spring stiffness in N/m (activation 1).
    """

    id: int
    joint: int
    parent_point: Vec3
    child_point: Vec3
    strength: float
    locked: bool = False


@dataclass(frozen=True, kw_only=True)
class Photoreceptor:
    """A photoreceptor gene on a segment: a direction from the segment's centre fixing
    both the receptor's place on the surface and the way it faces."""

    id: int
    segment: int
    direction: Vec3
    locked: bool = False


@dataclass(frozen=True, kw_only=True)
class Ref:
    """Which phenotype element a special brain node belongs to.

    kind: "muscle" (for effector and muscle_length nodes) or "photoreceptor".
    gene: id of the Muscle or Photoreceptor gene.
    instance: ordinal of the owner's expressed instance, in expansion order.
    """

    kind: Literal["muscle", "photoreceptor"]
    gene: int
    instance: int


@dataclass(frozen=True, kw_only=True)
class BrainNode:
    """One brain node. `type` is a key of esp.brain.nodes.NODE_TYPES; `params` holds that
    type's parameters by name; `inputs` are ids of the nodes wired into it, in order."""

    id: int
    type: str
    params: dict[str, float] = field(default_factory=dict)
    inputs: tuple[int, ...] = ()
    ref: Ref | None = None
    locked: bool = False


@dataclass(frozen=True, kw_only=True)
class Skill:
    """An encapsulated skill (paper section 3.2): its sigma node and the nodes it owns.

    restart_on_takeover: when the sigma node turns on after being 0, the skill's
    oscillators start their cycle again and its delays and derivatives forget, as at
    the start of a rollout (esp.brain.compile.BrainSpec.clock_sigma), so the skill acts
    the same whenever it takes over; False: they run on the rollout's clock."""

    name: str
    sigma: int
    nodes: tuple[int, ...]
    restart_on_takeover: bool = False


@dataclass(frozen=True, kw_only=True)
class Genome:
    """A whole creature. `root` is the id of the root segment gene.

    locomotion_direction: unit (cos, sin) of the angle from the heading of root axis
      `locomotion_axis` to the way the creature travels when FORWARD LOCOMOTION is
      active (for axis 0, x: the unit (x, y) of travel in the root frame); None until
      measured. locomotion_axis: 0 (root x) or 1 (root y: the axle of a creature that
      rolls about it, whose x axis spins), the root axis that keeps its heading.
    gait_peak: the hardest the creature presses the floor (body weights, averaged over
      50 ms) with the gait a strike must stand out from (STRIKE's pandemonium rivals,
      else every skill it had before STRIKE), each held on alone; a strike must beat it
      (esp.tasks.strike, esp.tasks.fight); None until measured.
    skills / pandemonium: filled in by the ESP method; empty for a plain creature.
    """

    root: int
    segments: tuple[Segment, ...]
    joints: tuple[Joint, ...] = ()
    muscles: tuple[Muscle, ...] = ()
    photoreceptors: tuple[Photoreceptor, ...] = ()
    brain: tuple[BrainNode, ...] = ()
    skills: tuple[Skill, ...] = ()
    pandemonium: tuple[tuple[str, ...], ...] = ()
    locomotion_direction: tuple[float, float] | None = None
    locomotion_axis: int = 0
    gait_peak: float | None = None

    def segment(self, segment_id: int) -> Segment:
        for s in self.segments:
            if s.id == segment_id:
                return s
        raise KeyError(f"no segment with id {segment_id}")

    def joint(self, joint_id: int) -> Joint:
        for j in self.joints:
            if j.id == joint_id:
                return j
        raise KeyError(f"no joint with id {joint_id}")

    def node(self, node_id: int) -> BrainNode:
        for n in self.brain:
            if n.id == node_id:
                return n
        raise KeyError(f"no brain node with id {node_id}")

    def muscle_sigma_ids(self) -> set[int]:
        """Sigma nodes that stand in front of a muscle effector (esp.method.encapsulate):
        every skill reaches the muscle through its own."""
        sigmas = {n.id for n in self.brain if n.type == "sigma"}
        return {n.inputs[0] for n in self.brain
                if n.type == "muscle" and n.inputs and n.inputs[0] in sigmas}

    def next_id(self) -> int:
        """One more than the largest id used by any element (ids are unique genome-wide)."""
        ids = [0]
        for group in (self.segments, self.joints, self.muscles, self.photoreceptors, self.brain):
            ids.extend(e.id for e in group)
        return max(ids) + 1
