"""Initial robot layout: explicit lists or seeded random placement (SPEC §6)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from controllers.shapes import closed
from sim.errors import ScenarioError
from sim.formation import ShapeTruth
from sim.obstacles import clearance_ok
from sim.scenario import Scenario

MAX_TRIES = 500  # random layouts tried before placement gives up
MAX_BATCHES = 200  # candidate batches per layout
STALL_BATCHES = 20  # batches in a row that place nothing: this layout is full


@dataclass(frozen=True)
class Layout:
    ids: np.ndarray  # (n,) int
    values: np.ndarray  # (n,) float
    positions: np.ndarray  # (n, 2)
    headings: np.ndarray  # (n,) radians: each robot's own frame


def components(positions: np.ndarray, comm_range: float) -> list[int]:
    """Sizes of the groups of the communication graph, largest first."""
    n = len(positions)
    pairs = cKDTree(positions).query_pairs(comm_range, output_type="ndarray")
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    return sorted(np.bincount(labels).tolist(), reverse=True)


def line_length_needed(n: int, radius: float, clearance: float) -> float:
    """Min-max distance needed for n discs to lie on one line (SPEC §4.3)."""
    return (n - 1) * (2 * radius + clearance)


def minmax_distance(values: np.ndarray, ids: np.ndarray, positions: np.ndarray) -> float:
    order = np.lexsort((ids, values))
    return float(np.linalg.norm(positions[order[-1]] - positions[order[0]]))


def line_blocked(
    values: np.ndarray, ids: np.ndarray, positions: np.ndarray, s: Scenario, room: float = 0.0
) -> bool:
    """Whether the min-max segment runs through an obstacle (or too near one for a disc):
    then some slots of the line cannot be reached by any rule. With ``room``, also
    whether it runs within ``room`` more of one."""
    if not s.obstacles:
        return False
    order = np.lexsort((ids, values))
    a, b = positions[order[0]], positions[order[-1]]
    k = max(2, int(np.ceil(np.linalg.norm(b - a) / (s.robots.radius / 2))) + 1)
    pts = a + (b - a) * np.linspace(0.0, 1.0, k)[:, None]
    return not bool(clearance_ok(pts, s, s.avoidance.margin + room).all())


def _line_fits(
    values: np.ndarray, ids: np.ndarray, pos: np.ndarray, s: Scenario, need: float
) -> bool:
    """``fit_line``: the min and the max far enough apart, and the segment between them clear
    of every obstacle, with room for a disc to pass between the line and the obstacle.

    A line that grazes an obstacle can be formed, but a robot that ends up on the
    obstacle's side of it cannot get past there to its slot: it must cross the line,
    through its neighbours' discs, or go all the way round the obstacle.

    The same holds outside a ring or a square: once closed, it is a wall to a robot outside
    it, whose way to its slot is round the outside (the spiral's robots are never shut out).
    """
    passage = 2 * (2 * s.robots.radius + s.avoidance.margin)
    if s.shaped:
        return shape_fits(values, ids, pos, s, passage if closed(s.formation.shape) else 0.0)
    if not s.robots.fit_line:
        return True
    if minmax_distance(values, ids, pos) < need:
        return False
    if not ends_off_walls(values, ids, pos, s, passage):
        return False
    return not line_blocked(values, ids, pos, s, room=passage)


def wall_room(s: Scenario, passage: float) -> np.ndarray:
    """How far the line's ends keep from the world's walls, per axis: a disc's clearance
    plus ``passage``, as from an obstacle, but never more than 40 % of the world's side,
    so that a world narrower than that still places its line near the middle."""
    full = s.robots.radius + s.avoidance.margin + passage
    return np.minimum(full, 0.4 * np.asarray(s.world.size, dtype=float))


def ends_off_walls(
    values: np.ndarray, ids: np.ndarray, pos: np.ndarray, s: Scenario, passage: float
) -> bool:
    """The min and the max stand ``wall_room`` off the world's walls.

    The walls are obstacles too: an end within two discs of one leaves a wedge between the
    line and the wall, narrower than a disc toward the end, that a robot on the wall's side
    whose slot lies toward that end cannot pass (the segment between two ends that keep off
    a rectangle's walls keeps off them too).
    """
    order = np.lexsort((ids, values))
    ends = pos[[order[0], order[-1]]]
    room = wall_room(s, passage)
    size = np.asarray(s.world.size, dtype=float)
    return bool(((ends >= room) & (ends <= size - room)).all())


def shape_fits(
    values: np.ndarray, ids: np.ndarray, pos: np.ndarray, s: Scenario, passage: float = 0.0
) -> bool:
    """A shape anchored at the min and reaching toward the max has every slot inside the
    world and clear of every obstacle, with the margin (SPEC §10), and ``passage`` more."""
    order = np.lexsort((ids, values))
    room = s.robots.radius + s.avoidance.margin + passage
    ideal, inside = ShapeTruth(s.formation.shape, s.spacing).fits(pos[order], s.world.size, room)
    return bool(inside.all()) and bool(clearance_ok(ideal, s, s.avoidance.margin + passage).all())


def _random_positions(rng: np.random.Generator, s: Scenario) -> np.ndarray | None:
    """Uniform discs clear of each other and of obstacles, by rejection in batches."""
    n, radius, gap = s.n, s.robots.radius, s.avoidance.margin
    w, h = s.world.size
    lo = np.array([radius, radius])
    hi = np.array([w - radius, h - radius])
    pts: list[tuple[float, float]] = []
    min_d = 2 * radius + gap
    near = min_d * min_d
    # accepted discs by grid cell, cells a little over one disc distance wide: a disc that
    # is too near lies in one of the nine cells around, so only those are compared
    cell = min_d * 1.01
    grid: dict[tuple[int, int], list[tuple[float, float]]] = {}
    stalled = 0
    for _ in range(MAX_BATCHES):
        cand = rng.uniform(lo, hi, size=(max(16, 2 * (n - len(pts))), 2))
        cand = cand[clearance_ok(cand, s, gap)]
        before = len(pts)
        for cx, cy in cand.tolist():
            gx, gy = math.floor(cx / cell), math.floor(cy / cell)
            if any(
                (px - cx) * (px - cx) + (py - cy) * (py - cy) < near
                for i in (gx - 1, gx, gx + 1)
                for j in (gy - 1, gy, gy + 1)
                for px, py in grid.get((i, j), ())
            ):
                continue
            pts.append((cx, cy))
            grid.setdefault((gx, gy), []).append((cx, cy))
            if len(pts) == n:
                return np.array(pts)
        stalled = stalled + 1 if len(pts) == before else 0
        if stalled >= STALL_BATCHES:
            return None
    return None


def make_layout(s: Scenario, rng: np.random.Generator, source: str = "scenario") -> Layout:
    r = s.robots
    if r.list is not None:
        ids = np.array([rb.id for rb in r.list], dtype=int)
        values = np.array([rb.value for rb in r.list], dtype=float)
        pos = np.array([rb.position for rb in r.list], dtype=float)
        clear = clearance_ok(pos, s, 0.0)
        if not clear.all():
            i = int(np.argmin(clear))
            raise ScenarioError(
                source, f"robot {r.list[i].id} overlaps an obstacle", f"robots.list[{i}].position"
            )
        groups = components(pos, r.comm_range)
        if len(groups) > 1:
            raise ScenarioError(
                source,
                f"initial communication graph is not connected: groups of {groups} robots",
                "robots.list",
            )
        return Layout(ids, values, pos, rng.uniform(-np.pi, np.pi, len(ids)))

    n = s.n
    ids = np.arange(n)
    need = line_length_needed(n, r.radius, s.avoidance.margin) if r.fit_line else 0.0
    if s.shaped:
        need = 0.0
    w, h = s.world.size
    if need > np.hypot(w - 2 * r.radius, h - 2 * r.radius):
        raise ScenarioError(
            source,
            f"fit_line needs a min-max distance of {need:.1f}, longer than the world's diagonal",
            "robots.fit_line",
        )
    failures = {"overlap": 0, "connected": 0, "fit_line": 0}
    for _ in range(MAX_TRIES):
        pos = _random_positions(rng, s)
        if pos is None:
            failures["overlap"] += 1
            if failures["overlap"] >= 10:  # a world this full will not empty on retry
                break
            continue
        values = rng.permutation(n).astype(float)
        if len(components(pos, r.comm_range)) > 1:
            failures["connected"] += 1
            continue

        if not _line_fits(values, ids, pos, s, need):
            # The same layout with other values often fits: try a few permutations.
            for _ in range(20):
                values = rng.permutation(n).astype(float)
                if _line_fits(values, ids, pos, s, need):
                    break
            else:
                failures["fit_line"] += 1
                continue
        return Layout(ids, values, pos, rng.uniform(-np.pi, np.pi, n))
    worst = max(failures, key=lambda k: failures[k])
    what = {
        "overlap": "robots do not fit without overlapping",
        "connected": "no connected communication graph found (comm_range too small?)",
        "fit_line": f"min-max distance never reached {need:.1f}, or the min-max segment "
        "always crossed an obstacle or ended near a wall of the world (fit_line)",
    }[worst]
    if worst == "fit_line" and s.shaped:
        what = (
            f"the {s.formation.shape} anchored at the min and reaching toward the max never "
            "fit inside the world clear of obstacles"
            + (", with room to pass outside it" if closed(s.formation.shape) else "")
            + " (formation)"
        )
    key = "formation" if worst == "fit_line" and s.shaped else "robots"
    raise ScenarioError(
        source, f"random placement failed after {sum(failures.values())} tries: {what}", key
    )
