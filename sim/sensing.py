"""Proximity sensing: what each robot perceives, rotated into its own frame, maybe noisy."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from controllers.readings import Readings, Segment


def neighbour_pairs(positions: np.ndarray, reach: float) -> np.ndarray:
    """Index pairs (i < j) closer than ``reach``, from a k-d tree (never all pairs)."""
    if len(positions) < 2:
        return np.empty((0, 2), dtype=int)
    return cKDTree(positions).query_pairs(reach, output_type="ndarray")


def read_all(
    ids: list[int],
    positions: np.ndarray,
    headings: np.ndarray,
    pairs: np.ndarray,
    comm_range: float,
    sense_range: float,
    noise: float,
    rng: np.random.Generator,
    walls: list[list[Segment]] | None = None,
    delivered: tuple[np.ndarray, np.ndarray] | None = None,
) -> list[Readings]:
    """Readings for every robot from pairs found within max(comm_range, sense_range).

    A comm neighbour's relative position is read off its message, so only the senders a
    robot heard this round are known: ``delivered`` gives them as (sender, receiver) index
    arrays (None: every robot in comm range is heard, as on a lossless bus).
    """
    n = len(ids)
    if len(pairs) == 0:
        return [Readings({}, np.empty((0, 2)), tuple(walls[i]) if walls else ()) for i in range(n)]
    me = np.concatenate([pairs[:, 0], pairs[:, 1]])
    other = np.concatenate([pairs[:, 1], pairs[:, 0]])
    rel = positions[other] - positions[me]
    dist = np.hypot(rel[:, 0], rel[:, 1])
    c, s = np.cos(-headings[me]), np.sin(-headings[me])
    local = np.column_stack([c * rel[:, 0] - s * rel[:, 1], s * rel[:, 0] + c * rel[:, 1]])
    if noise > 0:
        local = local + rng.normal(0.0, noise, size=local.shape)
    order = np.argsort(me, kind="stable")
    me, other, local, dist = me[order], other[order], local[order], dist[order]
    id_of = np.asarray(ids)
    known = dist <= comm_range
    if delivered is not None:
        src, dst = delivered
        known &= np.isin(me * n + other, dst * n + src)
    k = np.flatnonzero(known)
    nbr_ids = id_of[other[k]].tolist()
    nbr_at = list(zip(local[k, 0].tolist(), local[k, 1].tolist(), strict=True))
    nb = np.searchsorted(me[k], np.arange(n + 1)).tolist()
    sensed = np.flatnonzero(dist <= sense_range)
    discs = local[sensed]
    db = np.searchsorted(me[sensed], np.arange(n + 1)).tolist()
    no_walls: tuple[Segment, ...] = ()
    return [
        Readings(
            dict(zip(nbr_ids[nb[i] : nb[i + 1]], nbr_at[nb[i] : nb[i + 1]], strict=True)),
            discs[db[i] : db[i + 1]],
            tuple(walls[i]) if walls else no_walls,
        )
        for i in range(n)
    ]
