"""Where a robot goes each round (SPEC §4.3): a path robot to the midpoint of its path
neighbours (the paper's rule) or to its slot on the min-max segment (``slots``), a branch
robot beside the place it will be inserted, a held-back robot's tree neighbour toward it,
a robot on its detour off the path (``detour.py``) to its slot; and the tree edges its
step must keep."""

from __future__ import annotations

import math

from controllers.bug import BEHIND, ray_hits_wall, wall_point
from controllers.messages import NONE, Message
from controllers.readings import Readings, Vec
from controllers.shapes import centre, closed, outside, slot_at
from controllers.slots import ZERO, beside_gap, slot, turn

GO_HOLD = 4  # rounds a robot holds still after its tree goes (covers a bus delay of 3)
TUG_SLACK = 3.0  # a tugged robot gives its tugger this much room inside the safe link
FOLLOW_GIVE = 2.0  # room a robot leaves on its edge to a neighbour that follows it
TUG_MEMORY = 20  # rounds a robot tugged from behind a wall goes on after the tug was heard
TUG_PATIENCE = 8  # rounds standing still behind a tugger before I go my own way (shapes)
UNTUGGED = 60  # and for how long
ANCHOR_NEAR = 0.05  # a new root this near where the lost min was is there (shapes)
ROOM_EPS = 1e-6  # a max this much nearer the min than the path needs makes room
ROOM_OVER = 0.3  # and goes this much beyond, so that it does not creep up to the edge
ROOM_SLIDE = 0.05  # a slide along the walls it keeps off shorter than this makes no room
ANCHOR_PATIENCE = 200  # rounds it gets no nearer before it holds still where it is
# a robot whose sensor is noisy (``_noisy_goal``): the most readings its slot is the mean
# of, how far off (in the readings' scatter) a reading is news, how many standard errors
# of the mean it holds still within, and how fast it learns the scatter
NOISY_MEAN = 50
NOISY_NEWS = 4.0
NOISY_BAND = 4.0
NOISY_WIDEST = 0.1  # the widest band beyond the dead band
SCATTER_GAIN = 0.1
LANE_SEARCH = 40  # slots either side of its own that a robot in a lane looks for the nearest
NARROW_SPARE = 0.2  # room a narrow lane leaves beyond a disc's clearance from the wall
END_PAST = 1.5  # how far past the end of the line a robot going round it goes before crossing
END_ALIGN = 0.1  # and how near its lane it comes before it goes along it
BAND_FAR = 3.0  # a branch robot whose goal is this far along a narrow corridor's line goes by lane


def _past_end(end: float, beyond: float, a: Vec, body: float) -> Vec | None:
    """The step along the line (direction ``a``) toward ``END_PAST`` body lengths beyond its
    end ``end`` (-1 the min, +1 the max), for a robot ``beyond`` past it; None once that far."""
    if beyond >= END_PAST * body:
        return None
    k = (END_PAST + 0.5) * body - beyond
    return (end * a[0] * k, end * a[1] * k)


