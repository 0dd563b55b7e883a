"""What one robot's sensors return, in its own frame. Nothing here is global."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

Vec = tuple[float, float]


@dataclass(frozen=True, slots=True)
class Segment:
    """A piece of static obstacle boundary, relative to the robot."""

    a: Vec
    b: Vec


@dataclass(frozen=True, slots=True)
class Readings:
    # comm neighbours heard this round: serial number -> relative position, read off the
    # signal of the message each delivered (the paper's "relative direction")
    neighbours: dict[int, Vec]
    # every robot disc within sense_range: (k, 2) relative centres
    discs: np.ndarray = field(default_factory=lambda: np.empty((0, 2)))
    # static obstacle boundary within sense_range
    walls: tuple[Segment, ...] = ()


@dataclass(frozen=True, slots=True)
class RobotParams:
    """What a robot knows about itself and its hardware; identical on every robot."""

    radius: float = 0.5
    speed: float = 1.0
    comm_range: float = 25.0
    sense_range: float = 5.0
    clearance: float = 0.1  # wanted surface gap to other discs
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

    @property
    def safe_link(self) -> float:
        """Longest tree edge a robot steps to, leaving room for the other end's step; also the
        longest distance at which it takes a new parent (the link guard holds it from there)."""
        return self.comm_range - self.speed - self.link_margin
