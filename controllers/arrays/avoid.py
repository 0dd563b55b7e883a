"""Follow the Gap and the link guard on one robot's arrays: ``controllers/fgm.py`` and
``controllers/connectivity.py`` step for step, so that every step is the same float."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from controllers.arrays.pymath import hypot
from controllers.fgm import FREEST_AHEAD, FREEST_STEPS, PRESSED

_SAMPLE = 0.2
_EPS = 1e-9
_TIE = 1e-9


@njit(cache=True)
def obstacles(discs: np.ndarray, walls: np.ndarray, radius: float, reach: float, margin: float):
    """(m, 4) rows x, y, inflated radius, moves: sensed discs, then points along walls."""
    inflated = 2 * radius + margin
    wr = radius + margin + _SAMPLE / 2
    count = len(discs)
    for w in range(len(walls)):
        ax, ay, bx, by = walls[w, 0], walls[w, 1], walls[w, 2], walls[w, 3]
        length = hypot(bx - ax, by - ay)
        count += max(1, math.ceil(length / _SAMPLE)) + 1
    out = np.empty((count, 4))
    m = 0
    for i in range(len(discs)):
        out[m, 0], out[m, 1], out[m, 2], out[m, 3] = discs[i, 0], discs[i, 1], inflated, 1.0
        m += 1
    lim = (reach + wr) ** 2
    for w in range(len(walls)):
        ax, ay, bx, by = walls[w, 0], walls[w, 1], walls[w, 2], walls[w, 3]
        length = hypot(bx - ax, by - ay)
        k = max(1, math.ceil(length / _SAMPLE))
        for j in range(k + 1):
            t = j / k
            x, y = ax + (bx - ax) * t, ay + (by - ay) * t
            if x * x + y * y <= lim:
                out[m, 0], out[m, 1], out[m, 2], out[m, 3] = x, y, wr, 0.0
                m += 1
    return out[:m]


@njit(cache=True)
def max_safe_length(heading: float, length: float, obs: np.ndarray) -> float:
    hx, hy = math.cos(heading), math.sin(heading)
    best = length
    for i in range(len(obs)):
        x, y, r, moves = obs[i, 0], obs[i, 1], obs[i, 2], obs[i, 3] > 0.0
        d = hypot(x, y)
        along = x * hx + y * hy
        if along <= 0:
            continue
        if d <= r:
            return 0.0
        if moves and along * best * 2 > (d - r) * d:
            best = (d - r) * d / (2 * along)
        perp2 = d * d - along * along
        r2 = r * r
        if perp2 < r2:
            best = min(best, along - math.sqrt(r2 - perp2))
        if best <= 0:
            return 0.0
    return max(0.0, best)


@njit(cache=True)
def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


@njit(cache=True)
def _less(a: np.ndarray, i: int, j: int) -> bool:
    """Row i before row j, as Python sorts tuples."""
    for c in range(4):
        if a[i, c] < a[j, c]:
            return True
        if a[i, c] > a[j, c]:
            return False
    return False


@njit(cache=True)
def gap_centre(a1: float, d1: float, a2: float, d2: float) -> float:
    if a1 > a2:
        a1, d1, a2, d2 = a2, d2, a1, d1
    if a1 < _TIE and a2 > -_TIE:
        phi1, phi2 = abs(a1), abs(a2)
        c = math.cos(phi1 + phi2)
        norm = math.sqrt(max(_EPS, d1 * d1 + d2 * d2 + 2 * d1 * d2 * c))
        return math.acos(max(-1.0, min(1.0, (d1 + d2 * c) / norm))) - phi1
    return (a1 + a2) / 2


@njit(cache=True)
def _widest_gap(iv: np.ndarray, half_fov: float, reach: float):
    """As ``fgm._widest_gap``; (found, a1, d1, a2, d2)."""
    n = len(iv)
    if n == 0:
        return True, -half_fov, reach, half_fov, reach
    # insertion sort of the rows, as sorted() orders the tuples (stable, few rows)
    s = iv.copy()
    for i in range(1, n):
        j = i
        while j > 0 and _less(s, j, j - 1):
            for c in range(4):
                s[j, c], s[j - 1, c] = s[j - 1, c], s[j, c]
            j -= 1
    merged = np.empty((n, 4))
    k = 0
    for i in range(n):
        lo, hi, dlo, dhi = s[i, 0], s[i, 1], s[i, 2], s[i, 3]
        if k > 0 and lo <= merged[k - 1, 1]:
            m = merged[k - 1]
            if abs(lo - m[0]) <= _TIE:
                m[2] = min(m[2], dlo)
            if hi > m[1] + _TIE:
                m[1], m[3] = hi, dhi
            elif abs(hi - m[1]) <= _TIE:
                m[1], m[3] = max(hi, m[1]), min(m[3], dhi)
        else:
            merged[k, 0], merged[k, 1], merged[k, 2], merged[k, 3] = lo, hi, dlo, dhi
            k += 1
    found = False
    b1 = b2 = b3 = b4 = 0.0
    best = 0.0
    cur_a, cur_d = -half_fov, reach
    for i in range(k):
        lo, hi, dlo, dhi = merged[i, 0], merged[i, 1], merged[i, 2], merged[i, 3]
        if lo > cur_a:
            g2 = min(lo, half_fov)
            g3 = dlo if lo < half_fov else reach
            w = g2 - cur_a
            if w > 1e-6 and (not found or w > best):
                found, best, b1, b2, b3, b4 = True, w, cur_a, cur_d, g2, g3
        if hi > cur_a:
            cur_a, cur_d = hi, dhi
    if cur_a < half_fov:
        w = half_fov - cur_a
        if w > 1e-6 and (not found or w > best):
            found, best, b1, b2, b3, b4 = True, w, cur_a, cur_d, half_fov, reach
    return found, b1, b2, b3, b4


@njit(cache=True)
def follow_the_gap(
    gx: float,
    gy: float,
    obs: np.ndarray,
    alpha: float,
    beta: float,
    fov_deg: float,
    reach: float,
    freest: int = 0,
):
    """``FollowTheGap.__call__``: (step x, step y, waited). ``freest``: with no gap, the
    longest safe step over that many headings each way (``_freest_step``); 0: wait."""
    length = hypot(gx, gy)
    if length < _EPS:
        return 0.0, 0.0, False
    goal = math.atan2(gy, gx)
    if len(obs) == 0:
        return gx, gy, False
    if max_safe_length(goal, length, obs) >= length - _EPS:
        return gx, gy, False
    half_fov = fov_deg * (math.pi / 180.0) / 2
    iv = np.empty((len(obs), 4))
    k = 0
    for i in range(len(obs)):
        x, y, r = obs[i, 0], obs[i, 1], obs[i, 2]
        d = hypot(x, y)
        theta = _wrap(math.atan2(y, x) - goal)
        half = math.asin(min(1.0, r / max(d, _EPS)))
        border = math.sqrt(max(0.0, d * d - r * r))
        lo, hi = theta - half, theta + half
        if hi > -half_fov and lo < half_fov:
            iv[k, 0], iv[k, 1], iv[k, 2], iv[k, 3] = lo, hi, border, border
            k += 1
    found, a1, d1, a2, d2 = _widest_gap(iv[:k], half_fov, reach)
    if not found:
        return _freest(goal, length, obs, freest) if freest else (0.0, 0.0, True)
    phi_gap = gap_centre(a1, d1, a2, d2)
    nearest = math.inf
    for i in range(len(obs)):
        v = hypot(obs[i, 0], obs[i, 1]) - obs[i, 2]
        if v < nearest:
            nearest = v
    d_min = max(0.05, nearest)
    w = alpha / d_min
    phi = (w * phi_gap) / (w + beta) if (w + beta) > 0 else 0.0
    heading = goal + phi
    safe = max_safe_length(heading, length, obs)
    if safe <= 1e-6:
        heading = goal + phi_gap
        safe = max_safe_length(heading, length, obs)
        if safe <= 1e-6:
            return _freest(goal, length, obs, freest) if freest else (0.0, 0.0, True)
    return safe * math.cos(heading), safe * math.sin(heading), False


@njit(cache=True)
def pressed(obs: np.ndarray) -> bool:
    """``fgm.pressed``."""
    for i in range(len(obs)):
        if obs[i, 3] > 0.0 and hypot(obs[i, 0], obs[i, 1]) - obs[i, 2] < PRESSED:
            return True
    return False


@njit(cache=True)
def freest_turns(obs: np.ndarray, freest: bool, freest_pressed: bool) -> int:
    """``follow_the_gap``'s ``freest`` for a ``FollowTheGap`` with these two fields."""
    if freest:
        return FREEST_STEPS
    return FREEST_AHEAD if freest_pressed and pressed(obs) else 0


