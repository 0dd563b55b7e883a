"""Proximity sensing: what each robot perceives, rotated into its own frame, maybe noisy."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy.spatial import cKDTree

from controllers.readings import Readings, Segment
from sim.obstacles import clip_to_disc, point_segment_distance


def neighbour_pairs(positions: np.ndarray, reach: float) -> np.ndarray:
    """Index pairs (i < j) closer than ``reach``, from a k-d tree (never all pairs)."""
    if len(positions) < 2:
        return np.empty((0, 2), dtype=int)
    return cKDTree(positions).query_pairs(reach, output_type="ndarray")


@njit(cache=True)
def pair_distances(positions: np.ndarray, pairs: np.ndarray) -> np.ndarray:
    """The distance of each index pair: what ``np.hypot`` of the differences gives, without
    gathering two arrays of coordinates first."""
    d = np.empty(len(pairs))
    for k in range(len(pairs)):
        i, j = pairs[k, 0], pairs[k, 1]
        d[k] = math.hypot(positions[i, 0] - positions[j, 0], positions[i, 1] - positions[j, 1])
    return d


@njit(cache=True)
def within(pairs: np.ndarray, dist: np.ndarray, comm_range: float, close_range: float):
    """The pairs in comm range (their indices among ``pairs``, and the pairs) and those
    close enough to touch this round, in pair order: what ``flatnonzero`` and two
    gathers give, in one pass."""
    nc = nk = 0
    for k in range(len(pairs)):
        nc += dist[k] <= comm_range
        nk += dist[k] <= close_range
    comm = np.empty(nc, np.intp)
    comm_pairs = np.empty((nc, 2), pairs.dtype)
    close = np.empty((nk, 2), pairs.dtype)
    c = q = 0
    for k in range(len(pairs)):
        if dist[k] <= comm_range:
            comm[c] = k
            comm_pairs[c, 0], comm_pairs[c, 1] = pairs[k, 0], pairs[k, 1]
            c += 1
        if dist[k] <= close_range:
            close[q, 0], close[q, 1] = pairs[k, 0], pairs[k, 1]
            q += 1
    return comm, comm_pairs, close


@njit(cache=True)
def walls_in_view(
    positions: np.ndarray, headings: np.ndarray, segs: np.ndarray, reach: float
) -> tuple[np.ndarray, np.ndarray]:
    """The boundary and obstacle edges each robot senses, clipped to its range and in its
    own frame: robot ``i``'s are rows ``ptr[i]:ptr[i + 1]`` of ``xy`` (x1, y1, x2, y2)."""
    n, m = len(positions), len(segs)
    ptr = np.zeros(n + 1, np.intp)
    seen = np.zeros((n, m), np.bool_)
    part = np.empty(4)
    for i in range(n):
        px, py = positions[i, 0], positions[i, 1]
        for j in range(m):
            g = segs[j]
            near = point_segment_distance(px, py, g[0], g[1], g[2], g[3]) <= reach
            if near and clip_to_disc(px, py, g, reach, part):
                seen[i, j] = True
                ptr[i + 1] += 1
    for i in range(n):
        ptr[i + 1] += ptr[i]
    xy = np.empty((ptr[n], 4))
    k = 0
    for i in range(n):
        px, py = positions[i, 0], positions[i, 1]
        c, s = math.cos(-headings[i]), math.sin(-headings[i])
        for j in range(m):
            if not seen[i, j]:
                continue
            clip_to_disc(px, py, segs[j], reach, part)
            ax, ay = part[0] - px, part[1] - py
            bx, by = part[2] - px, part[3] - py
            xy[k, 0], xy[k, 1] = c * ax - s * ay, s * ax + c * ay
            xy[k, 2], xy[k, 3] = c * bx - s * by, s * bx + c * by
            k += 1
    return ptr, xy


