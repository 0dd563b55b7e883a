"""The registry of collision-avoidance filters: a scenario's ``avoidance.method`` names one.

A filter turns a desired step into a commanded one from local sensing, with the signature
of ``AvoidanceFilter`` (``controllers/filtered.py``). ``none`` passes the step through (the
paper's baseline); follow-the-gap lives in ``controllers/fgm.py``, ORCA in
``controllers/orca.py``. A new method is one entry in ``FILTERS``: a factory from the
scenario's avoidance parameters. A factory is called once per robot, so a filter with state
(ORCA's velocity estimates) is never shared.
"""

from __future__ import annotations

from collections.abc import Callable

from controllers.fgm import FollowTheGap
from controllers.filtered import AvoidanceFilter, Filtered
from controllers.orca import Orca, OrcaParams
from controllers.params import RobotParams
from controllers.readings import Readings, Vec

__all__ = ["FILTERS", "AvoidanceFilter", "Filtered", "make_filter", "no_avoidance"]


def no_avoidance(step: Vec, readings: Readings, params: RobotParams) -> Filtered:
    return Filtered(step)


# method -> factory(alpha, beta, fov_deg, margin, orca)
FILTERS: dict[str, Callable[[float, float, float, float, OrcaParams], AvoidanceFilter]] = {
    "none": lambda alpha, beta, fov_deg, margin, orca: no_avoidance,
    "fgm": lambda alpha, beta, fov_deg, margin, orca: FollowTheGap(alpha, beta, fov_deg, margin),
    "orca": lambda alpha, beta, fov_deg, margin, orca: Orca(orca),
}


def make_filter(
    method: str,
    alpha: float = 1.0,
    beta: float = 1.0,
    fov_deg: float = 180.0,
    margin: float = 0.1,
    orca: OrcaParams | None = None,
) -> AvoidanceFilter:
    """The filter a scenario's ``avoidance`` section names (a new one per call)."""
    try:
        factory = FILTERS[method]
    except KeyError:
        raise ValueError(f"unknown avoidance method {method!r}") from None
    return factory(alpha, beta, fov_deg, margin, orca or OrcaParams())
