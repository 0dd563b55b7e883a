"""One round at a time: bus -> controllers -> avoidance -> physics -> metrics (SPEC §3)."""

from __future__ import annotations

import gc
import math
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, replace
from functools import partial

import numpy as np

from controllers.arrays.records import MESSAGE, params_record
from controllers.avoidance import make_filter
from controllers.orca import OrcaParams
from controllers.params import AvoidanceParams, Hardware, RobotParams, SortingParams
from controllers.readings import Segment
from controllers.robot import Robot
from sim import metrics, obstacles
from sim.bus import Bus, RecordBus
from sim.engine import ArrayEngine, EngineError, RowView, supports
from sim.formation import ShapeTruth, heading_of
from sim.placement import (
    components,
    line_blocked,
    line_length_needed,
    make_layout,
    minmax_distance,
    shape_fits,
)
from sim.result import Result, RobotState
from sim.scenario import Scenario
from sim.sensing import (
    Sensed,
    heard_mask,
    neighbour_pairs,
    pair_distances,
    readings_of,
    sense_arrays,
    walls_in_view,
    within,
)
from sim.world import World


@dataclass(frozen=True)
class RoundInfo:
    round: int
    moved: float  # largest true displacement this round
    sorted: bool
    converged: bool
    electing: bool
    line_formed: bool = False

    def meets(self, until: str) -> bool:
        """Whether a run stopped by ``until`` (``stop.until``) stops in this round."""
        return self.line_formed if until == "line" else self.converged


@contextmanager
def collector_paused() -> Iterator[None]:
    """Python's cyclic garbage collector waits until the rounds inside are done.

    Rounds make almost no reference cycles (reference counting frees what they drop),
    but they make and drop many small objects, and each 700 of them set off a
    generational pass over every robot's memory: at 1,000 robots those passes took about
    40% of a round, and even one pass a round about 10% at 3,000. ``run`` and the
    drivers that step runs themselves pause it; it runs once when they are done.
    """
    was = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was:
            gc.enable()


