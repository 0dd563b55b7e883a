"""The pymunk world: robot discs driven with a limited force, walls, contact counting.

A robot follows its velocity command with a bounded force, so a pushed robot moves and a
blocked one is not driven through what blocks it (SPEC §3). ``drive`` says how:
- ``joint`` (SPEC §3): a force-limited pivot joint drags the disc after a kinematic control
  body, the usual pymunk top-down technique; the solver meets joint and contacts together;
- ``servo``: before each physics step the disc gets the force that brings it to its command
  within the step, capped at the same limit. No control body and no joint: pymunk steps
  such discs three to five times as fast, in some 40% less memory (``swarmorder bench``).
A free disc at its commanded velocity feels no force under either, bit for bit, so a run
without a contact moves every disc the same under both; in contact they differ in how the
solver shares the push, as two ways of modelling the same motors.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
import pymunk
import pymunk.batch as pb
from numba import njit
from scipy.spatial import cKDTree

ROBOT, OBSTACLE = 1, 2
DRIVES = ("joint", "servo")
# body I/O in one call per round (pymunk.batch), not one Python call per body
_READ = pb.BodyFields.BODY_ID | pb.BodyFields.POSITION | pb.BodyFields.ANGLE
_READ_LAYOUT = pb.get_body_layout(_READ)
_POS = _READ_LAYOUT[pb.BodyFields.POSITION][0]
_ANGLE = _READ_LAYOUT[pb.BodyFields.ANGLE][0]
_VEL = pb.BodyFields.VELOCITY
_FORCE = pb.BodyFields.FORCE
_TOUCH = pb.ArbiterFields.BODY_A_ID | pb.ArbiterFields.BODY_B_ID
# shape-filter categories: robot discs, the solid body of a point robot, static obstacles
CAT_DISC, CAT_BODY, CAT_STATIC = 0b001, 0b010, 0b100


@njit(cache=True)
def _surface_gaps(pos: np.ndarray, pairs: np.ndarray, diameter: float) -> tuple[int, float]:
    """How many of the disc pairs overlap, and the smallest gap between their surfaces
    (a physics step's clearance check, in one pass instead of five numpy temporaries)."""
    overlaps, least = 0, math.inf
    for k in range(len(pairs)):
        i, j = pairs[k, 0], pairs[k, 1]
        dx, dy = pos[i, 0] - pos[j, 0], pos[i, 1] - pos[j, 1]
        gap = math.sqrt(dx * dx + dy * dy) - diameter
        overlaps += gap < 0
        least = min(least, gap)
    return overlaps, least


def servo(command: np.ndarray, now: np.ndarray, gain: float, limit: float) -> np.ndarray:
    """``gain * (command - now)`` for each body, no longer than ``limit``: zero, bit for
    bit, for a body already at its command."""
    force = gain * (command - now)
    norm = np.hypot(force[:, 0], force[:, 1])
    over = norm > limit
    force[over] *= (limit / norm[over])[:, None]
    return force


@njit(cache=True)
def _below(clearance: np.ndarray, radius: float) -> tuple[int, float]:
    """How many discs of ``radius`` reach past a surface, and the smallest surface gap,
    from their centres' ``clearance``."""
    inside, least = 0, math.inf
    for c in clearance:
        gap = c - radius
        inside += gap < 0
        least = min(least, gap)
    return inside, least


class World:
    """Owns the physical truth. Robots are keyed by id; ``ids`` keeps their order."""

    def __init__(
        self,
        size: tuple[float, float],
        radius: float,
        solid: bool,
        round_dt: float,
        substeps: int,
        speed: float,
        obstacle_clearance: Callable[[np.ndarray], np.ndarray] | None = None,
        drive: str = "joint",
    ) -> None:
        if drive not in DRIVES:
            raise ValueError(f"drive must be one of {', '.join(DRIVES)}, not {drive!r}")
        self.size = size
        self.drive = drive
        # signed surface distance of robot centres to walls and obstacles (the truth)
        self._obstacle_clearance = obstacle_clearance
        self.radius = radius
        self.solid = solid
        self.round_dt = round_dt
        self.substeps = substeps
        self.space = pymunk.Space()
        self.space.gravity = (0.0, 0.0)
        self.mass = 1.0
        # enough force to reach full speed within one physics step, no more
        self.max_force = self.mass * (speed / round_dt) / (round_dt / substeps) * 2.0
        self.max_step = speed
        self.ids: list[int] = []
        self.bodies: list[pymunk.Body] = []
        self.controls: list[pymunk.Body] = []
        self._index: dict[int, int] = {}
        self._shapes: list[list[pymunk.Circle]] = []
        self._joints: list[pymunk.Constraint] = []
        self._buf = pb.Buffer()
        self._pos_buf = pb.Buffer()
        # rows of the robot bodies and their control bodies in pymunk's body order, found
        # again when bodies come or go or the order read differs from the one they came from
        self._rows = self._control_rows = np.empty(0, dtype=np.intp)
        self._body_ids = np.empty(0, dtype=np.uintp)
        self._space_ids = np.empty(0, dtype=np.uintp)
        self.robot_robot = 0
        self.robot_obstacle = 0
        self.in_contact: set[int] = set()
        self.min_clearance = math.inf
        self.min_clearance_obstacle = math.inf
        # physics steps spent in contact, summed over robot pairs / robots (duration)
        self.robot_robot_steps = 0
        self.robot_obstacle_steps = 0
        self.space.on_collision(ROBOT, ROBOT, begin=self._robot_robot)
        self.space.on_collision(ROBOT, OBSTACLE, begin=self._robot_obstacle)
        self._add_walls()

    # ----------------------------------------------------------------- set-up
    def _add_walls(self) -> None:
        w, h = self.size
        body = self.space.static_body
        corners = [(0, 0), (w, 0), (w, h), (0, h)]
        for a, b in zip(corners, corners[1:] + corners[:1], strict=True):
            seg = pymunk.Segment(body, a, b, 0.0)
            seg.collision_type = OBSTACLE
            seg.filter = pymunk.ShapeFilter(categories=CAT_STATIC)
            seg.friction = 0.0
            self.space.add(seg)

    def add_circle_obstacle(self, center: Sequence[float], radius: float) -> None:
        c = pymunk.Circle(self.space.static_body, radius, tuple(center))
        c.collision_type = OBSTACLE
        c.filter = pymunk.ShapeFilter(categories=CAT_STATIC)
        self.space.add(c)

    def add_polygon_obstacle(self, points: Sequence[Sequence[float]]) -> None:
        p = pymunk.Poly(self.space.static_body, [tuple(q) for q in points])
        p.collision_type = OBSTACLE
        p.filter = pymunk.ShapeFilter(categories=CAT_STATIC)
        self.space.add(p)

    def add_robot(self, rid: int, position: Sequence[float], heading: float) -> None:
        body = pymunk.Body(self.mass, math.inf)  # discs turn only where we turn them
        body.position = tuple(position)
        body.angle = heading
        shape = pymunk.Circle(body, self.radius)
        shape.collision_type = ROBOT
        shape.friction = 0.0
        shape.elasticity = 0.0
        shape.robot_id = rid  # type: ignore[attr-defined]
        shapes = [shape]
        if not self.solid:
            # a point robot: discs pass through each other (a sensor disc still reports
            # every overlap), but a solid body keeps it out of walls and obstacles
            shape.sensor = True
            shape.filter = pymunk.ShapeFilter(categories=CAT_DISC, mask=CAT_DISC)
            hull = pymunk.Circle(body, self.radius)
            hull.collision_type = ROBOT
            hull.friction = 0.0
            hull.elasticity = 0.0
            hull.filter = pymunk.ShapeFilter(categories=CAT_BODY, mask=CAT_STATIC)
            hull.robot_id = rid  # type: ignore[attr-defined]
            shapes.append(hull)
        else:
            shape.filter = pymunk.ShapeFilter(categories=CAT_DISC)
        self.space.add(body, *shapes)
        if self.drive == "joint":
            control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
            control.position = body.position
            joint = pymunk.PivotJoint(control, body, (0, 0), (0, 0))
            joint.max_bias = 0.0  # match velocity only: a blocked robot is not dragged through
            joint.max_force = self.max_force
            self.space.add(control, joint)
            self.controls.append(control)
            self._joints.append(joint)
        self._index[rid] = len(self.ids)
        self.ids.append(rid)
        self.bodies.append(body)
        self._shapes.append(shapes)
        self._space_ids = np.empty(0, dtype=np.uintp)  # rows are found again on the next read

    def remove_robot(self, rid: int) -> None:
        i = self._index.pop(rid)
        self.space.remove(self.bodies[i], *self._shapes[i])
        if self.drive == "joint":
            self.space.remove(self.controls[i], self._joints[i])
            del self.controls[i], self._joints[i]
        for seq in (self.ids, self.bodies, self._shapes):
            del seq[i]
        self._index = {r: k for k, r in enumerate(self.ids)}
        self._space_ids = np.empty(0, dtype=np.uintp)

    # ---------------------------------------------------------------- reading
    def _read(self) -> np.ndarray:
        """One record per body in pymunk's order: angle, x, y (see ``_READ_LAYOUT``)."""
        buf = self._buf
        buf.clear()
        pb.get_space_bodies(self.space, _READ, buf)
        ids = np.frombuffer(buf.int_buf(), dtype=np.uintp)
        if len(ids) != len(self._space_ids) or not np.array_equal(ids, self._space_ids):
            self._find_rows(ids)
        return np.frombuffer(buf.float_buf(), dtype=np.float64).reshape(len(ids), -1)

    def _find_rows(self, space_ids: np.ndarray) -> None:
        self._space_ids = space_ids.copy()
        row = {int(b): k for k, b in enumerate(space_ids.tolist())}
        self._rows = np.array([row[b.id] for b in self.bodies], dtype=np.intp)
        self._control_rows = np.array([row[c.id] for c in self.controls], dtype=np.intp)
        self._body_ids = space_ids[self._rows]

    def positions(self) -> np.ndarray:
        if not self.bodies:
            return np.empty((0, 2))
        return self._read()[self._rows, _POS : _POS + 2].copy()

    def _positions_now(self) -> np.ndarray:
        """``positions()`` between the physics steps of a round: bodies neither come nor go
        there, so the rows found at its start hold, and only positions are read."""
        buf = self._pos_buf
        buf.clear()
        pb.get_space_bodies(self.space, pb.BodyFields.POSITION, buf)
        return np.frombuffer(buf.float_buf(), dtype=np.float64).reshape(-1, 2)[self._rows]

    def headings(self) -> np.ndarray:
        if not self.bodies:
            return np.empty(0)
        return self._read()[self._rows, _ANGLE].copy()

    def pose(self) -> tuple[np.ndarray, np.ndarray]:
        """``positions()`` and ``headings()`` from one read of the space."""
        if not self.bodies:
            return np.empty((0, 2)), np.empty(0)
        rows = self._read()[self._rows]
        return rows[:, _POS : _POS + 2].copy(), rows[:, _ANGLE].copy()

    def _set_velocities(self, bodies: np.ndarray, controls: np.ndarray) -> None:
        """Velocities of every robot body and its control body (if it has one), in one
        call."""
        v = np.zeros((len(self._space_ids), 2))
        v[self._rows] = bodies
        if self.drive == "joint":
            v[self._control_rows] = controls
        self._write(_VEL, v)

    def _write(self, field: pb.BodyFields, values: np.ndarray) -> None:
        """One 2-vector ``field`` of every body in the space, rows in pymunk's order."""
        buf = pb.Buffer()
        buf.set_float_buf(values.tobytes())
        pb.set_space_bodies(self.space, field, buf)

    def drive_step(self, command: np.ndarray, dt: float) -> None:
        """Under the servo drive, the force on every robot body for the next physics step
        of ``dt``: what brings it to its ``command`` (world frame) within the step, at most
        ``max_force``. Under the joint drive the joints do this inside the solver."""
        if self.drive != "servo":
            return
        buf = self._pos_buf
        buf.clear()
        pb.get_space_bodies(self.space, _VEL, buf)
        now = np.frombuffer(buf.float_buf(), dtype=np.float64).reshape(-1, 2)
        force = np.zeros_like(now)
        force[self._rows] = servo(command, now[self._rows], self.mass / dt, self.max_force)
        self._write(_FORCE, force)

    def _touching(self) -> np.ndarray:
        """Whether each robot body has an arbiter right now, as ``Body.each_arbiter`` says.

        The space's cached arbiters (one batch read) are a superset of the bodies' own
        lists: they keep recently separated pairs and sensor overlaps too. So only the few
        bodies named there are asked one by one, and the answer is pymunk's own.
        """
        buf = self._buf
        buf.clear()
        pb.get_space_arbiters(self.space, _TOUCH, buf)
        named = np.frombuffer(buf.int_buf(), dtype=np.uintp)
        out = np.zeros(len(self.bodies), dtype=bool)
        if len(named) == 0:  # the usual round with avoidance; np.isin alone costs 20 us
            return out
        for i in np.flatnonzero(np.isin(self._body_ids, named)).tolist():
            found: list[pymunk.Arbiter] = []
            self.bodies[i].each_arbiter(found.append)
            out[i] = bool(found)
        return out

    # --------------------------------------------------------------- stepping
    def _robot_robot(self, arb: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        self.robot_robot += 1
        a, b = arb.shapes
        self.in_contact.update((a.robot_id, b.robot_id))  # type: ignore[attr-defined]

    def _robot_obstacle(self, arb: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        self.robot_obstacle += 1
        for s in arb.shapes:
            rid = getattr(s, "robot_id", None)
            if rid is not None:
                self.in_contact.add(rid)

    def step_round(self, velocities: np.ndarray, close: np.ndarray | None = None) -> np.ndarray:
        """Hold each robot's commanded world-frame velocity for one round; the positions
        it ends at.

        ``close``: index pairs that can come into contact this round (None: find them here);
        clearance is tracked on those pairs at every physics step.
        """
        self.in_contact = set()
        if close is None:
            reach = 2 * self.radius + 4 * self.max_step
            close = cKDTree(self.positions()).query_pairs(reach, output_type="ndarray")
        velocities = np.asarray(velocities, dtype=float).reshape(-1, 2)
        if not len(self._space_ids):
            self._read()  # robots came or went since the last read: find their rows again
        # pymunk moves bodies before it solves constraints, so a disc at rest would lose
        # the first substep and cover only (substeps - 1) / substeps of its step; a free
        # disc starts the round at the commanded velocity, and the drive holds it there.
        # A disc in contact starts at rest (as every disc ends a round), and its contacts
        # and the drive's force limit decide how far it gets, so it is never driven into
        # what it touches.
        free = ~self._touching()
        self._set_velocities(np.where(free[:, None], velocities, 0.0), velocities)
        dt = self.round_dt / self.substeps
        pos = np.empty((0, 2))  # substeps >= 1 (the scenario's schema)
        for _ in range(self.substeps):
            self.drive_step(velocities, dt)
            self.space.step(dt)
            pos = self._positions_now()
            self._track_clearance(pos, close)
            self._track_obstacles(pos)
        self._set_velocities(np.zeros_like(velocities), velocities)  # nothing coasts on
        return pos

    def _track_clearance(self, pos: np.ndarray, close: np.ndarray) -> None:
        if len(close) == 0:
            return
        overlaps, gap = _surface_gaps(pos, close, 2 * self.radius)
        self.robot_robot_steps += overlaps
        if gap < self.min_clearance:
            self.min_clearance = gap

    def _track_obstacles(self, pos: np.ndarray) -> None:
        if self._obstacle_clearance is None or len(pos) == 0:
            return
        inside, gap = _below(self._obstacle_clearance(pos), self.radius)
        self.robot_obstacle_steps += inside
        if gap < self.min_clearance_obstacle:
            self.min_clearance_obstacle = gap
