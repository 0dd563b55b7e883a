"""The formations beyond the line on one robot's rows: ``controllers/shapes.py`` step for
step, with the shape as a number (``SHAPES``)."""

from __future__ import annotations

import math

from numba import njit

from controllers import shapes as py
from controllers.arrays.pymath import hypot

SHAPES = {"line": 0, "ring": 1, "square": 2, "spiral": 3}
LINE, RING, SQUARE, SPIRAL = 0, 1, 2, 3
_LOOSE_SPIRAL = py.LOOSE["spiral"]
_ARC0 = py._ARC0


@njit(cache=True, inline="always")
def closed(shape: int) -> bool:
    return shape in (RING, SQUARE)


@njit(cache=True, inline="always")
def loose(shape: int) -> float:
    return _LOOSE_SPIRAL if shape == SPIRAL else 1.0


@njit(cache=True, inline="always")
def square_side(n: int) -> int:
    return max(1, math.ceil(n / 4))


@njit(cache=True, inline="always")
def _square(m: int):
    c = 1.0 / math.sqrt(2.0)
    return m - 1 + 2 * c, c


@njit(cache=True)
def centre(shape: int, n: int, spacing: float):
    """(found, x, y): the middle of a ring or a square, its own frame."""
    if shape == RING:
        return True, n * spacing / (2 * math.pi), 0.0
    if shape == SQUARE:
        big, c = _square(square_side(n))
        return True, spacing * hypot(big / 2 - c, big / 2), 0.0
    return False, 0.0, 0.0


@njit(cache=True)
def outside(shape: int, n: int, spacing: float, px: float, py_: float) -> float:
    if shape == RING:
        r = n * spacing / (2 * math.pi)
        return hypot(px - r, py_) - r
    big, c = _square(square_side(n))
    cx, cy = big / 2 - c, big / 2
    norm = hypot(cx, cy)
    x, y = px / spacing, py_ / spacing
    u, v = (x * cx - y * cy) / norm + c, (x * cy + y * cx) / norm
    return spacing * (max(abs(u - big / 2), abs(v - big / 2)) - big / 2)


@njit(cache=True)
def _square_frame(u: float, v: float, m: int, spacing: float):
    big, c = _square(m)
    cx, cy = big / 2 - c, big / 2
    norm = hypot(cx, cy)
    x, y = u - c, v
    return spacing * (x * cx + y * cy) / norm, spacing * (y * cx - x * cy) / norm


@njit(cache=True, inline="always")
def _spiral_arc(phi: float) -> float:
    return 0.5 * (phi * math.sqrt(1.0 + phi * phi) + math.asinh(phi))


@njit(cache=True)
def _spiral_phi(arc: float) -> float:
    target = _ARC0 + arc
    phi = math.sqrt(2.0 * target)
    for _ in range(60):
        step = (_spiral_arc(phi) - target) / math.sqrt(1.0 + phi * phi)
        phi -= step
        if abs(step) < 1e-13 * phi:
            break
    return phi


@njit(cache=True)
def slot_point(shape: int, k: int, n: int, spacing: float):
    """Slot ``k`` (0 the min) of ``n`` in the shape's own frame."""
    if k <= 0:
        return 0.0, 0.0
    if shape == RING:
        r = n * spacing / (2 * math.pi)
        a = 2 * math.pi * k / n
        return r - r * math.cos(a), r * math.sin(a)
    if shape == SQUARE:
        m = square_side(n)
        side, j = k // m % 4, k % m
        big, c = _square(m)
        t = c + j
        if side == 0:
            u, v = t, 0.0
        elif side == 1:
            u, v = big, t
        elif side == 2:
            u, v = big - t, big
        else:
            u, v = 0.0, big - t
        return _square_frame(u, v, m, spacing)
    b = spacing / (2 * math.pi)
    phi = _spiral_phi((k - 1) * spacing / b)
    r = b * phi
    return r * math.cos(phi - 2 * math.pi), r * math.sin(phi - 2 * math.pi)


# ------------------------------------------------------- on a robot's rows
@njit(cache=True, inline="always")
def turn(x: float, y: float, a: float):
    c, s = math.cos(a), math.sin(a)
    return c * x - s * y, s * x + c * y


@njit(cache=True, inline="always")
def wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


@njit(cache=True, inline="always")
def shape_n(me) -> int:
    """``_shape_n``: the count, or the path if it is longer."""
    return max(me.count, me.length)


@njit(cache=True)
def slot_at(shape: int, r: float, n: int, spacing: float):
    """``shapes.slot_at``: the point ``r`` slots along the shape, ``r`` fractional."""
    i = math.floor(r)
    w = r - i
    ax, ay = slot_point(shape, i, n, spacing)
    if w < 1e-12:
        return ax, ay
    bx, by = slot_point(shape, i + 1, n, spacing)
    return ax + w * (bx - ax), ay + w * (by - ay)


@njit(cache=True, inline="always")
def stretch(me, P) -> float:
    """``_stretch``: slots of the shape per hop of the path."""
    if P.shape == SPIRAL and me.count > me.span >= 2:
        return (me.count - 1) / (me.span - 1)
    return 1.0


@njit(cache=True)
def shape_slot(me, P, k: int):
    """``_shape_slot``: (found, x, y), the slot of path place ``k`` relative to me in the
    root's frame."""
    if not me.has_min or not me.has_heading or me.count == 0:
        return False, 0.0, 0.0
    n = shape_n(me)
    spacing = P.spacing * me.factor
    r = min(max(0.0, k * stretch(me, P)), float(n - 1))
    sx, sy = slot_at(P.shape, r, n, spacing)
    px, py_ = turn(sx, sy, me.heading)
    return True, me.min_x + px, me.min_y + py_


@njit(cache=True)
def _off(me, P, n: int, sp: float, rx: float, ry: float, t: float) -> float:
    wx, wy = turn(rx * t, ry * t, me.theta)
    ux, uy = turn(wx - me.min_x, wy - me.min_y, -me.heading)
    return outside(P.shape, n, sp, ux, uy)


@njit(cache=True)
def across(me, P, rx: float, ry: float) -> bool:
    """``_across``: the straight way to ``(rx, ry)`` (own frame) runs through a ring's or a
    square's inside while I am outside it, or out of it while I am inside."""
    if not closed(P.shape) or not me.has_theta or not me.has_min:
        return False
    if not me.has_heading or me.count == 0:
        return False
    n, sp = shape_n(me), P.spacing * me.factor
    band = sp / 2
    here = _off(me, P, n, sp, rx, ry, 0.0)
    if here < -band:
        return _off(me, P, n, sp, rx, ry, 1.0) > band
    if not here > band:
        return False
    inside = False
    for t in (0.25, 0.5, 0.75):
        inside = inside or _off(me, P, n, sp, rx, ry, t) < -band
    return inside
