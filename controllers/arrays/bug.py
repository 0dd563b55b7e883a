"""Boundary following on one robot's rows (``controllers/bug.py`` step for step): the
follower's state is the ``f_*`` fields of the robot's state record, and ``walls`` are the
sensed segments, rows ax, ay, bx, by in the robot's own frame."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from controllers.arrays.pymath import hypot
from controllers.bug import BEHIND, BoundaryFollower

_F = BoundaryFollower()  # its settings, as constants the kernels are compiled with
PATIENCE, PROGRESS, KEEP, TAUT_KEEP = _F.patience, _F.progress, _F.keep, _F.taut_keep
LONGEST, TURN_AFTER = _F.longest, _F.turn_after


@njit(cache=True)
def reset(me) -> None:
    """A new ``BoundaryFollower``."""
    me.f_active, me.f_side, me.f_hit, me.f_best = False, 1.0, np.inf, np.inf
    me.f_waited = me.f_rounds = me.f_taut = me.f_turns = 0


@njit(cache=True)
def wall_point(walls, w: int):
    """``bug.wall_point``: the point of sensed segment ``w`` nearest me (own frame)."""
    ax, ay, cx, cy = walls[w, 0], walls[w, 1], walls[w, 2], walls[w, 3]
    dx, dy = cx - ax, cy - ay
    dd = dx * dx + dy * dy
    t = 0.0 if dd == 0 else max(0.0, min(1.0, -(ax * dx + ay * dy) / dd))
    return ax + t * dx, ay + t * dy


@njit(cache=True)
def _nearest(walls):
    """``_nearest_wall_point``: (row, x, y, distance); row -1 with no walls."""
    best, bx, by, bd = -1, 0.0, 0.0, 0.0
    for w in range(len(walls)):
        px, py = wall_point(walls, w)
        d = hypot(px, py)
        if best < 0 or d < bd:
            best, bx, by, bd = w, px, py, d
    return best, bx, by, bd


@njit(cache=True)
def _side_toward(ax: float, ay: float, walls, w: int, wx: float, wy: float, reach: float):
    along_x, along_y = wy, -wx
    best, side = math.inf, 1.0
    for e in range(2):
        ex, ey = walls[w, 2 * e], walls[w, 2 * e + 1]
        to_end = hypot(ex, ey)
        known = to_end < reach - 1e-3
        cost = (to_end if known else reach) + hypot(ax - ex, ay - ey)
        if not known:
            cost += reach
        s = 1.0 if along_x * (ex - wx) + along_y * (ey - wy) >= 0 else -1.0
        if cost < best:
            best, side = cost, s
    return side


@njit(cache=True)
def ray_hits_wall(ax: float, ay: float, walls, clearance: float, reach: float) -> bool:
    length = min(hypot(ax, ay), reach)
    if length < 1e-9:
        return False
    ux, uy = ax / hypot(ax, ay), ay / hypot(ax, ay)
    for w in range(len(walls)):
        sx, sy, bx, by = walls[w, 0], walls[w, 1], walls[w, 2], walls[w, 3]
        steps = max(2, int(hypot(bx - sx, by - sy) / 0.2) + 1)
        for k in range(steps + 1):
            px, py = sx + (bx - sx) * k / steps, sy + (by - sy) * k / steps
            along = px * ux + py * uy
            if 0 < along < length + clearance and abs(px * uy - py * ux) < clearance:
                return True
    return False


@njit(cache=True)
def behind_wall(x: float, y: float, walls, reach: float) -> bool:
    """``motion._behind_wall``."""
    return len(walls) > 0 and ray_hits_wall(x, y, walls, BEHIND, reach)


@njit(cache=True)
def follow(
    me, ax: float, ay: float, walls, P, tether: bool, held: bool, taut: bool, may_turn: bool
):
    """``BoundaryFollower.step``: (found, step x, step y)."""
    body = 2.0 * P.radius
    keep = (TAUT_KEEP if taut else KEEP) * body
    dist = hypot(ax, ay)
    w, wx, wy, wd = _nearest(walls)
    if not me.f_active:
        if dist < me.f_best - PROGRESS:
            me.f_best, me.f_waited = dist, 0
        else:
            me.f_waited += 1
        near = w >= 0 and wd < KEEP * body + P.speed
        patient = tether or me.f_waited >= PATIENCE
        if not (near and patient and dist > body):
            return False, 0.0, 0.0
        if not ray_hits_wall(ax, ay, walls, BEHIND, P.sense_range):
            return False, 0.0, 0.0
        me.f_side = _side_toward(ax, ay, walls, w, wx, wy, P.sense_range)
        me.f_active, me.f_hit, me.f_rounds = True, dist, 0
    me.f_rounds += 0 if held else 1
    me.f_taut = me.f_taut + 1 if taut and may_turn else 0
    if me.f_taut >= TURN_AFTER << me.f_turns:
        me.f_side, me.f_taut, me.f_turns = -me.f_side, 0, me.f_turns + 1
    clear = not ray_hits_wall(ax, ay, walls, P.radius + 0.3, P.sense_range)
    nearer = tether or dist < me.f_hit - PROGRESS
    if (nearer and clear) or me.f_rounds > LONGEST:
        me.f_active, me.f_best, me.f_waited = False, dist, 0
        return False, 0.0, 0.0
    if w < 0:
        me.f_active, me.f_best, me.f_waited = False, dist, 0
        return False, 0.0, 0.0
    if wd < 1e-9:
        return False, 0.0, 0.0
    nx, ny = -wx / wd, -wy / wd
    tx, ty = -ny * me.f_side, nx * me.f_side
    push = max(-1.0, min(1.0, keep - wd))
    sx, sy = tx + nx * push, ty + ny * push
    heading = math.atan2(sy, sx)
    look = P.speed + keep
    for k in range(13):
        h = heading - me.f_side * math.radians(15 * k)
        if not ray_hits_wall(look * math.cos(h), look * math.sin(h), walls, 0.8 * keep, look):
            heading = h
            break
    return True, P.speed * math.cos(heading), P.speed * math.sin(heading)
