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
