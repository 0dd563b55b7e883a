"""One robot's round on its own rows (``controllers/robot.py``, the paper's rule or the
``slots`` rule on the line with no boundary in sight), and the loop that gives each robot
its rows.

``robot_round`` is called with the robot's state record, its memory tables, the messages
delivered to it and its own readings; it writes its broadcast into ``out`` and returns
its commanded step. ``swarm_round`` only slices those per robot: no robot's kernel sees
another's row.
"""

from __future__ import annotations

import types

import numpy as np
from numba import njit, prange

from controllers.arrays import bug, slots
from controllers.arrays.avoid import (
    follow_the_gap,
    freest_turns,
    limit_step,
    obstacles,
    pull_back,
    straight,
)
from controllers.arrays.motion import beside_parent, toward, tree_ids, wide_goal
from controllers.arrays.pymath import hypot
from controllers.arrays.records import TUG
from controllers.arrays.shapes import closed
from controllers.arrays.sort import (
    NONE,
    _names,
    detour_done,
    elect,
    feedback,
    find,
    fresh,
    fresh_row,
    freshness,
    handshake,
    index,
    leaf,
    restart,
    seen_at,
)
from controllers.robot import CREEP, ESCAPE_ROUNDS, STUCK_ROUNDS
from controllers.sorting.detour import DETOUR_DONE, LEAVE_AFTER, LEAVE_ROUNDS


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
            S[j].lr = -1
        S[j].x, S[j].y, S[j].t = nb_xy[k, 0], nb_xy[k, 1], now
    horizon = now - P.neighbour_memory
    kept = 0
    for j in range(me.nseen):
        if S[j].t >= horizon:
            if kept != j:
                S[kept] = S[j]
            kept += 1
    me.nseen = kept
    index(S, kept)


@njit(cache=True)
def _hear(me, L, H, ht, P, inbox, at) -> None:
    for k in range(len(inbox)):
        i = at[k]
        if i < 0:
            i = me.nheard
            me.nheard += 1
        H[i].sn, H[i].at = L[inbox[k]].sn, inbox[k]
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
    index(H, me.nheard)


# ----------------------------------------------------------------- motion
@njit(cache=True)
def _keep(me, L, H, S, P, mep: int):
    """The tree neighbours my step must stay in range of: rows x, y, slack."""
    ids = np.empty(me.nheard + 3, np.int64)
    n = tree_ids(me, L, H, S, mep, ids)
    keep = np.empty((n, 3))
    for q in range(n):
        j = seen_at(me, S, ids[q])
        keep[q, 0], keep[q, 1] = S[j].x, S[j].y
        keep[q, 2] = (me.round - S[j].t) * P.speed + 0.0
    return keep, ids[:n].copy()


@njit(cache=True)
def _motion(me, L, H, ht, S, P, mep: int):
    """``_motion`` under the paper's rule: (goal x, goal y, keep, keep ids)."""
    keep, kept = _keep(me, L, H, S, P, mep)
    if me.go and (me.parent == NONE or (me.key_v == me.gmax_v and me.sn == me.gmax_s)):
        return 0.0, 0.0, keep, kept  # the min and the max hold still
    jp = seen_at(me, S, me.parent)
    if jp < 0:
        me.need = 0.0
        return 0.0, 0.0, keep, kept
    px, py = S[jp].x, S[jp].y
    own, gx, gy = True, 0.0, 0.0
    jt = seen_at(me, S, me.approach) if me.approach != NONE else -1
    if jt >= 0:
        gx, gy = toward(me, S, P, me.approach)
    elif me.on_path:
        jf = seen_at(me, S, me.fparent)
        if jf < 0:
            own = False
        else:
            gx, gy = (px + S[jf].x) / 2, (py + S[jf].y) / 2
            if P.goal_pairs > 1:
                gx, gy = wide_goal(me, L, H, ht, S, P, gx, gy)
    else:
        gx, gy = beside_parent(me, L, H, S, P, px, py)
    if jt >= 0:
        me.need = hypot(S[jt].x, S[jt].y)
    else:
        me.need = hypot(gx, gy) if own else 0.0
    if not own:
        return 0.0, 0.0, keep, kept
    n = hypot(gx, gy)
    if n > P.speed:
        gx, gy = gx / n * P.speed, gy / n * P.speed
    return gx, gy, keep, kept


