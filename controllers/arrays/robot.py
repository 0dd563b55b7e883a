"""One robot's round on its own rows (``controllers/robot.py`` with the paper's rule), and
the loop that gives each robot its rows.

``robot_round`` is called with the robot's state record, its memory tables, the messages
delivered to it and its own readings; it writes its broadcast into ``out`` and returns
its commanded step. ``swarm_round`` only slices those per robot: no robot's kernel sees
another's row.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from controllers.arrays.avoid import follow_the_gap, limit_step, obstacles, pull_back
from controllers.arrays.pymath import hypot
from controllers.arrays.sort import (
    NONE,
    elect,
    feedback,
    find,
    freshness,
    handshake,
    my_child,
    my_root,
    restart,
    seen_at,
)

STUCK_ROUNDS = 3
ESCAPE_ROUNDS = 5


# ----------------------------------------------------------------- memory
@njit(cache=True)
def _recall(me, S, P, nb_sn, nb_xy, at) -> None:
    """``_recall``: this round's neighbours, and those heard lately where last heard;
    ``at``: where each already is in my table (``locate``)."""
    now = me.round
    for k in range(len(nb_sn)):
        j = at[k]
        if j < 0:
            j = me.nseen
            me.nseen += 1
            S[j].sn = nb_sn[k]
        S[j].x, S[j].y, S[j].t = nb_xy[k, 0], nb_xy[k, 1], now
    horizon = now - P.neighbour_memory
    kept = 0
    for j in range(me.nseen):
        if S[j].t >= horizon:
            if kept != j:
                S[kept] = S[j]
            kept += 1
    me.nseen = kept


@njit(cache=True)
def _hear(me, H, ht, P, inbox, at) -> None:
    for k in range(len(inbox)):
        i = at[k]
        if i < 0:
            i = me.nheard
            me.nheard += 1
        H[i] = inbox[k]
        ht[i] = me.round
    if me.round % 4 == 0:
        horizon = me.round - P.neighbour_timeout
        kept = 0
        for i in range(me.nheard):
            if ht[i] >= horizon:
                if kept != i:
                    H[kept] = H[i]
                    ht[kept] = ht[i]
                kept += 1
        me.nheard = kept


# ----------------------------------------------------------------- motion
@njit(cache=True)
def _toward(me, S, P, sn: int):
    j = seen_at(me, S, sn)
    if j < 0:
        return 0.0, 0.0
    x, y = S[j].x, S[j].y
    d = hypot(x, y)
    return (x / d * P.speed, y / d * P.speed) if d > 1e-9 else (0.0, 0.0)


@njit(cache=True)
def _keep(me, H, S, P, mep: int):
    """The tree neighbours my step must stay in range of: rows x, y, slack."""
    ids = np.empty(me.nheard + 3, np.int64)
    n = 0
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
    for k in range(c):
        sn = cand[k]
        if sn == NONE or seen_at(me, S, sn) < 0:
            continue
        dup = False
        for q in range(n):
            if ids[q] == sn:
                dup = True
        if not dup:
            ids[n] = sn
            n += 1
    keep = np.empty((n, 3))
    for q in range(n):
        j = seen_at(me, S, ids[q])
        keep[q, 0], keep[q, 1] = S[j].x, S[j].y
        keep[q, 2] = (me.round - S[j].t) * P.speed + 0.0
    return keep


@njit(cache=True)
def _wide_goal(me, H, ht, S, P, gx: float, gy: float):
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
def _beside_parent(me, H, S, P, px: float, py: float):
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
def _motion(me, H, ht, S, P, mep: int):
    """``_motion`` under the paper's rule: (goal x, goal y, keep)."""
    keep = _keep(me, H, S, P, mep)
    if me.go and (me.parent == NONE or (me.key_v == me.gmax_v and me.sn == me.gmax_s)):
        return 0.0, 0.0, keep  # the min and the max hold still
    jp = seen_at(me, S, me.parent)
    if jp < 0:
        me.need = 0.0
        return 0.0, 0.0, keep
    px, py = S[jp].x, S[jp].y
    own, gx, gy = True, 0.0, 0.0
    jt = seen_at(me, S, me.approach) if me.approach != NONE else -1
    if jt >= 0:
        gx, gy = _toward(me, S, P, me.approach)
    elif me.on_path:
        jf = seen_at(me, S, me.fparent)
        if jf < 0:
            own = False
        else:
            gx, gy = (px + S[jf].x) / 2, (py + S[jf].y) / 2
            if P.goal_pairs > 1:
                gx, gy = _wide_goal(me, H, ht, S, P, gx, gy)
    else:
        gx, gy = _beside_parent(me, H, S, P, px, py)
    if jt >= 0:
        me.need = hypot(S[jt].x, S[jt].y)
    else:
        me.need = hypot(gx, gy) if own else 0.0
    if not own:
        return 0.0, 0.0, keep
    n = hypot(gx, gy)
    if n > P.speed:
        gx, gy = gx / n * P.speed, gy / n * P.speed
    return gx, gy, keep


