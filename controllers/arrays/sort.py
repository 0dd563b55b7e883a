"""The topological sort on one robot's rows (``controllers/sorting``): the paper's
operations, and the ``slots`` rule's jumps and re-attachments.

Each function takes the robot's own state record ``me``, its heard messages (``H``: each
sender and where its message is in the log ``L``, ``records.HEARD``; ``ht``: the rounds
they were heard), its remembered neighbour positions ``S`` and the shared parameters
``P``; the message table is searched in the order the controller's dicts keep, so that
every tie falls the same way. ``mep`` is the epoch ``msgs`` was taken in at the start of
the round (``SortingController.step``).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from controllers.arrays.pymath import hypot
from controllers.arrays.shapes import across, closed, turn, wrap
from controllers.sorting.detour import (
    DETOUR_DONE,
    DETOUR_ROUNDS,
    FOLD_AFTER,
    REHANG_AFTER,
    ROPE_AFTER,
    ROPE_GAIN,
    SHUT_ROUNDS,
)
from controllers.sorting.operations import BACK_HOPS, SHORTCUT_FAR
from controllers.sorting.trees import (
    COUNT_DROP,
    COUNT_RISE,
    COUNT_SETTLE,
    STRAY,
    STRAY_STUCK,
    STRAY_WORD,
)

NONE = -1
INSERT, DELETE, NAV_MIN, NAV_MAX, JUMP, REATTACH = 1, 2, 3, 4, 5, 6


@njit(cache=True, inline="always")
def key_lt(av: float, a_s: int, bv: float, b_s: int) -> bool:
    return av < bv or (av == bv and a_s < b_s)


@njit(cache=True, inline="always")
def my_root(me, m) -> bool:
    """``m.root == self.root``."""
    return m.root_v == me.root_v and m.root_s == me.root_s


@njit(cache=True, inline="always")
def my_child(me, m, mep: int) -> bool:
    """A message in ``msgs`` that names me as parent, under my root (``children``)."""
    return m.epoch == mep and m.parent == me.sn and my_root(me, m)


# ------------------------------------------------------------------ lookups
@njit(cache=True, inline="always")
def _home(sn: int, size: int) -> int:
    return (np.int64(sn) * 2654435761) % size


@njit(cache=True)
def index(T, n: int) -> None:
    """Rebuild the hash index of the first ``n`` rows of a table of records keyed by
    ``sn`` (my heard messages or my neighbours' places): open addressing over ``2n``
    slots, two in each row's ``ix`` field, each holding a row number. A robot in a crowd
    remembers a couple of hundred senders and looks them up dozens of times a round,
    which a scan of the table paid for on every lookup. Rows are inserted in order, so
    ``find`` meets the first row with an ``sn`` first, as the scan did."""
    for i in range(n):
        T[i].ix[0] = T[i].ix[1] = -1
    size = 2 * n
    for i in range(n):
        h = _home(T[i].sn, size)
        while T[h >> 1].ix[h & 1] >= 0:
            h = h + 1 if h + 1 < size else 0
        T[h >> 1].ix[h & 1] = i


@njit(cache=True, inline="always")
def find(T, n: int, sn: int) -> int:
    """The row of ``sn`` among the first ``n`` rows of an ``index``-ed table (my heard
    messages with ``me.nheard``, my neighbours' places with ``me.nseen``), -1 if none."""
    if n == 0:
        return -1
    size = 2 * n
    h = _home(sn, size)
    while True:
        i = T[h >> 1].ix[h & 1]
        if i < 0:
            return -1
        if T[i].sn == sn:
            return i
        h = h + 1 if h + 1 < size else 0


@njit(cache=True)
def msg(me, L, H, sn: int, mep: int) -> int:
    """``msgs.get(sn)``: its message if of the epoch ``msgs`` was taken in."""
    if sn == NONE:
        return -1
    i = find(H, me.nheard, sn)
    return i if i >= 0 and L[H[i].at].epoch == mep else -1


@njit(cache=True)
def fresh(me, L, H, ht, P, sn: int) -> int:
    """``_fresh``: heard lately, in my epoch, under my root."""
    if sn == NONE:
        return -1
    i = find(H, me.nheard, sn)
    return i if i >= 0 and fresh_row(me, L, H, ht, P, i) else -1


@njit(cache=True, inline="always")
def fresh_row(me, L, H, ht, P, i: int) -> bool:
    """``fresh`` of the sender in row ``i`` of my table (a sender has one row), without
    looking it up again."""
    return (
        ht[i] >= me.round - P.fresh_rounds
        and L[H[i].at].epoch == me.epoch
        and my_root(me, L[H[i].at])
    )


@njit(cache=True)
def seen_at(me, S, sn: int) -> int:
    """Index of ``sn`` among the neighbours I know the place of (recalled), -1 if not."""
    if sn == NONE:
        return -1
    return find(S, me.nseen, sn)


@njit(cache=True)
def in_reach(me, L, H, S, P, sn: int, strict: bool, sight: bool) -> bool:
    j = seen_at(me, S, sn)
    if j < 0:
        return False
    if not strict:
        return True
    age = me.round - S[j].t
    if hypot(S[j].x, S[j].y) + age * P.speed > P.safe_link:
        return False
    return not (sight and me.sight) or in_sight(me, L, H, S, P, sn, S[j].x, S[j].y)


@njit(cache=True)
def in_sight(me, L, H, S, P, sn: int, tx: float, ty: float) -> bool:
    wide = 2 * P.radius + P.clearance
    tt = tx * tx + ty * ty
    r2 = P.sense_range**2
    for i in range(me.nseen):
        other = S[i].sn
        x, y = S[i].x, S[i].y
        if other == sn or other == me.parent or x * x + y * y > r2:
            continue
        k = find(H, me.nheard, other)
        if k < 0 or not L[H[k].at].on_path:
            continue
        t = max(0.0, min(1.0, (x * tx + y * ty) / tt)) if tt > 0 else 0.0
        if hypot(x - t * tx, y - t * ty) < wide:
            return False
    return True


@njit(cache=True)
def is_above_of(me, L, H, ht, P, who: int, x: int) -> bool:
    """``who in self._ancestors(x)``. The walk stops where the controller's does, at
    ``nheard + 2`` robots; it keeps no list of robots visited: a robot met again on a loop
    was no answer the first time, nor is any robot after it."""
    for _ in range(me.nheard + 2):
        if x == NONE:
            return False
        if x == who:
            return True
        if x == me.sn:
            return False
        i = fresh(me, L, H, ht, P, x)
        if i < 0:
            return False
        x = L[H[i].at].parent
    return False


# ---------------------------------------------------------------- recovery
@njit(cache=True)
def restart(me, P, epoch: int) -> None:
    me.epoch = epoch
    me.root_v, me.root_s, me.dist, me.parent = me.key_v, me.sn, 0, NONE
    me.stable, me.complete, me.go = 0, False, False
    me.go_round = -1
    me.sub_v = me.gmax_v = me.key_v
    me.sub_s = me.gmax_s = me.sn
    me.on_path, me.fparent = False, NONE
    me.req = me.acc = False
    me.approach = NONE
    if me.has_heading and me.has_theta:
        # the shape's heading in my own frame: should I be the new root, the shape keeps
        # its orientation
        me.has_kept, me.kept_heading = True, wrap(me.heading - me.theta)
    if me.has_last:
        # and its anchor: a new root goes there (``slots.to_old_anchor``)
        me.has_anchor, me.anchor_x, me.anchor_y = True, me.last_x, me.last_y
        me.anchor_best, me.anchor_wait = math.inf, 0
    me.count, me.has_heading = 0, False
    me.pinned = me.roped = me.leaving = me.detour = 0
    me.shut_in = me.rehang = 0
    me.has_to = False
    me.sight, me.sight_wait = P.line_of_sight, 0
    me.seq = me.fresh_seq = 0
    me.beat_best, me.beat_round = 0, me.round
    me.stale = False
    me.fresh_round = me.round
    me.hold = me.round + 2


@njit(cache=True)
def attach(me, P, L, H, i: int) -> None:
    me.parent, me.root_v, me.root_s, me.dist = (
        H[i].sn,
        L[H[i].at].root_v,
        L[H[i].at].root_s,
        L[H[i].at].dist + 1,
    )
    me.seq = me.fresh_seq = L[H[i].at].seq
    me.fresh_round = me.round
    me.stale = False
    me.go = True
    me.req = me.acc = False
    me.approach = NONE
    me.sight = P.line_of_sight
    me.quiet_until = me.round + 2


@njit(cache=True)
def newest_seq(me, L, H, ht, P, pi: int) -> int:
    """The newest ``seq`` up my parent's chain, as far as the controller walks it (my
    parent and me, then ``nheard`` robots at most); a robot met again on a loop adds
    nothing new, so no list of robots visited is kept."""
    best = L[H[pi].at].seq
    x = L[H[pi].at].parent
    for _ in range(me.nheard):
        if x == NONE or x == me.sn or x == H[pi].sn:
            break
        i = fresh(me, L, H, ht, P, x)
        if i < 0:
            break
        best = max(best, L[H[i].at].seq)
        x = L[H[i].at].parent
    return best


@njit(cache=True)
def freshness(me, L, H, ht, S, P, mep: int) -> None:
    pi = -1
    if me.parent == NONE:
        me.seq += 1
    else:
        pi = fresh(me, L, H, ht, P, me.parent)
        if pi >= 0:
            me.seq = newest_seq(me, L, H, ht, P, pi)
    if me.seq != me.fresh_seq:
        me.fresh_seq, me.fresh_round = me.seq, me.round
    silent = me.round - me.fresh_round
    # cut off where a parent falls silent, and below it once the parent says so
    me.stale = silent > P.stale_rounds and (pi < 0 or L[H[pi].at].stale)
    if not me.stale or me.round - me.accepted_at <= P.jump_lock:
        return
    best_d, best_sn, best_i = np.inf, NONE, -1
    for i in range(me.nheard):
        m = L[H[i].at]
        if m.epoch != mep or not m.go or m.stale:
            continue
        if not my_root(me, m):
            continue
        if not m.seq > me.seq + P.seq_margin or is_above_of(me, L, H, ht, P, me.sn, m.parent):
            continue
        if not in_reach(me, L, H, S, P, m.sn, True, False):
            continue
        j = seen_at(me, S, m.sn)
        d = hypot(S[j].x, S[j].y)
        if best_i < 0 or d < best_d or (d == best_d and m.sn < best_sn):
            best_d, best_sn, best_i = d, m.sn, i
    if best_i >= 0:
        attach(me, P, L, H, best_i)
        me.switches += 1
    elif silent > P.stale_rounds + P.neighbour_timeout:
        restart(me, P, me.epoch + 1)


@njit(cache=True)
def join(me, L, H, ht, S, P, mep: int) -> bool:
    """``_join``: a late robot attaches to the nearest live neighbour."""
    going = False
    for i in range(me.nheard):
        going = going or (L[H[i].at].epoch == mep and L[H[i].at].go)
    if not going or me.lagging:
        return False
    for i in range(me.nheard):
        if L[H[i].at].epoch == mep and key_lt(
            me.key_v, me.sn, L[H[i].at].root_v, L[H[i].at].root_s
        ):
            restart(me, P, me.epoch + 1)
            return True
    me.approach = NONE
    near_d, near_sn = np.inf, NONE
    best_d, best_i, best_sn = np.inf, -1, NONE
    for i in range(me.nheard):
        m = L[H[i].at]
        if m.epoch != mep or m.stale or not m.go:
            continue
        j = seen_at(me, S, m.sn)
        if j < 0:
            continue
        d = hypot(S[j].x, S[j].y)
        if near_sn == NONE or d < near_d or (d == near_d and m.sn < near_sn):
            near_d, near_sn = d, m.sn
        nearer = best_i < 0 or d < best_d or (d == best_d and m.sn < best_sn)
        if nearer and in_reach(me, L, H, S, P, m.sn, True, False):
            best_d, best_i, best_sn = d, i, m.sn
    if best_i >= 0:
        attach(me, P, L, H, best_i)
        return True
    if near_sn != NONE:
        me.approach = near_sn
    return True


# ---------------------------------------------------------------- election
@njit(cache=True)
def elect(me, L, H, ht, S, P, mep: int) -> None:
    pi = msg(me, L, H, me.parent, mep)
    if pi >= 0 and L[H[pi].at].go and my_root(me, L[H[pi].at]):
        me.go, me.seq = True, 0
        return
    lost = pi < 0 or ht[pi] < me.round - P.fresh_rounds
    if lost and join(me, L, H, ht, S, P, mep):
        return
    if me.round < me.hold:
        return
    bv, bs, bd, bsn = me.key_v, me.sn, 0, NONE
    for i in range(me.nheard):
        m = L[H[i].at]
        if m.epoch != mep:
            continue
        sn = m.sn
        if m.go and sn != me.parent:
            continue
        if seen_at(me, S, sn) < 0 and sn != me.parent:
            continue
        cv, cs, cd = m.root_v, m.root_s, m.dist + 1
        if cv < bv or (
            cv == bv and (cs < bs or (cs == bs and (cd < bd or (cd == bd and sn < bsn))))
        ):
            bv, bs, bd, bsn = cv, cs, cd, sn
    new_root = bv != me.root_v or bs != me.root_s
    if bv != me.root_v or bs != me.root_s or bd != me.dist or bsn != me.parent:
        me.root_v, me.root_s, me.dist, me.parent = bv, bs, bd, bsn
        me.stable = 0
    else:
        me.stable += 1
    if root_gone(me, L, H, P, mep, new_root):
        restart(me, P, me.epoch + 1)
        return
    agree = not me.lagging
    sv, ss = me.key_v, me.sn
    kids_complete = True
    heard = 0
    for i in range(me.nheard):
        m = L[H[i].at]
        if m.epoch != mep:
            continue
        heard += 1
        same = my_root(me, m)
        if not same:
            agree = False
        if m.parent == me.sn and same:
            if key_lt(sv, ss, m.sub_v, m.sub_s):
                sv, ss = m.sub_v, m.sub_s
            if not m.complete:
                kids_complete = False
    me.sub_v, me.sub_s = sv, ss
    if P.shaped:
        count_robots(me, L, H, ht, mep)
    aligned = me.has_theta or not P.slots  # slots: frames aligned first
    me.complete = agree and aligned and me.stable >= P.settle_rounds and kids_complete
    if me.parent == NONE and me.complete and heard > 0:
        me.go, me.seq = True, 0
        me.gmax_v, me.gmax_s = me.sub_v, me.sub_s
        if P.shaped:
            me.count = me.size  # every subtree reported complete with its size


@njit(cache=True)
def root_gone(me, L, H, P, mep: int, new_root: bool) -> bool:
    """``Election._root_gone``: the root's heartbeat has stopped during the election."""
    if me.parent == NONE:
        me.seq += 1
    else:
        pi = msg(me, L, H, me.parent, mep)
        if pi >= 0:
            me.seq = L[H[pi].at].seq
    if new_root or me.seq > me.beat_best:
        me.beat_best, me.beat_round = me.seq, me.round
    silent = me.round - me.beat_round
    return me.parent != NONE and silent > P.stale_rounds + P.neighbour_timeout


# ----------------------------------------------------------- feedback tree
@njit(cache=True)
def count_settle(size: int, count: int) -> int:
    """``trees._settle``."""
    if count == 0:
        return COUNT_SETTLE
    if size > count:
        return COUNT_SETTLE + COUNT_RISE * size
    return COUNT_DROP


@njit(cache=True)
def count_robots(me, L, H, ht, mep: int) -> None:
    """``_count``: robots in my subtree, the count copied down from the root (which takes
    a size that stood still long enough), and the word of strays (path robots far from
    their slots), the freshest heard this round from my children and the path robots
    farther down the path, a round older."""
    size = 1
    far = not me.has_est or (hypot(me.est_x, me.est_y) > STRAY and me.stray_wait < STRAY_STUCK)
    word = STRAY_WORD if me.on_path and me.parent != NONE and far else 0
    for i in range(me.nheard):
        m = L[H[i].at]
        if my_child(me, m, mep):
            size += m.size
        heard_now = m.stray_word > word and m.epoch == mep and my_root(me, m) and ht[i] == me.round
        below = m.parent == me.sn or (me.on_path and m.on_path and m.dist > me.dist)
        if heard_now and below:
            word = m.stray_word - 1
    me.stray_word = word
    if size != me.size:
        me.size, me.size_since = size, me.round
    if me.parent == NONE:
        settle = count_settle(me.size, me.count)
        if me.round - me.size_since >= settle:
            me.count = me.size
    else:
        pi = msg(me, L, H, me.parent, mep)
        if pi >= 0 and L[H[pi].at].count > 0:
            me.count = L[H[pi].at].count
            if L[H[pi].at].has_heading:
                me.has_heading, me.heading = True, L[H[pi].at].heading


@njit(cache=True)
def feedback(me, L, H, ht, P, mep: int) -> None:
    sv, ss = me.key_v, me.sn
    me.has_children = False
    # ``_grandchildren``: the largest subtree maximum below each child (``below_v[j]``,
    # ``below_s[j]`` for ``kids[j]``; ``below[j]`` whether any robot named it)
    nb = me.nheard if P.shaped else 0  # used on a shape only
    kids = np.empty(nb, np.int64)
    nk = 0
    below = np.zeros(nb, np.bool_)
    below_v = np.zeros(nb)
    below_s = np.zeros(nb, np.int64)
    for i in range(me.nheard):
        m = L[H[i].at]
        if my_child(me, m, mep):
            me.has_children = True
            if P.shaped:
                kids[nk] = m.sn
                nk += 1
            if key_lt(sv, ss, m.sub_v, m.sub_s):
                sv, ss = m.sub_v, m.sub_s
    if P.shaped:  # heard this round, naming a child as parent
        for i in range(me.nheard):
            m = L[H[i].at]
            if not (ht[i] == me.round and m.epoch == mep and my_root(me, m)):
                continue
            for j in range(nk):
                if kids[j] != m.parent:
                    continue
                if not below[j] or key_lt(below_v[j], below_s[j], m.sub_v, m.sub_s):
                    below[j], below_v[j], below_s[j] = True, m.sub_v, m.sub_s
                if key_lt(sv, ss, m.sub_v, m.sub_s):
                    sv, ss = m.sub_v, m.sub_s
                break
    me.sub_v, me.sub_s = sv, ss
    if me.parent == NONE:
        me.gmax_v, me.gmax_s = sv, ss
        me.dist = 0
    else:
        pi = msg(me, L, H, me.parent, mep)
        if pi >= 0:
            if key_lt(L[H[pi].at].gmax_v, L[H[pi].at].gmax_s, sv, ss):
                me.gmax_v, me.gmax_s = sv, ss
            else:
                me.gmax_v, me.gmax_s = L[H[pi].at].gmax_v, L[H[pi].at].gmax_s
            me.dist = L[H[pi].at].dist + 1
    me.on_path = me.sub_v == me.gmax_v and me.sub_s == me.gmax_s
    if P.shaped:
        count_robots(me, L, H, ht, mep)
    me.fparent = NONE
    if me.on_path and not (me.key_v == me.gmax_v and me.sn == me.gmax_s):
        j = 0  # children come in the order ``kids`` holds them
        for i in range(me.nheard):
            m = L[H[i].at]
            if not my_child(me, m, mep):
                continue
            mine = m.sub_v == me.gmax_v and m.sub_s == me.gmax_s
            via = P.shaped and below[j] and below_v[j] == me.gmax_v and below_s[j] == me.gmax_s
            j += 1
            if mine or via:
                me.fparent = m.sn
                break


# -------------------------------------------------------------- operations
@njit(cache=True)
def peer(me, L, H, sn: int, mep: int) -> int:
    i = msg(me, L, H, sn, mep)
    if i >= 0 and L[H[i].at].go and my_root(me, L[H[i].at]):
        return i
    return -1


@njit(cache=True)
def _names(tug, n: int, sn: int) -> bool:
    found = False
    for q in range(n):
        found = found or tug[q] == sn
    return found


@njit(cache=True)
def is_tugger(me, L, H, ht, i: int) -> bool:
    """Whether heard message ``i`` says I hold its sender back, from a sender with farther
    to go than I have (``_tuggers``)."""
    m = L[H[i].at]
    if ht[i] < me.round - 1 or m.epoch != me.epoch:
        return False
    if not (m.need > me.need or (m.need == me.need and key_lt(me.key_v, me.sn, m.key_v, m.sn))):
        return False
    return _names(m.tug, m.ntug, me.sn)


@njit(cache=True)
def leaf(me, L, H) -> bool:
    """``_leaf``: no child of mine, and no message I hold names me as parent (any epoch,
    any root)."""
    found = me.has_children
    for i in range(me.nheard):
        found = found or L[H[i].at].parent == me.sn
    return not found


@njit(cache=True)
def may_jump(me, L, H, P) -> bool:
    """``_may_jump``: off the path by every sign I have."""
    if me.on_path or me.off_path < 3:
        return False
    if me.round - me.accepted_at <= P.jump_lock:
        return False
    for i in range(me.nheard):
        m = L[H[i].at]
        if m.parent == me.sn and (m.on_path or (m.sub_v == me.gmax_v and m.sub_s == me.gmax_s)):
            return False
    return True


@njit(cache=True)
def jump(me, L, H, ht, S, P, mep: int, pi: int) -> int:
    """``_jump``: the path robot to jump to, NONE if none (``pi``: my parent's peer row)."""
    if not may_jump(me, L, H, P):
        return NONE
    best = bracket = -1
    for i in range(me.nheard):
        if L[H[i].at].epoch != mep or not fresh_row(me, L, H, ht, P, i):
            continue
        m = L[H[i].at]
        if not (m.go and m.on_path and key_lt(m.key_v, m.sn, me.key_v, me.sn)):
            continue
        if m.sn == me.parent or m.requesting:
            continue
        if m.succ and key_lt(m.succ_v, m.succ_s, m.key_v, m.sn):
            continue  # about to be repaired
        if behind(m):
            continue  # behind a descent: to leave, not to grow
        if not in_reach(me, L, H, S, P, m.sn, True, True):
            continue
        if is_above_of(me, L, H, ht, P, me.sn, m.parent):
            continue
        brackets_me = m.succ and key_lt(me.key_v, me.sn, m.succ_v, m.succ_s)
        if brackets_me and (
            bracket < 0 or key_lt(L[H[bracket].at].key_v, H[bracket].sn, m.key_v, m.sn)
        ):
            bracket = i
        if best < 0 or key_lt(L[H[best].at].key_v, H[best].sn, m.key_v, m.sn):
            best = i
    if bracket >= 0:
        best = bracket
    if best < 0:
        return back(me, L, H, ht, S, P, pi)
    b = L[H[best].at]
    parent_ok = (
        pi >= 0 and L[H[pi].at].on_path and key_lt(L[H[pi].at].key_v, H[pi].sn, me.key_v, me.sn)
    )
    parent_ok = parent_ok and not behind(L[H[pi].at])
    if parent_ok and not key_lt(L[H[pi].at].key_v, H[pi].sn, b.key_v, b.sn):
        return NONE  # my parent is already the nearest below me that I can reach
    if (
        parent_ok
        and L[H[pi].at].succ
        and key_lt(me.key_v, me.sn, L[H[pi].at].succ_v, L[H[pi].at].succ_s)
    ):
        return NONE  # I am where I belong
    return b.sn


@njit(cache=True)
def backs_to(me, L, H, S, P, i: int, pi: int) -> bool:
    """``_backs_to``: may I jump back to the sender of row ``i`` (``pi``: my parent's
    peer row)?"""
    if not (P.shaped and closed(P.shape)):
        return False
    m = L[H[i].at]
    if pi < 0 or not L[H[pi].at].on_path or not (m.go and m.on_path):
        return False
    if not key_lt(me.key_v, me.sn, m.key_v, m.sn):
        return False
    if not key_lt(m.key_v, m.sn, L[H[pi].at].key_v, H[pi].sn):
        return False
    if m.dist > L[H[pi].at].dist - BACK_HOPS:
        return False
    if m.succ and key_lt(m.succ_v, m.succ_s, m.key_v, m.sn):
        return False
    if behind(m) or not in_reach(me, L, H, S, P, m.sn, True, True):
        return False
    j = seen_at(me, S, m.sn)
    return not across(me, P, S[j].x, S[j].y)


@njit(cache=True)
def back(me, L, H, ht, S, P, pi: int) -> int:
    """``_back``: on a ring or a square, the path robot in reach with the smallest key
    above mine to jump back to, below my parent's; NONE if none."""
    best = -1
    for i in range(me.nheard):
        if not fresh_row(me, L, H, ht, P, i):
            continue
        m = L[H[i].at]
        if m.sn == me.parent or m.requesting or not backs_to(me, L, H, S, P, i, pi):
            continue
        if is_above_of(me, L, H, ht, P, me.sn, m.parent):
            continue
        if best < 0 or key_lt(m.key_v, m.sn, L[H[best].at].key_v, H[best].sn):
            best = i
    return H[best].sn if best >= 0 else NONE


@njit(cache=True)
def switchable(me, m, mep: int) -> bool:
    """``_switchable`` (and my epoch): a robot ``reattach`` or ``shortcut`` may take."""
    if m.epoch != mep or m.sn == me.parent:
        return False
    return m.go and my_root(me, m) and not m.stale and not m.requesting


@njit(cache=True)
def reattach(me, L, H, ht, S, P, mep: int) -> int:
    """``_reattach``: the max that holds its parent back (on the line), a robot leaving the
    path, or a branch robot tied to its parent across a ring or a square, takes the
    nearest other robot it can reach as parent (on its own side of the shape); NONE: none."""
    leaving = me.leaving > 0
    anchored_max = me.key_v == me.gmax_v and me.sn == me.gmax_s and not P.shaped
    if me.parent == NONE:
        return NONE
    jp = seen_at(me, S, me.parent)
    tied = P.shaped and not me.on_path and jp >= 0 and across(me, P, S[jp].x, S[jp].y)
    # a rope too short to get my child round a wall: a parent nearer the child
    jc = seen_at(me, S, me.rope_child) if me.roped >= ROPE_AFTER else -1
    roped = jc >= 0 and jp >= 0 and not tied
    rx, ry = (S[jc].x, S[jc].y) if roped else (0.0, 0.0)
    if not roped and jp >= 0 and me.band_held >= ROPE_AFTER and not me.on_path:
        # held on my way round the end of the line: a parent nearer that end
        roped, rx, ry = band_end_at(me, L, H, S[jp].x, S[jp].y)
    tugged = False
    if anchored_max and not (leaving or tied):
        i = find(H, me.nheard, me.parent)
        tugged = i >= 0 and is_tugger(me, L, H, ht, i)
    if not (leaving or tied or tugged or roped):
        return NONE
    if me.round - me.accepted_at <= P.jump_lock:
        return NONE
    if not roped and not leaf(me, L, H):
        return NONE
    cx, cy, short = 0.0, 0.0, 0.0
    if roped:
        cx, cy = rx, ry
        short = hypot(S[jp].x - cx, S[jp].y - cy) - ROPE_GAIN
    elif leaving and me.has_to:  # out from behind a wall: nearest where I am going
        cx, cy = me.to_x, me.to_y
    best_d, best_sn = np.inf, NONE
    for i in range(me.nheard):
        m = L[H[i].at]
        if not switchable(me, m, mep) or m.parent == NONE:
            continue
        if leaving and ((m.key_v == m.gmax_v and m.sn == m.gmax_s) or m.leaving):
            continue
        if not in_reach(me, L, H, S, P, m.sn, True, False):
            continue
        if roped and not m.on_path:
            continue
        j = seen_at(me, S, m.sn)
        if tied and across(me, P, S[j].x, S[j].y):
            continue
        d = hypot(S[j].x - cx, S[j].y - cy)
        if roped and d >= short:
            continue
        if best_sn == NONE or d < best_d:
            best_d, best_sn = d, m.sn
    return best_sn


@njit(cache=True)
def band_end_at(me, L, H, px: float, py: float):
    """``_band_end_at``: the end of the line I go round as a branch robot (own frame), as
    my parent on the path knows it; False: none."""
    i = find(H, me.nheard, me.parent)
    if abs(me.band_end) != 1.0 or i < 0 or not me.has_theta:
        return False, 0.0, 0.0
    pm = L[H[i].at]
    if not pm.on_path or not pm.has_min or not pm.has_max:
        return False, 0.0, 0.0
    x, y = end_point(pm, me.band_end, me.theta, px, py)
    return True, x, y


@njit(cache=True)
def end_point(pm, end: float, th: float, px: float, py: float):
    """``Motion._end_point``: the end ``end`` of the line (-1 the min, +1 the max) from me,
    as the path robot ``pm``, at (``px``, ``py``), knows it."""
    if end < 0:
        ex, ey = turn(pm.min_x, pm.min_y, -th)
    else:
        ex, ey = turn(pm.max_x, pm.max_y, -th)
    return px + ex, py + ey


@njit(cache=True)
def rehang_to(me, L, H, S, P, mep: int) -> int:
    """``_rehang_to``: on my detour, another robot in reach to hang from, neither an end
    nor a leaf to be, nearest me or where I am going; NONE: none."""
    if me.round - me.accepted_at <= P.jump_lock:
        return NONE
    ox, oy = (me.to_x, me.to_y) if me.has_to else (0.0, 0.0)
    best_d, best_sn = np.inf, NONE
    for i in range(me.nheard):
        m = L[H[i].at]
        if not switchable(me, m, mep) or m.parent == NONE:
            continue
        if (m.key_v == m.gmax_v and m.sn == m.gmax_s) or m.leaving:
            continue
        if not in_reach(me, L, H, S, P, m.sn, True, False):
            continue
        j = seen_at(me, S, m.sn)
        d = hypot(S[j].x - ox, S[j].y - oy)
        if best_sn == NONE or d < best_d or (d == best_d and m.sn < best_sn):
            best_d, best_sn = d, m.sn
    return best_sn


@njit(cache=True)
def shortcut(me, L, H, ht, S, P, mep: int) -> int:
    """``_shortcut``: on a ring or a square, a path robot below mine, nearer me than half
    my parent's distance and at least two places back, once my parent has stood far off
    for ``FOLD_AFTER`` rounds; NONE: none."""
    whole = me.count > 0 and me.length >= me.count
    if not (P.shaped and closed(P.shape) and me.on_path and whole):
        me.far_since = -1
        return NONE
    jp = seen_at(me, S, me.parent) if me.parent != NONE else -1
    far = hypot(S[jp].x, S[jp].y) if jp >= 0 else 0.0
    if far <= SHORTCUT_FAR * P.spacing:
        me.far_since = -1
        return NONE
    if me.far_since < 0 or me.far_parent != me.parent:
        me.far_since, me.far_parent = me.round, me.parent
    if me.round - me.far_since < FOLD_AFTER:
        return NONE
    if me.round - me.accepted_at <= P.jump_lock:
        return NONE
    best_d, best_sn = -1, NONE
    for i in range(me.nheard):
        m = L[H[i].at]
        if not switchable(me, m, mep) or not m.on_path:
            continue
        if not key_lt(m.key_v, m.sn, me.key_v, me.sn) or m.dist >= me.dist - 1:
            continue
        if not in_reach(me, L, H, S, P, m.sn, True, False):
            continue
        j = seen_at(me, S, m.sn)
        if hypot(S[j].x, S[j].y) >= far / 2:
            continue
        if is_above_of(me, L, H, ht, P, me.sn, m.parent):
            continue
        if best_sn == NONE or m.dist > best_d or (m.dist == best_d and m.sn < best_sn):
            best_d, best_sn = m.dist, m.sn
    return best_sn


@njit(cache=True)
def behind(m) -> bool:
    """``operations._behind`` for a message: a path robot below a larger key."""
    return m.has_top and key_lt(m.key_v, m.sn, m.top_v, m.top_s)


@njit(cache=True)
def gives_way(me, L, H, ht, S, P, gi: int) -> bool:
    """``_yield``: on a shape, my parent and its parent (row ``gi``) both above me, I
    leave my parent's deletion to my path successor, which deletes me instead."""
    if not P.shaped or not key_lt(me.key_v, me.sn, L[H[gi].at].key_v, H[gi].sn):
        return False
    if me.fparent == NONE:
        return False
    fi = fresh(me, L, H, ht, P, me.fparent)
    jp, jc = seen_at(me, S, me.parent), seen_at(me, S, me.fparent)
    if fi < 0 or not L[H[fi].at].on_path or jp < 0 or jc < 0:
        return False
    gap = hypot(S[jp].x - S[jc].x, S[jp].y - S[jc].y)
    return gap + 2 * P.speed <= P.safe_link


@njit(cache=True)
def detour_done(me) -> bool:
    return me.has_est and hypot(me.est_x, me.est_y) < DETOUR_DONE


@njit(cache=True)
def candidates(me, L, H, ht, S, P, mep: int, strict: bool, ops, targets) -> int:
    """``_candidates`` into ``ops`` / ``targets``, in order of preference; their count."""
    k = 0
    pi = peer(me, L, H, me.parent, mep)
    if me.detour > 0:  # on my own way round: back on the path only at my slot
        if strict and me.rehang >= REHANG_AFTER:
            t = rehang_to(me, L, H, S, P, mep)
            if t != NONE:
                ops[0], targets[0] = REATTACH, t
                return 1
        if strict and detour_done(me):
            t = jump(me, L, H, ht, S, P, mep, pi)
            if t != NONE:
                ops[0], targets[0] = JUMP, t
                return 1
        return 0
    if P.slots and strict:
        t = reattach(me, L, H, ht, S, P, mep)
        if t == NONE:
            t = shortcut(me, L, H, ht, S, P, mep)
        if t != NONE:
            ops[0], targets[0] = REATTACH, t
            return 1
        t = jump(me, L, H, ht, S, P, mep, pi)
        if t != NONE:
            ops[k], targets[k] = JUMP, t
            k += 1
    if pi < 0 or not L[H[pi].at].on_path:
        return k
    pv, ps = L[H[pi].at].key_v, H[pi].sn
    gi = peer(me, L, H, L[H[pi].at].parent, mep) if L[H[pi].at].parent != NONE else -1
    grand_ok = gi >= 0 and L[H[gi].at].on_path and in_reach(me, L, H, S, P, H[gi].sn, strict, True)
    if me.on_path:
        wrong = key_lt(pv, ps, L[H[gi].at].key_v, H[gi].sn) if gi >= 0 else False
        above = key_lt(me.key_v, me.sn, pv, ps)  # my parent above me: unless I give way
        if grand_ok and (
            wrong or L[H[pi].at].leaving or (above and not gives_way(me, L, H, ht, S, P, gi))
        ):
            ops[k], targets[k] = DELETE, H[gi].sn
            k += 1
        # insertions, largest key first; none that would sit behind a descent. The few
        # that qualify are gathered in one pass over what I heard, then ordered (keys
        # are unique), rather than found with a pass each
        rows = np.empty(me.nheard, np.int64)
        q = 0
        for i in range(me.nheard):
            s = L[H[i].at]
            if s.epoch != mep or s.sn == me.sn or s.parent != me.parent or not s.go:
                continue
            if not my_root(me, s) or s.on_path:
                continue
            if not (key_lt(pv, ps, s.key_v, s.sn) and key_lt(s.key_v, s.sn, me.key_v, me.sn)):
                continue
            if L[H[pi].at].has_top and key_lt(s.key_v, s.sn, L[H[pi].at].top_v, L[H[pi].at].top_s):
                continue
            c = q  # insertion sort, largest key first
            while c > 0 and key_lt(L[H[rows[c - 1]].at].key_v, H[rows[c - 1]].sn, s.key_v, s.sn):
                rows[c] = rows[c - 1]
                c -= 1
            rows[c] = i
            q += 1
        for c in range(q):
            if in_reach(me, L, H, S, P, H[rows[c]].sn, strict, True):
                ops[k], targets[k] = INSERT, H[rows[c]].sn
                k += 1
    else:
        if grand_ok and (key_lt(me.key_v, me.sn, pv, ps) or L[H[pi].at].leaving):
            ops[k], targets[k] = NAV_MIN, H[gi].sn
            k += 1
        if key_lt(pv, ps, me.key_v, me.sn):
            for i in range(me.nheard):
                s = L[H[i].at]
                if s.epoch != mep or s.sn == me.sn or s.parent != me.parent or not s.go:
                    continue
                if not my_root(me, s):
                    continue
                if (
                    s.on_path
                    and key_lt(s.key_v, s.sn, me.key_v, me.sn)
                    and in_reach(me, L, H, S, P, s.sn, strict, True)
                ):
                    ops[k], targets[k] = NAV_MAX, s.sn
                    k += 1
    return k


@njit(cache=True)
def choose(me, L, H, ht, S, P, mep: int):
    """``_choose``: (found, op, target); sets ``approach`` to a partner out of reach."""
    ops = np.empty(me.nheard + 2, np.int64)
    targets = np.empty(me.nheard + 2, np.int64)
    k = candidates(me, L, H, ht, S, P, mep, True, ops, targets)
    for c in range(k):
        ti = msg(me, L, H, targets[c], mep)
        if ti >= 0 and not L[H[ti].at].requesting:
            return True, ops[c], targets[c]
    if me.sight:
        # ``_blocked``: held up only by the line-of-sight rule, go ahead after a while
        me.sight = False
        k = candidates(me, L, H, ht, S, P, mep, True, ops, targets)
        first = -1
        for c in range(k):
            if not L[H[msg(me, L, H, targets[c], mep)].at].requesting:
                first = c
                break
        if first < 0:
            me.sight, me.sight_wait = True, 0
        else:
            me.sight_wait += 1
            if me.sight_wait <= P.sight_patience:
                me.sight = True
            else:
                me.sight_wait = 0
                return True, ops[first], targets[first]
    k = candidates(me, L, H, ht, S, P, mep, False, ops, targets)
    if k > 0:
        me.approach = targets[0]
    elif at_descent(me, L, H, ht, S, P):
        me.approach = me.parent
    return False, 0, NONE


@njit(cache=True)
def at_descent(me, L, H, ht, S, P) -> bool:
    """``_at_descent``: on a shape, a path robot below its parent, or after a parent behind
    a descent, closes in on its parent, so that the junction's deletions are in reach."""
    if not (P.shaped and me.on_path) or me.parent == NONE:
        return False
    pi = fresh(me, L, H, ht, P, me.parent)
    j = seen_at(me, S, me.parent)
    if pi < 0 or not L[H[pi].at].on_path or j < 0:
        return False
    at = key_lt(me.key_v, me.sn, L[H[pi].at].key_v, H[pi].sn) or behind(L[H[pi].at])
    return at and hypot(S[j].x, S[j].y) > P.safe_link / 3


@njit(cache=True)
def valid(me, L, H, ht, S, P, mep: int, op: int, target: int) -> bool:
    if op == REATTACH:
        i = fresh(me, L, H, ht, P, target)
        return i >= 0 and L[H[i].at].go and in_reach(me, L, H, S, P, target, True, False)
    if op == JUMP:  # still off the path, and the target still a path robot below me
        i = fresh(me, L, H, ht, P, target)
        return (
            may_jump(me, L, H, P)
            and i >= 0
            and L[H[i].at].on_path
            and (
                key_lt(L[H[i].at].key_v, H[i].sn, me.key_v, me.sn)
                or backs_to(me, L, H, S, P, i, peer(me, L, H, me.parent, mep))
            )
            and not behind(L[H[i].at])
            and in_reach(me, L, H, S, P, target, True, False)
            and not is_above_of(me, L, H, ht, P, me.sn, L[H[i].at].parent)
        )
    ops = np.empty(me.nheard + 2, np.int64)
    targets = np.empty(me.nheard + 2, np.int64)
    k = candidates(me, L, H, ht, S, P, mep, True, ops, targets)
    found = False
    for c in range(k):
        found = found or (ops[c] == op and targets[c] == target)
    return found


@njit(cache=True)
def can_accept(me, L, H, ht, S, P, mep: int, i: int) -> bool:
    m = L[H[i].at]
    if not (m.go and my_root(me, m)) or m.sn == me.parent:
        return False
    if me.leaving > 0 or me.detour > 0:  # I am to be a leaf: no new children
        return False
    if not in_reach(me, L, H, S, P, m.sn, True, False):
        return False
    op = m.request_op
    if op == REATTACH:
        return True
    if op in (INSERT, NAV_MAX):
        return me.parent != NONE and m.parent == me.parent
    if op == JUMP:
        return (
            me.on_path
            and not key_lt(me.key_v, me.sn, me.top_v, me.top_s)
            and not m.on_path
            and key_lt(m.sub_v, m.sub_s, me.gmax_v, me.gmax_s)
            # below me, or on a ring or a square jumping back (``back``)
            and (key_lt(me.key_v, me.sn, m.key_v, m.sn) or (P.shaped and closed(P.shape)))
            and m.sn != me.parent
            and m.sn != me.fparent
            and not is_above_of(me, L, H, ht, P, m.sn, me.parent)
        )
    if op in (DELETE, NAV_MIN):
        pi = msg(me, L, H, m.parent, mep)
        return pi >= 0 and L[H[pi].at].parent == me.sn and not L[H[pi].at].requesting
    return False


@njit(cache=True)
def handshake(me, L, H, ht, S, P, mep: int, draws) -> None:
    switched = False
    if me.req:
        ti = msg(me, L, H, me.req_target, mep)
        if ti >= 0 and L[H[ti].at].accept_to == me.sn and L[H[ti].at].accept_id == me.req_rid:
            me.req = False
            safe = not is_above_of(me, L, H, ht, P, me.sn, L[H[ti].at].parent)
            if safe and valid(me, L, H, ht, S, P, mep, me.req_op, me.req_target):
                me.parent = me.req_target
                me.switches += 1
                switched = True
                # a leaf that left the path goes round on its own; a jump ends that
                gone = me.req_op == REATTACH and me.leaving > 0 and not me.rejoin
                rehung = me.req_op == REATTACH and me.detour > 0  # on my way still
                way = SHUT_ROUNDS if me.has_to else DETOUR_ROUNDS
                me.detour = way if gone else me.detour if rehung else 0
                me.leaving = me.band_held = 0
            me.sight = P.line_of_sight
            me.quiet_until = me.round + 2
        elif me.round - me.req_since > P.handshake_timeout:
            me.req = False
            me.sight = P.line_of_sight
            me.quiet_until = me.round + 1 + draws[me.draw]
            me.draw += 1
    if me.acc:
        ci = msg(me, L, H, me.acc_child, mep)
        gone = ci < 0 or L[H[ci].at].request_to != me.sn or L[H[ci].at].request_id != me.acc_rid
        if gone or me.round - me.acc_since > 4 * P.handshake_timeout:
            me.acc = False
    if switched or me.req or me.acc:
        return
    if P.slots and me.on_path and me.round >= me.quiet_until:
        # repairs of the path itself, and on a shape its growth, come before serving
        # branch robots
        ops = np.empty(me.nheard + 2, np.int64)
        targets = np.empty(me.nheard + 2, np.int64)
        k = candidates(me, L, H, ht, S, P, mep, True, ops, targets)
        own = False
        for c in range(k):
            own = own or ops[c] == DELETE or (ops[c] == INSERT and P.shaped)
        if own:
            found, op, target = choose(me, L, H, ht, S, P, mep)
            if found:
                me.req, me.req_target, me.req_op = True, target, op
                me.req_rid = me.req_since = me.round
                return
    best = -1
    for i in range(me.nheard):
        m = L[H[i].at]
        if m.epoch != mep or m.request_to != me.sn:
            continue
        if best >= 0 and H[best].sn < m.sn:
            continue
        if can_accept(me, L, H, ht, S, P, mep, i):
            best = i
    if best >= 0:
        me.acc, me.acc_child, me.acc_rid, me.acc_since = (
            True,
            H[best].sn,
            L[H[best].at].request_id,
            me.round,
        )
        me.accepted_at = me.round
        return
    me.approach = NONE
    if me.round < me.quiet_until or me.parent == NONE:
        return
    found, op, target = choose(me, L, H, ht, S, P, mep)
    if found:
        me.req, me.req_target, me.req_op = True, target, op
        me.req_rid = me.req_since = me.round