# ------------------------------------------------------------------ round
@njit(cache=True)
def _sort(me, L, H, ht, S, P, inbox, nb_sn, nb_xy, walls, draws, heard_at, seen_at_):
    """``SortingController.step``: (goal x, goal y, keep, keep ids)."""
    me.round += 1
    me.aim_x = me.aim_y = 0.0
    me.following = me.going_round = NONE
    me.folded = False
    _recall(me, S, P, nb_sn, nb_xy, seen_at_)
    _hear(me, L, H, ht, P, inbox, heard_at)
    newest = me.epoch
    for i in range(me.nheard):
        if L[H[i].at].epoch > newest:
            newest = L[H[i].at].epoch
    if newest > me.epoch:
        restart(me, P, newest)
    mep = me.epoch
    count = 0
    for i in range(me.nheard):
        if L[H[i].at].epoch == mep:
            count += 1
    me.lagging = count < me.nheard
    if P.slots:
        slots.align(me, L, H, ht, S, P, mep)
    if not me.go:
        elect(me, L, H, ht, S, P, mep)
    if me.go:
        feedback(me, L, H, ht, P, mep)
        freshness(me, L, H, ht, S, P, mep)
    if me.go and me.go_round < 0:
        me.go_round = me.round
    if me.go:
        handshake(me, L, H, ht, S, P, mep, draws)
        feedback(me, L, H, ht, P, mep)
        if P.slots:
            slots.chain(me, L, H, ht, S, P)
            return slots.motion(me, L, H, ht, S, P, mep, walls)
        return _motion(me, L, H, ht, S, P, mep)
    gx, gy = toward(me, S, P, me.approach)
    return gx, gy, np.empty((0, 3)), np.empty(0, np.int64)


@njit(cache=True)
def sort_round(me, L, H, ht, S, P, inbox, nb_sn, nb_xy, walls, draws):
    """The sort alone, for a robot driven by hand (``controllers/arrays/one.py``)."""
    heard_at = np.empty(len(inbox), np.int64)
    seen_at_ = np.empty(len(nb_sn), np.int64)
    locate(me, L, H, S, inbox, nb_sn, heard_at, seen_at_)
    return _sort(me, L, H, ht, S, P, inbox, nb_sn, nb_xy, walls, draws, heard_at, seen_at_)


@njit(cache=True)
def _avoid(gx: float, gy: float, obs, P, escape: bool):
    if not P.fgm:
        return gx, gy, False
    if escape:
        turns = freest_turns(obs, P.shaped, True)  # escape_free on a shape, else escape
        return follow_the_gap(gx, gy, obs, 1.0, 0.0, 360.0, P.sense_range, turns)
    return follow_the_gap(gx, gy, obs, P.alpha, P.beta, P.fov_deg, P.sense_range)