# ------------------------------------------------------------------ round
@njit(cache=True)
def _sort(me, H, ht, S, P, inbox, nb_sn, nb_xy, draws, heard_at, seen_at_):
    """``SortingController.step``: (goal x, goal y, keep)."""
    me.round += 1
    _recall(me, S, P, nb_sn, nb_xy, seen_at_)
    _hear(me, H, ht, P, inbox, heard_at)
    newest = me.epoch
    for i in range(me.nheard):
        if H[i].epoch > newest:
            newest = H[i].epoch
    if newest > me.epoch:
        restart(me, P, newest)
    mep = me.epoch
    count = 0
    for i in range(me.nheard):
        if H[i].epoch == mep:
            count += 1
    me.lagging = count < me.nheard
    if not me.go:
        elect(me, H, ht, S, P, mep)
    if me.go:
        feedback(me, H, mep)
        freshness(me, H, ht, S, P, mep)
    if me.go and me.go_round < 0:
        me.go_round = me.round
    if me.go:
        handshake(me, H, ht, S, P, mep, draws)
        feedback(me, H, mep)
        return _motion(me, H, ht, S, P, mep)
    gx, gy = _toward(me, S, P, me.approach)
    return gx, gy, np.empty((0, 3))


@njit(cache=True)
def sort_round(me, H, ht, S, P, inbox, nb_sn, nb_xy, draws):
    """The sort alone, for a robot driven by hand (``controllers/arrays/one.py``)."""
    heard_at = np.empty(len(inbox), np.int64)
    seen_at_ = np.empty(len(nb_sn), np.int64)
    locate(me, H, S, inbox, nb_sn, heard_at, seen_at_)
    return _sort(me, H, ht, S, P, inbox, nb_sn, nb_xy, draws, heard_at, seen_at_)


@njit(cache=True)
def _avoid(gx: float, gy: float, obs, P, escape: bool):
    if not P.fgm:
        return gx, gy, False
    if escape:
        return follow_the_gap(gx, gy, obs, 1.0, 0.0, 360.0, P.sense_range)
    return follow_the_gap(gx, gy, obs, P.alpha, P.beta, P.fov_deg, P.sense_range)


@njit(cache=True)
def robot_round(me, H, ht, S, P, inbox, nb_sn, nb_xy, discs, walls, draws, out, heard_at, seen_at_):
    """Sort, avoid, keep the tree edges (``Robot.step``); (step x, step y, waited).
    ``heard_at`` / ``seen_at_``: where each sender and neighbour already is in my tables
    (``locate``)."""
    gx, gy, keep = _sort(me, H, ht, S, P, inbox, nb_sn, nb_xy, draws, heard_at, seen_at_)
    obs = obstacles(discs, walls, P.radius, P.sense_range, P.margin)
    escape = False
    if me.escaping > 0 and P.fgm:
        me.escaping -= 1
        escape = True
    fx, fy, waited = _avoid(gx, gy, obs, P, escape)
    sx, sy = limit_step(fx, fy, keep, P.safe_link, P.speed)
    anchored = me.go and (me.parent == NONE or (me.key_v == me.gmax_v and me.sn == me.gmax_s))
    if sx == 0.0 and sy == 0.0 and not anchored:
        found, bx, by = pull_back(keep, P.safe_link, P.speed)
        if found:
            fx, fy, waited = _avoid(bx, by, obs, P, False)
            sx, sy = limit_step(fx, fy, keep, P.safe_link, P.speed)
    want = hypot(gx, gy)
    got = hypot(sx, sy)
    if want > 0.05 and got < 0.1 * want:
        me.stuck += 1
        if me.stuck >= STUCK_ROUNDS and P.fgm:
            me.escaping, me.stuck = ESCAPE_ROUNDS, 0
    else:
        me.stuck = 0
    if not (sx == 0.0 and sy == 0.0):
        for j in range(me.nseen):
            S[j].x, S[j].y = S[j].x - sx, S[j].y - sy
    broadcast(me, out)
    return sx, sy, waited


