"""Measures from the simulator's truth: true positions, true keys, the robots' real pointers."""

from __future__ import annotations

import itertools
import math

import numpy as np
from numba import njit

NONE = -1


@njit(cache=True)
def parent_rows(ids: np.ndarray, parents: np.ndarray) -> np.ndarray:
    """Each robot's parent as a row of ``ids`` (distinct): -1 for none (a root), -2 for a
    parent that is not among ``ids``."""
    n = len(ids)
    out = np.empty(len(parents), np.int64)
    if n == 0:
        return out
    order = np.argsort(ids, kind="mergesort")
    by_id = ids[order]
    for k in range(len(parents)):
        at = min(np.searchsorted(by_id, parents[k]), n - 1)
        if by_id[at] == parents[k]:
            out[k] = order[at]
        else:
            out[k] = -1 if parents[k] == NONE else -2
    return out


@njit(cache=True)
def tree_shape(prow: np.ndarray) -> tuple[int, bool, bool]:
    """(roots, every robot reaches a root, some pointers close a cycle) of the parent
    rows of ``parent_rows``."""
    n = len(prow)
    state = np.zeros(n, np.int8)  # 0 not seen, 1 on this walk, 2 reaches a root, 3 does not
    trail = np.empty(n, np.int64)
    roots, cycle = 0, False
    for i in range(n):
        if prow[i] == -1:
            roots += 1
    for start in range(n):
        k, node = 0, start
        while node >= 0 and state[node] == 0:
            state[node] = 1
            trail[k] = node
            k += 1
            node = prow[node]
        if node == -1:
            ok = True
        elif node == -2:
            ok = False
        elif state[node] == 1:
            ok, cycle = False, True
        else:
            ok = state[node] == 2
        for j in range(k):
            state[trail[j]] = 2 if ok else 3
    reach = True
    for i in range(n):
        reach = reach and state[i] == 2
    return roots, reach, cycle


@njit(cache=True)
def path_rows(prow: np.ndarray, end: int) -> np.ndarray:
    """Rows from the root down to ``end`` along parent rows (stops at a cycle)."""
    seen = np.zeros(len(prow), np.bool_)
    chain = np.empty(len(prow), np.int64)
    k, node = 0, end
    while node >= 0 and not seen[node]:
        seen[node] = True
        chain[k] = node
        k += 1
        node = prow[node]
    return chain[:k][::-1].copy()


def _rows_of(parents: dict[int, int]) -> tuple[np.ndarray, np.ndarray]:
    ids = np.fromiter(parents, dtype=np.int64, count=len(parents))
    ps = np.fromiter(parents.values(), dtype=np.int64, count=len(parents))
    return ids, parent_rows(ids, ps)


def main_path(parents: dict[int, int], keys: dict[int, tuple[float, int]]) -> list[int]:
    """Ids from the root to the true maximum along parent pointers (stops at a cycle)."""
    top = max(keys, key=keys.__getitem__)
    if top not in parents:
        return []
    ids, prow = _rows_of(parents)
    end = int(np.flatnonzero(ids == top)[0])
    return ids[path_rows(prow, end)].tolist()


def is_one_tree(parents: dict[int, int]) -> bool:
    """Exactly one root and every robot reaches it: no cycle, no orphan."""
    roots, reach, _ = tree_shape(_rows_of(parents)[1])
    return roots == 1 and reach


def has_cycle(parents: dict[int, int]) -> bool:
    """Whether following parent pointers ever comes back to where it started."""
    return tree_shape(_rows_of(parents)[1])[2]


def is_sorted(path: list[int], keys: dict[int, tuple[float, int]]) -> bool:
    """Every robot on the path, path from the true min, keys ascending."""
    if len(path) != len(keys):
        return False
    ks = [keys[i] for i in path]
    return all(a < b for a, b in itertools.pairwise(ks))


def goal_errors(p: np.ndarray) -> np.ndarray:
    """Distance of each interior path robot to the midpoint of its path neighbours; ``p``:
    the path's positions, from the root."""
    if len(p) < 3:
        return np.zeros(0)
    mid = (p[:-2] + p[2:]) / 2
    return np.hypot(*(p[1:-1] - mid).T)


@njit(cache=True)
def connected(n: int, pairs: np.ndarray) -> bool:
    """Whether the pairs join all ``n`` robots into one group (union-find)."""
    if n <= 1:
        return True
    up = np.arange(n)
    groups = n
    for k in range(len(pairs)):
        a, b = pairs[k, 0], pairs[k, 1]
        while up[a] != a:
            up[a] = up[up[a]]
            a = up[a]
        while up[b] != b:
            up[b] = up[up[b]]
            b = up[b]
        if a != b:
            up[a] = b
            groups -= 1
    return groups == 1


def lower_bound_rounds(positions: np.ndarray, keys: list[tuple[float, int]], speed: float) -> int:
    """Rounds a centralized planner needs at least: the k-th robot by key to slot k/(n-1)."""
    n = len(keys)
    order = sorted(range(n), key=keys.__getitem__)
    a, b = positions[order[0]], positions[order[-1]]
    worst = 0.0
    for k, i in enumerate(order):
        slot = a + (b - a) * (k / (n - 1))
        worst = max(worst, float(np.hypot(*(positions[i] - slot))))
    return math.ceil(worst / speed - 1e-9)


def order_along_line(positions: np.ndarray) -> np.ndarray:
    """Indices sorted by projection on the line from the first to the last row given."""
    a, b = positions[0], positions[-1]
    axis = (b - a) / max(np.hypot(*(b - a)), 1e-12)
    return np.argsort((positions - a) @ axis, kind="stable")


def slot_errors(p: np.ndarray) -> np.ndarray:
    """Distance of each interior path robot to its slot: rank / (length - 1) of the way
    along the segment between the true positions of the path's two ends; ``p``: the
    path's positions, from the root."""
    if len(p) < 3:
        return np.zeros(0)
    f = np.arange(1, len(p) - 1) / (len(p) - 1)
    slots = p[0] + f[:, None] * (p[-1] - p[0])
    return np.hypot(*(p[1:-1] - slots).T)


def line_measures_of(p: np.ndarray) -> dict[str, float | int]:
    """Distances from the segment between the true min and max, order along it, spacing
    of key-adjacent robots (SPEC §4.5); ``p``: the live robots' positions, smallest key
    first."""
    if len(p) < 2:
        return dict(NO_LINE)
    a, b = p[0], p[-1]
    ab = b - a
    length = float(np.hypot(*ab))
    rel = p - a
    axis = ab / length if length > 1e-12 else np.array([1.0, 0.0])
    proj = rel @ axis if length > 1e-12 else np.zeros(len(p))
    closest = a + np.clip(proj, 0.0, length)[:, None] * axis
    return line_block(p, np.hypot(*(p - closest).T), proj)


# the line block of a swarm of fewer than two robots
NO_LINE = {"error_max": 0.0, "error_mean": 0.0, "inversions": 0,
           "spacing_min": 0.0, "spacing_max": 0.0}  # fmt: skip


def line_block(p: np.ndarray, err: np.ndarray, along: np.ndarray) -> dict[str, float | int]:
    """SPEC §4.5's measures from each robot's distance ``err`` from the ideal line or shape
    and its position ``along`` it; ``p``: the robots' positions, smallest key first."""
    gaps = np.hypot(*np.diff(p, axis=0).T)
    return {
        "error_max": float(err.max()),
        "error_mean": float(err.mean()),
        "inversions": int(np.count_nonzero(np.diff(along) < 0)),
        "spacing_min": float(gaps.min()),
        "spacing_max": float(gaps.max()),
    }