@njit(cache=True)
def robot_round(
    me, L, H, ht, S, P, inbox, nb_sn, nb_xy, discs, walls, draws, out, heard_at, seen_at_
):
    """Sort, avoid, keep the tree edges (``Robot.step``); (step x, step y, waited).
    ``heard_at`` / ``seen_at_``: where each sender and neighbour already is in my tables
    (``locate``)."""
    gx, gy, keep, kept = _sort(
        me, L, H, ht, S, P, inbox, nb_sn, nb_xy, walls, draws, heard_at, seen_at_
    )
    if P.slots:
        if me.following != me.f_following:
            # a new aim: the side I follow a wall by was chosen for the old one
            me.f_following = me.following
            bug.reset(me)
        if len(walls) > 0:
            found, bx, by = bug.follow(
                me, me.aim_x, me.aim_y, walls, P,
                me.following != NONE,
                me.nheld > 0 and slots.followed(me, L, H, ht, kept),
                me.nheld > 0,
                me.detour > 0,
            )  # fmt: skip
            if found:
                gx, gy = bx, by
        else:
            me.f_active = False
    obs = obstacles(discs, walls, P.radius, P.sense_range, P.margin)
    escape = False
    if me.escaping > 0 and P.fgm:
        me.escaping -= 1
        escape = True
    fx, fy, waited = _avoid(gx, gy, obs, P, escape)
    to_aim = hypot(me.aim_x, me.aim_y)
    creeping = False
    if P.slots and P.fgm and not me.f_active and to_aim < CREEP * P.radius:
        # within a few radii of its aim, a robot takes the free part of the way
        cx, cy, cw = straight(gx, gy, obs)
        if hypot(cx, cy) >= 1e-3:
            fx, fy, waited, creeping = cx, cy, cw, True
    sx, sy = limit_step(fx, fy, keep, P.safe_link, P.speed)
    if P.slots:
        _holders(me, fx, fy, sx, sy, keep, kept, P)
    if sx == 0.0 and sy == 0.0 and not slots.anchored(me, P):
        found, bx, by = pull_back(keep, P.safe_link, P.speed)
        if found:
            fx, fy, waited = _avoid(bx, by, obs, P, False)
            sx, sy = limit_step(fx, fy, keep, P.safe_link, P.speed)
    want = hypot(gx, gy)
    got = hypot(sx, sy)
    near = P.slots and to_aim < 2 * P.radius
    held = P.slots and me.nheld > 0
    if want > 0.05 and got < 0.1 * want and not (near or creeping or held):
        me.stuck += 1
        if me.stuck >= STUCK_ROUNDS and P.fgm:
            me.escaping, me.stuck = ESCAPE_ROUNDS, 0
    else:
        me.stuck = 0
    _moved(me, L, H, ht, S, P, sx, sy)
    broadcast(me, P, out)
    return sx, sy, waited


@njit(cache=True)
def _holders(me, wx: float, wy: float, sx: float, sy: float, keep, kept, P) -> None:
    """``_holders``: the tree neighbours whose edge alone cuts my step to less than half,
    the ``TUG`` lowest serial numbers, in order."""
    me.nheld = 0
    w = hypot(wx, wy)
    if w < 0.05 or hypot(sx, sy) > 0.5 * w:
        return
    found = np.empty(len(kept), np.int64)
    n = 0
    for q in range(len(kept)):
        ax, ay = limit_step(wx, wy, keep[q : q + 1], P.safe_link, P.speed)
        if hypot(ax, ay) < 0.5 * w:
            found[n] = kept[q]
            n += 1
    found = np.sort(found[:n])
    n = min(n, TUG)
    for q in range(n):
        me.held[q] = found[q]
    me.nheld = n


@njit(cache=True)
def _hang(me, L, H, ht, S, P) -> bool:
    """``Detour._someone_to_hang_from``."""
    for i in range(me.nheard):
        m = L[H[i].at]
        if m.sn == me.parent or m.parent == NONE or m.leaving or not fresh_row(me, L, H, ht, P, i):
            continue
        j = seen_at(me, S, m.sn)
        if j >= 0 and hypot(S[j].x, S[j].y) <= P.safe_link:
            return True
    return False


