"""Measures from the simulator's truth: true positions, true keys, the robots' real pointers."""

from __future__ import annotations

import itertools
import math

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

NONE = -1


def main_path(parents: dict[int, int], keys: dict[int, tuple[float, int]]) -> list[int]:
    """Ids from the root to the true maximum along parent pointers (stops at a cycle)."""
    node = max(keys, key=keys.__getitem__)
    chain: list[int] = []
    seen: set[int] = set()
    while node != NONE and node in parents and node not in seen:
        seen.add(node)
        chain.append(node)
        node = parents[node]
    return chain[::-1]


def is_one_tree(parents: dict[int, int]) -> bool:
    """Exactly one root and every robot reaches it: no cycle, no orphan."""
    roots = [r for r, p in parents.items() if p == NONE]
    if len(roots) != 1:
        return False
    depth: dict[int, int] = {roots[0]: 0}
    for start in parents:
        trail = []
        node = start
        while node not in depth:
            if node not in parents or node in trail:
                return False
            trail.append(node)
            node = parents[node]
        for k in trail:
            depth[k] = 0
    return True


def has_cycle(parents: dict[int, int]) -> bool:
    """Whether following parent pointers ever comes back to where it started."""
    done: set[int] = set()
    for start in parents:
        trail: set[int] = set()
        node = start
        while node in parents and node not in done:
            if node in trail:
                return True
            trail.add(node)
            node = parents[node]
        done |= trail
    return False


def is_sorted(path: list[int], keys: dict[int, tuple[float, int]]) -> bool:
    """Every robot on the path, path from the true min, keys ascending."""
    if len(path) != len(keys):
        return False
    ks = [keys[i] for i in path]
    return all(a < b for a, b in itertools.pairwise(ks))


def goal_errors(path: list[int], pos: dict[int, np.ndarray]) -> np.ndarray:
    """Distance of each interior path robot to the midpoint of its path neighbours."""
    if len(path) < 3:
        return np.zeros(0)
    p = np.array([pos[i] for i in path])
    mid = (p[:-2] + p[2:]) / 2
    return np.hypot(*(p[1:-1] - mid).T)


def connected(n: int, pairs: np.ndarray) -> bool:
    if n <= 1:
        return True
    g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    k, _ = connected_components(g, directed=False)
    return k == 1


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


def slot_errors(path: list[int], pos: dict[int, np.ndarray]) -> np.ndarray:
    """Distance of each interior path robot to its slot: rank / (length - 1) of the way
    along the segment between the true positions of the path's two ends."""
    if len(path) < 3:
        return np.zeros(0)
    p = np.array([pos[i] for i in path])
    f = np.arange(1, len(path) - 1) / (len(path) - 1)
    slots = p[0] + f[:, None] * (p[-1] - p[0])
    return np.hypot(*(p[1:-1] - slots).T)


def line_measures(by_key: list[int], pos: dict[int, np.ndarray]) -> dict[str, float | int]:
    """Distances from the segment between the true min and max, order along it, spacing
    of key-adjacent robots (SPEC §4.5); ``by_key``: live robot ids, smallest key first."""
    if len(by_key) < 2:
        return {"error_max": 0.0, "error_mean": 0.0, "inversions": 0,
                "spacing_min": 0.0, "spacing_max": 0.0}  # fmt: skip
    p = np.array([pos[i] for i in by_key])
    a, b = p[0], p[-1]
    ab = b - a
    length = float(np.hypot(*ab))
    rel = p - a
    axis = ab / length if length > 1e-12 else np.array([1.0, 0.0])
    proj = rel @ axis if length > 1e-12 else np.zeros(len(p))
    closest = a + np.clip(proj, 0.0, length)[:, None] * axis
    err = np.hypot(*(p - closest).T)
    gaps = np.hypot(*np.diff(p, axis=0).T)
    return {
        "error_max": float(err.max()),
        "error_mean": float(err.mean()),
        "inversions": int(np.count_nonzero(np.diff(proj) < 0)),
        "spacing_min": float(gaps.min()),
        "spacing_max": float(gaps.max()),
    }
