"""Boundary following for a robot whose goal lies behind a static obstacle (bug-style).

Follow-the-gap picks a free heading around what it senses, but behind a concave obstacle
(a U with its goal beyond the closed side) every free heading leads back into the pocket:
the robot presses against the wall forever. A robot that stops making progress toward
its aim while a boundary is near follows that boundary instead, keeping it on one side
at a fixed distance, and leaves it (Bug2's rule, with the sensed boundary for the
m-line test) once it is nearer its aim than where it met the wall and the straight way
there is clear of walls. Everything is in the robot's own frame, from its own sensing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from controllers.params import RobotParams
from controllers.readings import Readings, Segment, Vec

BEHIND = 0.15  # an aim is behind a wall when the straight way to it passes this near one


def wall_point(seg: Segment) -> Vec:
    """The point of a sensed segment nearest me (own frame: I am at the origin)."""
    (ax, ay), (bx, by) = seg.a, seg.b
    dx, dy = bx - ax, by - ay
    dd = dx * dx + dy * dy
    t = 0.0 if dd == 0 else max(0.0, min(1.0, -(ax * dx + ay * dy) / dd))
    return ax + t * dx, ay + t * dy


def _nearest_wall_point(readings: Readings) -> tuple[Vec, float, Segment] | None:
    best: tuple[Vec, float, Segment] | None = None
    for seg in readings.walls:
        px, py = wall_point(seg)
        d = math.hypot(px, py)
        if best is None or d < best[1]:
            best = ((px, py), d, seg)
    return best


def _side_toward(aim: Vec, wall: tuple[Vec, float, Segment], reach: float) -> float:
    """The side to follow the wall by: the way round its nearer end, ``me -> end -> aim``.

    An end sensed inside my range is a corner I can turn; one at the edge of my range is
    only where my sensing stops, and the boundary goes on beyond it. Without a corner in
    sight this is the tangent that turns me toward the aim, Bug2's own choice; with one,
    it is the short way round, which for a robot held on a tether can be the only way.
    """
    (wx, wy), _, seg = wall
    along = (wy, -wx)  # the tangent that side +1 follows
    best, side = math.inf, 1.0
    for end in (seg.a, seg.b):
        ex, ey = end
        to_end = math.hypot(ex, ey)
        known = to_end < reach - 1e-3
        cost = (to_end if known else reach) + math.hypot(aim[0] - ex, aim[1] - ey)
        if not known:
            cost += reach  # the boundary goes on out of sight
        s = 1.0 if along[0] * (ex - wx) + along[1] * (ey - wy) >= 0 else -1.0
        if cost < best:
            best, side = cost, s
    return side


def ray_hits_wall(aim: Vec, readings: Readings, clearance: float, reach: float) -> bool:
    """Whether the straight way toward ``aim`` (as far as ``reach``) passes within
    ``clearance`` of a sensed boundary."""
    length = min(math.hypot(*aim), reach)
    if length < 1e-9:
        return False
    ux, uy = aim[0] / math.hypot(*aim), aim[1] / math.hypot(*aim)
    for seg in readings.walls:
        (ax, ay), (bx, by) = seg.a, seg.b
        steps = max(2, int(math.hypot(bx - ax, by - ay) / 0.2) + 1)
        for k in range(steps + 1):
            px, py = ax + (bx - ax) * k / steps, ay + (by - ay) * k / steps
            along = px * ux + py * uy
            if 0 < along < length + clearance and abs(px * uy - py * ux) < clearance:
                return True
    return False


@dataclass(slots=True)
class BoundaryFollower:
    patience: int = 8  # rounds without progress beside a wall before following it
    progress: float = 0.3  # what counts as progress toward the aim
    keep: float = 1.3  # distance kept from the boundary while following it
    taut_keep: float = 0.9  # and while a tree edge holds me back: the rope's short way
    longest: int = 400  # rounds of following before giving up on it
    active: bool = False
    side: float = 1.0  # +1: boundary on my right, -1: on my left
    hit: float = math.inf  # distance to the aim where I met the boundary
    best: float = math.inf
    waited: int = 0
    rounds: int = 0
    turn_after: int = 10  # rounds held back by a tree edge before I follow the other way
    taut_rounds: int = 0
    turns: int = 0

    def step(
        self,
        aim: Vec,
        readings: Readings,
        params: RobotParams,
        tether: bool = False,
        held: bool = False,
        taut: bool = False,
        may_turn: bool = False,
    ) -> Vec | None:
        """The step to take instead of the goal step, or None to go on as usual.

        ``tether``: the aim is a tree neighbour I must come after (it is held back by our
        edge): I go round the wall between us at once, and leave the wall only when I
        see it, not when I am nearer it, because the way round can lead away before it
        leads back. ``held``: my last step was cut by a tree edge; while a neighbour
        goes round a wall to me, that time does not count against ``longest``.
        ``taut``: a tree edge cut my last step; I hug the wall, since a rope round a
        corner is shortest along it, and one held at full length may have no room to spare.
        ``may_turn``: held back round after round, I follow the wall the other way (a leaf
        on its detour off the path, which hangs from a parent chosen for being near, not
        for being on its way; a path robot's neighbours come round to it instead).
        """
        # the kept distances are a disc of radius 0.5's, in body lengths
        body = 2.0 * params.hardware.radius
        keep = (self.taut_keep if taut else self.keep) * body
        dist = math.hypot(*aim)
        wall = _nearest_wall_point(readings)
        if not self.active:
            if dist < self.best - self.progress:
                self.best, self.waited = dist, 0
            else:
                self.waited += 1
            near = wall is not None and wall[1] < self.keep * body + params.hardware.speed
            patient = tether or self.waited >= self.patience
            if not (near and patient and dist > body):
                return None
            if not ray_hits_wall(aim, readings, BEHIND, params.hardware.sense_range):
                # the straight way crosses no wall (it may run beside one: a line along a
                # wall): it is robots that hold me up
                return None
            self.side = _side_toward(aim, wall, params.hardware.sense_range)
            self.active, self.hit, self.rounds = True, dist, 0
        self.rounds += 0 if held else 1
        # held back by a tree edge round after round: this way round is longer than the
        # rope, so try the other; each turn waits twice as long as the last, so a robot
        # held both ways does not swing to and fro
        self.taut_rounds = self.taut_rounds + 1 if taut and may_turn else 0
        if self.taut_rounds >= self.turn_after << self.turns:
            self.side, self.taut_rounds, self.turns = -self.side, 0, self.turns + 1
        clear = not ray_hits_wall(
            aim, readings, params.hardware.radius + 0.3, params.hardware.sense_range
        )
        nearer = tether or dist < self.hit - self.progress
        if (nearer and clear) or self.rounds > self.longest:
            self.active, self.best, self.waited = False, dist, 0
            return None
        if wall is None:  # lost the boundary (rounded a corner): turn back toward it
            self.active, self.best, self.waited = False, dist, 0
            return None
        (wx, wy), d, _ = wall
        if d < 1e-9:
            return None
        nx, ny = -wx / d, -wy / d  # from the wall toward me
        tx, ty = -ny * self.side, nx * self.side  # along the wall
        push = max(-1.0, min(1.0, keep - d))  # back to the kept distance
        sx, sy = tx + nx * push, ty + ny * push
        heading = math.atan2(sy, sx)
        # a wall ahead (an inner corner): turn away from the followed side until free
        look = params.hardware.speed + keep
        for k in range(13):
            h = heading - self.side * math.radians(15 * k)
            ahead = (look * math.cos(h), look * math.sin(h))
            if not ray_hits_wall(ahead, readings, 0.8 * keep, look):
                heading = h
                break
        return (
            params.hardware.speed * math.cos(heading),
            params.hardware.speed * math.sin(heading),
        )
