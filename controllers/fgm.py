"""Follow the Gap (Sezer and Gokasan 2012; SPEC §5) as a filter on one robot's desired step.

Everything is in the robot's own frame and comes from its own sensing. Robots are inflated
to ``R = 2 r + margin``, static boundaries to ``r + margin``. Other robots move in the same
round, so a robot claims at most half of the free distance toward any robot it senses
(``step . u <= (d - R) / 2``): if both do so, they cannot meet. Static obstacles do not move;
against them the whole free distance may be used.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from controllers.filtered import Filtered
from controllers.params import RobotParams
from controllers.readings import Readings, Segment, Vec

_SAMPLE = 0.2  # spacing of points along a sensed boundary segment
_EPS = 1e-9
_TIE = 1e-9  # angles this close to the reference bearing are on it (mirror symmetry)
FREEST_STEPS = 32  # headings tried on each side of the goal by a jammed robot with no gap
FREEST_AHEAD = FREEST_STEPS // 2 - 1  # of them, those that still go toward the goal
PRESSED = 0.02  # a sensed robot nearer than this beyond its inflated radius presses me


@dataclass(frozen=True, slots=True)
class Obstacle:
    """A point to keep ``radius`` away from; ``moves``: another robot (shares the gap)."""

    x: float
    y: float
    radius: float
    moves: bool


def sensed_obstacles(readings: Readings, params: RobotParams, margin: float) -> list[Obstacle]:
    r = params.hardware.radius
    inflated = 2 * r + margin
    out = [Obstacle(x, y, inflated, True) for x, y in readings.discs.tolist()]
    for seg in readings.walls:
        out.extend(_segment_points(seg, params.hardware.sense_range, r + margin + _SAMPLE / 2))
    return out


def _segment_points(seg: Segment, reach: float, radius: float) -> list[Obstacle]:
    (ax, ay), (bx, by) = seg.a, seg.b
    length = math.hypot(bx - ax, by - ay)
    k = max(1, math.ceil(length / _SAMPLE))
    pts = []
    for i in range(k + 1):
        t = i / k
        x, y = ax + (bx - ax) * t, ay + (by - ay) * t
        if x * x + y * y <= (reach + radius) ** 2:
            pts.append(Obstacle(x, y, radius, False))
    return pts


def pressed(obstacles: list[Obstacle]) -> bool:
    """Whether a sensed robot stands at the margin: it blocks a half-plane of bearings, so
    two of them a little less than a disc apart leave no gap at all, and a wall beyond
    closes what is left, however far off (a robot in the notch between two line discs,
    a wall 2.4 away, stood still there for good); yet it can slide out sideways."""
    return any(o.moves and math.hypot(o.x, o.y) - o.radius < PRESSED for o in obstacles)


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def max_safe_length(heading: float, length: float, obstacles: list[Obstacle]) -> float:
    """Longest move along ``heading`` (<= length) that enters no inflated obstacle and, for
    robots, claims at most half of the free gap. Moving away from an overlap is allowed."""
    hx, hy = math.cos(heading), math.sin(heading)
    best = length
    for ob in obstacles:
        d = math.hypot(ob.x, ob.y)
        along = ob.x * hx + ob.y * hy  # closest approach happens at this distance
        if along <= 0:
            continue  # moving away from it
        if d <= ob.radius:
            return 0.0  # already inside: only moving away is allowed
        if ob.moves and along * best * 2 > (d - ob.radius) * d:  # half the gap at most
            best = (d - ob.radius) * d / (2 * along)
        perp2 = d * d - along * along
        r2 = ob.radius * ob.radius
        if perp2 < r2:  # the ray would enter the disc: stop at its edge
            best = min(best, along - math.sqrt(r2 - perp2))
        if best <= 0:
            return 0.0
    return max(0.0, best)


def blocked_intervals(
    obstacles: list[Obstacle], ref: float
) -> list[tuple[float, float, float, float]]:
    """(lo, hi, d_lo, d_hi): angular intervals, relative to ``ref``, blocked by each inflated
    obstacle, with the distance to the border points at each end."""
    out = []
    for ob in obstacles:
        d = math.hypot(ob.x, ob.y)
        theta = _wrap(math.atan2(ob.y, ob.x) - ref)
        half = math.asin(min(1.0, ob.radius / max(d, _EPS)))
        border = math.sqrt(max(0.0, d * d - ob.radius * ob.radius))
        out.append((theta - half, theta + half, border, border))
    return out


def gap_centre(a1: float, d1: float, a2: float, d2: float) -> float:
    """Bearing of the centre of the chord between two gap borders (SPEC §5.4).

    Borders on opposite sides of the reference: the paper's closed form, with the border
    on the clockwise side as border 1. Same side: the mean of the border angles.
    """
    if a1 > a2:
        a1, d1, a2, d2 = a2, d2, a1, d1
    if a1 < _TIE and a2 > -_TIE:  # a border on the reference counts as either side
        phi1, phi2 = abs(a1), abs(a2)
        c = math.cos(phi1 + phi2)
        norm = math.sqrt(max(_EPS, d1 * d1 + d2 * d2 + 2 * d1 * d2 * c))
        return math.acos(max(-1.0, min(1.0, (d1 + d2 * c) / norm))) - phi1
    return (a1 + a2) / 2


@dataclass(frozen=True, slots=True)
class FollowTheGap:
    alpha: float = 1.0
    beta: float = 1.0
    fov_deg: float = 180.0
    margin: float = 0.1
    freest: bool = False  # with no gap, take the heading with the longest safe step
    freest_pressed: bool = False  # with no gap, pressed by a robot: the freest way ahead

    @property
    def escape(self) -> FollowTheGap:
        """The same filter looking all around and following the gap alone: a jammed robot
        backs into open space instead of waiting for a way toward its goal; pressed by a
        robot at the margin with no gap (``pressed``), it slides out sideways."""
        return FollowTheGap(
            alpha=1.0, beta=0.0, fov_deg=360.0, margin=self.margin, freest_pressed=True
        )

    @property
    def escape_free(self) -> FollowTheGap:
        """``escape``, and with no gap all around, the heading with the longest safe step
        (slots rule, shapes). A robot pressed, at the margin, between two neighbours a
        little less than a disc apart sees every bearing blocked, since a neighbour at the
        margin blocks a half-plane of bearings; yet it can slide out sideways."""
        return replace(self.escape, freest=True)

    def straight(self, step: Vec, readings: Readings, params: RobotParams) -> Filtered:
        """The straight step, cut to the part of it that is safe. Near its goal between
        two neighbours, a robot whose way is only shortened by the half-gap rule creeps in;
        the gap search would send it off toward a wider gap, and back, round after round."""
        length = math.hypot(*step)
        if length < _EPS:
            return Filtered((0.0, 0.0))
        obstacles = sensed_obstacles(readings, params, self.margin)
        safe = max_safe_length(math.atan2(step[1], step[0]), length, obstacles)
        if safe > 1e-3:
            return Filtered((step[0] * safe / length, step[1] * safe / length))
        # against a neighbour: slide along it (the part of the step not toward it)
        ahead = [o for o in obstacles if o.x * step[0] + o.y * step[1] > 0]
        if ahead:
            ob = min(ahead, key=lambda o: math.hypot(o.x, o.y) - o.radius)
            d = math.hypot(ob.x, ob.y)
            ux, uy = ob.x / d, ob.y / d
            toward = step[0] * ux + step[1] * uy
            tx, ty = step[0] - toward * ux, step[1] - toward * uy
            tl = math.hypot(tx, ty)
            if tl > 1e-6:
                safe = max_safe_length(math.atan2(ty, tx), tl, obstacles)
                if safe > 1e-3:
                    return Filtered((tx * safe / tl, ty * safe / tl))
        return Filtered((0.0, 0.0), waited=True)

    def __call__(self, step: Vec, readings: Readings, params: RobotParams) -> Filtered:
        gx, gy = step
        length = math.hypot(gx, gy)
        if length < _EPS:
            return Filtered((0.0, 0.0))
        goal = math.atan2(gy, gx)
        obstacles = sensed_obstacles(readings, params, self.margin)
        if not obstacles:
            return Filtered(step)
        # 1. the straight step, if it is free
        if max_safe_length(goal, length, obstacles) >= length - _EPS:
            return Filtered(step)
        # 2-3. gaps within the field of view around the goal bearing
        half_fov = math.radians(self.fov_deg) / 2
        reach = params.hardware.sense_range
        intervals = [
            iv
            for iv in blocked_intervals(obstacles, goal)
            if iv[1] > -half_fov and iv[0] < half_fov
        ]
        gap = _widest_gap(intervals, half_fov, reach)
        if gap is None:
            return self._none(goal, length, obstacles)
        a1, d1, a2, d2 = gap
        # 4-5. gap centre, blended with the goal bearing (0 here) by alpha / d_min and beta
        phi_gap = gap_centre(a1, d1, a2, d2)
        d_min = max(0.05, min(math.hypot(o.x, o.y) - o.radius for o in obstacles))
        w = self.alpha / d_min
        phi = (w * phi_gap) / (w + self.beta) if (w + self.beta) > 0 else 0.0
        heading = goal + phi
        # 6. as far as is safe, never farther than the goal step
        safe = max_safe_length(heading, length, obstacles)
        if safe <= 1e-6:
            # the blend may point at a border; the gap centre itself is free by construction
            heading = goal + phi_gap
            safe = max_safe_length(heading, length, obstacles)
            if safe <= 1e-6:
                return self._none(goal, length, obstacles)
        return Filtered((safe * math.cos(heading), safe * math.sin(heading)))

    def _none(self, goal: float, length: float, obstacles: list[Obstacle]) -> Filtered:
        """No gap to follow: wait, or (``freest``) take the longest safe step; pressed
        (``freest_pressed``), the longest that still goes some way toward the goal, so
        that a robot slides out on the side it was heading, not back where it came from."""
        if self.freest:
            return _freest_step(goal, length, obstacles)
        if self.freest_pressed and pressed(obstacles):
            return _freest_step(goal, length, obstacles, FREEST_AHEAD)
        return Filtered((0.0, 0.0), waited=True)


def _freest_step(
    goal: float, length: float, obstacles: list[Obstacle], turns: int = FREEST_STEPS
) -> Filtered:
    """The heading with the longest safe step, tried every pi / FREEST_STEPS from the goal
    bearing outward, ``turns`` each way, nearer first on a tie; none at all: wait."""
    best_h, best = goal, max_safe_length(goal, length, obstacles)
    for k in range(1, turns + 1):
        for sign in (1.0, -1.0):
            h = goal + sign * k * math.pi / FREEST_STEPS
            safe = max_safe_length(h, length, obstacles)
            if safe > best + _EPS:
                best_h, best = h, safe
    if best <= 1e-3:
        return Filtered((0.0, 0.0), waited=True)
    return Filtered((best * math.cos(best_h), best * math.sin(best_h)))


def _widest_gap(
    intervals: list[tuple[float, float, float, float]], half_fov: float, reach: float
) -> tuple[float, float, float, float] | None:
    """Free intervals between blocked ones and the field-of-view limits; the widest, as
    (angle1, dist1, angle2, dist2). Field-of-view limits are borders at sensing range."""
    if not intervals:
        return (-half_fov, reach, half_fov, reach)
    merged: list[list[float]] = []
    for lo, hi, dlo, dhi in sorted(intervals):
        if merged and lo <= merged[-1][1]:
            m = merged[-1]
            # borders that coincide keep the nearer distance, whichever sorted first, so
            # that a mirrored scene gives a mirrored gap
            if abs(lo - m[0]) <= _TIE:
                m[2] = min(m[2], dlo)
            if hi > m[1] + _TIE:
                m[1], m[3] = hi, dhi
            elif abs(hi - m[1]) <= _TIE:
                m[1], m[3] = max(hi, m[1]), min(m[3], dhi)
        else:
            merged.append([lo, hi, dlo, dhi])
    gaps = []
    cur_a, cur_d = -half_fov, reach
    for lo, hi, dlo, dhi in merged:
        if lo > cur_a:
            gaps.append((cur_a, cur_d, min(lo, half_fov), dlo if lo < half_fov else reach))
        if hi > cur_a:
            cur_a, cur_d = hi, dhi
    if cur_a < half_fov:
        gaps.append((cur_a, cur_d, half_fov, reach))
    gaps = [g for g in gaps if g[2] - g[0] > 1e-6]
    if not gaps:
        return None
    return max(gaps, key=lambda g: g[2] - g[0])
