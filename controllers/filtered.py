"""What every collision-avoidance filter takes and gives, shared by the filters and the
registry that names them (``controllers/avoidance.py``), so that neither imports the other's
module to get it."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from controllers.params import RobotParams
from controllers.readings import Readings, Vec


@dataclass(frozen=True, slots=True)
class Filtered:
    step: Vec
    waited: bool = False  # no way through this round: the robot stands still


class AvoidanceFilter(Protocol):
    def __call__(self, step: Vec, readings: Readings, params: RobotParams) -> Filtered: ...
