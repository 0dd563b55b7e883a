"""Shorten a step so that no tree edge can break (SPEC §4.3, "connectivity is never lost").

Each end of an edge keeps its new position within ``safe_link = comm_range - speed - margin``
of the other end's *current* position; since the other end moves at most ``speed``, the
edge stays shorter than ``comm_range``. An edge already longer than that (stretched by a
push or by noise) may only shrink: the end must come nearer the other end's current position
by ``2 speed² / d``, which covers the worst case of both ends stepping sideways. Standing
still is always allowed.

A tree neighbour whose last message was lost is kept at its last known position, with a
``slack`` of the distance it may have moved since; the edge must then hold with that much
to spare.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from controllers.readings import Vec

Kept = tuple[float, float, float]  # a tree neighbour: x, y (own frame), slack


def pull_back(keep: list[Kept], max_dist: float, speed: float) -> Vec | None:
    """A full step toward the most stretched tree edge when one is stretched (a push,
    noise); None when no edge is."""
    if not keep:
        return None
    qx, qy, slack = max(keep, key=lambda q: math.hypot(q[0], q[1]) + q[2])
    d = math.hypot(qx, qy)
    if d + slack <= max_dist or d < 1e-9:
        return None
    return (qx / d * speed, qy / d * speed)


def limit_step(step: Vec, keep: Iterable[Kept], max_dist: float, speed: float) -> Vec:
    """The longest part of ``step`` that keeps every edge."""
    sx, sy = step
    ss = sx * sx + sy * sy
    if ss == 0.0:
        return step
    lo, hi = 0.0, 1.0
    for qx, qy, slack in keep:
        qs = qx * sx + qy * sy
        qq = qx * qx + qy * qy
        reach = max_dist - slack
        c = reach
        if qq > reach * reach:
            d = math.sqrt(qq)
            c = d - 2 * speed * speed / d
        disc = qs * qs - ss * (qq - c * c)
        if disc < 0:
            return (0.0, 0.0)
        root = math.sqrt(disc)
        lo = max(lo, (qs - root) / ss)
        hi = min(hi, (qs + root) / ss)
        if lo > hi:
            return (0.0, 0.0)
    return (sx * hi, sy * hi)