@njit(cache=True)
def _freest(goal: float, length: float, obs: np.ndarray, turns: int):
    """``fgm._freest_step``: (step x, step y, waited)."""
    best_h, best = goal, max_safe_length(goal, length, obs)
    for k in range(1, turns + 1):
        for sign in (1.0, -1.0):
            h = goal + sign * k * math.pi / FREEST_STEPS
            safe = max_safe_length(h, length, obs)
            if safe > best + _EPS:
                best_h, best = h, safe
    if best <= 1e-3:
        return 0.0, 0.0, True
    return best * math.cos(best_h), best * math.sin(best_h), False


@njit(cache=True)
def limit_step(sx: float, sy: float, keep: np.ndarray, max_dist: float, speed: float):
    """``connectivity.limit_step``; ``keep`` rows are x, y, slack."""
    ss = sx * sx + sy * sy
    if ss == 0.0:
        return sx, sy
    lo, hi = 0.0, 1.0
    for i in range(len(keep)):
        qx, qy, slack = keep[i, 0], keep[i, 1], keep[i, 2]
        qs = qx * sx + qy * sy
        qq = qx * qx + qy * qy
        reach = max_dist - slack
        c = reach
        if qq > reach * reach:
            d = math.sqrt(qq)
            c = d - 2 * speed * speed / d
        disc = qs * qs - ss * (qq - c * c)
        if disc < 0:
            return 0.0, 0.0
        root = math.sqrt(disc)
        lo = max(lo, (qs - root) / ss)
        hi = min(hi, (qs + root) / ss)
        if lo > hi:
            return 0.0, 0.0
    return sx * hi, sy * hi


