"""The formations beyond the line (SPEC §10): where the robot of rank ``k`` of ``n`` stands.

Every shape is drawn in its own frame: the anchor (the min, rank 0) at the origin and the
shape reaching out along +x, the bearing from the min to the max when motion starts. A
robot turns its slot into the root's frame with the heading it was told and adds its own
vector to the min; the simulator places the same points to measure the truth.

Consecutive slots are ``spacing`` apart along the curve, and no two slots come closer
than ``spacing`` times a little under one, so discs that fit at ``spacing`` on a line fit
on every shape:
- ``ring``: circumference ``n * spacing``; the centre lies along +x, the max ends next to
  the min (the chord between neighbours is ``2 R sin(pi / n)``, within 2 % of the spacing
  for n >= 10).
- ``square``: ``m = ceil(n / 4)`` slots on each side, every slot on the outline. No slot
  sits on a corner: the two slots beside a corner are ``spacing / sqrt 2`` from it, one
  spacing apart. A slot on the corner would have its two neighbours only ``sqrt 2``
  spacings apart, too close for a robot to pass between them, and a robot inside the
  square could never reach it; beside a cut corner the gap is ``1.85`` spacings. The side
  is ``(m - 1 + sqrt 2)`` spacings (a perimeter a little over ``n * spacing``); the min
  sits on the first side next to a corner, and +x points from it to the square's centre.
- ``spiral``: the min at the centre; the arm ``r = b phi`` with ``b = spacing / 2 pi``
  (turns ``spacing`` apart) starts one spacing out, at ``phi = 2 pi``, so that the tight
  inner turn, where chords fall short of arcs, is left empty; slots are ``spacing``
  apart in arc length from there.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

# A spiral fills a disc: once its arms are packed, a robot to be inserted in the middle of
# the path has nowhere to wait and no way in. While the sort is still inserting robots,
# the spiral is this many times larger (slots and turns alike), so that a robot waits
# between two arms, ``beside`` off the path on either side; once the path holds every
# robot, it closes up to its spacing, every robot straight in toward the centre.
LOOSE = {"spiral": 5.0}


def closed(shape: str) -> bool:
    """Whether the shape encloses its inside (ring, square): a path can hang across it."""
    return shape in ("ring", "square")


def loose(shape: str) -> float:
    """The factor on the spacing while the sort inserts robots."""
    return LOOSE.get(shape, 1.0)


def centre(shape: str, n: int, spacing: float) -> tuple[float, float] | None:
    """The middle of a closed shape (ring, square) in its own frame; None for the others."""
    if shape == "ring":
        return (n * spacing / (2 * math.pi), 0.0)
    if shape == "square":
        big, c = _square(square_side(n))
        return (spacing * math.hypot(big / 2 - c, big / 2), 0.0)
    return None


def outside(shape: str, n: int, spacing: float, p: tuple[float, float]) -> float:
    """How far the point ``p`` (the shape's own frame) lies outside a closed shape's curve;
    negative inside: from the centre for a ring, along the nearer axis for a square."""
    if shape == "ring":
        r = centre(shape, n, spacing)[0]
        return math.hypot(p[0] - r, p[1]) - r
    big, c = _square(square_side(n))
    cx, cy = big / 2 - c, big / 2
    norm = math.hypot(cx, cy)
    x, y = p[0] / spacing, p[1] / spacing
    u, v = (x * cx - y * cy) / norm + c, (x * cy + y * cx) / norm  # _square_frame undone
    return spacing * (max(abs(u - big / 2), abs(v - big / 2)) - big / 2)


def square_side(n: int) -> int:
    """Slots along one side of the square (corner to corner)."""
    return max(1, math.ceil(n / 4))


def _square(m: int) -> tuple[float, float]:
    """The side of a square of ``m`` slots a side, and the gap from a corner to the slot
    beside it, in spacings."""
    c = 1.0 / math.sqrt(2.0)
    return m - 1 + 2 * c, c


def _square_frame(u: float, v: float, m: int, spacing: float) -> tuple[float, float]:
    """A point of the square ``[0, side]^2`` (spacings) in the shape's frame: the min's
    slot ``(c, 0)`` at the origin, the square's centre along +x."""
    big, c = _square(m)
    cx, cy = big / 2 - c, big / 2
    norm = math.hypot(cx, cy)
    x, y = u - c, v
    return (spacing * (x * cx + y * cy) / norm, spacing * (y * cx - x * cy) / norm)


def _spiral_arc(phi: float) -> float:
    """Arc length of ``r = phi`` (unit pitch factor) from the centre to ``phi``."""
    return 0.5 * (phi * math.sqrt(1.0 + phi * phi) + math.asinh(phi))


_ARC0 = _spiral_arc(2 * math.pi)


def _spiral_phi(arc: float) -> float:
    """The angle at which ``r = phi`` has run ``arc`` beyond ``phi = 2 pi`` (Newton's
    method from above, where the arc length is convex and it converges monotonically)."""
    target = _ARC0 + arc
    phi = math.sqrt(2.0 * target)  # arc >= phi^2 / 2, so this is not below the root
    for _ in range(60):
        step = (_spiral_arc(phi) - target) / math.sqrt(1.0 + phi * phi)
        phi -= step
        if abs(step) < 1e-13 * phi:
            break
    return phi


def _spiral_phis(arc: np.ndarray) -> np.ndarray:
    """``_spiral_phi`` over an array, the same iteration elementwise."""
    target = _ARC0 + arc
    phi = np.sqrt(2.0 * target)
    for _ in range(60):
        step = (0.5 * (phi * np.sqrt(1.0 + phi * phi) + np.arcsinh(phi)) - target) / np.sqrt(
            1.0 + phi * phi
        )
        phi = phi - step
        if np.all(np.abs(step) < 1e-13 * phi):
            break
    return phi


def slot_point(shape: str, k: int, n: int, spacing: float) -> tuple[float, float]:
    """Slot ``k`` (0 the min) of ``n`` in the shape's own frame."""
    if k <= 0:
        return (0.0, 0.0)
    if shape == "ring":
        r = n * spacing / (2 * math.pi)
        a = 2 * math.pi * k / n
        return (r - r * math.cos(a), r * math.sin(a))
    if shape == "square":
        m = square_side(n)
        side, j = k // m % 4, k % m
        big, c = _square(m)
        t = c + j  # along the side, in spacings from its corner
        u, v = ((t, 0.0), (big, t), (big - t, big), (0.0, big - t))[side]
        return _square_frame(u, v, m, spacing)
    if shape == "spiral":
        b = spacing / (2 * math.pi)
        phi = _spiral_phi((k - 1) * spacing / b)
        r = b * phi
        return (r * math.cos(phi - 2 * math.pi), r * math.sin(phi - 2 * math.pi))
    raise ValueError(f"unknown shape {shape!r}")


def slot_at(shape: str, r: float, n: int, spacing: float) -> tuple[float, float]:
    """The point ``r`` slots along the shape, ``r`` fractional: on the straight between
    the two slots it falls between."""
    i = math.floor(r)
    w = r - i
    ax, ay = slot_point(shape, i, n, spacing)
    if w < 1e-12:
        return (ax, ay)
    bx, by = slot_point(shape, i + 1, n, spacing)
    return (ax + w * (bx - ax), ay + w * (by - ay))


def slot_points(shape: str, n: int, spacing: float) -> np.ndarray:
    """All ``n`` slots, shape frame, as an (n, 2) array."""
    if shape == "spiral":
        pts, _ = curve(shape, n, spacing, per_slot=1)
        return pts[:n]
    return np.array([slot_point(shape, k, n, spacing) for k in range(n)], dtype=float).reshape(n, 2)


def curve(shape: str, n: int, spacing: float, per_slot: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """The shape's curve through its slots as a fine polyline, and the arc position of each
    vertex in slots (vertex ``j * per_slot`` is slot ``j``). The ring closes back to the
    min; the square's corners are vertices."""
    ks = np.arange((n - 1) * per_slot + 1) / per_slot
    if shape == "ring":
        ks = np.arange(n * per_slot + 1) / per_slot
        r = n * spacing / (2 * math.pi)
        a = 2 * math.pi * ks / n
        pts = np.column_stack([r - r * np.cos(a), r * np.sin(a)])
    elif shape == "square":
        # the whole outline, corners included, from the min round to the min; the
        # position along it is in spacings of outline (a cut corner counts sqrt 2)
        m = square_side(n)
        big, c = _square(m)
        way = [(c, 0.0), (big, 0.0), (big, big), (0.0, big), (0.0, 0.0), (c, 0.0)]
        uv, ks = [np.array(way[:1])], [np.zeros(1)]
        for (ua, va), (ub, vb) in itertools.pairwise(way):
            steps = max(1, math.ceil(math.hypot(ub - ua, vb - va) * per_slot))
            f = np.arange(1, steps + 1) / steps
            uv.append(np.column_stack([ua + (ub - ua) * f, va + (vb - va) * f]))
            ks.append(ks[-1][-1] + f * math.hypot(ub - ua, vb - va))
        uv_all, ks = np.vstack(uv), np.concatenate(ks)
        pts = np.array([_square_frame(u, v, m, spacing) for u, v in uv_all])
    elif shape == "spiral":
        # slot 0 is the centre, off the arm: the first stretch is the straight hop to slot 1
        b = spacing / (2 * math.pi)
        phi = _spiral_phis(np.maximum(0.0, ks - 1) * spacing / b)
        r = b * phi
        pts = np.column_stack([r * np.cos(phi - 2 * math.pi), r * np.sin(phi - 2 * math.pi)])
        first = ks <= 1
        pts[first] = np.column_stack([ks[first] * spacing, np.zeros(int(first.sum()))])
    else:
        raise ValueError(f"unknown shape {shape!r}")
    return pts, ks


def rotate(pts: np.ndarray, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return pts @ np.array([[c, s], [-s, c]])