@njit(cache=True)
def _pin(me, L, H, ht, S, P) -> None:
    """``Detour._pin``: rounds the edge of a parent that cannot follow me (the root, or one
    held back by its own parent) held me back while I followed a wall; too many, and I
    leave the path; and the rounds my parent's edge held me back while I followed a child
    of mine."""
    holds = False
    for q in range(me.nheld):
        holds = holds or me.held[q] == me.parent
    ci = find(H, me.nheard, me.following) if me.following != NONE else -1
    roped = not me.on_path and ci >= 0 and L[H[ci].at].parent == me.sn and holds
    if roped and me.following == me.rope_child:
        me.roped += 1
    elif roped:
        me.roped, me.rope_child = 1, me.following
    else:
        me.roped, me.rope_child = 0, NONE
    if me.detour > 0:
        me.detour -= 1
    at = me.detour > 0 and not me.has_to and detour_done(me)
    me.at_slot = me.at_slot + 1 if at else 0
    if me.at_slot >= LEAVE_AFTER:
        me.detour, me.at_slot = 0, 0
    me.rehang = me.rehang + 1 if me.detour > 0 and holds else 0
    if me.band_end == 0.0 or me.on_path:
        me.band_held = 0
    elif holds:
        me.band_held += 1
    if me.has_to and me.leaving == 0:
        near = hypot(me.to_x, me.to_y) < DETOUR_DONE
        if me.detour == 0 or near or me.rehang >= LEAVE_AFTER:
            me.detour, me.has_to = 0, False  # there, out of time, or held with no way on
    if me.detour == 0 and me.leaving == 0:
        me.end_trip = False
    if me.leaving > 0:
        me.leaving -= 1
        return
    if P.shaped and closed(P.shape) and slots.fold_stuck(me, P):
        me.leaving, me.fold_wait, me.rejoin = LEAVE_ROUNDS, 0, True
        return
    # shut in behind a wall, or on my way round the end of the line (``Detour._pin``)
    if not P.shaped and slots.fold_stuck(me, P) and (me.f_active or me.lane_end != 0.0):
        me.leaving, me.fold_wait, me.rejoin = LEAVE_ROUNDS, 0, False
        me.end_trip = not me.f_active
        return
    pi = fresh(me, L, H, ht, P, me.parent)
    pinned = False
    if me.f_active and me.on_path and pi >= 0 and holds:
        pm = L[H[pi].at]
        pinned = pm.parent == NONE or _names(pm.tug, pm.ntug, pm.parent)
    me.pinned = me.pinned + 1 if pinned else 0
    if me.pinned >= LEAVE_AFTER and me.detour == 0 and me.has_est:
        me.leaving, me.pinned, me.rejoin = LEAVE_ROUNDS, 0, False
        return
    # a branch robot shut in behind a wall from its parent (``Detour._pin``)
    free = pi >= 0 and not L[H[pi].at].leaving and leaf(me, L, H)
    shut = me.f_active and not me.on_path and me.detour == 0 and holds
    me.shut_in = me.shut_in + 1 if shut and free else (me.shut_in if me.f_active else 0)
    jp = seen_at(me, S, me.parent)
    if (
        me.shut_in >= LEAVE_AFTER
        and free
        and jp >= 0
        and not slots.anchored(me, P)
        and _hang(me, L, H, ht, S, P)
    ):
        me.leaving, me.shut_in, me.rejoin = LEAVE_ROUNDS, 0, False
        me.has_to, me.to_x, me.to_y = True, S[jp].x, S[jp].y


@njit(cache=True)
def _moved(me, L, H, ht, S, P, sx: float, sy: float) -> None:
    """``SortingController.moved``: the step taken; remembered places shift the other way."""
    if P.slots:
        _pin(me, L, H, ht, S, P)
    if P.shaped:
        slots.tug_stalled(me, P, sx, sy)
    if sx == 0.0 and sy == 0.0:
        return
    for j in range(me.nseen):
        S[j].x, S[j].y = S[j].x - sx, S[j].y - sy
    if me.has_est:
        me.est_x, me.est_y = me.est_x - sx, me.est_y - sy
    if me.has_to:
        me.to_x, me.to_y = me.to_x - sx, me.to_y - sy
    if me.has_last:
        me.last_x, me.last_y = me.last_x - sx, me.last_y - sy
    if me.has_anchor:
        me.anchor_x, me.anchor_y = me.anchor_x - sx, me.anchor_y - sy
    if P.slots and me.has_theta:
        wx, wy = slots.turn(sx, sy, me.theta)
        if me.has_min:
            me.min_x, me.min_y = me.min_x - wx, me.min_y - wy
        if me.has_max:
            me.max_x, me.max_y = me.max_x - wx, me.max_y - wy