@njit(cache=True)
def broadcast(me, out) -> None:
    """Write the message my state says into ``out`` (``SortingController._message``)."""
    out.sn, out.key_v = me.sn, me.key_v
    out.root_v, out.root_s, out.dist, out.parent = me.root_v, me.root_s, me.dist, me.parent
    out.complete, out.go = me.complete, me.go
    out.sub_v, out.sub_s, out.gmax_v, out.gmax_s = me.sub_v, me.sub_s, me.gmax_v, me.gmax_s
    out.on_path, out.fparent = me.on_path, me.fparent
    out.requesting = me.req
    out.request_to = me.req_target if me.req else NONE
    out.request_op = me.req_op if me.req else 0
    out.request_id = me.req_rid if me.req else 0
    out.accept_to = me.acc_child if me.acc else NONE
    out.accept_id = me.acc_rid if me.acc else 0
    out.epoch, out.seq, out.stale, out.need = me.epoch, me.seq, me.stale, me.need


@njit(cache=True)
def locate(me, H, S, inbox, nb_sn, heard_at, seen_at_) -> int:
    """Where each sender in my inbox, and each neighbour I sense, already is in my tables
    (-1: new), and how many slots the round fills."""
    new = 0
    for k in range(len(inbox)):
        heard_at[k] = find(H, me.nheard, inbox[k].sn)
        new += heard_at[k] < 0
    most = me.nheard + new
    new = 0
    for k in range(len(nb_sn)):
        seen_at_[k] = seen_at(me, S, nb_sn[k])
        new += seen_at_[k] < 0
    return max(most, me.nseen + new)


def _locate_all(state, heard, seen, start, inbox, iptr, nb_sn, nptr, heard_at, seen_at_):
    """``locate`` for every robot, on its own rows; the slots each needs."""
    need = np.empty(len(state), np.int64)
    for i in prange(len(state)):
        me = state[i]
        need[i] = locate(
            me,
            heard[start[i] : start[i] + me.nheard],
            seen[start[i] : start[i] + me.nseen],
            inbox[iptr[i] : iptr[i + 1]],
            nb_sn[nptr[i] : nptr[i + 1]],
            heard_at[iptr[i] : iptr[i + 1]],
            seen_at_[nptr[i] : nptr[i + 1]],
        )
    return need


@njit(cache=True)
def move_blocks(heard, heard_t, seen, old, new, size) -> None:
    """Copy memory blocks within the pool to their new places (-1: a new, empty block),
    front to back, block by block in the order given."""
    for i in range(len(old)):
        if old[i] < 0:
            continue
        for k in range(size[i]):
            heard[new[i] + k] = heard[old[i] + k]
            heard_t[new[i] + k] = heard_t[old[i] + k]
            seen[new[i] + k] = seen[old[i] + k]


def _swarm_round(
    state, heard, heard_t, seen, start, cap, params, inbox, iptr, nb_sn, nb_xy, nptr, discs, dptr,
    walls, wptr, draws, out, steps, waited, heard_at, seen_at_,
) -> None:  # fmt: skip
    """Every robot's round, each on its own rows and its own slice of the round's data
    (no robot reads another's row, so the order of robots does not matter). ``params``
    is the one-row parameter array."""
    for i in prange(len(state)):
        a, b = start[i], start[i] + cap[i]
        sx, sy, w = robot_round(
            state[i],
            heard[a:b],
            heard_t[a:b],
            seen[a:b],
            params[0],
            inbox[iptr[i] : iptr[i + 1]],
            nb_sn[nptr[i] : nptr[i + 1]],
            nb_xy[nptr[i] : nptr[i + 1]],
            discs[dptr[i] : dptr[i + 1]],
            walls[wptr[i] : wptr[i + 1]],
            draws[i],
            out[i],
            heard_at[iptr[i] : iptr[i + 1]],
            seen_at_[nptr[i] : nptr[i + 1]],
        )
        steps[i, 0], steps[i, 1] = sx, sy
        waited[i] = w


# Each loop twice: on one core, and on every core. Robots do not share rows, so both give
# the same result; the engine takes the second only where that is safe (``sim/engine.py``).
locate_all = njit(cache=True)(_locate_all)
locate_all_parallel = njit(cache=True, parallel=True)(_locate_all)
swarm_round = njit(cache=True)(_swarm_round)
swarm_round_parallel = njit(cache=True, parallel=True)(_swarm_round)
