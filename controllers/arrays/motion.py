"""Where a robot goes, the parts both rules share (``controllers/sorting/motion.py``): toward
a partner out of reach, the path robot's wider midpoint, and a branch robot beside its
parent. Same arguments as ``sort.py``."""

from __future__ import annotations

import numpy as np
from numba import njit

from controllers.arrays.pymath import hypot
from controllers.arrays.sort import NONE, find, my_child, my_root, seen_at


@njit(cache=True)
def toward(me, S, P, sn: int):
    j = seen_at(me, S, sn)
    if j < 0:
        return 0.0, 0.0
    x, y = S[j].x, S[j].y
    d = hypot(x, y)
    return (x / d * P.speed, y / d * P.speed) if d > 1e-9 else (0.0, 0.0)


@njit(cache=True)
def wide_goal(me, H, ht, S, P, gx: float, gy: float):
    sx, sy, n = gx, gy, 1
    for k in range(2, P.goal_pairs + 1):
        ja = jb = -1
        for i in range(me.nheard):
            m = H[i]
            if ht[i] < me.round - 2 or not (m.on_path and m.go) or m.epoch != me.epoch:
                continue
            if not my_root(me, m):
                continue
            j = seen_at(me, S, m.sn)
            if j < 0:
                continue
            if m.dist == me.dist - k:
                ja = j
            if m.dist == me.dist + k:
                jb = j
        if ja < 0 or jb < 0:
            break
        sx += (S[ja].x + S[jb].x) / 2
        sy += (S[ja].y + S[jb].y) / 2
        n += 1
    return sx / n, sy / n


@njit(cache=True)
def beside_parent(me, H, S, P, px: float, py: float):
    pm = H[find(H, me.nheard, me.parent)]
    if pm.on_path:
        ja, jb = seen_at(me, S, pm.parent), seen_at(me, S, pm.fparent)
        if ja >= 0 and jb >= 0:
            lx, ly = S[jb].x - S[ja].x, S[jb].y - S[ja].y
            norm = hypot(lx, ly)
            if norm > 1e-9:
                nx, ny = -ly / norm, lx / norm
                if nx * -px + ny * -py < 0:
                    nx, ny = -nx, -ny
                off = P.beside
                return px + nx * off, py + ny * off
    d = hypot(px, py)
    stop = 2 * P.radius + P.clearance + P.standoff_extra
    if d <= stop:
        return 0.0, 0.0
    return px / d * (d - stop), py / d * (d - stop)


@njit(cache=True)
def tree_ids(me, H, S, mep: int, ids) -> int:
    """My tree neighbours whose place I know, into ``ids``: parent, children, the partner
    of my request and the child I accepted (``tree``, as the controller lists them); their
    count."""
    cand = np.empty(me.nheard + 3, np.int64)
    c = 0
    cand[c] = me.parent
    c += 1
    for i in range(me.nheard):
        if my_child(me, H[i], mep):
            cand[c] = H[i].sn
            c += 1
    cand[c] = me.req_target if me.req else NONE
    cand[c + 1] = me.acc_child if me.acc else NONE
    c += 2
    n = 0
    for k in range(c):
        sn = cand[k]
        if sn == NONE or seen_at(me, S, sn) < 0:
            continue
        dup = False
        for q in range(n):
            dup = dup or ids[q] == sn
        if not dup:
            ids[n] = sn
            n += 1
    return n
