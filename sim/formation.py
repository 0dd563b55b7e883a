"""The truth of a formation other than the line (SPEC §10, §4.5): the ideal shape fitted to
where the robots are, and how far they are from it.

The fitted shape is anchored at the true position of the live min, holds the live robots'
slots (``controllers/shapes.py``) and is turned to the rotation that brings the slots
nearest the robots of their rank (least squares, in closed form). Each robot is measured
against the shape's curve: its distance from it, and the arc position of its nearest
point, whose order along the curve must be the key order.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from scipy.spatial import cKDTree

from controllers.shapes import curve, loose, rotate, slot_points
from sim.metrics import NO_LINE, line_block

PER_SLOT = 8  # curve vertices per slot: the polyline is within 1e-3 of the curve


class ShapeTruth:
    """Measures of one run's shape; the curve for each robot count is kept."""

    def __init__(self, shape: str, spacing: float) -> None:
        self.shape, self.spacing = shape, spacing
        self._curves: dict[int, tuple[np.ndarray, np.ndarray, cKDTree]] = {}

    def _curve(self, n: int) -> tuple[np.ndarray, np.ndarray, cKDTree]:
        """The fine polyline of the shape for ``n`` robots, built once (only the measures
        need it; placement needs only the slots)."""
        if n not in self._curves:
            pts, arc = curve(self.shape, n, self.spacing, PER_SLOT)
            self._curves[n] = (pts, arc, cKDTree(pts))
        return self._curves[n]

    def slots(self, anchor: np.ndarray, heading: float, n: int) -> np.ndarray:
        """The ``n`` slots anchored at ``anchor``, reaching out along ``heading``."""
        return anchor + rotate(_slots(self.shape, n, self.spacing), heading)

    def fit(self, p: np.ndarray) -> float:
        """The heading that brings the slots nearest ``p`` (rank order), anchored at p[0]."""
        s = _slots(self.shape, len(p), self.spacing)
        q = p - p[0]
        cross = float(np.sum(s[:, 0] * q[:, 1] - s[:, 1] * q[:, 0]))
        dot = float(np.sum(s[:, 0] * q[:, 0] + s[:, 1] * q[:, 1]))
        return math.atan2(cross, dot) if abs(cross) + abs(dot) > 1e-12 else 0.0

    def measures(self, p: np.ndarray) -> dict[str, float | int]:
        """The line block of SPEC §4.5 against the fitted shape; ``p``: the live robots'
        true positions, smallest key first."""
        n = len(p)
        if n < 2:
            return dict(NO_LINE)
        heading = self.fit(p)
        pts, arc, tree = self._curve(n)
        local = rotate(p - p[0], -heading)  # the robots in the shape's own frame
        err, where = _to_polyline(local, pts, arc, tree)
        where[0] = 0.0  # the anchor, where a closed curve also ends
        return line_block(p, err, where)

    def slot_errors(self, p: np.ndarray) -> np.ndarray:
        """Distance of each robot but the min from its slot of the fitted shape."""
        if len(p) < 2:
            return np.zeros(0)
        ideal = self.slots(p[0], self.fit(p), len(p))
        return np.hypot(*(p[1:] - ideal[1:]).T)

    def fits(
        self, p: np.ndarray, world: tuple[float, float], room: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """The slots of the shape as the run will anchor it (at the min, toward the max),
        at its spacing and at the looser spacing of the sort (``shapes.loose``), and
        whether each is at least ``room`` inside the world; ``p`` in key order. The world
        is convex, so a slot between the two inside it is inside too."""
        ideal = self.slots(p[0], heading_of(p), len(p))
        factor = loose(self.shape)
        if factor != 1.0:
            ideal = np.vstack([ideal, p[0] + (ideal - p[0]) * factor])
        w, h = world
        inside = np.all((ideal >= room) & (ideal <= np.array([w, h]) - room), axis=1)
        return ideal, inside

    def lower_bound(self, p: np.ndarray, heading: float, speed: float) -> int:
        """SPEC §7 for a shape: the k-th robot by key to slot k of the shape anchored at
        the min and turned toward the max, as the run anchors it; ``p`` in key order."""
        ideal = self.slots(p[0], heading, len(p))
        return math.ceil(float(np.hypot(*(p - ideal).T).max()) / speed - 1e-9)


@lru_cache(maxsize=16)
def _slots(shape: str, n: int, spacing: float) -> np.ndarray:
    """``slot_points``, kept (read-only): placement asks for the same shape over and over."""
    pts = slot_points(shape, n, spacing)
    pts.flags.writeable = False
    return pts


def heading_of(p: np.ndarray) -> float:
    """The bearing from the min to the max (``p`` in key order), which orients a shape."""
    d = p[-1] - p[0]
    return math.atan2(float(d[1]), float(d[0]))


def _to_polyline(
    q: np.ndarray, pts: np.ndarray, arc: np.ndarray, tree: cKDTree
) -> tuple[np.ndarray, np.ndarray]:
    """Distance from each point to the polyline and the arc position of its nearest point,
    searched on the two segments beside the nearest vertex."""
    _, j = tree.query(q)
    last = len(pts) - 1
    best = np.full(len(q), np.inf)
    where = arc[j].astype(float)
    for a in (np.maximum(j - 1, 0), np.minimum(j, last - 1)):
        b = a + 1
        seg = pts[b] - pts[a]
        ll = np.maximum(np.sum(seg * seg, axis=1), 1e-24)
        t = np.clip(np.sum((q - pts[a]) * seg, axis=1) / ll, 0.0, 1.0)
        foot = pts[a] + t[:, None] * seg
        d = np.hypot(*(q - foot).T)
        better = d < best
        best = np.where(better, d, best)
        where = np.where(better, arc[a] + t * (arc[b] - arc[a]), where)
    return best, where