@njit(cache=True)
def broadcast(me, P, out) -> None:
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
    mine = me.troot_v == me.root_v and me.troot_s == me.root_s  # theta refers to my root
    sl = P.slots
    out.succ, out.succ_v, out.succ_s = sl and me.succ, me.succ_v, me.succ_s
    out.has_theta, out.theta = sl and mine and me.has_theta, me.theta
    out.probe_to = me.probe_to if mine else NONE
    out.has_probe, out.probe_x, out.probe_y = mine and me.has_probe, me.probe_x, me.probe_y
    out.has_min, out.min_x, out.min_y = sl and me.has_min, me.min_x, me.min_y
    out.has_max, out.max_x, out.max_y = sl and me.has_max, me.max_x, me.max_y
    out.length = me.length if sl else 0
    out.ntug = me.nheld if sl else 0
    for q in range(TUG):
        out.tug[q] = me.held[q] if q < out.ntug else NONE
    out.follows, out.leaving = me.going_round, me.leaving > 0 or me.detour > 0
    sh = P.shaped
    out.size, out.count = me.size if sh else 0, me.count if sh else 0
    out.has_heading, out.heading = sh and me.has_heading, me.heading
    out.closing, out.stray_word = me.closing if sh else 0, me.stray_word if sh else 0
    out.has_top, out.top_v, out.top_s = sh, me.top_v, me.top_s


@njit(cache=True)
def locate(me, L, H, S, inbox, nb_sn, heard_at, seen_at_) -> int:
    """Where each sender in my inbox, and each neighbour I sense, already is in my tables
    (-1: new), and how many slots the round fills."""
    new = 0
    for k in range(len(inbox)):
        heard_at[k] = find(H, me.nheard, L[inbox[k]].sn)
        new += heard_at[k] < 0
    most = me.nheard + new
    new = 0
    for k in range(len(nb_sn)):
        seen_at_[k] = seen_at(me, S, nb_sn[k])
        new += seen_at_[k] < 0
    return max(most, me.nseen + new)


def _locate_all(state, log, heard, seen, start, inbox, iptr, nb_sn, nptr, heard_at, seen_at_):
    """``locate`` for every robot, on its own rows; the slots each needs."""
    need = np.empty(len(state), np.int64)
    for i in prange(len(state)):
        me = state[i]
        need[i] = locate(
            me,
            log,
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
    state, log, heard, heard_t, seen, start, cap, params, inbox, iptr, nb_sn, nb_xy, nptr, discs,
    dptr, walls, wptr, draws, out, steps, waited, heard_at, seen_at_,
) -> None:  # fmt: skip
    """Every robot's round, each on its own rows and its own slice of the round's data
    (no robot reads another's row, so the order of robots does not matter). ``params``
    is the one-row parameter array."""
    for i in prange(len(state)):
        a, b = start[i], start[i] + cap[i]
        sx, sy, w = robot_round(
            state[i],
            log,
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


def _twin(f, name: str):
    """``f`` under another name. Numba files a cached kernel under its function's name and
    first line, not under its compile options: a loop compiled on one core and on every
    core from the same function shares one cache entry, and a process can load the other
    version (on every core, in a pool's process, is fatal under OpenMP after a fork)."""
    g = types.FunctionType(f.__code__, f.__globals__, name, f.__defaults__, f.__closure__)
    g.__qualname__ = name
    return g


# Each loop twice: on one core, and on every core. Robots do not share rows, so both give
# the same result; the engine takes the second only where that is safe (``sim/engine.py``).
locate_all = njit(cache=True)(_locate_all)
locate_all_parallel = njit(cache=True, parallel=True)(_twin(_locate_all, "_locate_all_wide"))
swarm_round = njit(cache=True)(_swarm_round)
swarm_round_parallel = njit(cache=True, parallel=True)(_twin(_swarm_round, "_swarm_round_wide"))
