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
def wide_goal(me, L, H, ht, S, P, gx: float, gy: float):
    sx, sy, n = gx, gy, 1
    for k in range(2, P.goal_pairs + 1):
        ja = jb = -1
        for i in range(me.nheard):
            m = L[H[i].at]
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
def beside_parent(me, L, H, S, P, px: float, py: float):
    pm = L[H[find(H, me.nheard, me.parent)].at]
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


_EMPTY = np.iinfo(np.int64).min  # a slot never used
_DUMMY = np.iinfo(np.int64).min + 1  # a slot whose key was discarded


@njit(cache=True, inline="always")
def _hash(k: int) -> np.uint64:
    """CPython's hash of a small int, as an unsigned size (-1 hashes to -2)."""
    return np.uint64(-2 if k == -1 else k)


@njit(cache=True)
def _insert_clean(table, mask: int, k: int) -> None:
    hs = _hash(k)
    perturb = hs
    i = np.int64(hs & np.uint64(mask))
    while True:
        if table[i] == _EMPTY:
            table[i] = k
            return
        if i + 9 <= mask:
            for j in range(1, 10):
                if table[i + j] == _EMPTY:
                    table[i + j] = k
                    return
        perturb >>= np.uint64(5)
        i = np.int64((np.uint64(i) * np.uint64(5) + np.uint64(1) + perturb) & np.uint64(mask))


@njit(cache=True)
def _set_add(table, fill_used, k: int):
    """``set.add`` as CPython 3.11 does it (``setobject.c``); the table, maybe resized."""
    hs = _hash(k)
    mask = len(table) - 1
    i = np.int64(hs & np.uint64(mask))
    free = -1
    perturb = hs
    while True:
        probes = 9 if i + 9 <= mask else 0
        e = i
        while True:
            if table[e] == _EMPTY:
                if free >= 0:
                    table[free] = k
                    fill_used[1] += 1
                    return table
                fill_used[0] += 1
                fill_used[1] += 1
                table[e] = k
                if fill_used[0] * 5 < mask * 3:
                    return table
                size = 8
                while size <= fill_used[1] * 4:
                    size <<= 1
                new = np.full(size, _EMPTY, np.int64)
                for q in range(len(table)):
                    if table[q] != _EMPTY and table[q] != _DUMMY:
                        _insert_clean(new, size - 1, table[q])
                fill_used[0] = fill_used[1]
                return new
            if table[e] == k:
                return table
            if table[e] == _DUMMY and free < 0:
                free = e
            e += 1
            if probes == 0:
                break
            probes -= 1
        perturb >>= np.uint64(5)
        i = np.int64((np.uint64(i) * np.uint64(5) + np.uint64(1) + perturb) & np.uint64(mask))


@njit(cache=True)
def tree_ids(me, L, H, S, mep: int, ids) -> int:
    """My tree neighbours whose place I know, into ``ids``: parent, children, the partner
    of my request and the child I accepted, in the order the controller's set of them
    iterates (``tree = {parent, *children}``, then ``add``, ``discard(NONE)``): an edge
    pulled back at full length ties with another now and then, and the first kept wins.
    Their count."""
    table = np.full(8, _EMPTY, np.int64)
    fill_used = np.zeros(2, np.int64)
    table = _set_add(table, fill_used, me.parent)
    for i in range(me.nheard):
        if my_child(me, L[H[i].at], mep):
            table = _set_add(table, fill_used, H[i].sn)
    if me.req:
        table = _set_add(table, fill_used, me.req_target)
    if me.acc:
        table = _set_add(table, fill_used, me.acc_child)
    n = 0
    for q in range(len(table)):
        sn = table[q]
        if sn in (_EMPTY, _DUMMY, NONE):  # discard(NONE)
            continue
        if seen_at(me, S, sn) >= 0:
            ids[n] = sn
            n += 1
    return n
