"""The ``slots`` rule on one robot's rows, on the line: the turn into the root's frame, rank,
length and both ends read along the tree (``controllers/sorting/trees.py``), and the way
to the slot, by a lane when the straight way makes no progress, or to where a branch robot
waits (``controllers/sorting/motion.py``). Same arguments as ``sort.py``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from controllers.arrays.bug import behind_wall, wall_point
from controllers.arrays.motion import beside_parent, toward, tree_ids, wide_goal
from controllers.arrays.pymath import hypot
from controllers.arrays.shapes import (
    SPIRAL,
    centre,
    closed,
    loose,
    outside,
    shape_n,
    shape_slot,
    slot_point,
    stretch,
    turn,
    wrap,
)
from controllers.arrays.sort import (
    NONE,
    end_point,
    find,
    fresh,
    is_tugger,
    key_lt,
    my_root,
    seen_at,
)
from controllers.sorting.detour import DETOUR_DONE, FOLD_AFTER
from controllers.sorting.motion import (
    ANCHOR_NEAR,
    ANCHOR_PATIENCE,
    BAND_FAR,
    END_ALIGN,
    END_PAST,
    FOLLOW_GIVE,
    GO_HOLD,
    LANE_SEARCH,
    NARROW_SPARE,
    NOISY_BAND,
    NOISY_MEAN,
    NOISY_NEWS,
    NOISY_WIDEST,
    ROOM_EPS,
    ROOM_OVER,
    ROOM_SLIDE,
    SCATTER_GAIN,
    TUG_MEMORY,
    TUG_PATIENCE,
    TUG_SLACK,
    UNTUGGED,
)
from controllers.sorting.trees import CLOSE_HOLD, CLOSE_PACE, CLOSE_PATIENCE


# --------------------------------------------------------------- geometry
@njit(cache=True, inline="always")
def square(x: float) -> float:
    """``x ** 2`` as CPython computes it, through the C library's ``pow``, which differs
    from ``x * x`` in the last bit for about one value in a thousand: an exponent the
    compiler cannot see as a constant keeps it from turning the call into ``x * x``."""
    return math.pow(x, 2.0 + 0.0 * x)


@njit(cache=True)
def theta_from(ix: float, iy: float, yx: float, yy: float, your_theta: float):
    """``slots.theta_from``: (found, my turn into the root's frame)."""
    if hypot(ix, iy) < 1e-6 or hypot(yx, yy) < 1e-6:
        return False, 0.0
    mine = math.atan2(iy, ix)
    yours = math.atan2(-yy, -yx)
    return True, wrap(your_theta - (mine - yours))


@njit(cache=True)
def beside_ref(ax, ay, bx, by, off: float, rx: float, ry: float, toward: bool):
    """``beside_gap`` with ``ref`` and ``toward``."""
    mx, my = (ax + bx) / 2, (ay + by) / 2
    lx, ly = bx - ax, by - ay
    norm = hypot(lx, ly)
    if norm < 1e-9:
        return mx, my
    nx, ny = -ly / norm, lx / norm
    s = nx * (rx - mx) + ny * (ry - my)
    if (s < 0) if toward else (s > 0):
        nx, ny = -nx, -ny
    return mx + nx * off, my + ny * off


@njit(cache=True)
def beside_gap(ax: float, ay: float, bx: float, by: float, off: float):
    return beside_ref(ax, ay, bx, by, off, 0.0, 0.0, True)


@njit(cache=True)
def beside_shape(me, P, ax: float, ay: float, bx: float, by: float):
    """``_beside``: ``beside_gap``, on a ring or a square on my side of the shape."""
    if not (closed(P.shape) and me.has_theta and me.has_min and me.has_heading):
        return beside_gap(ax, ay, bx, by, P.beside)
    if me.count == 0:
        return beside_gap(ax, ay, bx, by, P.beside)
    n, sp = shape_n(me), P.spacing * me.factor
    ux, uy = turn(-me.min_x, -me.min_y, -me.heading)
    off = outside(P.shape, n, sp, ux, uy)
    if abs(off) <= sp / 2:
        return beside_gap(ax, ay, bx, by, P.beside)
    _, c0, c1 = centre(P.shape, n, sp)
    rcx, rcy = turn(c0, c1, me.heading)
    cx, cy = turn(me.min_x + rcx, me.min_y + rcy, -me.theta)
    return beside_ref(ax, ay, bx, by, P.beside, cx, cy, off < 0)


# --------------------------------------------------------------- the frame
@njit(cache=True)
def align(me, L, H, ht, S, P, mep: int) -> None:
    """``_align``: my theta from neighbours' probes of me, then a probe of my own."""
    if not (me.troot_v == me.root_v and me.troot_s == me.root_s):
        me.has_theta = False
        me.troot_v, me.troot_s = me.root_v, me.root_s
        me.tsum_c = me.tsum_s = 0.0
    if me.key_v == me.root_v and me.sn == me.root_s:
        me.has_theta, me.theta = True, 0.0
    else:
        # only probes of me count, taken in serial order: the few are sorted, not all
        # that I hear (in a crowd of 300 that sort was a third of a robot's round)
        sns = np.empty(me.nheard, np.int64)
        rows = np.empty(me.nheard, np.int64)
        k = 0
        for i in range(me.nheard):
            m = L[H[i].at]
            if m.epoch == mep and m.probe_to == me.sn:
                sns[k], rows[k] = H[i].sn, i
                k += 1
        order = np.argsort(sns[:k])
        for q in range(k):
            i = rows[order[q]]
            m = L[H[i].at]
            if not m.has_theta or not m.has_probe:
                continue
            if not my_root(me, m) or ht[i] != me.round:
                continue
            j = seen_at(me, S, m.sn)
            if j < 0 or S[j].lr != me.round - 1:
                continue
            bx, by = S[j].lx, S[j].ly
            still = not (me.go or m.go) or hypot(bx - S[j].x, by - S[j].y) < P.still
            if not still:
                continue
            ok, sample = theta_from(bx, by, m.probe_x, m.probe_y, m.theta)
            if not ok:
                continue
            w = square(bx) + square(by)
            me.tsum_c = me.tsum_c + w * math.cos(sample)
            me.tsum_s = me.tsum_s + w * math.sin(sample)
            me.has_theta, me.theta = True, math.atan2(me.tsum_s, me.tsum_c)
    me.probe_to, me.has_probe = NONE, False
    if me.has_theta:
        # sorted(sn for near if without a theta) or sorted(near), near: my root's, in reach
        best_without = NONE
        n_without = n_near = 0
        sns = np.empty(me.nheard, np.int64)
        without = np.empty(me.nheard, np.bool_)
        for i in range(me.nheard):
            m = L[H[i].at]
            if m.epoch != mep or not my_root(me, m) or seen_at(me, S, m.sn) < 0:
                continue
            sns[n_near], without[n_near] = m.sn, not m.has_theta
            n_without += not m.has_theta
            n_near += 1
        if n_near > 0:
            pick = sns[:n_near][without[:n_near]] if n_without > 0 else sns[:n_near]
            # the serial at this round's place in sorted order (serials are unique)
            best_without = np.partition(pick, me.round % len(pick))[me.round % len(pick)]
            j = seen_at(me, S, best_without)
            me.probe_to, me.has_probe = best_without, True
            me.probe_x, me.probe_y = S[j].x, S[j].y
    for j in range(me.nseen):
        S[j].lx, S[j].ly, S[j].lr = S[j].x, S[j].y, me.round


# ------------------------------------------------------- along the tree
@njit(cache=True)
def walk(me, L, H, ht, S, P, first: int, down: bool):
    """``_walk``: (row of the farthest robot I sense along the tree from ``first``, hops,
    the largest key on the way as value and serial); row -1 when ``first`` is not heard
    lately or not sensed."""
    i = fresh(me, L, H, ht, P, first)
    if i < 0 or seen_at(me, S, first) < 0:
        return -1, 0, 0.0, 0
    hops = 1
    visited = np.empty(me.nheard + 2, np.int64)
    visited[0], visited[1] = me.sn, first
    nv = 2
    tv, ts = L[H[i].at].key_v, int(H[i].sn)  # the largest key on the way
    while True:
        m = L[H[i].at]
        nxt = m.fparent if down else m.parent
        if nxt == NONE or seen_at(me, S, nxt) < 0:
            return i, hops, tv, ts
        for v in range(nv):
            if visited[v] == nxt:
                return i, hops, tv, ts
        n = fresh(me, L, H, ht, P, nxt)
        if n < 0 or not L[H[n].at].go or (down and not L[H[n].at].on_path):
            return i, hops, tv, ts
        if nv == len(visited):
            return i, hops, tv, ts
        visited[nv] = nxt
        nv += 1
        i, hops = n, hops + 1
        if key_lt(tv, ts, L[H[n].at].key_v, H[n].sn):
            tv, ts = L[H[n].at].key_v, int(H[n].sn)


@njit(cache=True)
def chain(me, L, H, ht, S, P) -> None:
    """``_chain``: rank, path length, vectors to both ends in the root's frame; on a shape,
    its heading and how far it has closed."""
    me.off_path = 0 if me.on_path else me.off_path + 1
    fi = fresh(me, L, H, ht, P, me.fparent) if me.fparent != NONE else -1
    me.succ = fi >= 0
    if fi >= 0:
        me.succ_v, me.succ_s = L[H[fi].at].key_v, H[fi].sn
    me.has_min = False
    closing = onward(me.closing)
    me.top_v, me.top_s = me.key_v, me.sn
    if me.parent == NONE:
        me.has_min, me.min_x, me.min_y = True, 0.0, 0.0
    else:
        a, hops, tv, ts = walk(me, L, H, ht, S, P, me.parent, False)
        if a >= 0:
            closing = onward(L[H[a].at].closing)  # its word is a round old
            if P.shaped and me.on_path:
                if L[H[a].at].has_top and key_lt(tv, ts, L[H[a].at].top_v, L[H[a].at].top_s):
                    tv, ts = L[H[a].at].top_v, L[H[a].at].top_s
                if key_lt(me.top_v, me.top_s, tv, ts):
                    me.top_v, me.top_s = tv, ts
            me.dist = L[H[a].at].dist + hops
            if L[H[a].at].has_min and me.has_theta:
                j = seen_at(me, S, H[a].sn)
                ex, ey = turn(S[j].x, S[j].y, me.theta)
                me.has_min, me.min_x, me.min_y = True, ex + L[H[a].at].min_x, ey + L[H[a].at].min_y
    if P.shaped and me.has_min and me.has_theta:
        me.has_last = True
        me.last_x, me.last_y = turn(me.min_x, me.min_y, -me.theta)
    me.has_max, me.length = False, 0
    if me.key_v == me.gmax_v and me.sn == me.gmax_s:
        me.has_max, me.max_x, me.max_y, me.length = True, 0.0, 0.0, me.dist + 1
    elif me.on_path and fi >= 0 and L[H[fi].at].parent == me.sn:
        z, _, _, _ = walk(me, L, H, ht, S, P, me.fparent, True)
        if z >= 0:
            me.length = L[H[z].at].length
            if L[H[z].at].has_max and me.has_theta:
                j = seen_at(me, S, H[z].sn)
                ex, ey = turn(S[j].x, S[j].y, me.theta)
                me.has_max, me.max_x, me.max_y = True, ex + L[H[z].at].max_x, ey + L[H[z].at].max_y
    if not P.shaped:
        return
    if me.length > 0:
        me.span = me.length
    elif not me.on_path and me.parent != NONE:
        pi = fresh(me, L, H, ht, P, me.parent)
        if pi >= 0 and L[H[pi].at].on_path and L[H[pi].at].length > 0:
            me.span = L[H[pi].at].length
    if me.parent == NONE and not me.has_heading:
        # the shape reaches out toward where the max is when motion starts; a root elected
        # after a fault keeps the heading of the shape the swarm has been building
        if me.has_kept:
            me.has_heading, me.heading = True, me.kept_heading
        elif me.has_max and hypot(me.max_x, me.max_y) > 1e-9:
            me.has_heading, me.heading = True, math.atan2(me.max_y, me.max_x)
    nearing(me, P)
    if me.parent == NONE:
        whole = 0 < me.count <= me.length
        wait = me.stray_word > 0 and me.closing == CLOSE_HOLD and me.close_wait < CLOSE_PATIENCE
        me.close_wait = me.close_wait + 1 if whole and wait else 0
        closing = (me.closing if wait else me.closing + 1) if whole else 0
    me.closing = closing
    me.factor = close_up(me, P, closing)


@njit(cache=True)
def nearing(me, P) -> None:
    """``trees._nearing``: the rounds I, on the path, get no nearer my slot."""
    if not me.on_path or not me.has_est:
        me.stray_best, me.stray_last, me.stray_wait = math.inf, math.inf, 0
        return
    d = hypot(me.est_x, me.est_y)
    moved = me.dist != me.stray_rank or d - me.stray_last > 2 * P.speed
    if moved or d < me.stray_best - P.lane_progress:
        me.stray_best, me.stray_wait, me.stray_rank = d, 0, me.dist
    else:
        me.stray_wait += 1
    me.stray_last = d


@njit(cache=True)
def onward(closing: int) -> int:
    """``trees.onward``: the closing count a round on; 0 and ``CLOSE_HOLD`` stay put."""
    return closing if closing == 0 or closing == CLOSE_HOLD else closing + 1


@njit(cache=True)
def close_up(me, P, closing: int) -> float:
    """``Trees.close_up``: the factor on the shape's spacing, ``closing`` rounds after the
    root learnt the path holds every robot."""
    top = loose(P.shape)
    if top == 1.0 or closing == 0:
        return top
    n = me.count
    px, py = slot_point(P.shape, n - 1, n, P.spacing)
    out = hypot(px, py)
    rate = CLOSE_PACE * P.speed / max(out, 1e-9)
    return max(1.0, top - max(0, closing - CLOSE_HOLD) * rate)


# ------------------------------------------------------------- the goal
@njit(cache=True)
def in_band(me, P, ex: float, ey: float):
    """``_in_band``: zero while my slot's mean is within the dead band plus its standard
    errors; near it, only the step back within that band."""
    band = P.deadband + min(NOISY_WIDEST, NOISY_BAND * math.sqrt(me.scatter / me.hold_n))
    d = hypot(ex, ey)
    if d < band:
        return 0.0, 0.0
    if d < P.goal_jump:
        return ex * (d - band) / d, ey * (d - band) / d
    return ex, ey


@njit(cache=True)
def noisy_goal(me, P, gx: float, gy: float):
    """``_noisy_goal``: near my slot, the mean of the readings since the last news."""
    v, n = me.scatter, me.hold_n
    dx, dy = gx - me.est_x, gy - me.est_y
    e2 = dx * dx + dy * dy
    news = min(2 * P.goal_jump, max(P.goal_jump, NOISY_NEWS * math.sqrt(v)))
    if e2 > news * news:
        ex, ey, n = gx, gy, 1
    else:
        v += SCATTER_GAIN * (e2 - v)
        n = min(n + 1, NOISY_MEAN)
        ex, ey = me.est_x + dx / n, me.est_y + dy / n
    me.est_x, me.est_y, me.hold_n, me.scatter = ex, ey, n, v
    return in_band(me, P, ex, ey)


@njit(cache=True)
def slot_goal(me, P):
    """``_slot_goal``: (found, x, y), my slot on the min-max segment, or my rank's slot of
    the shape, filtered over rounds."""
    n, k = me.length, me.dist
    if not me.has_theta:
        return False, 0.0, 0.0
    if P.shaped:
        if k <= 0:
            return False, 0.0, 0.0
        ok, hx, hy = shape_slot(me, P, k)
        if not ok:
            return False, 0.0, 0.0
        gx, gy = turn(hx, hy, -me.theta)
    else:
        if not me.has_min or not me.has_max:
            return False, 0.0, 0.0
        if n < 3 or not 0 < k < n - 1:
            return False, 0.0, 0.0
        f = k / (n - 1)
        sx = me.min_x + (me.max_x - me.min_x) * f
        sy = me.min_y + (me.max_y - me.min_y) * f
        gx, gy = turn(sx, sy, -me.theta)
    noisy = P.noise > 0
    if noisy and me.has_est and hypot(me.est_x, me.est_y) < P.goal_jump:
        ex, ey = noisy_goal(me, P, gx, gy)
        return True, ex, ey
    if not me.has_est or hypot(gx - me.est_x, gy - me.est_y) > P.goal_jump:
        ex, ey = gx, gy
    else:
        a = P.goal_smoothing
        ex, ey = me.est_x + a * (gx - me.est_x), me.est_y + a * (gy - me.est_y)
    me.has_est, me.est_x, me.est_y = True, ex, ey
    if noisy:
        me.hold_n = 1
        ex, ey = in_band(me, P, ex, ey)
        return True, ex, ey
    if hypot(ex, ey) < P.deadband:
        return True, 0.0, 0.0
    return True, ex, ey


@njit(cache=True)
def body_length(P) -> float:
    """``Motion._body``: my diameter, the unit of the lanes' lengths."""
    return 2.0 * P.radius


@njit(cache=True)
def lane_room(P, lanes: float) -> float:
    """``_lane_room``: how far off a wall must be for ``lanes`` lanes beside the line."""
    return lanes * P.lane + P.radius + P.clearance + 0.3 * body_length(P)


@njit(cache=True)
def walled(nx: float, ny: float, across: float, walls, P, lanes: float):
    """``_walled``: whether a sensed boundary leaves no room for a lane (``lanes`` lanes
    out) on the + and - sides of the line."""
    room = lane_room(P, lanes)
    plus = minus = False
    for w in range(len(walls)):
        ax, ay, bx, by = walls[w, 0], walls[w, 1], walls[w, 2], walls[w, 3]
        for t in (0.0, 0.25, 0.5, 0.75, 1.0):
            c = across + (ax + (bx - ax) * t) * nx + (ay + (by - ay) * t) * ny
            plus = plus or 0 < c < room
            minus = minus or -room < c <= 0
    return plus, minus


@njit(cache=True)
def ends(me, L, H):
    """``_ends``: (found, min x, y, max x, y), the max from my parent on the path when I
    am off it on my way round the end of the line."""
    if not me.has_min:
        return False, 0.0, 0.0, 0.0, 0.0
    if me.has_max:
        return True, me.min_x, me.min_y, me.max_x, me.max_y
    i = find(H, me.nheard, me.parent) if me.end_trip else -1
    if i < 0:
        return False, 0.0, 0.0, 0.0, 0.0
    pm = L[H[i].at]
    if not pm.on_path or not pm.has_min or not pm.has_max:
        return False, 0.0, 0.0, 0.0, 0.0
    x0, y0 = me.min_x, me.min_y
    return True, x0, y0, x0 + pm.max_x - pm.min_x, y0 + pm.max_y - pm.min_y


@njit(cache=True)
def lane_frame(me, L, H, P, gx: float, gy: float):
    """``_lane_frame``: (found, direction x, y, normal x, y, along, across, outside)."""
    if not P.shaped:
        ok, x0, y0, x1, y1 = ends(me, L, H)
        if not ok or not me.has_theta:
            return False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
        ax, ay = turn(x1 - x0, y1 - y0, -me.theta)
        norm = hypot(ax, ay)
        if norm < 1e-9:
            return False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
        ax, ay = ax / norm, ay / norm
        nx, ny = -ay, ax
        mx, my = -gx, -gy
        return True, ax, ay, nx, ny, mx * ax + my * ay, mx * nx + my * ny, 0.0
    k, n = me.dist, shape_n(me)
    reach = min(LANE_SEARCH, math.ceil(hypot(gx, gy) / P.spacing) + 2)
    best, j, found, hx, hy = math.inf, k, False, 0.0, 0.0
    for i in range(k - reach, k + reach + 1):
        ok, vx, vy = shape_slot(me, P, i)
        if ok and 0 <= i < n:
            d = vx * vx + vy * vy
            if d < best:
                best, j, found, hx, hy = d, i, True, vx, vy
    oka, pax, pay = shape_slot(me, P, j - 1)
    okb, pbx, pby = shape_slot(me, P, j + 1)
    if not (found and oka and okb):
        return False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    ax, ay = turn(pbx - pax, pby - pay, -me.theta)
    norm = hypot(ax, ay)
    if norm < 1e-9:
        return False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    ax, ay = ax / norm, ay / norm
    nx, ny = -ay, ax
    tx, ty = turn(hx, hy, -me.theta)
    mx, my = -tx, -ty
    along = (j - k) * P.spacing * me.factor * stretch(me, P) + mx * ax + my * ay
    out = 0.0
    has_c, cx, cy = centre(P.shape, n, P.spacing)
    if has_c:
        cx, cy = turn(cx, cy, me.heading)
        cx, cy = turn(me.min_x + cx - hx, me.min_y + cy - hy, -me.theta)
        out = -1.0 if cx * nx + cy * ny > 0 else 1.0
    return True, ax, ay, nx, ny, along, mx * nx + my * ny, out


@njit(cache=True)
def by_lane(me, L, H, P, gx: float, gy: float, walls):
    """``_by_lane``: the way to my slot, through a lane beside the line (or the shape) when
    the straight way makes no progress."""
    d = hypot(gx, gy)
    body = body_length(P)
    if d < me.lane_best - P.lane_progress:
        me.lane_best, me.lane_wait = d, 0
    else:
        me.lane_wait += 1
    if me.lane_rounds == 0 and me.lane_wait >= P.lane_patience and d > body:
        failed = d > me.lane_from - P.lane_progress
        me.lane_not = me.lane_side if failed else 0.0
        me.lane_from = d
        me.lane_rounds, me.lane_side = P.lane_rounds, 0.0
        me.lane_end = 0.0
    if me.lane_rounds <= 0:
        return gx, gy
    ok, ax, ay, nx, ny, along, across, out = lane_frame(me, L, H, P, gx, gy)
    if not ok:
        return gx, gy
    me.lane_rounds -= 1
    if me.lane_side == 0.0 and out != 0.0:
        # on a ring or a square, a lane outside the shape: a slot on a corner (or on the
        # convex side of any bend) is open to the outside
        plus, minus = walled(nx, ny, across, walls, P, 1.0)
        side = out if not (plus if out > 0 else minus) else -out
        me.lane_side = side if me.lane_not != side else -side
    if me.lane_side == 0.0 and not P.shaped:
        me.lane_side = corridor_lane(me, L, H, P, ax, ay, nx, ny, along, across, walls)
    if me.lane_side == 0.0:
        plus, minus = walled(nx, ny, across, walls, P, 1.0)
        mine = 1.0 if across > 0 else -1.0
        if plus != minus and abs(across) >= 0.5 * body and (plus if mine > 0 else minus):
            me.lane_side = mine  # off the line on the walled side: no way across it
        elif plus != minus:  # a lane against a wall would be no lane at all
            me.lane_side = -1.0 if plus else 1.0
            if not P.shaped and (1.0 if along < 0 else -1.0) != me.lane_side:
                # both ways share the free side: the walled side's way is a second lane
                plus, minus = walled(nx, ny, across, walls, P, 2.0)
                if not (plus if me.lane_side > 0 else minus):
                    me.lane_side *= 2.0
        elif me.lane_not != 0.0:
            me.lane_side = -me.lane_not
        elif abs(across) < 0.5 * body:
            me.lane_side = 1.0 if along < 0 else -1.0
        else:
            me.lane_side = 1.0 if across > 0 else -1.0
    lane = me.lane_side * P.lane
    if abs(along) < 0.3 * body:
        me.lane_rounds, me.lane_end = 0, 0.0
        me.lane_best, me.lane_wait = d, 0
        return gx, gy
    off = lane - across
    if abs(me.lane_end) == 1.0:  # along my side to past the end of the line
        beyond = -me.lane_end * end_along(me, L, H, ax, ay, me.lane_end)
        going, sx, sy = past_end(me.lane_end, beyond, ax, ay, body)
        if going:
            return sx, sy
        me.lane_end *= 2.0
    if me.lane_end != 0.0 or abs(lane) < P.lane - 1e-9:  # across into the lane, then along
        if abs(off) >= END_ALIGN * body:
            return nx * off, ny * off
        me.lane_end = 0.0
    w = max(0.0, min(1.0, 1.0 - abs(off) / (1.2 * body)))
    return -ax * along * w + nx * off, -ay * along * w + ny * off


@njit(cache=True)
def corridor_lane(me, L, H, P, ax: float, ay: float, nx: float, ny: float, along, across, walls):
    """``_corridor_lane``: in a corridor with no room for a second lane on either side,
    the lane to take (a signed multiple of ``lane``), or 0."""
    one, fp, fm = one_lane_a_side(P, nx, ny, across, walls)
    if not one:
        return 0.0
    op, om = narrow_lane(P, fp), narrow_lane(P, fm)
    if op == 0.0 or om == 0.0:
        return 0.0
    way = 1.0 if along < 0 else -1.0
    body = body_length(P)
    mine = (1.0 if across > 0 else -1.0) if abs(across) >= 0.5 * body else way
    side = mine
    if mine != way and me.lane_not * mine > 0:
        side, me.lane_end = way, -way
        trip = abs(end_along(me, L, H, ax, ay, -way)) + END_PAST * body
        me.lane_rounds += math.ceil(2.0 * trip / P.speed)
    return side * (op if side > 0 else om) / P.lane


@njit(cache=True)
def banded(me, L, H, P, gx: float, gy: float, px: float, py: float, walls):
    """``_banded``: a branch robot whose goal is far along a narrow corridor's line comes
    straight out to its side's lane, then goes along it; on the other way's side and no
    nearer for ``lane_rounds`` rounds, it goes round the end of the line behind it."""
    i = find(H, me.nheard, me.parent)
    if i < 0:
        return gx, gy
    pm = L[H[i].at]
    if not pm.on_path or not me.has_theta or not pm.has_min or not pm.has_max:
        return gx, gy
    th = me.theta
    ax, ay = turn(pm.max_x - pm.min_x, pm.max_y - pm.min_y, -th)
    norm = hypot(ax, ay)
    if norm < 1e-9:
        return gx, gy
    ax, ay = ax / norm, ay / norm
    nx, ny = -ay, ax
    along = gx * ax + gy * ay
    mx, my = turn(pm.min_x, pm.min_y, -th)
    across = -((px + mx) * nx + (py + my) * ny)
    end = me.band_end
    body = body_length(P)
    if abs(along) < BAND_FAR * body or (abs(across) < 0.5 * body and abs(end) != 2.0):
        band_reset(me)
        return gx, gy
    one, fp, fm = one_lane_a_side(P, nx, ny, across, walls)
    if not one:
        band_reset(me)
        return gx, gy
    d = hypot(gx, gy)
    if d < me.band_best - P.lane_progress:
        me.band_best, me.band_wait = d, 0
    else:
        me.band_wait += 1
    way = 1.0 if along > 0 else -1.0
    mine = 1.0 if across > 0 else -1.0
    if end == 0.0 and mine != way and me.band_wait >= P.lane_rounds:
        end = -way  # head on, on the other way's side: round the end behind me
        me.band_end = end
    if abs(end) == 1.0:
        qx, qy = end_point(pm, end, th, px, py)
        beyond = -end * (qx * ax + qy * ay)
        going, sx, sy = past_end(end, beyond, ax, ay, body)
        if going:
            return sx, sy
        end = 2.0 * end
        me.band_end = end
    if abs(end) == 2.0:  # across, to the lane on my way's side
        side = -end / 2.0
        lane = narrow_lane(P, fp) if side > 0 else -narrow_lane(P, fm)
        off = lane - across
        if lane != 0.0 and abs(off) >= END_ALIGN * body:
            return nx * off, ny * off
        band_reset(me)
    lane = narrow_lane(P, fp) if across > 0 else -narrow_lane(P, fm)
    if lane == 0.0:
        return gx, gy
    off = lane - across
    if abs(off) >= END_ALIGN * body:
        return nx * off, ny * off
    return ax * along + nx * off, ay * along + ny * off


@njit(cache=True)
def band_reset(me) -> None:
    """``_band_reset``: no way round the end."""
    me.band_end, me.band_best, me.band_wait = 0.0, math.inf, 0


@njit(cache=True)
def one_lane_a_side(P, nx: float, ny: float, across: float, walls):
    """``_one_lane_a_side``: (whether neither side has room for a second lane, room on
    the + side, room on the - side)."""
    fp, fm = side_room(nx, ny, across, walls)
    two = lane_room(P, 2.0)
    return not (fp >= two or fm >= two), fp, fm


@njit(cache=True)
def past_end(end: float, beyond: float, ax: float, ay: float, body: float):
    """``_past_end``: (still going, the step toward ``END_PAST`` body lengths beyond the
    end)."""
    if beyond >= END_PAST * body:
        return False, 0.0, 0.0
    k = (END_PAST + 0.5) * body - beyond
    return True, end * ax * k, end * ay * k


@njit(cache=True)
def end_along(me, L, H, ax: float, ay: float, end: float) -> float:
    """``_end_along``: how far along the line the min (``end`` -1) or max (+1) is."""
    _, x0, y0, x1, y1 = ends(me, L, H)
    ex0 = x0 if end < 0 else x1
    ey0 = y0 if end < 0 else y1
    ex, ey = turn(ex0, ey0, -me.theta)
    return ex * ax + ey * ay


@njit(cache=True)
def narrow_lane(P, free: float) -> float:
    """``_narrow_lane``: how far off the line a lane goes where the wall is ``free`` from
    it; 0: no lane."""
    spare = NARROW_SPARE * body_length(P)
    off = min(P.lane, free - P.radius - P.clearance - spare)
    return off if off >= 2.0 * P.radius + P.clearance + spare / 4 else 0.0


@njit(cache=True)
def side_room(nx: float, ny: float, across: float, walls):
    """``_side_room``: how far the nearest sensed boundary is on the + and - sides."""
    plus = minus = math.inf
    for w in range(len(walls)):
        ax, ay, bx, by = walls[w, 0], walls[w, 1], walls[w, 2], walls[w, 3]
        for t in (0.0, 0.25, 0.5, 0.75, 1.0):
            c = across + (ax + (bx - ax) * t) * nx + (ay + (by - ay) * t) * ny
            if c > 0:
                plus = min(plus, c)
            else:
                minus = min(minus, -c)
    return plus, minus


@njit(cache=True)
def waiting_point(me, L, H, S, P, px: float, py: float):
    """``_waiting_point`` on the line: beside the edge I will be inserted into, or past my
    parent toward the end where my place is."""
    pm = L[H[find(H, me.nheard, me.parent)].at]
    js = seen_at(me, S, pm.fparent) if pm.on_path and pm.fparent != NONE else -1
    bracketed = (
        pm.succ
        and key_lt(pm.key_v, pm.sn, me.key_v, me.sn)
        and key_lt(me.key_v, me.sn, pm.succ_v, pm.succ_s)
    )
    if js >= 0 and bracketed:
        return beside_shape(me, P, px, py, S[js].x, S[js].y)
    if pm.on_path and me.has_theta and P.shaped:
        below = key_lt(me.key_v, me.sn, pm.key_v, pm.sn)
        return shape_wait(me, L, H, S, P, px, py, pm.dist, bracketed, below)
    if pm.on_path and me.has_theta:
        th = me.theta
        if bracketed and pm.has_max and pm.length > pm.dist + 1:
            tx, ty = turn(pm.max_x, pm.max_y, -th)
            f = 1.0 / (pm.length - 1 - pm.dist)
            return beside_gap(px, py, px + tx * f, py + ty * f, P.beside)
        below = key_lt(me.key_v, me.sn, pm.key_v, pm.sn)
        has = pm.has_min if below else pm.has_max
        ex0 = pm.min_x if below else pm.max_x
        ey0 = pm.min_y if below else pm.max_y
        if not bracketed and has and hypot(ex0, ey0) > 1e-9:
            ex, ey = turn(ex0, ey0, -th)
            f = min(1.0, P.seek / hypot(ex, ey))
            return px + ex * f, py + ey * f
    return beside_parent(me, L, H, S, P, px, py)


@njit(cache=True)
def shape_wait(me, L, H, S, P, px: float, py: float, d: int, bracketed: bool, below: bool):
    """``_shape_wait``: my parent's successor is a slot on from my parent, and robots below
    (above) my key lie back (on) along the shape."""
    ok, hx, hy = shape_slot(me, P, d)
    if not ok:
        return beside_parent(me, L, H, S, P, px, py)
    if bracketed:
        okn, nx, ny = shape_slot(me, P, d + 1)
        if not okn:
            return beside_parent(me, L, H, S, P, px, py)
        tx, ty = turn(nx - hx, ny - hy, -me.theta)
        return beside_shape(me, P, px, py, px + tx, py + ty)
    hops = max(1, int(np.rint(P.seek / (P.spacing * me.factor * stretch(me, P)))))
    f = d - hops if below else d + hops
    oka, pax, pay = shape_slot(me, P, f - 1)
    okb, pbx, pby = shape_slot(me, P, f + 1)
    if not (oka and okb) or hypot(pbx - pax, pby - pay) < 1e-9:
        return beside_parent(me, L, H, S, P, px, py)
    ax, ay = turn(pax - hx, pay - hy, -me.theta)
    bx, by = turn(pbx - hx, pby - hy, -me.theta)
    return beside_shape(me, P, px + ax, py + ay, px + bx, py + by)


# ------------------------------------------------------------- the tugs
@njit(cache=True)
def cut_off(me, L, H, ht, S, P, ids, n: int, out) -> int:
    """``_cut_off``: neighbours in reach whose parent is gone, after ``ids[:n]`` in
    ``out``; the new count."""
    lag = me.seq - P.seq_margin
    k = n
    for i in range(me.nheard):
        m = L[H[i].at]
        if ht[i] < me.round - 1 or not m.go or m.epoch != me.epoch or not my_root(me, m):
            continue
        if not (m.stale if P.shaped else m.seq < lag):
            continue
        j = seen_at(me, S, m.sn)
        if j < 0:
            continue
        dup = False
        for q in range(n):
            dup = dup or ids[q] == m.sn
        if dup or hypot(S[j].x, S[j].y) > P.safe_link:
            continue
        out[k] = m.sn
        k += 1
    return k


@njit(cache=True)
def give(me, L, H, ht, sn: int) -> float:
    """``_give``: room on my edge to a neighbour that comes round a wall to me."""
    i = find(H, me.nheard, sn)
    if i < 0 or ht[i] < me.round - 1 or L[H[i].at].follows != me.sn:
        return 0.0
    for q in range(L[H[i].at].ntug):
        if L[H[i].at].tug[q] != me.sn:
            return 0.0
    return FOLLOW_GIVE


@njit(cache=True)
def tugger(me, L, H, ht, S, P, ids, n: int, walls) -> int:
    """``_tugger``: the farthest tree neighbour that says I hold it back; and one behind a
    wall from me, for ``TUG_MEMORY`` rounds after its word or until I see it."""
    now = me.round
    if now < me.untugged_until:
        return NONE
    best, best_d, live = NONE, -1.0, False
    for i in range(me.nheard):
        if not is_tugger(me, L, H, ht, i):
            continue
        sn = H[i].sn
        inside = False
        for q in range(n):
            inside = inside or ids[q] == sn
        if not inside:
            continue
        j = seen_at(me, S, sn)
        d = hypot(S[j].x, S[j].y)
        if not live or d > best_d:
            best, best_d, live = sn, d, True
    if live:
        me.tug_sn, me.tug_until = best, now + TUG_MEMORY
    sn = me.tug_sn
    if sn == NONE or now > me.tug_until:
        return NONE
    inside = False
    for q in range(n):
        inside = inside or ids[q] == sn
    if not inside:
        return NONE
    j = seen_at(me, S, sn)
    seen = not behind_wall(S[j].x, S[j].y, walls, P.sense_range)
    if not live and seen:
        me.tug_sn, me.tug_until = NONE, 0
        return NONE
    return sn


# ------------------------------------------------------------- the step
@njit(cache=True)
def _own_goal(me, L, H, ht, S, P, mep: int, px: float, py: float, lanes: bool, walls):
    """``_own_goal``: (found, x, y)."""
    if me.detour > 0 and me.has_to:
        return True, me.to_x, me.to_y  # shut in off the path: to where my parent was
    if me.detour > 0 and me.has_est:
        if me.end_trip and lanes:  # round the end of the line, by the lanes as before
            gx, gy = by_lane(me, L, H, P, me.est_x, me.est_y, walls)
            return True, gx, gy
        return True, me.est_x, me.est_y
    ja = seen_at(me, S, me.approach) if me.approach != NONE else -1
    if ja >= 0:
        if behind_wall(S[ja].x, S[ja].y, walls, P.sense_range):
            return True, S[ja].x, S[ja].y  # the whole way, for the boundary follower
        gx, gy = toward(me, S, P, me.approach)
        return True, gx, gy
    if me.on_path:
        ok, gx, gy = slot_goal(me, P)
        if ok and taut(me, P):
            jf = seen_at(me, S, me.fparent)
            if jf >= 0:
                return True, (px + S[jf].x) / 2, (py + S[jf].y) / 2
        if ok:
            if lanes:
                gx, gy = by_lane(me, L, H, P, gx, gy, walls)
            return True, gx, gy
        jf = seen_at(me, S, me.fparent)
        if jf < 0:
            return False, 0.0, 0.0
        gx, gy = (px + S[jf].x) / 2, (py + S[jf].y) / 2
        if P.goal_pairs > 1:
            gx, gy = wide_goal(me, L, H, ht, S, P, gx, gy)
        return True, gx, gy
    gx, gy = waiting_point(me, L, H, S, P, px, py)
    if lanes and not P.shaped:
        gx, gy = banded(me, L, H, P, gx, gy, px, py, walls)
    return True, gx, gy


@njit(cache=True)
def motion(me, L, H, ht, S, P, mep: int, walls):
    """``_motion`` under the slots rule: (goal x, goal y, keep, keep ids)."""
    ids = np.empty(2 * me.nheard + 3, np.int64)
    n = tree_ids(me, L, H, S, mep, ids)
    tree_n = n
    n = cut_off(me, L, H, ht, S, P, ids, tree_n, ids)
    keep = np.empty((n, 3))
    for q in range(n):
        j = seen_at(me, S, ids[q])
        keep[q, 0], keep[q, 1] = S[j].x, S[j].y
        keep[q, 2] = (me.round - S[j].t) * P.speed + give(me, L, H, ht, ids[q])
    kept = ids[:n].copy()
    if me.on_path:
        ja, jb = seen_at(me, S, me.parent), seen_at(me, S, me.fparent)
        me.folded = (
            ja >= 0 and jb >= 0 and hypot(S[ja].x - S[jb].x, S[ja].y - S[jb].y) <= P.safe_link
        )
    if me.round - me.go_round < GO_HOLD:
        return 0.0, 0.0, keep, kept
    if anchored(me, P) and me.has_anchor:  # on a shape: the root
        found, gx, gy = to_old_anchor(me, P)
        if found:
            return gx, gy, keep, kept
    if anchored(me, P) and me.parent != NONE and not P.shaped:
        found, gx, gy = room(me, P, walls)
        if found:
            return gx, gy, keep, kept
    if anchored(me, P):
        return 0.0, 0.0, keep, kept  # the min and the max hold still
    jp = seen_at(me, S, me.parent)
    if jp < 0:
        me.need = 0.0
        return 0.0, 0.0, keep, kept
    px, py = S[jp].x, S[jp].y
    t = tugger(me, L, H, ht, S, P, ids, tree_n, walls)
    me.following = t
    lanes = t == NONE and P.shape != SPIRAL
    own, ox, oy = _own_goal(me, L, H, ht, S, P, mep, px, py, lanes, walls)
    ja = seen_at(me, S, me.approach) if me.approach != NONE else -1
    if ja >= 0:
        me.need = hypot(S[ja].x, S[ja].y)
    else:
        me.need = hypot(ox, oy) if own else 0.0
    if t != NONE:
        li = find(H, me.nheard, t)
        if li >= 0:
            me.need = min(me.need, max(0.0, L[H[li].at].need - 0.01))
    if t == NONE and not own:
        return 0.0, 0.0, keep, kept
    gx, gy = (ox, oy) if own else (0.0, 0.0)
    if t != NONE:
        j = seen_at(me, S, t)
        tx, ty = S[j].x, S[j].y
        d = hypot(tx, ty)
        if behind_wall(tx, ty, walls, P.sense_range):
            # go its way round the wall, and ask it for room on our edge to do so
            gx, gy = tx, ty
            me.going_round = t
        else:
            near = P.safe_link - TUG_SLACK
            f = max(0.0, d - near) / d if d > 1e-9 else 0.0
            gx, gy = tx * f, ty * f
    me.aim_x, me.aim_y = gx, gy
    norm = hypot(gx, gy)
    if norm > P.speed:
        gx, gy = gx / norm * P.speed, gy / norm * P.speed
    return gx, gy, keep, kept


@njit(cache=True)
def to_old_anchor(me, P):
    """``_to_old_anchor``: (walking, step x, step y)."""
    gx, gy = me.anchor_x, me.anchor_y
    d = hypot(gx, gy)
    if d < me.anchor_best - ANCHOR_NEAR / 10:
        me.anchor_best, me.anchor_wait = d, 0
    else:
        me.anchor_wait += 1
    if d <= ANCHOR_NEAR or me.anchor_wait >= ANCHOR_PATIENCE:
        me.has_anchor = False
        return False, 0.0, 0.0
    me.aim_x, me.aim_y = gx, gy
    if d > P.speed:
        gx, gy = gx / d * P.speed, gy / d * P.speed
    return True, gx, gy


@njit(cache=True)
def room(me, P, walls):
    """``_room``: (walking, step x, step y), the max making room on a line too short,
    a lane's room off every wall it senses."""
    if not me.has_min or not me.has_theta or me.dist < 1:
        return False, 0.0, 0.0
    mx, my = turn(me.min_x, me.min_y, -me.theta)
    d = hypot(mx, my)
    gap = 2 * P.radius + P.clearance
    short = me.dist * gap - d
    if short <= ROOM_EPS or d < 1e-9:
        return False, 0.0, 0.0
    ux, uy = -mx / d, -my / d
    off = lane_room(P, 1.0)
    bx = by = 0.0  # away from the walls nearer than that, to a lane's room
    for w in range(len(walls)):
        px, py = wall_point(walls, w)
        q = hypot(px, py)
        if not 1e-9 < q < off:
            continue
        into = (ux * px + uy * py) / q
        if into > 0:  # no nearer: slide along it
            ux, uy = ux - into * px / q, uy - into * py / q
        bx, by = bx - (off - q) * px / q, by - (off - q) * py / q
    u = hypot(ux, uy)
    if u < ROOM_SLIDE:
        ux, uy, bx, by = -mx / d, -my / d, 0.0, 0.0  # in a corner: straight away
    else:
        ux, uy = ux / u, uy / u
    go = min(P.speed, short + ROOM_OVER)
    sx, sy = ux * go + bx, uy * go + by
    s = hypot(sx, sy)
    if s > P.speed:
        sx, sy = sx / s * P.speed, sy / s * P.speed
    me.aim_x, me.aim_y = ux * (short + ROOM_OVER) + bx, uy * (short + ROOM_OVER) + by
    return True, sx, sy


@njit(cache=True)
def anchored(me, P) -> bool:
    """The min and the max hold still once the tree goes; on a shape, only the min."""
    top = me.key_v == me.gmax_v and me.sn == me.gmax_s and not P.shaped
    return me.go and (me.parent == NONE or top)


@njit(cache=True)
def tug_stalled(me, P, sx: float, sy: float) -> None:
    """``_tug_stalled``: following a tugger without moving for ``TUG_PATIENCE`` rounds, I
    go my own way for ``UNTUGGED`` rounds."""
    if me.following == NONE:
        me.stalled = 0
        return
    still = hypot(sx, sy) < P.lane_progress / 10
    me.stalled = me.stalled + 1 if still else 0
    if me.stalled >= TUG_PATIENCE:
        me.stalled = 0
        me.tug_sn, me.tug_until = NONE, 0
        me.untugged_until = me.round + UNTUGGED


@njit(cache=True)
def taut(me, P) -> bool:
    """``_taut``: I am on a rope hung round a ring or a square, where no robot can fold."""
    if not (P.shaped and closed(P.shape)):
        return False
    if me.fold_wait < FOLD_AFTER or me.folded or not me.has_est:
        return False
    return hypot(me.est_x, me.est_y) > DETOUR_DONE


@njit(cache=True)
def fold_stuck(me, P) -> bool:
    """``_fold_stuck``: I am the fold of a path hung across the shape, or shut in behind
    a wall on the line."""
    top = me.key_v == me.gmax_v and me.sn == me.gmax_s
    if not me.on_path or me.detour > 0 or not me.has_est or top:
        me.fold_best, me.fold_wait = math.inf, 0
        return False
    d = hypot(me.est_x, me.est_y)
    if d < me.fold_best - P.lane_progress:
        me.fold_best, me.fold_wait = d, 0
    else:
        me.fold_wait += 1
    return me.fold_wait >= FOLD_AFTER and d > DETOUR_DONE and me.nheld > 0 and me.folded


@njit(cache=True)
def followed(me, L, H, ht, kept) -> bool:
    """Whether a tree neighbour is going round a wall to me."""
    for q in range(len(kept)):
        i = find(H, me.nheard, kept[q])
        if i >= 0 and ht[i] >= me.round - 1 and L[H[i].at].follows == me.sn:
            return True
    return False
