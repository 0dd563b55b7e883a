"""Collision-avoidance filters: turn a desired step into a commanded one, from local sensing.

``none`` passes the step through (the paper's baseline). Follow-the-gap comes with its own
module; every filter has the signature of ``AvoidanceFilter``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from controllers.readings import Readings, RobotParams, Vec


@dataclass(frozen=True, slots=True)
class Filtered:
    step: Vec
    waited: bool = False  # no way through this round: the robot stands still


class AvoidanceFilter(Protocol):
    def __call__(self, step: Vec, readings: Readings, params: RobotParams) -> Filtered: ...


def no_avoidance(step: Vec, readings: Readings, params: RobotParams) -> Filtered:
    return Filtered(step)


FILTERS: dict[str, AvoidanceFilter] = {"none": no_avoidance}
