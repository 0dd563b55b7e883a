"""What a robot knows about itself, in three groups: its hardware, its sorting rule and
its avoidance. Identical on every robot; built from a scenario by ``sim/loop.py``.

The groups say where a parameter belongs when reading the controller: ``p.hardware.speed``
is a fact about the robot, ``p.sorting.handshake_timeout`` a choice of the rule.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from typing import Any


@dataclass(frozen=True, slots=True)
class Hardware:
    """The robot's body and radio."""

    radius: float = 0.5
    speed: float = 1.0
    comm_range: float = 25.0
    sense_range: float = 5.0
    noise: float = 0.0  # its sensor's noise, a relative position's std (its datasheet)


@dataclass(frozen=True, slots=True)
class SortingParams:
    """The topological sort (SPEC §4) and the ``slots`` rule's motion."""

    settle_rounds: int = 3  # election: rounds of no change before a subtree reports complete
    handshake_timeout: int = 8  # rounds a request waits for an acceptance
    neighbour_timeout: int = 30  # rounds of silence after which a neighbour is gone
    neighbour_memory: int = 4  # rounds a lost neighbour is still assumed where last heard
    # rounds without news from the root (seq standing still) after which a robot is cut off;
    # short, because until it re-attaches nothing keeps its subtree in range of the rest
    stale_rounds: int = 10
    seq_margin: int = 10  # a cut-off robot adopts only a neighbour this far ahead in seq
    link_margin: float = 0.5  # safety kept inside comm_range on tree edges
    standoff_extra: float = 4.0  # branch robots stop this far beyond touching their parent
    beside: float = 3.0  # branch robots wait this far off the path's local line
    line_of_sight: bool = False  # take a new parent only across free space (experimental)
    sight_patience: int = 30  # rounds an operation waits for a clear view, then goes ahead
    goal_pairs: int = 1  # path goal: mean of the midpoints of the k-th neighbours, k <= this
    # "paper": the paper's operations and midpoint goal; "slots": the same operations plus
    # long jumps, and path robots aim at their rank's slot on the min-max segment
    rule: str = "paper"
    fresh_rounds: int = 3  # a neighbour's vectors older than this are not chained
    still: float = 0.05  # a neighbour whose reading moved less than this has not moved
    goal_jump: float = 0.3  # a slot estimate that moves more than this is taken at once
    goal_smoothing: float = 0.3  # else it is averaged, this much of each new reading
    jump_lock: int = 12  # rounds after accepting a request in which a robot does not jump
    lane: float = 1.6  # a robot that cannot pass along the line does so this far beside it
    lane_patience: int = 8  # rounds without progress toward its slot before it does
    lane_progress: float = 0.3  # what counts as progress
    lane_rounds: int = 60  # longest stay in the lane
    seek: float = 6.0  # a branch robot out of sight of its place looks this far past its parent
    deadband: float = 0.02  # nearer its slot estimate than this, a robot holds still
    # the formation (SPEC §10, controllers/shapes.py): "line" between the min and the max,
    # or a ring, square or spiral anchored at the min, slots ``spacing`` apart (slots rule)
    shape: str = "line"
    spacing: float = 1.2

    def for_body(self, radius: float) -> SortingParams:
        """The rule's lengths for a robot of ``radius``: they were measured on robots of
        radius 0.5 (a body length of 1), and a lane 1.6 off the line is no lane for a disc
        of radius 1, which must keep 2.15 off the line to pass its discs (``BODY_LENGTHS``)."""
        body = 2.0 * radius
        return replace(self, **{f: getattr(self, f) * body for f in BODY_LENGTHS})


# the rule's lengths that scale with a robot's body (``SortingParams.for_body``)
BODY_LENGTHS = ("standoff_extra", "beside", "lane", "seek")


@dataclass(frozen=True, slots=True)
class AvoidanceParams:
    """What every avoidance filter keeps to."""

    clearance: float = 0.1  # wanted surface gap to other discs


GROUPS = {"hardware": Hardware, "sorting": SortingParams, "avoidance": AvoidanceParams}


@dataclass(frozen=True, slots=True)
class RobotParams:
    hardware: Hardware = field(default_factory=Hardware)
    sorting: SortingParams = field(default_factory=SortingParams)
    avoidance: AvoidanceParams = field(default_factory=AvoidanceParams)

    @classmethod
    def of(cls, **flat: Any) -> RobotParams:
        """Parameters from flat names (``RobotParams.of(speed=2, goal_pairs=4)``), each put
        in its group; an unknown name is a TypeError, as for a dataclass."""
        parts: dict[str, dict[str, Any]] = {g: {} for g in GROUPS}
        for name, value in flat.items():
            group = next((g for g, c in GROUPS.items() if name in _names(c)), None)
            if group is None:
                raise TypeError(f"RobotParams has no parameter {name!r}")
            parts[group][name] = value
        return cls(**{g: GROUPS[g](**kw) for g, kw in parts.items()})

    @property
    def safe_link(self) -> float:
        """Longest tree edge a robot steps to, leaving room for the other end's step; also the
        longest distance at which it takes a new parent (the link guard holds it from there)."""
        return self.hardware.comm_range - self.hardware.speed - self.sorting.link_margin


def _names(cls: type) -> set[str]:
    return {f.name for f in fields(cls)}
