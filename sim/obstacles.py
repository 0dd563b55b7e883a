"""Static obstacle geometry: the boundary wall, polygons, circles; as segments for sensing."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from sim.scenario import Scenario

CIRCLE_SIDES = 48


def circle_polygon(center, radius: float, sides: int = CIRCLE_SIDES) -> list[tuple[float, float]]:
    """A polygon circumscribing the circle, so sensing it errs on the safe side."""
    r = radius / math.cos(math.pi / sides)
    cx, cy = center
    return [
        (cx + r * math.cos(2 * math.pi * k / sides), cy + r * math.sin(2 * math.pi * k / sides))
        for k in range(sides)
    ]


def polygons(s: Scenario) -> list[list[tuple[float, float]]]:
    out = []
    for ob in s.obstacles:
        if ob.circle is not None:
            out.append(circle_polygon(ob.circle.center, ob.circle.radius))
        else:
            out.append([tuple(p) for p in ob.polygon])
    return out


def segments(s: Scenario) -> np.ndarray:
    """(m, 4) array of x1, y1, x2, y2: the boundary wall and every obstacle edge."""
    w, h = s.world.size
    rows = [(0, 0, w, 0), (w, 0, w, h), (w, h, 0, h), (0, h, 0, 0)]
    for poly in polygons(s):
        for a, b in zip(poly, poly[1:] + poly[:1], strict=True):
            rows.append((a[0], a[1], b[0], b[1]))
    return np.array(rows, dtype=float)


def distance_to_segments(points: np.ndarray, segs: np.ndarray) -> np.ndarray:
    """(n, m) distances from each point to each segment."""
    points = np.ascontiguousarray(points, dtype=float).reshape(-1, 2)
    segs = np.ascontiguousarray(segs, dtype=float).reshape(-1, 4)
    return _distance_to_segments(points, segs)


@njit(cache=True)
def point_segment_distance(px, py, ax, ay, x2, y2) -> float:
    """From (px, py) to the segment (ax, ay)-(x2, y2); a segment of no length is a point."""
    bx, by = x2 - ax, y2 - ay
    bb = max(bx * bx + by * by, 1e-12)
    t = min(max(((px - ax) * bx + (py - ay) * by) / bb, 0.0), 1.0)
    return math.hypot(px - (ax + t * bx), py - (ay + t * by))


@njit(cache=True)
def _distance_to_segments(points: np.ndarray, segs: np.ndarray) -> np.ndarray:
    """One pass over points and segments: a big swarm senses walls every round, and the
    numpy form built five (n, m, 2) temporaries for it."""
    out = np.empty((len(points), len(segs)))
    for i in range(len(points)):
        for j in range(len(segs)):
            g = segs[j]
            out[i, j] = point_segment_distance(points[i, 0], points[i, 1], g[0], g[1], g[2], g[3])
    return out


def inside_any(points: np.ndarray, s: Scenario) -> np.ndarray:
    """Whether each point lies inside an obstacle (polygons are convex pieces)."""
    inside = np.zeros(len(points), dtype=bool)
    for poly in polygons(s):
        p = np.array(poly)
        edge = np.roll(p, -1, axis=0) - p
        rel = points[:, None, :] - p[None, :, :]
        cross = edge[None, :, 0] * rel[..., 1] - edge[None, :, 1] * rel[..., 0]
        inside |= np.all(cross >= 0, axis=1) | np.all(cross <= 0, axis=1)
    return inside


def clearance_ok(points: np.ndarray, s: Scenario, gap: float) -> np.ndarray:
    """Discs centred at ``points`` stay ``gap`` clear of every obstacle (the wall is checked
    by placement bounds)."""
    if not s.obstacles:
        return np.ones(len(points), dtype=bool)
    segs = segments(s)[4:]
    near = distance_to_segments(points, segs).min(axis=1) >= s.robots.radius + gap
    return near & ~inside_any(points, s)


@njit(cache=True)
def clip_to_disc(cx: float, cy: float, g: np.ndarray, reach: float, out: np.ndarray) -> bool:
    """The part of segment ``g`` (x1, y1, x2, y2) within ``reach`` of (cx, cy), into
    ``out``; False if none of it is.

    A sensor sees the boundary only as far as it reaches: a whole wall edge would hand a
    robot two world corners, which amount to a global position.
    """
    ax, ay = g[0] - cx, g[1] - cy
    dx, dy = g[2] - g[0], g[3] - g[1]
    dd = dx * dx + dy * dy
    ad = ax * dx + ay * dy
    aa = ax * ax + ay * ay
    disc = ad * ad - dd * (aa - reach * reach)
    if not (disc >= 0 and dd > 0):
        return False
    root = math.sqrt(disc)
    t0 = min(max((-ad - root) / dd, 0.0), 1.0)
    t1 = min(max((-ad + root) / dd, 0.0), 1.0)
    if not t1 > t0:
        return False
    out[0], out[1] = g[0] + t0 * dx, g[1] + t0 * dy
    out[2], out[3] = g[0] + t1 * dx, g[1] + t1 * dy
    return True


@dataclass(frozen=True)
class Surfaces:
    """The world's walls and obstacles as arrays: the truth measures every disc's clearance
    from them at every physics step."""

    size: tuple[float, float]
    circles: np.ndarray  # (k, 3): centre x, y, radius
    corners: np.ndarray  # (v, 2): each polygon's corners, one polygon after another
    ptr: np.ndarray  # polygon q's corners are corners[ptr[q] : ptr[q + 1]]


def surfaces(s: Scenario) -> Surfaces:
    circles = [(*ob.circle.center, ob.circle.radius) for ob in s.obstacles if ob.circle]
    polys = [ob.polygon for ob in s.obstacles if ob.circle is None]
    sizes = [len(p) for p in polys]
    return Surfaces(
        (float(s.world.size[0]), float(s.world.size[1])),
        np.array(circles, dtype=float).reshape(-1, 3),
        np.array([tuple(q) for p in polys for q in p], dtype=float).reshape(-1, 2),
        np.concatenate([[0], np.cumsum(sizes)]).astype(np.intp),
    )


def clearance(points: np.ndarray, g: Surfaces) -> np.ndarray:
    """Signed distance from each point to the nearest wall or obstacle surface, exact for
    circles (negative: inside)."""
    points = np.ascontiguousarray(points, dtype=float).reshape(-1, 2)
    return _clearance(points, g.size[0], g.size[1], g.circles, g.corners, g.ptr)


def obstacle_clearance(points: np.ndarray, s: Scenario) -> np.ndarray:
    """``clearance`` from the scenario's walls and obstacles."""
    return clearance(points, surfaces(s))


@njit(cache=True)
def _clearance(points, w, h, circles, corners, ptr) -> np.ndarray:
    out = np.empty(len(points))
    for i in range(len(points)):
        x, y = points[i, 0], points[i, 1]
        best = min(min(x, w - x), min(y, h - y))
        for c in range(len(circles)):
            best = min(best, math.hypot(x - circles[c, 0], y - circles[c, 1]) - circles[c, 2])
        for q in range(len(ptr) - 1):
            a, b = ptr[q], ptr[q + 1]
            dist, left, right = math.inf, True, True
            for e in range(a, b):
                f = e + 1 if e + 1 < b else a
                px, py, qx, qy = corners[e, 0], corners[e, 1], corners[f, 0], corners[f, 1]
                dist = min(dist, point_segment_distance(x, y, px, py, qx, qy))
                cross = (qx - px) * (y - py) - (qy - py) * (x - px)
                left = left and cross >= 0
                right = right and cross <= 0
            best = min(best, -dist if (left or right) else dist)
        out[i] = best
    return out