class Simulation:
    """Holds the truth of one run. Robots see only what ``sim.sensing`` and the bus give them."""

    def __init__(self, scenario: Scenario, source: str = "scenario", engine: str = "auto") -> None:
        """``engine``: "arrays" runs every robot's round in one compiled call (the paper's
        rule, avoidance none or fgm), "objects" one controller object per robot, "auto"
        the arrays where they run the scenario."""
        self.scenario = s = scenario
        seeds = np.random.SeedSequence(s.seed).spawn(3)
        place_rng, bus_rng, self._sense_rng = (np.random.default_rng(x) for x in seeds)
        layout = make_layout(s, place_rng, source)
        r = s.robots
        self.params = RobotParams(
            Hardware(r.radius, r.speed, r.comm_range, r.sense_range, s.sensing.noise),
            SortingParams(
                line_of_sight=s.line_of_sight,
                goal_pairs=s.sorting.goal_pairs,
                rule=s.sorting.rule,
                shape=s.formation.shape,
                spacing=s.spacing,
            ).for_body(r.radius),
            AvoidanceParams(clearance=s.avoidance.margin),
        )
        self.world = World(
            s.world.size,
            r.radius,
            s.physics.solid,
            s.physics.round_dt,
            s.physics.substeps,
            r.speed,
            obstacle_clearance=partial(obstacles.clearance, g=obstacles.surfaces(s)),
            drive=s.physics.drive,
        )
        for ob in s.obstacles:
            if ob.circle is not None:
                self.world.add_circle_obstacle(ob.circle.center, ob.circle.radius)
            else:
                self.world.add_polygon_obstacle(ob.polygon)
        av = s.avoidance
        orca = OrcaParams(**av.orca.model_dump())
        # one filter per robot: a filter may keep state of its own robot's readings
        self._filter = lambda: make_filter(
            av.method, av.alpha, av.beta, av.fov_deg, av.margin, orca
        )
        self._segments = obstacles.segments(s)
        arrays = supports(s.sorting.rule, av.method, s.shaped)
        if engine == "arrays" and not arrays:
            raise EngineError(
                f"the array engine runs the paper and slots rules with avoidance none or fgm, "
                f"not rule {s.sorting.rule!r} with {av.method!r}"
            )
        self.engine: ArrayEngine | None = None
        if arrays and engine != "objects":
            P = params_record(self.params, av.method, av.alpha, av.beta, av.fov_deg, av.margin)
            self.engine = ArrayEngine(self.params, P)
            self.bus: Bus = RecordBus(s.bus.drop, s.bus.delay, bus_rng, MESSAGE)
        else:
            self.bus = Bus(s.bus.drop, s.bus.delay, bus_rng)
        self.robots: dict[int, Robot | RowView] = {}
        self.values: dict[int, float] = {}
        self.removed: dict[int, RobotState] = {}
        for rid, value, pos, heading in zip(
            layout.ids.tolist(),
            layout.values.tolist(),
            layout.positions,
            layout.headings,
            strict=True,
        ):
            self._add(rid, value, pos, heading)
        self.shape = ShapeTruth(s.formation.shape, s.spacing) if s.shaped else None
        self.warnings: list[str] = []
        if self.shape is not None:
            self._shape_feasibility(layout)
        else:
            self._line_feasibility(layout)
        self.round = 0
        self.sorted_round: int | None = None
        self.election_round: int | None = None
        self.converged = False
        self.waits = 0
        self.travel: dict[int, float] = dict.fromkeys(self.robots, 0.0)
        # the live robots' travel by world row, added to each round without a Python loop
        # over robots; ``travel`` is brought up to date from it when robots come or go
        self._travel_rows = np.zeros(len(self.robots))
        self.tree_breaks = 0
        self.disconnections = 0
        self.tree_violations = 0  # rounds whose parent pointers are not one tree
        self.tree_cycles = 0  # of those, rounds with a cycle (an orphan alone is no cycle)
        self._broken: set[int] = set()
        self._was_connected = True
        self._events = sorted(s.events, key=lambda e: e.round)
        self._path: list[int] = []
        self._order_for: list[int] | None = None  # the ids that ``_order`` sorts
        self._order = np.zeros(0, np.int64)
        self._line: dict[str, float | int | bool | None] | None = {}
        self._line_at = np.zeros((0, 2))  # the positions ``line`` is measured from, by key
        self.line_round: int | None = None
        self.timing = dict.fromkeys(("sensing", "controllers", "bus", "physics", "metrics"), 0.0)

    def _line_feasibility(self, layout) -> None:
        """SPEC §4.3: whether the line between the min and the max has room for every
        disc and is clear of obstacles; the centralized lower bound (§7)."""
        s, r = self.scenario, self.scenario.robots
        need = line_length_needed(s.n, r.radius, s.avoidance.margin)
        self.feasible = minmax_distance(layout.values, layout.ids, layout.positions) >= need - 1e-9
        keys = [(v, i) for v, i in zip(layout.values.tolist(), layout.ids.tolist(), strict=True)]
        self.lower_bound = metrics.lower_bound_rounds(layout.positions, keys, r.speed)
        if not self.feasible:
            self.warnings.append(
                f"min-max distance is below {need:.1f}: the robots cannot fit on one line"
            )
        if line_blocked(layout.values, layout.ids, layout.positions, s):
            self.feasible = False
            self.warnings.append(
                "the min-max segment crosses an obstacle: part of the line cannot be reached"
            )

    def _shape_feasibility(self, layout) -> None:
        """SPEC §10: whether the shape, anchored at the min and reaching toward the max,
        lies inside the world and clear of obstacles; its lower bound (§7)."""
        s = self.scenario
        order = np.lexsort((layout.ids, layout.values))
        p = layout.positions[order]
        self.lower_bound = self.shape.lower_bound(p, heading_of(p), s.robots.speed)
        self.feasible = shape_fits(layout.values, layout.ids, layout.positions, s)
        if not self.feasible:
            self.warnings.append(
                f"the {s.formation.shape} anchored at the min and reaching toward the max "
                "leaves the world or crosses an obstacle: part of it cannot be reached"
            )

    def _add(self, rid: int, value: float, pos, heading: float) -> None:
        rng = np.random.default_rng([self.scenario.seed, rid, 1])
        if self.engine is not None:
            self.engine.add(rid, value, rng)
            self.robots[rid] = RowView(self.engine, rid)
        else:
            self.robots[rid] = Robot(rid, value, self.params, self._filter(), rng)
        self.values[rid] = value
        self.world.add_robot(rid, pos, heading)

    # ------------------------------------------------------------------ truth
    def keys(self) -> dict[int, tuple[float, int]]:
        return {rid: (self.values[rid], rid) for rid in self.robots}

    def parents(self) -> dict[int, int]:
        if self.engine is not None:
            e = self.engine
            return dict(zip(e.ids, e.column("parent").tolist(), strict=True))
        return {rid: rb.brain.parent for rid, rb in self.robots.items()}

    def _switches(self) -> int:
        if self.engine is not None:
            return int(self.engine.column("switches").sum())
        return sum(rb.brain.switches for rb in self.robots.values())  # type: ignore[union-attr]

    def positions_by_id(self) -> dict[int, np.ndarray]:
        return dict(zip(self.world.ids, self.world.positions(), strict=True))

    # ----------------------------------------------------------------- events
    def _fold_travel(self) -> None:
        for rid, t in zip(self.world.ids, self._travel_rows.tolist(), strict=True):
            self.travel[rid] = t

    def _apply_events(self) -> None:
        changed, added = False, []
        if self._events and self._events[0].round <= self.round:
            self._fold_travel()
        while self._events and self._events[0].round <= self.round:
            ev = self._events.pop(0)
            pos = self.positions_by_id()
            by_key = sorted(self.robots, key=lambda rid: (self.values[rid], rid))
            ranked = [by_key[k] for k in ev.remove_rank if -len(by_key) <= k < len(by_key)]
            gone = [rid for rid in dict.fromkeys([*ev.remove, *ranked]) if rid in self.robots]
            for rid in gone:
                p = pos[rid]
                self.removed[rid] = RobotState(
                    rid, self.values[rid], float(p[0]), float(p[1]), False, True
                )
                del self.robots[rid]
                if self.engine is not None:
                    self.engine.remove(rid)
                self.world.remove_robot(rid)
                self.bus.forget(rid)
            if gone:
                self._warn_if_split(f"removing {gone}")
            changed = changed or bool(gone or ev.add)
            for spec in ev.add:
                if spec.beside_rank is not None:
                    by_key = sorted(self.robots, key=lambda rid: (self.values[rid], rid))
                    near = self.positions_by_id()[by_key[spec.beside_rank]]
                    gap = 2 * self.params.hardware.radius + 2 * self.scenario.avoidance.margin
                    want = near + np.array([gap, 0.0])
                    at = self._free_spot(want)
                else:
                    want = np.asarray(spec.position, dtype=float)
                    at = self._free_spot(want)
                    if not np.allclose(at, want):
                        self.warnings.append(
                            f"round {self.round}: robot {spec.id} added at "
                            f"({at[0]:.2f}, {at[1]:.2f}), the nearest free spot to "
                            f"({want[0]:g}, {want[1]:g})"
                        )
                heading = float(
                    np.random.default_rng([self.scenario.seed, spec.id, 2]).uniform(
                        -math.pi, math.pi
                    )
                )
                self._add(spec.id, spec.value, at, heading)
                added.append(spec.id)
                self.travel.setdefault(spec.id, 0.0)
        if changed:
            self._travel_rows = np.array([self.travel[rid] for rid in self.world.ids], float)
            self._check_fit()
        if added:
            self._warn_if_split(f"adding {added}")

    def _check_fit(self) -> None:
        """After robots come or go, the line between the new min and max may no longer
        have room for every disc, or may run through an obstacle (SPEC §4.3), as placement
        checks at the start: say so instead of silently jamming."""
        keys = self.keys()
        if len(keys) < 2 or self.shape is not None:
            return
        by_key = sorted(keys, key=keys.__getitem__)
        pos = self.positions_by_id()
        d = float(np.hypot(*(pos[by_key[0]] - pos[by_key[-1]])))
        need = line_length_needed(
            len(keys), self.params.hardware.radius, self.scenario.avoidance.margin
        )
        if d < need - 1e-9:
            self.feasible = False
            self.warnings.append(
                f"round {self.round}: min-max distance {d:.1f} is below {need:.1f}: "
                f"the {len(keys)} robots cannot fit on one line"
            )
        values = np.array([keys[i][0] for i in by_key])
        at = np.array([pos[i] for i in by_key])
        if line_blocked(values, np.array(by_key), at, self.scenario):
            self.feasible = False
            self.warnings.append(
                f"round {self.round}: the new min-max segment crosses an obstacle: part "
                "of the line cannot be reached"
            )

    def _warn_if_split(self, what: str) -> None:
        """An event that cuts the communication graph leaves groups no algorithm can join."""
        sizes = components(self.world.positions(), self.params.hardware.comm_range)
        if len(sizes) > 1:
            self.warnings.append(
                f"round {self.round}: {what} splits the communication graph into "
                f"groups of {', '.join(map(str, sizes))} robots"
            )

    def _free_spot(self, want: np.ndarray) -> np.ndarray:
        """The requested point, or the nearest one on rings around it where the new disc
        keeps the avoidance margin to every robot, obstacle and wall."""
        s, r = self.scenario, self.params.hardware.radius
        gap = 2 * r + s.avoidance.margin
        w, h = s.world.size
        pos = self.world.positions()
        ring = np.linspace(0, 2 * math.pi, 24, endpoint=False)
        lo, hi = r + s.avoidance.margin, np.array([w, h]) - r - s.avoidance.margin
        for radius in np.arange(0.0, max(w, h), gap / 2):
            pts = want + radius * np.column_stack([np.cos(ring), np.sin(ring)])
            if radius == 0.0:
                pts = want[None, :]
            ok = np.all((pts >= lo) & (pts <= hi), axis=1)
            ok &= obstacles.clearance_ok(pts, s, s.avoidance.margin)
            if len(pos):
                d = np.hypot(*(pts[:, None, :] - pos[None, :, :]).transpose(2, 0, 1))
                ok &= d.min(axis=1) >= gap
            if ok.any():
                return pts[int(np.argmax(ok))]
        return want

    # ------------------------------------------------------------------ round
    def step(self) -> RoundInfo:
        clock = time.perf_counter
        t0 = clock()
        self.round += 1
        self._apply_events()
        w, p = self.world, self.params
        ids = list(w.ids)
        pos, heads = w.pose()
        reach = max(p.hardware.comm_range, p.hardware.sense_range)
        pairs = neighbour_pairs(pos, reach)
        if len(pairs):
            d = pair_distances(pos, pairs)
            self._dist = d
            hw = p.hardware
            comm, comm_pairs, close = within(pairs, d, hw.comm_range, 2 * hw.radius + 4 * hw.speed)
        else:
            comm_pairs = close = pairs
            comm = np.empty(0, dtype=np.intp)
            self._dist = np.empty(0)
        connected = metrics.connected(len(ids), comm_pairs)
        if self._was_connected and not connected:
            self.disconnections += 1
        self._was_connected = connected

        if self.engine is not None:
            steps, waited, t1, t2 = self._engine_round(ids, pos, heads, pairs, comm, comm_pairs)
        else:
            delivery = self.bus.deliver_edges(ids, comm_pairs)
            sensed = self._sense(ids, pos, heads, pairs, heard_mask(pairs, comm, delivery.edges))
            readings = readings_of(sensed, self._sense_walls(pos, heads))
            t1 = clock()
            cmds = [
                self.robots[rid].step(box, sensed)  # type: ignore[union-attr]
                for rid, box, sensed in zip(ids, delivery.inboxes, readings, strict=True)
            ]
            t2 = clock()
            self.bus.send(ids, [c.message for c in cmds])
            steps = np.array([c.step for c in cmds], dtype=float).reshape(-1, 2)
            waited = [c.waited for c in cmds]
        self.neighbour_count = 2 * len(comm_pairs) / max(1, len(ids))
        t3 = clock()

        self.waits += int(np.count_nonzero(waited))
        c, s = np.cos(heads), np.sin(heads)
        world_steps = np.column_stack(
            [c * steps[:, 0] - s * steps[:, 1], s * steps[:, 0] + c * steps[:, 1]]
        )
        new = w.step_round(world_steps / self.scenario.physics.round_dt, close)
        t4 = clock()

        moved = np.hypot(*(new - pos).T) if len(ids) else np.zeros(0)
        self._travel_rows += moved
        info = self._measure(ids, new, moved)
        tm = self.timing
        tm["sensing"] += t1 - t0
        tm["controllers"] += t2 - t1
        tm["bus"] += t3 - t2
        tm["physics"] += t4 - t3
        tm["metrics"] += clock() - t4
        return info

    def _sense(self, ids, pos, heads, pairs, heard) -> Sensed:
        hw = self.params.hardware
        noise, rng = self.scenario.sensing.noise, self._sense_rng
        return sense_arrays(
            ids, pos, heads, pairs, hw.comm_range, hw.sense_range, noise, rng, heard, self._dist
        )

    def _engine_round(self, ids, pos, heads, pairs, comm, comm_pairs) -> tuple:
        """The round on the array engine: the same bus, sensing and walls as for objects.
        Returns the steps, who waited, and when sensing and the controllers were done."""
        assert self.engine is not None and isinstance(self.bus, RecordBus)
        delivery = self.bus.deliver_records(ids, comm_pairs)
        sensed = self._sense(ids, pos, heads, pairs, heard_mask(pairs, comm, delivery.edges))
        wall_ptr, wall_xy = self._walls_in_view(pos, heads)
        t1 = time.perf_counter()
        steps, waited = self.engine.round(ids, delivery, sensed, wall_xy, wall_ptr)
        t2 = time.perf_counter()
        e = self.engine
        self.bus.keep(e.heard["at"], e.start, e.state["nheard"], len(ids))
        self.bus.send_records(ids, e.out)
        return steps, waited, t1, t2

    def _sense_walls(self, pos: np.ndarray, heads: np.ndarray) -> list[list[Segment]]:
        """Boundary and obstacle edges within sense range, in each robot's own frame."""
        ptr, xy = self._walls_in_view(pos, heads)
        rows = xy.tolist()
        return [
            [Segment((x1, y1), (x2, y2)) for x1, y1, x2, y2 in rows[ptr[i] : ptr[i + 1]]]
            for i in range(len(pos))
        ]

    def _walls_in_view(self, pos: np.ndarray, heads: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``sensing.walls_in_view`` of this world's walls and obstacles."""
        reach = self.params.hardware.sense_range
        return walls_in_view(pos, heads, self._segments, reach)

    def _key_order(self, ids: list[int]) -> np.ndarray:
        """Rows of ``ids`` by key, smallest first; kept until robots come or go."""
        if self._order_for != ids:
            vals = np.array([self.values[rid] for rid in ids], dtype=float)
            self._order = np.lexsort((np.asarray(ids), vals))
            self._order_for = list(ids)
        return self._order

    def _measure(self, ids: list[int], pos: np.ndarray, moved: np.ndarray) -> RoundInfo:
        if self.engine is not None:
            go = self.engine.state["go"]
            parent = self.engine.state["parent"]
        else:
            brains = [self.robots[rid].brain for rid in ids]
            go = np.array([b.go for b in brains], dtype=bool)  # type: ignore[union-attr]
            parent = np.array([b.parent for b in brains], dtype=np.int64)  # type: ignore[union-attr]
        electing = not bool(go.all())
        if self.election_round is None and not electing:
            self.election_round = self.round
        id_arr = np.asarray(ids, dtype=np.int64)
        prow = metrics.parent_rows(id_arr, parent)
        roots, reach, cycle = metrics.tree_shape(prow)
        if go.any() and not (roots == 1 and reach):
            self.tree_violations += 1
            if cycle:
                self.tree_cycles += 1
        child = np.flatnonzero(prow >= 0)
        gap = pos[child] - pos[prow[child]]
        long = np.hypot(gap[:, 0], gap[:, 1]) > self.params.hardware.comm_range
        broken = set(id_arr[child[long]].tolist())
        self.tree_breaks += len(broken - self._broken)
        self._broken = broken
        order = self._key_order(ids)
        path = metrics.path_rows(prow, int(order[-1])) if len(ids) else np.zeros(0, np.int64)
        self._path = id_arr[path].tolist()
        is_sorted = len(path) == len(ids) and bool(np.array_equal(path, order))
        if is_sorted and self.sorted_round is None:
            self.sorted_round = self.round
        converged = False
        tol = self.scenario.stop.tolerance
        if is_sorted:
            errs = self._goal_errors(pos[path])
            converged = bool(np.all(errs <= tol))
            if self.scenario.sorting.rule == "slots" and len(moved):
                # a robot still stepping toward its slot has not converged: so a converged
                # run also ends with its line formed (SPEC §4.5)
                converged = converged and float(moved.max()) < tol
        self.converged = converged
        formed = self._measure_line(pos[order], is_sorted, moved)
        return RoundInfo(
            self.round,
            float(moved.max()) if len(moved) else 0.0,
            is_sorted,
            converged,
            electing,
            formed,
        )

    def _goal_errors(self, p: np.ndarray) -> np.ndarray:
        """Distance of each path robot from its goal point under the run's rule, from the
        truth: the midpoint of its path neighbours (paper) or its slot (slots); ``p``: the
        main path's true positions, from the root."""
        if self.shape is not None:
            return self.shape.slot_errors(p)
        if self.scenario.sorting.rule == "slots":
            return metrics.slot_errors(p)
        return metrics.goal_errors(p)

    def _measure_line(self, by_key: np.ndarray, is_sorted: bool, moved) -> bool:
        """SPEC §4.5: the live robots against the segment between the true min and max (or
        the fitted shape); ``by_key``: their true positions, smallest key first. Whether
        the line is formed this round.

        A round whose path is not sorted, or whose robots still move, cannot be formed, so
        its measures are taken only if ``line`` is read: fitting a shape to 10,000 robots
        every round was a tenth of a round while the path grew, and the line's measures a
        tenth of a round of 15 robots."""
        s = self.scenario.stop
        settled = bool(len(moved) == 0 or float(moved.max()) < s.tolerance)
        if not (is_sorted and settled):
            self._line, self._line_at = None, by_key
            return False
        m = self._line_measures(by_key)
        tol = s.line_tolerance if s.line_tolerance is not None else self.scenario.robots.radius
        formed = bool(m["error_max"] <= tol and m["inversions"] == 0)
        if formed and self.line_round is None:
            self.line_round = self.round
        self._line = {"formed": formed, "round": self.line_round, **m}
        return formed

    def _line_measures(self, by_key: np.ndarray) -> dict[str, float | int]:
        if self.shape is not None:
            return self.shape.measures(by_key)
        return metrics.line_measures_of(by_key)

    @property
    def line(self) -> dict[str, float | int | bool | None]:
        """The line block (SPEC §4.5) of the last round; empty before the first."""
        if self._line is None:
            m = self._line_measures(self._line_at)
            self._line = {"formed": False, "round": self.line_round, **m}
        return self._line

    # -------------------------------------------------------------------- run
    def run(
        self,
        max_rounds: int | None = None,
        should_stop: Callable[[], bool] | None = None,
        on_round: Callable[[Simulation, RoundInfo], None] | None = None,
    ) -> Result:
        limit = max_rounds or self.scenario.stop.max_rounds
        t0 = time.perf_counter()
        interrupted = False
        with collector_paused():
            while self.round < limit:
                info = self.step()
                if on_round is not None:
                    on_round(self, info)
                if info.meets(self.scenario.stop.until):
                    break
                if should_stop is not None and should_stop():
                    interrupted = True
                    break
        return self.result(time.perf_counter() - t0, interrupted)

    def run_each(self, untils: Sequence[str]) -> dict[str, Result]:
        """One run for several stop criteria (``stop.until`` values): the trajectory does
        not depend on when a run stops, so each result is taken in the round its criterion
        is met, and the run goes on until the last is met or ``stop.max_rounds``. Each is
        the result a run stopped by it alone would give, wall time apart."""
        limit = self.scenario.stop.max_rounds
        t0 = time.perf_counter()
        wanted = list(dict.fromkeys(untils))  # once each, in the order given
        out: dict[str, Result] = {}
        with collector_paused():
            while self.round < limit and len(out) < len(wanted):
                info = self.step()
                for until in wanted:
                    if until not in out and info.meets(until):
                        out[until] = self.result(time.perf_counter() - t0, until=until)
        if len(out) < len(wanted):  # the rest ran to max_rounds
            last = self.result(time.perf_counter() - t0)
            out |= {u: replace(last, until=u) for u in wanted if u not in out}
        return {u: out[u] for u in untils}

    def result(
        self, wall_time: float, interrupted: bool = False, until: str | None = None
    ) -> Result:
        s = self.scenario
        pos = self.positions_by_id()
        on_path = set(self._path)
        robots = [
            RobotState(
                rid, self.values[rid], float(pos[rid][0]), float(pos[rid][1]), rid in on_path
            )
            for rid in sorted(self.robots)
        ] + [self.removed[rid] for rid in sorted(self.removed)]
        self._fold_travel()
        travel = list(self.travel.values())
        errs = self._goal_errors(np.array([pos[i] for i in self._path]).reshape(-1, 2))
        clearance = self.world.min_clearance
        clear_ob = self.world.min_clearance_obstacle
        return Result(
            scenario=s.name,
            seed=s.seed,
            avoidance=s.avoidance.method,
            converged=self.converged,
            rounds=self.round,
            sorted_round=self.sorted_round,
            contacts={
                "robot_robot": self.world.robot_robot,
                "robot_obstacle": self.world.robot_obstacle,
            },
            min_clearance=round(clearance, 6) if np.isfinite(clearance) else None,
            waits=self.waits,
            travel={"total": round(sum(travel), 4), "max": round(max(travel, default=0.0), 4)},
            messages={
                "sent": self.bus.sent,
                "delivered": self.bus.delivered,
                "dropped": self.bus.dropped,
            },
            tree_breaks=self.tree_breaks,
            disconnections=self.disconnections,
            feasible=self.feasible,
            lower_bound_rounds=self.lower_bound,
            wall_time_s=round(wall_time, 3),
            robots=robots,
            path=list(self._path),
            solid=s.physics.solid,
            goal_pairs=s.sorting.goal_pairs,
            n=len(self.robots),
            election_round=self.election_round,
            tree_violations=self.tree_violations,
            tree_cycles=self.tree_cycles,
            parent_switches=self._switches(),
            goal_error={
                "max": round(float(errs.max()), 4) if len(errs) else 0.0,
                "mean": round(float(errs.mean()), 4) if len(errs) else 0.0,
            },
            interrupted=interrupted,
            warnings=list(self.warnings),
            min_clearance_obstacle=round(clear_ob, 6) if np.isfinite(clear_ob) else None,
            line={k: (round(v, 6) if isinstance(v, float) else v) for k, v in self.line.items()},
            rule=s.sorting.rule,
            until=until or s.stop.until,
            contact_steps={
                "robot_robot": self.world.robot_robot_steps,
                "robot_obstacle": self.world.robot_obstacle_steps,
            },
        )


def run(scenario: Scenario, **kwargs) -> Result:
    """Run a scenario to its stop criterion or ``stop.max_rounds`` (``swarmorder.run`` wraps
    it, with a seed and overrides, for notebooks)."""
    return Simulation(scenario).run(**kwargs)