@njit(cache=True)
def grouped(keys: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """The stable order that groups ``keys`` (each in ``range(n)``), and where each group
    starts in it (``n + 1`` bounds): ``argsort(kind="stable")`` by counting, in O(len)."""
    bounds = np.zeros(n + 1, np.intp)
    for k in keys:
        bounds[k + 1] += 1
    for i in range(n):
        bounds[i + 1] += bounds[i]
    at = bounds[:-1].copy()
    order = np.empty(len(keys), np.intp)
    for j in range(len(keys)):
        order[at[keys[j]]] = j
        at[keys[j]] += 1
    return order, bounds


@dataclass(frozen=True)
class Sensed:
    """Every robot's readings as arrays, grouped by robot: robot ``i``'s comm neighbours
    are ``nb_ids[nb_ptr[i]:nb_ptr[i + 1]]`` at ``nb_xy[...]`` (own frame), its sensed discs
    ``discs[disc_ptr[i]:disc_ptr[i + 1]]``."""

    nb_ptr: np.ndarray
    nb_ids: np.ndarray
    nb_xy: np.ndarray
    disc_ptr: np.ndarray
    discs: np.ndarray


@njit(cache=True)
def heard_mask(pairs: np.ndarray, comm: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Which robot heard which this round, over ``pairs`` both ways (``i`` senses ``j`` at
    ``k``, ``j`` senses ``i`` at ``len(pairs) + k``): ``comm`` are the indices of the comm
    pairs among ``pairs``, ``edges`` the bus's delivered edges along them
    (``sim.bus.Delivery.edges``: sender first)."""
    p, c = len(pairs), len(comm)
    mask = np.zeros(2 * p, dtype=np.bool_)
    for e in edges:
        if e < c:  # pairs[k, 0] sent to pairs[k, 1]: the second robot heard
            mask[p + comm[e]] = True
        else:  # the first robot heard
            mask[comm[e - c]] = True
    return mask


def sense_arrays(
    ids: list[int],
    positions: np.ndarray,
    headings: np.ndarray,
    pairs: np.ndarray,
    comm_range: float,
    sense_range: float,
    noise: float,
    rng: np.random.Generator,
    heard: np.ndarray | None = None,
    dist: np.ndarray | None = None,
) -> Sensed:
    """Readings for every robot from pairs found within max(comm_range, sense_range).

    A comm neighbour's relative position is read off its message, so only the senders a
    robot heard this round are known: ``heard`` marks them (``heard_mask``; None: every
    robot in comm range is heard, as on a lossless bus). ``dist``: the pairs' distances,
    if known already.
    """
    n = len(ids)
    if len(pairs) == 0:
        zero = np.zeros(n + 1, dtype=np.intp)
        return Sensed(zero, np.empty(0, np.int64), np.empty((0, 2)), zero, np.empty((0, 2)))
    if dist is None:
        rel = positions[pairs[:, 1]] - positions[pairs[:, 0]]
        dist = np.hypot(rel[:, 0], rel[:, 1])
    # each pair both ways, as (me, other): pairs[:, 0] sensing pairs[:, 1] first
    jitter = rng.normal(0.0, noise, size=(2 * len(pairs), 2)) if noise > 0 else np.empty((0, 2))
    if heard is None:
        heard = np.ones(2 * len(pairs), dtype=bool)
    return Sensed(
        *_sense(
            pairs, positions, np.cos(-headings), np.sin(-headings), dist, jitter, heard,
            np.asarray(ids, dtype=np.int64), comm_range, sense_range,
        )
    )  # fmt: skip


@njit(cache=True)
def _sense(pairs, pos, cos, sin, dist, jitter, heard, ids, comm_range, sense_range):
    """The readings of every directed pair, grouped by the sensing robot in pair order:
    comm neighbours heard (id, own-frame position) and discs within sense range."""
    n, p = len(pos), len(pairs)
    nb_ptr = np.zeros(n + 1, np.intp)
    disc_ptr = np.zeros(n + 1, np.intp)
    for e in range(2 * p):
        me = pairs[e, 0] if e < p else pairs[e - p, 1]
        d = dist[e % p]
        if d <= comm_range and heard[e]:
            nb_ptr[me + 1] += 1
        if d <= sense_range:
            disc_ptr[me + 1] += 1
    for i in range(n):
        nb_ptr[i + 1] += nb_ptr[i]
        disc_ptr[i + 1] += disc_ptr[i]
    nb_ids = np.empty(nb_ptr[n], np.int64)
    nb_xy = np.empty((nb_ptr[n], 2))
    discs = np.empty((disc_ptr[n], 2))
    nb_at = nb_ptr[:-1].copy()
    disc_at = disc_ptr[:-1].copy()
    noisy = len(jitter) > 0
    for e in range(2 * p):
        if e < p:
            me, other = pairs[e, 0], pairs[e, 1]
        else:
            me, other = pairs[e - p, 1], pairs[e - p, 0]
        d = dist[e % p]
        hear = d <= comm_range and heard[e]
        if not (hear or d <= sense_range):
            continue
        rx, ry = pos[other, 0] - pos[me, 0], pos[other, 1] - pos[me, 1]
        c, s = cos[me], sin[me]
        x, y = c * rx - s * ry, s * rx + c * ry
        if noisy:
            x, y = x + jitter[e, 0], y + jitter[e, 1]
        if hear:
            k = nb_at[me]
            nb_ids[k], nb_xy[k, 0], nb_xy[k, 1] = ids[other], x, y
            nb_at[me] += 1
        if d <= sense_range:
            k = disc_at[me]
            discs[k, 0], discs[k, 1] = x, y
            disc_at[me] += 1
    return nb_ptr, nb_ids, nb_xy, disc_ptr, discs


def readings_of(r: Sensed, walls: list[list[Segment]] | None = None) -> list[Readings]:
    """The same readings as one ``Readings`` per robot, for the object controllers."""
    n = len(r.nb_ptr) - 1
    no_walls: tuple[Segment, ...] = ()
    nbr_ids = r.nb_ids.tolist()
    nbr_at = list(zip(r.nb_xy[:, 0].tolist(), r.nb_xy[:, 1].tolist(), strict=True))
    nb = r.nb_ptr.tolist()
    db = r.disc_ptr.tolist()
    return [
        Readings(
            dict(zip(nbr_ids[nb[i] : nb[i + 1]], nbr_at[nb[i] : nb[i + 1]], strict=True)),
            r.discs[db[i] : db[i + 1]],
            tuple(walls[i]) if walls else no_walls,
        )
        for i in range(n)
    ]
