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
    heard: dict[int, set[int]] | None = None,
) -> list[Readings]:
    """Readings for every robot from pairs found within max(comm_range, sense_range).

    ``heard``: per receiver id, the senders whose message it received this round; a comm
    neighbour's relative position is read off its message, so only those are known
    (None: every robot in comm range, as for a lossless bus in unit tests).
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
    bounds = np.searchsorted(me, np.arange(n + 1))
    comm = dist <= comm_range
    sensed = dist <= sense_range
    id_arr = np.asarray(ids)[other].tolist()
    local_list = local.tolist()
    comm_list = comm.tolist()
    out: list[Readings] = []
    empty: set[int] = set()
    for i in range(n):
        a, b = bounds[i], bounds[i + 1]
        got = None if heard is None else heard.get(ids[i], empty)
        nbrs = {
            id_arr[k]: (local_list[k][0], local_list[k][1])
            for k in range(a, b)
            if comm_list[k] and (got is None or id_arr[k] in got)
        }
        discs = local[a:b][sensed[a:b]]
        out.append(Readings(nbrs, discs, tuple(walls[i]) if walls else ()))
    return out
