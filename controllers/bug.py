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
from controllers.readings import Readings, Vec

BEHIND = 0.15  # an aim is behind a wall when the straight way to it passes this near one


def _nearest_wall_point(readings: Readings) -> tuple[Vec, float] | None:
    best: tuple[Vec, float] | None = None
    for seg in readings.walls:
        (ax, ay), (bx, by) = seg.a, seg.b
        dx, dy = bx - ax, by - ay
        dd = dx * dx + dy * dy
        t = 0.0 if dd == 0 else max(0.0, min(1.0, -(ax * dx + ay * dy) / dd))
        px, py = ax + t * dx, ay + t * dy
        d = math.hypot(px, py)
        if best is None or d < best[1]:
            best = ((px, py), d)
    return best


def _ray_hits_wall(aim: Vec, readings: Readings, clearance: float, reach: float) -> bool:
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
    longest: int = 400  # rounds of following before giving up on it
    active: bool = False
    side: float = 1.0  # +1: boundary on my right, -1: on my left
    hit: float = math.inf  # distance to the aim where I met the boundary
    best: float = math.inf
    waited: int = 0
    rounds: int = 0

    def step(self, aim: Vec, readings: Readings, params: RobotParams) -> Vec | None:
        """The step to take instead of the goal step, or None to go on as usual."""
        dist = math.hypot(*aim)
        wall = _nearest_wall_point(readings)
        if not self.active:
            if dist < self.best - self.progress:
                self.best, self.waited = dist, 0
            else:
                self.waited += 1
            near = wall is not None and wall[1] < self.keep + params.hardware.speed
            if not (near and self.waited >= self.patience and dist > 1.0):
                return None
            if not _ray_hits_wall(aim, readings, BEHIND, params.hardware.sense_range):
                # the straight way crosses no wall (it may run beside one: a line along a
                # wall): it is robots that hold me up
                return None
            (wx, wy), _ = wall
            # follow with the boundary on the side that turns me toward the aim
            along = (wy, -wx)  # the tangent that side +1 follows
            self.side = 1.0 if along[0] * aim[0] + along[1] * aim[1] >= 0 else -1.0
            self.active, self.hit, self.rounds = True, dist, 0
        self.rounds += 1
        clear = not _ray_hits_wall(
            aim, readings, params.hardware.radius + 0.3, params.hardware.sense_range
        )
        if (dist < self.hit - self.progress and clear) or self.rounds > self.longest:
            self.active, self.best, self.waited = False, dist, 0
            return None
        if wall is None:  # lost the boundary (rounded a corner): turn back toward it
            self.active, self.best, self.waited = False, dist, 0
            return None
        (wx, wy), d = wall
        if d < 1e-9:
            return None
        nx, ny = -wx / d, -wy / d  # from the wall toward me
        tx, ty = -ny * self.side, nx * self.side  # along the wall
        push = max(-1.0, min(1.0, self.keep - d))  # back to the kept distance
        sx, sy = tx + nx * push, ty + ny * push
        heading = math.atan2(sy, sx)
        # a wall ahead (an inner corner): turn away from the followed side until free
        look = params.hardware.speed + self.keep
        for k in range(13):
            h = heading - self.side * math.radians(15 * k)
            ahead = (look * math.cos(h), look * math.sin(h))
            if not _ray_hits_wall(ahead, readings, 0.8 * self.keep, look):
                heading = h
                break
        return (
            params.hardware.speed * math.cos(heading),
            params.hardware.speed * math.sin(heading),
        )
