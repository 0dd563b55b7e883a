"""Static obstacle geometry: the boundary wall, polygons, circles; as segments for sensing."""

from __future__ import annotations

import math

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
def _distance_to_segments(points: np.ndarray, segs: np.ndarray) -> np.ndarray:
    """One pass over points and segments: a big swarm senses walls every round, and the
    numpy form built five (n, m, 2) temporaries for it."""
    out = np.empty((len(points), len(segs)))
    for j in range(len(segs)):
        ax, ay = segs[j, 0], segs[j, 1]
        bx, by = segs[j, 2] - ax, segs[j, 3] - ay
        bb = max(bx * bx + by * by, 1e-12)
        for i in range(len(points)):
            px, py = points[i, 0] - ax, points[i, 1] - ay
            t = min(max((px * bx + py * by) / bb, 0.0), 1.0)
            out[i, j] = math.hypot(points[i, 0] - (ax + t * bx), points[i, 1] - (ay + t * by))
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


def clip_to_disc(centre: np.ndarray, segs: np.ndarray, reach: float) -> np.ndarray:
    """The parts of ``segs`` (m, 4) that lie within ``reach`` of ``centre``, as (k, 4).

    A sensor sees the boundary only as far as it reaches: a whole wall edge would hand a
    robot two world corners, which amount to a global position.
    """
    a = segs[:, 0:2] - centre
    d = segs[:, 2:4] - segs[:, 0:2]
    dd = np.einsum("ij,ij->i", d, d)
    ad = np.einsum("ij,ij->i", a, d)
    aa = np.einsum("ij,ij->i", a, a)
    disc = ad * ad - dd * (aa - reach * reach)
    ok = (disc >= 0) & (dd > 0)
    root = np.sqrt(np.where(ok, disc, 0.0))
    safe = np.where(dd > 0, dd, 1.0)
    t0 = np.clip((-ad - root) / safe, 0.0, 1.0)
    t1 = np.clip((-ad + root) / safe, 0.0, 1.0)
    ok &= t1 > t0
    p0 = segs[:, 0:2] + t0[:, None] * d
    p1 = segs[:, 0:2] + t1[:, None] * d
    return np.hstack([p0, p1])[ok]


def obstacle_clearance(points: np.ndarray, s: Scenario) -> np.ndarray:
    """Signed distance from each point to the nearest wall or obstacle surface, exact for
    circles (negative: inside)."""
    w, h = s.world.size
    x, y = points[:, 0], points[:, 1]
    best = np.minimum(np.minimum(x, w - x), np.minimum(y, h - y))
    polys = []
    for ob in s.obstacles:
        if ob.circle is not None:
            c = np.asarray(ob.circle.center)
            best = np.minimum(best, np.hypot(x - c[0], y - c[1]) - ob.circle.radius)
        else:
            polys.append([tuple(p) for p in ob.polygon])
    for poly in polys:
        p = np.array(poly, dtype=float)
        segs = np.hstack([p, np.roll(p, -1, axis=0)])
        dist = distance_to_segments(points, segs).min(axis=1)
        edge = np.roll(p, -1, axis=0) - p
        rel = points[:, None, :] - p[None, :, :]
        cross = edge[None, :, 0] * rel[..., 1] - edge[None, :, 1] * rel[..., 0]
        inside = np.all(cross >= 0, axis=1) | np.all(cross <= 0, axis=1)
        best = np.minimum(best, np.where(inside, -dist, dist))
    return best
