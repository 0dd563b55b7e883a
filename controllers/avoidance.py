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


def make_filter(
    method: str, alpha: float = 1.0, beta: float = 1.0, fov_deg: float = 180.0, margin: float = 0.1
) -> AvoidanceFilter:
    """The filter a scenario's ``avoidance`` section names."""
    if method == "none":
        return no_avoidance
    if method == "fgm":
        from controllers.fgm import FollowTheGap

        return FollowTheGap(alpha=alpha, beta=beta, fov_deg=fov_deg, margin=margin)
    raise ValueError(f"unknown avoidance method {method!r}")