@njit(cache=True)
def pull_back(keep: np.ndarray, max_dist: float, speed: float):
    """``connectivity.pull_back``: (found, x, y)."""
    if len(keep) == 0:
        return False, 0.0, 0.0
    best, at = -math.inf, 0
    for i in range(len(keep)):
        v = hypot(keep[i, 0], keep[i, 1]) + keep[i, 2]
        if v > best:
            best, at = v, i
    qx, qy, slack = keep[at, 0], keep[at, 1], keep[at, 2]
    d = hypot(qx, qy)
    if d + slack <= max_dist or d < 1e-9:
        return False, 0.0, 0.0
    return True, qx / d * speed, qy / d * speed


@njit(cache=True)
def straight(sx: float, sy: float, obs: np.ndarray):
    """``FollowTheGap.straight``: the straight step cut to its safe part, or the part of it
    that slides along the neighbour in the way; (step x, step y, waited)."""
    length = hypot(sx, sy)
    if length < _EPS:
        return 0.0, 0.0, False
    safe = max_safe_length(math.atan2(sy, sx), length, obs)
    if safe > 1e-3:
        return sx * safe / length, sy * safe / length, False
    best, at = math.inf, -1
    for i in range(len(obs)):
        if obs[i, 0] * sx + obs[i, 1] * sy > 0:
            v = hypot(obs[i, 0], obs[i, 1]) - obs[i, 2]
            if at < 0 or v < best:
                best, at = v, i
    if at >= 0:
        d = hypot(obs[at, 0], obs[at, 1])
        ux, uy = obs[at, 0] / d, obs[at, 1] / d
        toward = sx * ux + sy * uy
        tx, ty = sx - toward * ux, sy - toward * uy
        tl = hypot(tx, ty)
        if tl > 1e-6:
            safe = max_safe_length(math.atan2(ty, tx), tl, obs)
            if safe > 1e-3:
                return tx * safe / tl, ty * safe / tl, False
    return 0.0, 0.0, True
