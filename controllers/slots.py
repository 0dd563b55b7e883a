"""Where a path robot's slot is, from what the path told it (the ``slots`` rule).

The midpoint rule straightens a path of ``n`` robots in about ``0.8 n²`` rounds, because an
error travels one hop per round and decays by ``cos(π/n)``. A robot that knows its rank
``k``, the path's length ``L`` and where both ends are can go straight to its slot,
``k / (L - 1)`` of the way from the min to the max. Rank and length travel over the bus
(hop counts from the min, and the max's hop count passed back along the path); the ends
are found by chaining: each robot adds the relative position of its tree neighbour, as it
senses it, to that neighbour's own vector to the end.

The vectors are added in one frame, the root's. Robot frames do not turn in this model,
so each robot needs the angle between its frame and the root's only once; it gets it
during the election, while nobody moves, from mutual bearings: ``u`` senses ``v`` at ``a``
(in ``u``'s frame), ``v`` senses ``u`` at ``b`` (in ``v``'s frame) and broadcasts it; ``a``
and ``-b`` are the same vector in two frames, so their angle difference is the turn from
``v``'s frame into ``u``'s. Everything here takes one robot's own readings and messages.
"""

from __future__ import annotations

import math

from controllers.readings import Vec

ZERO: Vec = (0.0, 0.0)


def turn(v: Vec, angle: float) -> Vec:
    c, s = math.cos(angle), math.sin(angle)
    return (c * v[0] - s * v[1], s * v[0] + c * v[1])


def wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def theta_from(i_see_you: Vec, you_see_me: Vec, your_theta: float) -> float | None:
    """My turn into the root's frame, from yours and our mutual bearings."""
    if math.hypot(*i_see_you) < 1e-6 or math.hypot(*you_see_me) < 1e-6:
        return None
    mine = math.atan2(i_see_you[1], i_see_you[0])
    yours = math.atan2(-you_see_me[1], -you_see_me[0])
    # a = turn(-b, h_v - h_u), so h_v - h_u = mine - yours; theta_u = theta_v - (h_v - h_u)
    return wrap(your_theta - (mine - yours))


def slot(to_min: Vec, to_max: Vec, rank: int, length: int) -> Vec:
    """The slot ``rank / (length - 1)`` of the way from the min to the max, relative to me."""
    f = rank / (length - 1)
    return (to_min[0] + (to_max[0] - to_min[0]) * f, to_min[1] + (to_max[1] - to_min[1]) * f)


def beside_gap(a: Vec, b: Vec, off: float, ref: Vec = ZERO, toward: bool = True) -> Vec:
    """A waiting point beside the middle of the path edge from ``a`` to ``b``, ``off`` from
    it on the side I am on: where a robot to be inserted between them waits out of the
    way of the robots on the line. With ``ref``: on the side of ``ref`` (``toward``) or
    the other (a ring's or a square's centre, ``motion._beside``)."""
    mx, my = (a[0] + b[0]) / 2, (a[1] + b[1]) / 2
    lx, ly = b[0] - a[0], b[1] - a[1]
    norm = math.hypot(lx, ly)
    if norm < 1e-9:
        return (mx, my)
    nx, ny = -ly / norm, lx / norm
    s = nx * (ref[0] - mx) + ny * (ref[1] - my)  # > 0: the normal points toward ref
    if (s < 0) if toward else (s > 0):
        nx, ny = -nx, -ny
    return (mx + nx * off, my + ny * off)
