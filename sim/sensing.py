"""Proximity sensing: what each robot perceives, rotated into its own frame, maybe noisy."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy.spatial import cKDTree

from controllers.readings import Readings, Segment


def neighbour_pairs(positions: np.ndarray, reach: float) -> np.ndarray:
    """Index pairs (i < j) closer than ``reach``, from a k-d tree (never all pairs)."""
    if len(positions) < 2:
        return np.empty((0, 2), dtype=int)
    return cKDTree(positions).query_pairs(reach, output_type="ndarray")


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


def heard_mask(pairs: np.ndarray, comm: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Which robot heard which this round, over ``pairs`` both ways (``i`` senses ``j`` at
    ``k``, ``j`` senses ``i`` at ``len(pairs) + k``): ``comm`` are the indices of the comm
    pairs among ``pairs``, ``edges`` the bus's delivered edges along them
    (``sim.bus.Delivery.edges``: sender first)."""
    p, c = len(pairs), len(comm)
    mask = np.zeros(2 * p, dtype=bool)
    e = edges[edges < c]  # pairs[k, 0] sent to pairs[k, 1]: the second robot heard
    mask[p + comm[e]] = True
    e = edges[edges >= c] - c  # the first robot heard
    mask[comm[e]] = True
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
) -> Sensed:
    """Readings for every robot from pairs found within max(comm_range, sense_range).

    A comm neighbour's relative position is read off its message, so only the senders a
    robot heard this round are known: ``heard`` marks them (``heard_mask``; None: every
    robot in comm range is heard, as on a lossless bus).
    """
    n = len(ids)
    if len(pairs) == 0:
        zero = np.zeros(n + 1, dtype=np.intp)
        return Sensed(zero, np.empty(0, np.int64), np.empty((0, 2)), zero, np.empty((0, 2)))
    me = np.concatenate([pairs[:, 0], pairs[:, 1]])
    other = np.concatenate([pairs[:, 1], pairs[:, 0]])
    rel = positions[other] - positions[me]
    dist = np.hypot(rel[:, 0], rel[:, 1])
    c, s = np.cos(-headings[me]), np.sin(-headings[me])
    local = np.column_stack([c * rel[:, 0] - s * rel[:, 1], s * rel[:, 0] + c * rel[:, 1]])
    if noise > 0:
        local = local + rng.normal(0.0, noise, size=local.shape)
    order, _ = grouped(me, n)
    me, other, local, dist = me[order], other[order], local[order], dist[order]
    id_of = np.asarray(ids, dtype=np.int64)
    known = dist <= comm_range
    if heard is not None:
        known &= heard[order]
    k = np.flatnonzero(known)
    sensed = np.flatnonzero(dist <= sense_range)
    bounds = np.arange(n + 1)
    return Sensed(
        np.searchsorted(me[k], bounds),
        id_of[other[k]],
        local[k],
        np.searchsorted(me[sensed], bounds),
        local[sensed],
    )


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
