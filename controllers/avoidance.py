"""The registry of collision-avoidance filters: a scenario's ``avoidance.method`` names one.

A filter turns a desired step into a commanded one from local sensing, with the signature
of ``AvoidanceFilter`` (``controllers/filtered.py``). ``none`` passes the step through (the
paper's baseline); follow-the-gap lives in ``controllers/fgm.py``. A new method is one entry
in ``FILTERS``: a factory from the scenario's avoidance parameters.
"""

from __future__ import annotations

from collections.abc import Callable

from controllers.fgm import FollowTheGap
from controllers.filtered import AvoidanceFilter, Filtered
from controllers.readings import Readings, RobotParams, Vec

__all__ = ["FILTERS", "AvoidanceFilter", "Filtered", "make_filter", "no_avoidance"]


def no_avoidance(step: Vec, readings: Readings, params: RobotParams) -> Filtered:
    return Filtered(step)


# method -> factory(alpha, beta, fov_deg, margin)
FILTERS: dict[str, Callable[[float, float, float, float], AvoidanceFilter]] = {
    "none": lambda alpha, beta, fov_deg, margin: no_avoidance,
    "fgm": lambda alpha, beta, fov_deg, margin: FollowTheGap(alpha, beta, fov_deg, margin),
}


def make_filter(
    method: str, alpha: float = 1.0, beta: float = 1.0, fov_deg: float = 180.0, margin: float = 0.1
) -> AvoidanceFilter:
    """The filter a scenario's ``avoidance`` section names."""
    try:
        factory = FILTERS[method]
    except KeyError:
        raise ValueError(f"unknown avoidance method {method!r}") from None
    return factory(alpha, beta, fov_deg, margin)