class Motion:
    """Mixed into ``SortingController`` (``controller.py``), whose state it reads and writes."""

    def _motion(self, rd: Readings) -> tuple[Vec, tuple[Vec, ...]]:
        nb = rd.neighbours
        tree = {self.parent, *self.children}
        if self.request is not None:
            tree.add(self.request.target)
        if self.accepted is not None:
            tree.add(self.accepted.child)
        tree.discard(NONE)
        speed = self.hw.speed
        ids = tuple(sn for sn in tree if sn in nb)
        self._keep_ids = kept = ids + self._cut_off(nb, tree) if self.slots else ids
        keep = tuple((*nb[sn], self.age(sn) * speed + self._give(sn)) for sn in kept)
        if self.on_path:
            a, b = nb.get(self.parent), nb.get(self.fparent)
            self._folded = (
                a is not None
                and b is not None
                and math.hypot(a[0] - b[0], a[1] - b[1]) <= self.p.safe_link
            )
        if self.slots and self.round - self._go_round < GO_HOLD:
            # a robot that chose me as parent while my go was on its way to it is my child
            # before its message says so, over a slow bus: hold still until I hear it
            return (0.0, 0.0), keep
        if self.anchored and self.kept_anchor is not None:  # on a shape: the root
            goal = self._to_old_anchor()
            if goal is not None:
                return goal, keep
        if self.anchored and self.parent != NONE and not self.shaped:
            room = self._room(rd)
            if room is not None:
                return room, keep
        if self.anchored:  # the min and the max hold still (SPEC §4.3), tugged or not
            return (0.0, 0.0), keep
        pp = nb.get(self.parent)
        if pp is None:
            self.need = 0.0
            return (0.0, 0.0), keep
        self.following = tugger = self._tugger(ids, rd)
        own = self._own_goal(rd, pp, lanes=tugger == NONE and self.opts.shape != "spiral")
        target = self.approach
        far = nb[target] if target != NONE and target in nb else own
        self.need = 0.0 if far is None else math.hypot(*far)
        led = self.heard.get(tugger) if tugger != NONE else None
        if led is not None:
            # while I follow a tugger, my own way is not what I go by: my need stays below
            # its need, or going its way (away from my goal) would soon make me the one
            # it must follow, and we would take turns for ever
            self.need = min(self.need, max(0.0, led[0].need - 0.01))
        if tugger == NONE and own is None:
            return (0.0, 0.0), keep
        gx, gy = own if own is not None else (0.0, 0.0)
        if tugger != NONE:  # a tree neighbour is held back by our edge: go its way
            tx, ty = nb[tugger]
            d = math.hypot(tx, ty)
            if _behind_wall((tx, ty), rd, self.hw.sense_range):
                # it is behind a wall: head for it, so that the boundary follower takes me
                # round the wall its way, and ask it for room on our edge to do so
                gx, gy = tx, ty
                self.going_round = tugger
            else:
                near = self.p.safe_link - TUG_SLACK
                f = max(0.0, d - near) / d if d > 1e-9 else 0.0
                gx, gy = tx * f, ty * f
        self.aim = (gx, gy)
        n = math.hypot(gx, gy)
        if n > self.hw.speed:
            gx, gy = gx / n * self.hw.speed, gy / n * self.hw.speed
        return (gx, gy), keep

    def _to_old_anchor(self) -> Vec | None:
        """A root elected after its shape lost the min walks to where the min was, then
        holds still: the shape was placed to fit the world from there, and hung from
        wherever the new root stood, part of it could lie beyond a wall (ring-100 seed 7
        lost its min while the robot ranked 1 stood 15 from it, and its ring left the
        world). It gives up once it has got no nearer for ``ANCHOR_PATIENCE`` rounds."""
        gx, gy = self.kept_anchor  # type: ignore[misc]
        d = math.hypot(gx, gy)
        if d < self.anchor_best - ANCHOR_NEAR / 10:
            self.anchor_best, self.anchor_wait = d, 0
        else:
            self.anchor_wait += 1
        if d <= ANCHOR_NEAR or self.anchor_wait >= ANCHOR_PATIENCE:
            self.kept_anchor = None
            return None
        self.aim = (gx, gy)
        if d > self.hw.speed:
            gx, gy = gx / d * self.hw.speed, gy / d * self.hw.speed
        return gx, gy

    def _room(self, rd: Readings) -> Vec | None:
        """The max on a line too short for the path (SPEC §4.3) steps straight away from
        the min until it is not. A lost min, a lost max or an added robot can leave the
        new ends nearer than ``dist`` discs need, and then no slot rule can fit the path
        between them: lostmin-25-early seeds 1 and 3 stood for good on a line 12.9 and
        20.5 long that 24 robots needed 25.3 of. A line with room is never touched.

        It keeps a lane's room from every wall it senses, sliding along one instead of
        walking up to it: a line's end at a wall leaves a wedge between them that no robot
        on that side can pass (cor-50-w12-lostmin seed 5, in scenarios/corridors: the max
        walked out to 1.1 from a corridor's wall, and a robot stood in the wedge for good)."""
        if self.to_min is None or self.theta is None or self.dist < 1:
            return None
        mx, my = turn(self.to_min, -self.theta)
        d = math.hypot(mx, my)
        gap = 2 * self.hw.radius + self.p.avoidance.clearance
        short = self.dist * gap - d
        if short <= ROOM_EPS or d < 1e-9:
            return None
        ux, uy = -mx / d, -my / d
        off = self._lane_room()
        bx = by = 0.0  # away from the walls nearer than that, to a lane's room
        for seg in rd.walls:
            px, py = wall_point(seg)
            q = math.hypot(px, py)
            if not 1e-9 < q < off:
                continue
            into = (ux * px + uy * py) / q
            if into > 0:  # no nearer: slide along it
                ux, uy = ux - into * px / q, uy - into * py / q
            bx, by = bx - (off - q) * px / q, by - (off - q) * py / q
        u = math.hypot(ux, uy)
        if u < ROOM_SLIDE:
            # in a corner no slide makes room: straight away, up to the walls, as without
            # them (line-40-add-two seed 0: the added max in the world's corner)
            ux, uy, bx, by = -mx / d, -my / d, 0.0, 0.0
        else:
            ux, uy = ux / u, uy / u
        go = min(self.hw.speed, short + ROOM_OVER)
        sx, sy = ux * go + bx, uy * go + by
        s = math.hypot(sx, sy)
        if s > self.hw.speed:
            sx, sy = sx / s * self.hw.speed, sy / s * self.hw.speed
        self.aim = (ux * (short + ROOM_OVER) + bx, uy * (short + ROOM_OVER) + by)
        return sx, sy

    def _cut_off(self, nb: dict[int, Vec], tree: set[int]) -> tuple[int, ...]:
        """Neighbours in reach that have heard nothing from the root for ``seq_margin``
        rounds more than I have: their parent is gone, they wait to re-attach, and no
        tree edge keeps them in range of the rest. I keep them in range until they do;
        otherwise the swarm can walk away from them in the meantime.

        On a shape, a neighbour is cut off when it says so (``stale``: its seq stood
        still and its parent is silent or stale, ``recovery.py``). The root's seq travels
        a few hops a round, so the far end of a long path lags its middle by more than
        ``seq_margin``: in a spiral of 120, two robots held themselves in range of the
        max, a path robot across an arm from them, and were never inserted."""
        now, lag = self.round, self.seq - self.opts.seq_margin
        reach = self.p.safe_link
        return tuple(
            sn
            for sn, (m, t) in self.heard.items()
            if t >= now - 1
            and sn in nb
            and sn not in tree
            and m.go
            and m.epoch == self.epoch
            and m.root == self.root
            and (m.stale if self.shaped else m.seq < lag)
            and math.hypot(*nb[sn]) <= reach
        )

    @property
    def followed(self) -> bool:
        """Whether a tree neighbour is going round a wall to me."""
        return any(self._comes_round(sn) for sn in self._keep_ids)

    def _comes_round(self, sn: int) -> bool:
        """Whether ``sn`` said last round that it goes round a wall to me."""
        mt = self.heard.get(sn)
        return mt is not None and mt[1] >= self.round - 1 and mt[0].follows == self.sn

    def _give(self, sn: int) -> float:
        """Room kept on my edge to a neighbour that comes round a wall to me: at the edge's
        full length it could not step along the wall without lengthening the edge, and we
        would both wait for ever."""
        if not self._comes_round(sn):
            return 0.0
        # room helps only a follower free to take it: one that another edge holds back
        # cannot come nearer, and the room would shorten the rope it hangs on
        m = self.heard[sn][0]
        return FOLLOW_GIVE if all(h == self.sn for h in m.tug) else 0.0

    def _tugger(self, ids: tuple[int, ...], rd: Readings) -> int:
        """The tree neighbour I follow: the farthest that says I hold it back; and one
        behind a wall from me, for ``TUG_MEMORY`` rounds after its word or until I see
        it. Going round a wall takes me away from it before it brings me nearer: a tug
        that lasted only while heard would hand me round one step at a time, each
        undone as soon as the tugger took it."""
        nb = rd.neighbours
        now = self.round
        if now < self._untugged_until:
            return NONE
        live = [sn for sn in self._tuggers if sn in ids]
        if live:
            self._tug = (max(live, key=lambda sn: math.hypot(*nb[sn])), now + TUG_MEMORY)
        sn, until = self._tug
        if sn == NONE or now > until or sn not in ids:
            return NONE
        seen = not _behind_wall(nb[sn], rd, self.hw.sense_range)
        if not live and seen:
            self._tug = (NONE, 0)
            return NONE
        return sn

    def _tug_stalled(self, step: Vec) -> None:
        """On a ring or a square, the tugger can be across the shape from me, behind a row
        of robots that follow-the-gap finds no way through: following it, I stand still,
        it waits for me, and neither reaches its slot. After ``TUG_PATIENCE`` such rounds
        I go my own way, round the shape, for ``UNTUGGED`` rounds."""
        if self.following == NONE:
            self._stalled = 0
            return
        still = math.hypot(*step) < self.opts.lane_progress / 10
        self._stalled = self._stalled + 1 if still else 0
        if self._stalled >= TUG_PATIENCE:
            self._stalled = 0
            self._tug = (NONE, 0)
            self._untugged_until = self.round + UNTUGGED

    def _own_goal(self, rd: Readings, pp: Vec, lanes: bool) -> Vec | None:
        """Where my own part of the sort takes me (before any tug); None: hold still.
        ``lanes``: take the lane detour if the straight way makes no progress."""
        nb = rd.neighbours
        if self.detour > 0 and self._detour_to is not None:
            return self._detour_to  # shut in off the path: on my way to where my parent was
        if self.detour > 0 and self._goal_est is not None:
            # off the path, on my own way round to my slot; round the end of the line, by
            # the lanes as before
            est = self._goal_est
            return self._by_lane(est, rd) if self._end_trip and lanes else est
        target = self.approach
        if target != NONE and target in nb:
            if _behind_wall(nb[target], rd, self.hw.sense_range):
                # the whole way, not a step: a step's length is a disc's, at which the
                # boundary follower counts me as there and never takes me round the wall
                return nb[target]
            return self._toward(target, rd)
        if self.on_path:
            goal = self._slot_goal() if self.slots else None
            fp = nb.get(self.fparent)
            if goal is not None and fp is not None and self._taut:
                return (pp[0] + fp[0]) / 2, (pp[1] + fp[1]) / 2
            if goal is not None:
                return self._by_lane(goal, rd) if lanes else goal
            if fp is None:
                return None
            g = (pp[0] + fp[0]) / 2, (pp[1] + fp[1]) / 2
            return self._wide_goal(rd, g) if self.opts.goal_pairs > 1 else g
        if not self.slots:
            return self._beside_parent(pp, nb)
        wait = self._waiting_point(pp, nb)
        return self._banded(wait, rd, pp) if lanes and not self.shaped else wait

    def _wide_goal(self, rd: Readings, near: Vec) -> Vec:
        """Mean of the midpoints of the path robots k hops before and after me, for every
        k up to ``goal_pairs`` at which both are heard (``near`` is k = 1).

        Where a fold or a corner puts the nearest midpoint inside my neighbours' discs, the
        wider midpoints still lie in the free side of the bend; on a straight, evenly
        spaced line all of them are where I am, so the settled line is the paper's.
        A path robot's hop count to the root is its place on the path.
        """
        nb = rd.neighbours
        fresh = self.round - 2
        by_dist: dict[int, Vec] = {}
        for sn, (m, t) in self.heard.items():
            if (
                t >= fresh
                and sn in nb
                and m.on_path
                and m.go
                and m.epoch == self.epoch
                and m.root == self.root
            ):
                by_dist[m.dist] = nb[sn]
        sx, sy, n = near[0], near[1], 1
        me = self.dist
        for k in range(2, self.opts.goal_pairs + 1):
            a, b = by_dist.get(me - k), by_dist.get(me + k)
            if a is None or b is None:
                break
            sx += (a[0] + b[0]) / 2
            sy += (a[1] + b[1]) / 2
            n += 1
        return sx / n, sy / n

    def _by_lane(self, goal: Vec, rd: Readings) -> Vec:
        """Slots rule: the way to my slot, through a lane beside the line when the straight
        way makes no progress.

        On a line a disc cannot pass its neighbour: a robot that ends up on the wrong side
        of one, or behind a row of them, makes no progress however it turns. Then it steps
        out to a lane ``lane`` off the line (the freer side), travels along it to beside
        its slot, and merges in from the side, where its neighbours are a whole spacing
        away. After a lane that brought it no nearer, the next is on the other side.
        """
        d = math.hypot(*goal)
        if d < self._lane_best - self.opts.lane_progress:
            self._lane_best, self._lane_wait = d, 0
        else:
            self._lane_wait += 1
        if self._lane_rounds == 0 and self._lane_wait >= self.opts.lane_patience and d > self._body:
            # a lane that brought me no nearer had a robot in it coming the other way, or
            # was the wrong side of one: two robots on one side of the line, going
            # opposite ways, met head on in the same lane time after time
            failed = d > self._lane_from - self.opts.lane_progress
            self._lane_not = self._lane_side if failed else 0.0
            self._lane_from = d
            self._lane_rounds, self._lane_side = self.opts.lane_rounds, 0.0
            self._lane_end = 0.0
        frame = self._lane_frame(goal) if self._lane_rounds > 0 else None
        if frame is None:
            return goal
        self._lane_rounds -= 1
        (ax, ay), (nx, ny), along, across, outside = frame
        if self._lane_side == 0.0 and outside != 0.0:
            # on a ring or a square, a lane outside the shape: a slot on a corner (or on
            # the convex side of any bend) is open to the outside, while from the inside
            # its two neighbours stand too close together to pass between
            plus, minus = self._walled((nx, ny), across, rd)
            side = outside if not (plus if outside > 0 else minus) else -outside
            self._lane_side = side if self._lane_not != side else -side
        if self._lane_side == 0.0 and not self.shaped:
            self._lane_side = self._corridor_lane((ax, ay), (nx, ny), along, across, rd)
        if self._lane_side == 0.0:
            plus, minus = self._walled((nx, ny), across, rd)
            mine = 1.0 if across > 0 else -1.0
            if plus != minus and abs(across) >= 0.5 * self._body and (plus if mine > 0 else minus):
                # off the line on the walled side: the free side is across the line, and
                # no robot can cross it (a corridor 5 wide: narrow-20-w5 seed 6)
                self._lane_side = mine
            elif plus != minus:  # a lane against a wall would be no lane at all
                self._lane_side = -1.0 if plus else 1.0
                if not self.shaped and (1.0 if along < 0 else -1.0) != self._lane_side:
                    # both ways share the free side: the way the walled side would take
                    # is a second lane out, or two robots passing meet head on in one
                    # lane for ever (corridor-60-long seed 1: eight robots, four each way)
                    plus, minus = self._walled((nx, ny), across, rd, 2.0)
                    if not (plus if self._lane_side > 0 else minus):
                        self._lane_side *= 2.0
            elif self._lane_not != 0.0:
                self._lane_side = -self._lane_not
            elif abs(across) < 0.5 * self._body:
                # on the line: keep to one side by the way I go (toward the max: +), so
                # that two robots passing each other do not meet head on in one lane
                self._lane_side = 1.0 if along < 0 else -1.0
            else:
                self._lane_side = 1.0 if across > 0 else -1.0
        lane = self._lane_side * self.opts.lane
        if abs(along) < 0.3 * self._body:  # beside my slot: merge in
            self._lane_rounds, self._lane_end = 0, 0.0
            self._lane_best, self._lane_wait = d, 0
            return goal
        off = lane - across
        if abs(self._lane_end) == 1.0:  # along my side to past the end of the line
            beyond = -self._lane_end * self._end_along((ax, ay), self._lane_end)
            step = _past_end(self._lane_end, beyond, (ax, ay), self._body)
            if step is not None:
                return step
            self._lane_end *= 2.0
        if self._lane_end != 0.0 or abs(lane) < self.opts.lane - 1e-9:
            # then straight across into the lane, and only then along it: a lane nearer
            # the line than usual has a wall near, too near for follow-the-gap to enter
            # the lane slantwise (the gap's far borders close it)
            if abs(off) >= END_ALIGN * self._body:
                return (nx * off, ny * off)
            self._lane_end = 0.0
        # out into the lane first, blending into travel along it: the farther from the
        # lane, the less of the step goes along (no switching back and forth)
        w = max(0.0, min(1.0, 1.0 - abs(off) / (1.2 * self._body)))
        return (-ax * along * w + nx * off, -ay * along * w + ny * off)

    def _corridor_lane(self, a: Vec, n: Vec, along: float, across: float, rd: Readings) -> float:
        """In a corridor with no room for a second lane on either side of the line: the
        lane to take (a signed multiple of ``lane``), or 0 where this does not apply.

        There one lane a side is all there is, so traffic keeps to a side by the way it
        goes (toward the max: +), each lane as near the line as a disc passes its discs
        where the wall leaves no more room (a corridor 5 wide has a lane either side). A
        robot off the line on the other side keeps to it at first; once a lane there
        brought it no nearer (a robot coming the other way, head on: narrow-20-w5 seed
        3), it goes round the end of the line behind it, since it cannot cross the line's
        discs, and comes back along its own side."""
        room = self._one_lane_a_side(n, across, rd)
        if room is None:
            return 0.0
        fp, fm = room
        op, om = self._narrow_lane(fp), self._narrow_lane(fm)
        if op == 0.0 or om == 0.0:
            return 0.0
        way = 1.0 if along < 0 else -1.0
        mine = (1.0 if across > 0 else -1.0) if abs(across) >= 0.5 * self._body else way
        side = mine
        if mine != way and self._lane_not * mine > 0:
            side, self._lane_end = way, -way
            trip = abs(self._end_along(a, -way)) + END_PAST * self._body
            self._lane_rounds += math.ceil(2.0 * trip / self.hw.speed)
        return side * (op if side > 0 else om) / self.opts.lane

    def _banded(self, goal: Vec, rd: Readings, pp: Vec) -> Vec:
        """A branch robot beside the line in a corridor too narrow for a second lane on
        either side, whose goal is far along the line (which its parent on the path knows):
        it comes straight out to its side's lane first and then goes along it, as a robot in
        a lane does (``_by_lane``): slantwise,
        the line's discs on one side and the wall on the other leave follow-the-gap no gap
        (narrow-20-w5 seed 6: a robot beyond the max, its place 27 along, stood for good).

        Each way keeps to its side as on the path (toward the max: +). A branch robot on
        the other way's side keeps to it at first; no nearer its goal for ``lane_rounds``
        rounds, it has met a robot coming the other way head on (nc-25-l120-w5 seed 4:
        two going toward the min, one toward the max, for good), and goes round the end
        of the line behind it, across, and on along its way's side (``_band_end``)."""
        got = self.heard.get(self.parent)
        pm = got[0] if got is not None else None
        th = self.theta
        if pm is None or not pm.on_path or th is None or pm.to_min is None or pm.to_max is None:
            return goal
        ax, ay = turn((pm.to_max[0] - pm.to_min[0], pm.to_max[1] - pm.to_min[1]), -th)
        norm = math.hypot(ax, ay)
        if norm < 1e-9:
            return goal
        ax, ay = ax / norm, ay / norm
        nx, ny = -ay, ax
        along = goal[0] * ax + goal[1] * ay
        mx, my = turn(pm.to_min, -th)  # the min from my parent, then from me
        across = -((pp[0] + mx) * nx + (pp[1] + my) * ny)
        end = self._band_end
        body = self._body
        if abs(along) < BAND_FAR * body or (abs(across) < 0.5 * body and abs(end) != 2.0):
            self._band_reset()
            return goal
        room = self._one_lane_a_side((nx, ny), across, rd)
        if room is None:
            self._band_reset()
            return goal
        fp, fm = room
        d = math.hypot(goal[0], goal[1])
        if d < self._band_best - self.opts.lane_progress:
            self._band_best, self._band_wait = d, 0
        else:
            self._band_wait += 1
        way = 1.0 if along > 0 else -1.0  # toward the max: the + side, as on the path
        mine = 1.0 if across > 0 else -1.0
        if end == 0.0 and mine != way and self._band_wait >= self.opts.lane_rounds:
            # on the other way's side, and no nearer: head on with a robot coming the other
            # way. Round the end of the line behind me, as a path robot goes
            end = self._band_end = -way
        if abs(end) == 1.0:
            qx, qy = self._end_point(pm, end, pp)
            beyond = -end * (qx * ax + qy * ay)
            step = _past_end(end, beyond, (ax, ay), body)
            if step is not None:
                return step
            end = self._band_end = 2.0 * end
        if abs(end) == 2.0:  # across, to the lane on my way's side
            side = -end / 2.0
            lane = self._narrow_lane(fp) if side > 0 else -self._narrow_lane(fm)
            off = lane - across
            if lane != 0.0 and abs(off) >= END_ALIGN * body:
                return (nx * off, ny * off)
            self._band_reset()
        lane = self._narrow_lane(fp) if across > 0 else -self._narrow_lane(fm)
        if lane == 0.0:
            return goal
        off = lane - across
        if abs(off) >= END_ALIGN * body:
            return (nx * off, ny * off)
        return (ax * along + nx * off, ay * along + ny * off)

    def _band_reset(self) -> None:
        """A branch robot out of the band, or across on its way's side: no way round."""
        self._band_end, self._band_best, self._band_wait = 0.0, math.inf, 0

    def _one_lane_a_side(self, n: Vec, across: float, rd: Readings) -> tuple[float, float] | None:
        """The room from the line to the nearest boundary on its + and - sides, where
        neither leaves room for a second lane; None where one does."""
        fp, fm = self._side_room(n, across, rd)
        two = self._lane_room(2.0)
        return None if fp >= two or fm >= two else (fp, fm)

    def _end_along(self, a: Vec, end: float) -> float:
        """How far along the line (direction ``a``, own frame) the min (``end`` -1) or the
        max (+1) is from me."""
        ends = self._ends()
        assert ends is not None  # as for the lane frame, in the same round
        e = ends[0] if end < 0 else ends[1]
        ex, ey = turn(e, -self.theta)
        return ex * a[0] + ey * a[1]

    def _narrow_lane(self, free: float) -> float:
        """How far off the line a lane goes on a side whose wall is ``free`` from it: the
        usual lane where there is room, nearer where there is not, down to a disc that
        passes the line's discs with room to spare; 0: no lane."""
        r, c = self.hw.radius, self.p.avoidance.clearance
        spare = NARROW_SPARE * self._body
        off = min(self.opts.lane, free - r - c - spare)
        return off if off >= 2.0 * r + c + spare / 4 else 0.0

    def _side_room(self, n: Vec, across: float, rd: Readings) -> tuple[float, float]:
        """How far the nearest sensed boundary is from the line on its + and - sides."""
        plus = minus = math.inf
        for seg in rd.walls:
            (ax, ay), (bx, by) = seg.a, seg.b
            for t in (0.0, 0.25, 0.5, 0.75, 1.0):
                c = across + (ax + (bx - ax) * t) * n[0] + (ay + (by - ay) * t) * n[1]
                if c > 0:
                    plus = min(plus, c)
                else:
                    minus = min(minus, -c)
        return plus, minus

    def _ends(self) -> tuple[Vec, Vec] | None:
        """The vectors to the min and the max (root frame): my own on the path; off it, on
        my way round the end of the line (``detour.py``), the max as my parent on the path
        sees it from the min, since a branch robot learns no vector to the max."""
        if self.to_min is None:
            return None
        if self.to_max is not None:
            return self.to_min, self.to_max
        got = self.heard.get(self.parent) if self._end_trip else None
        pm = got[0] if got is not None else None
        if pm is None or not pm.on_path or pm.to_min is None or pm.to_max is None:
            return None
        x0, y0 = self.to_min
        return self.to_min, (x0 + pm.to_max[0] - pm.to_min[0], y0 + pm.to_max[1] - pm.to_min[1])

    def _lane_frame(self, goal: Vec) -> tuple[Vec, Vec, float, float, float] | None:
        """The line's direction and normal where I am (own frame), how far along it I am
        past my slot and how far off it, and which side of the normal is outside the
        shape (+1, -1; 0 for the line and the spiral). The line's direction is the same
        everywhere; a shape's is the way it runs at its slot nearest me, so that a lane
        beside a ring or a square bends with it."""
        if not self.shaped:
            ends = self._ends()
            if ends is None or self.theta is None:
                return None
            (x0, y0), (x1, y1) = ends
            ax, ay = turn((x1 - x0, y1 - y0), -self.theta)
            norm = math.hypot(ax, ay)
            if norm < 1e-9:
                return None
            ax, ay = ax / norm, ay / norm
            nx, ny = -ay, ax
            mx, my = -goal[0], -goal[1]  # me, relative to my slot
            return (ax, ay), (nx, ny), mx * ax + my * ay, mx * nx + my * ny, 0.0
        k, n = self.dist, self._shape_n
        reach = min(LANE_SEARCH, math.ceil(math.hypot(*goal) / self.opts.spacing) + 2)
        best, j, here = math.inf, k, None
        for i in range(k - reach, k + reach + 1):
            v = self._shape_slot(i)
            if v is not None and 0 <= i < n:
                d = v[0] * v[0] + v[1] * v[1]
                if d < best:
                    best, j, here = d, i, v
        a, b = self._shape_slot(j - 1), self._shape_slot(j + 1)
        if here is None or a is None or b is None:
            return None
        ax, ay = turn((b[0] - a[0], b[1] - a[1]), -self.theta)
        norm = math.hypot(ax, ay)
        if norm < 1e-9:
            return None
        ax, ay = ax / norm, ay / norm
        nx, ny = -ay, ax
        hx, hy = turn(here, -self.theta)  # my nearest slot, relative to me
        mx, my = -hx, -hy  # me, relative to that slot
        along = (j - k) * self.opts.spacing * self.factor * self._stretch + mx * ax + my * ay
        outside = 0.0
        c = centre(self.opts.shape, n, self.opts.spacing)
        if c is not None:
            # the shape's centre relative to my nearest slot, own frame (the min, slot 0,
            # is at my vector to it)
            cx, cy = turn(c, self.heading)
            sx, sy = self.to_min
            cx, cy = turn((sx + cx - here[0], sy + cy - here[1]), -self.theta)
            outside = -1.0 if cx * nx + cy * ny > 0 else 1.0
        return (ax, ay), (nx, ny), along, mx * nx + my * ny, outside

    def _across(self, rel: Vec) -> bool:
        """On a ring or a square: whether the straight way to ``rel`` (own frame) runs
        through the shape's inside while I am outside it, or out of it while I am inside.
        The robots on the shape are in the way, however near the other is by radio: a
        robot that takes it as parent can only wait, tied across the shape."""
        me = self._off(ZERO)
        if me is None:
            return False

        def off(t: float) -> float:  # how far outside the shape the point t of the way is
            return self._off((rel[0] * t, rel[1] * t)) or 0.0

        band = self.opts.spacing * self.factor / 2
        if me < -band:
            return off(1.0) > band
        return me > band and any(off(t) < -band for t in (0.25, 0.5, 0.75))

    @property
    def _shape_n(self) -> int:
        """Robots the shape has slots for: the count, or the path if it is longer."""
        return max(self.count, self.length)

    @property
    def _stretch(self) -> float:
        """Slots of the shape per hop of the path: on a spiral, a path shorter than the
        count spreads over the whole spiral of the count, as the line's path spreads over
        the whole segment from the min to the max. With a slot a hop, a short path drew
        the swarm's tree in round the min, and the path robots then had to push out
        through the crowd as the path grew (a 500-robot spiral jammed that way, its path
        robots tens of units short of their slots). A ring or a square closes once its
        path reaches round it, shutting in the robots still inside: they keep a slot a
        hop, and their path grows round the shape from the min."""
        if self.opts.shape == "spiral" and self.count > self.span >= 2:
            return (self.count - 1) / (self.span - 1)
        return 1.0

    def _shape_slot(self, k: int) -> Vec | None:
        """The slot of path place ``k`` relative to me, in the root's frame: my vector to
        the min plus the slot, turned by the heading the root gave the shape, and scaled by
        this round's factor (``trees.close_up``)."""
        if self.to_min is None or self.heading is None or self.count == 0:
            return None
        n = self._shape_n
        spacing = self.opts.spacing * self.factor
        r = min(max(0.0, k * self._stretch), float(n - 1))
        px, py = turn(slot_at(self.opts.shape, r, n, spacing), self.heading)
        return (self.to_min[0] + px, self.to_min[1] + py)

    def _end_point(self, pm: Message, end: float, pp: Vec) -> Vec:
        """The end ``end`` of the line (-1 the min, +1 the max) from me, as the path robot
        ``pm``, at ``pp``, knows it."""
        ex, ey = turn(pm.to_min if end < 0 else pm.to_max, -self.theta)
        return pp[0] + ex, pp[1] + ey

    @property
    def _body(self) -> float:
        """My body length, the unit of the lanes' lengths: they were measured on discs of
        radius 0.5, and the same lengths on a disc of radius 1 left no lane at all."""
        return 2.0 * self.hw.radius

    def _lane_room(self, lanes: float = 1.0) -> float:
        """How far off a wall must be for ``lanes`` lanes beside the line: the lanes, a
        disc and its clearance, and 0.3 body lengths to spare."""
        spare = 0.3 * self._body
        return lanes * self.opts.lane + self.hw.radius + self.p.avoidance.clearance + spare

    def _walled(self, n: Vec, across: float, rd: Readings, lanes: float = 1.0) -> tuple[bool, bool]:
        """Whether a sensed boundary leaves no room for a lane (``lanes`` lanes out) on the
        + and - sides of the line (``n`` its normal, ``across`` my offset from it)."""
        room = self._lane_room(lanes)
        plus = minus = False
        for seg in rd.walls:
            (ax, ay), (bx, by) = seg.a, seg.b
            for t in (0.0, 0.25, 0.5, 0.75, 1.0):
                c = across + (ax + (bx - ax) * t) * n[0] + (ay + (by - ay) * t) * n[1]
                plus = plus or 0 < c < room
                minus = minus or -room < c <= 0
        return plus, minus

    def _waiting_point(self, pp: Vec, nb: dict[int, Vec]) -> Vec:
        """Slots rule: a branch robot between its parent and the parent's successor in key
        order waits beside the middle of that edge, where it will be inserted."""
        pm = self.heard[self.parent][0]
        succ = nb.get(pm.fparent) if pm.on_path and pm.fparent != NONE else None
        bracketed = pm.succ_key is not None and pm.key < self.key < pm.succ_key
        if succ is not None and bracketed:
            return self._beside(pp, succ)
        th = self.theta
        if pm.on_path and th is not None and self.shaped:
            return self._shape_wait(pp, pm.dist, bracketed, nb)
        if pm.on_path and th is not None:
            # Out of sight of the robots I must get near, I still know from my parent where
            # the path runs: its successor is a spacing toward the max, and robots below
            # (above) my key lie toward the min (max). Without this, a robot that hears no
            # path robot to jump to, and is out of the reach of the one that would insert
            # it, waits beside its parent for ever.
            if bracketed and pm.to_max is not None and pm.length > pm.dist + 1:
                tx, ty = turn(pm.to_max, -th)
                f = 1.0 / (pm.length - 1 - pm.dist)
                return beside_gap(pp, (pp[0] + tx * f, pp[1] + ty * f), self.opts.beside)
            end = pm.to_min if self.key < pm.key else pm.to_max
            if not bracketed and end is not None and math.hypot(*end) > 1e-9:
                # a few units past my parent along the path, toward that end: near the
                # robots I must hear to jump on, and well within my parent's reach
                ex, ey = turn(end, -th)
                f = min(1.0, self.opts.seek / math.hypot(ex, ey))
                return (pp[0] + ex * f, pp[1] + ey * f)
        return self._beside_parent(pp, nb)

    def _shape_wait(self, pp: Vec, d: int, bracketed: bool, nb: dict[int, Vec]) -> Vec:
        """``_waiting_point`` on a shape: the path runs along the shape's slots, so my
        parent's successor is a slot on from my parent, and robots below (above) my key lie
        back (on) along the shape, not toward the min (max) in a straight line."""
        pm = self.heard[self.parent][0]
        here = self._shape_slot(d)
        if here is None:
            return self._beside_parent(pp, nb)
        if bracketed:
            nxt = self._shape_slot(d + 1)
            if nxt is None:
                return self._beside_parent(pp, nb)
            tx, ty = turn((nxt[0] - here[0], nxt[1] - here[1]), -self.theta)
            return self._beside(pp, (pp[0] + tx, pp[1] + ty))
        # a few slots on from my parent, toward the robots I must hear to jump on, and
        # beside the shape on my side of it, not in the way of the robots on it
        hops = max(1, round(self.opts.seek / (self.opts.spacing * self.factor * self._stretch)))
        f = d - hops if self.key < pm.key else d + hops
        a, b = self._shape_slot(f - 1), self._shape_slot(f + 1)
        if a is None or b is None or math.hypot(b[0] - a[0], b[1] - a[1]) < 1e-9:
            return self._beside_parent(pp, nb)
        ax, ay = turn((a[0] - here[0], a[1] - here[1]), -self.theta)
        bx, by = turn((b[0] - here[0], b[1] - here[1]), -self.theta)
        return self._beside((pp[0] + ax, pp[1] + ay), (pp[0] + bx, pp[1] + by))

    def _beside(self, a: Vec, b: Vec) -> Vec:
        """``beside_gap``, but on a ring or a square on my side of the shape, not of the
        edge: outside a corner of a square, the edges of the next side have me on their
        inner side, and a waiting point beside them fell inside the square, across it from
        me. Off the shape by less than half a spacing, the edge's side."""
        found = self._side_and_centre()
        if found is None:
            return beside_gap(a, b, self.opts.beside)
        side, c = found  # outside: away from the centre; inside: toward it
        return beside_gap(a, b, self.opts.beside, c, toward=side < 0)

    def _off(self, rel: Vec) -> float | None:
        """How far outside a ring or a square the point ``rel`` (own frame) lies, negative
        inside; None on other shapes or before I know where the shape is."""
        shape = self.opts.shape
        if not closed(shape) or self.theta is None or self.to_min is None:
            return None
        if self.heading is None or self.count == 0:
            return None
        wx, wy = turn(rel, self.theta)
        mx, my = self.to_min
        sp = self.opts.spacing * self.factor
        return outside(shape, self._shape_n, sp, turn((wx - mx, wy - my), -self.heading))

    def _side_and_centre(self) -> tuple[float, Vec] | None:
        """On a ring or a square: 1.0 if I am outside it, -1.0 inside, and its centre in my
        own frame; None on it (within half a spacing), on other shapes, or not yet known."""
        off = self._off(ZERO)
        sp = self.opts.spacing * self.factor
        c = centre(self.opts.shape, self._shape_n, sp)
        if off is None or c is None or abs(off) <= sp / 2:
            return None
        cx, cy = turn(c, self.heading)
        mx, my = self.to_min
        return (1.0 if off > 0 else -1.0), turn((mx + cx, my + cy), -self.theta)

    def _beside_parent(self, pp: Vec, nb: dict[int, Vec]) -> Vec:
        """A branch robot waits beside its parent, off the local line of the path, so that
        path robots do not have to pass it; without that line, short of the parent."""
        pm = self.heard[self.parent][0]
        ends = [nb.get(pm.parent), nb.get(pm.fparent)] if pm.on_path else []
        if len(ends) == 2 and ends[0] is not None and ends[1] is not None:
            (ax, ay), (bx, by) = ends
            lx, ly = bx - ax, by - ay
            norm = math.hypot(lx, ly)
            if norm > 1e-9:
                nx, ny = -ly / norm, lx / norm
                if nx * -pp[0] + ny * -pp[1] < 0:  # stay on the side I am on
                    nx, ny = -nx, -ny
                off = self.opts.beside
                return pp[0] + nx * off, pp[1] + ny * off
        d = math.hypot(*pp)
        stop = 2 * self.hw.radius + self.p.avoidance.clearance + self.opts.standoff_extra
        if d <= stop:
            return (0.0, 0.0)
        return pp[0] / d * (d - stop), pp[1] / d * (d - stop)

    def _slot_goal(self) -> Vec | None:
        """My slot on the min-max segment, if I know my rank, the length and both ends; on
        a shape, my rank's slot of the shape, if I know the count and the heading too."""
        n, k = self.length, self.dist
        if self.theta is None:
            return None
        if self.shaped:
            here = self._shape_slot(k) if k > 0 else None
            if here is None:
                return None
            gx, gy = turn(here, -self.theta)
        else:
            if self.to_min is None or self.to_max is None:
                return None
            if n < 3 or not 0 < k < n - 1:
                return None
            gx, gy = turn(slot(self.to_min, self.to_max, k, n), -self.theta)
        # A slot does not move once the path is sorted, but its estimate carries the
        # sensing noise of the hops it was chained over: a change of more than
        # ``goal_jump`` is news and is taken at once; a smaller one is averaged over
        # rounds, and within ``deadband`` of it I hold still, rather than jitter forever.
        est = self._goal_est
        p = self.p
        noisy = p.hardware.noise > 0
        if noisy and est is not None and math.hypot(*est) < p.sorting.goal_jump:
            return self._noisy_goal(gx, gy)
        if est is None or math.hypot(gx - est[0], gy - est[1]) > p.sorting.goal_jump:
            est = (gx, gy)
        else:
            a = p.sorting.goal_smoothing
            est = (est[0] + a * (gx - est[0]), est[1] + a * (gy - est[1]))
        self._goal_est = est
        if noisy:
            self._hold_n = 1
            return self._in_band(est)
        if math.hypot(*est) < p.sorting.deadband:
            return ZERO
        return est

    def _noisy_goal(self, gx: float, gy: float) -> Vec:
        """``_slot_goal`` near my slot, for a robot whose sensor is noisy (its datasheet's
        ``noise``); farther than ``goal_jump`` it goes as without noise.

        Chained over a hundred hops, a slot estimate scatters by several times the
        sensor's noise, round after round, and a fixed gain and dead band let it walk the
        robot about for ever (square-190 at a noise of 0.03 never held still). Near it, my
        slot is the mean of the readings since the last news (up to ``NOISY_MEAN`` of
        them); news is a reading further off than ``goal_jump`` and ``NOISY_NEWS`` times
        the scatter the readings have there (but never more than twice ``goal_jump``, or a
        slot that moves steadily would drag a lagging mean, and the scatter, up without
        end: spiral-100 at a noise of 0.02)."""
        p = self.p.sorting
        est, n, v = self._goal_est, self._hold_n, self._scatter
        dx, dy = gx - est[0], gy - est[1]
        e2 = dx * dx + dy * dy
        news = min(2 * p.goal_jump, max(p.goal_jump, NOISY_NEWS * math.sqrt(v)))
        if e2 > news * news:
            est, n = (gx, gy), 1
        else:
            v += SCATTER_GAIN * (e2 - v)
            n = min(n + 1, NOISY_MEAN)
            est = (est[0] + dx / n, est[1] + dy / n)
        self._goal_est, self._hold_n, self._scatter = est, n, v
        return self._in_band(est)

    def _in_band(self, est: Vec) -> Vec:
        """A noisy robot holds still while its slot's mean is within the dead band plus
        ``NOISY_BAND`` of its standard errors (at most ``NOISY_WIDEST``), and near it steps
        only back within that band, not to a mean that scatters."""
        p = self.p.sorting
        band = p.deadband + min(NOISY_WIDEST, NOISY_BAND * math.sqrt(self._scatter / self._hold_n))
        d = math.hypot(*est)
        if d < band:
            return ZERO
        if d < p.goal_jump:
            return (est[0] * (d - band) / d, est[1] * (d - band) / d)
        return est

    def _toward(self, sn: int, rd: Readings) -> Vec:
        rel = rd.neighbours.get(sn) if sn != NONE else None
        if rel is None:
            return (0.0, 0.0)
        d = math.hypot(*rel)
        return (rel[0] / d * self.hw.speed, rel[1] / d * self.hw.speed) if d > 1e-9 else (0.0, 0.0)


def _behind_wall(to: Vec, rd: Readings, reach: float) -> bool:
    """Whether a sensed boundary lies across the straight way ``to`` a neighbour."""
    return bool(rd.walls) and ray_hits_wall(to, rd, BEHIND, reach)
