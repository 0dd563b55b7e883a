"""The feedback tree and what a robot knows of the path beyond its sensors (SPEC §4.2): the
convergecast of subtree maxima that puts a robot on the main path, and, under the ``slots``
rule, its turn into the root's frame and its rank, the path's length and both ends, read
along the tree from the messages it heard."""

from __future__ import annotations

import math

from controllers.messages import NONE, Key, Message
from controllers.readings import Readings
from controllers.shapes import loose, slot_point
from controllers.slots import ZERO, theta_from, turn

COUNT_SETTLE = 10  # rounds the root's subtree size stands still before it is the count
COUNT_DROP = 100  # rounds it stands still before a smaller size is the count
COUNT_RISE = 3  # and rounds per robot before a larger size replaces a count already taken
CLOSE_HOLD = 20  # rounds a whole path stays loose: the last robot in makes room for itself
CLOSE_PACE = 0.5  # of a robot's speed: how fast the outermost slot moves as a shape closes
STRAY = 2.0  # a path robot farther than this from its slot holds a spiral's closing up
STRAY_WORD = 40  # rounds the word of a stray lives as it is passed up the path
STRAY_STUCK = 60  # rounds a stray gets no nearer its slot before it stops holding it up
CLOSE_PATIENCE = 600  # rounds in a row the closing waits for strays before it goes on


def _settle(size: int, count: int) -> int:
    """Rounds the root's size stands still before it is taken as the count."""
    if count == 0:
        return COUNT_SETTLE
    if size > count:
        return COUNT_SETTLE + COUNT_RISE * size
    return COUNT_DROP


def onward(closing: int) -> int:
    """The closing count a round on, from a count heard (or kept) a round ago: 0 stays 0
    (the path is not whole), and ``CLOSE_HOLD`` stays put, since the root holds the count
    there while it waits for strays. Were it counted on, a robot ``j`` jumps down the
    chain would count ``j`` rounds past the hold, and the outer arms closed while the
    root waited: their slots swept in across the inner arms' (spiral-500 ended with 19
    robots shut outside the spiral)."""
    return closing if closing in (0, CLOSE_HOLD) else closing + 1


class Trees:
    """Mixed into ``SortingController`` (``controller.py``), whose state it reads and writes."""

    def _feedback(self, msgs: dict[int, Message]) -> None:
        """Continuous convergecast of subtree maxima; on path iff the max is below me."""
        self.children = [
            sn for sn, m in msgs.items() if m.parent == self.sn and m.root == self.root
        ]
        best = self.key
        for c in self.children:
            if msgs[c].sub_max > best:
                best = msgs[c].sub_max
        below = self._grandchildren(msgs) if self.shaped else {}
        for b in below.values():
            if b > best:
                best = b
        self.sub_max = best
        if self.parent == NONE:
            self.gmax = self.sub_max
            self.dist = 0
        else:
            pm = msgs.get(self.parent)
            if pm is not None:
                self.gmax = max(pm.gmax, self.sub_max)
                self.dist = pm.dist + 1
        self.on_path = self.sub_max == self.gmax
        if self.shaped:
            self._count(msgs)
        self.fparent = NONE
        if self.on_path and self.key != self.gmax:
            for c in self.children:
                if msgs[c].sub_max == self.gmax or below.get(c) == self.gmax:
                    self.fparent = c
                    break

    def _grandchildren(self, msgs: dict[int, Message]) -> dict[int, Key]:
        """The largest subtree maximum below each child, from the robots heard this round
        that name the child as parent. When my path child takes its sibling as parent (an
        insertion), the sibling's word that the max is below it is a round behind: without
        this, I left the path for that round, and so did every robot above me, a round
        later each, and their own insertions failed (7 in 8 at 250 robots). Used on a
        shape only, where the path's growth is what a large swarm waits for (on the line
        it sped up insertions that hang the path across an obstacle, ``_handshake``)."""
        kids = set(self.children)
        out: dict[int, Key] = {}
        now = self.round
        for sn, m in msgs.items():
            if m.parent in kids and m.root == self.root and self.heard[sn][1] == now:
                b = out.get(m.parent)
                if b is None or m.sub_max > b:
                    out[m.parent] = m.sub_max
        return out

    def _count(self, msgs: dict[int, Message]) -> None:
        """Robots in the tree: a convergecast of subtree sizes, which the root takes as the
        count once its own size has stood still for ``COUNT_SETTLE`` rounds (while a robot
        changes parent, the old and the new parent may both count it, or neither), and
        which every robot copies from its parent. Alongside it, the word of strays (path
        robots more than ``STRAY`` from their slots, which a spiral waits for): a stray
        says ``STRAY_WORD``, and every robot passes on the freshest word it heard this
        round from its children and from the path robots farther down the path, a round
        older. Summed up the tree, a count of strays took a round a hop each way: from
        the far end of a 500-robot path, 500 rounds, so the root waited out its patience
        on strays long since in their slots. A path robot hears robots several hops down
        the chain and several arms out across a spiral, and a word that ages dies out
        in ``STRAY_WORD`` rounds once no robot is a stray."""
        size = 1 + sum(msgs[c].size for c in self.children)
        est = self._goal_est
        far = est is None or (math.hypot(*est) > STRAY and self._stray_wait < STRAY_STUCK)
        stray = self.on_path and self.parent != NONE and far
        word = STRAY_WORD if stray else 0
        now, root, dist, on = self.round, self.root, self.dist, self.on_path
        for sn, m in msgs.items():
            heard_now = m.stray_word > word and m.root == root and self.heard[sn][1] == now
            below = m.parent == self.sn or (on and m.on_path and m.dist > dist)
            if heard_now and below:
                word = m.stray_word - 1
        self.stray_word = word
        if size != self.size:
            self.size, self._size_since = size, self.round
        if self.parent == NONE:
            # a size that stood still long enough is the count: soon if it is the first,
            # late if it is less, as a robot on its way from one parent to another can be
            # missing from both for a while, and a count too low would close a spiral
            # before its last robots are in; and late if it is more than a count taken,
            # in proportion to it, since a robot that moves up its chain is counted by
            # its new ancestors before its old ones, hop by hop, drop it (ring-130 on a
            # bus that drops a quarter and delays a round counted 192 for 150 rounds)
            settle = _settle(self.size, self.count)
            if self.round - self._size_since >= settle:
                self.count = self.size
        else:
            pm = msgs.get(self.parent)
            if pm is not None and pm.count > 0:
                self.count = pm.count
                if pm.heading is not None:
                    self.heading = pm.heading

    def _fresh(self, sn: int) -> Message | None:
        """The message ``sn`` sent lately, in my epoch and under my root, or None."""
        return self._fresh_msgs().get(sn)

    def _fresh_msgs(self) -> dict[int, Message]:
        """Every message heard lately in my epoch and under my root, by sender.

        Asked dozens of times a round along the tree, so built once per (round, epoch,
        root); ``heard`` changes only at the start of a round."""
        now = (self.round, self.epoch, self.root)
        if self._fresh_for != now:
            self._fresh_for = now
            horizon = self.round - self.opts.fresh_rounds
            epoch, root = self.epoch, self.root
            self._fresh_table = {
                s: m
                for s, (m, t) in self.heard.items()
                if t >= horizon and m.epoch == epoch and m.root == root
            }
        return self._fresh_table

    def _ancestors(self, x: int) -> set[int]:
        """The robots above ``x`` (a robot's parent) as far as the messages I heard lately
        tell, ``x`` included."""
        out: set[int] = set()
        fresh = self._fresh_msgs()
        while x != NONE and x not in out:
            out.add(x)
            if x == self.sn:
                break  # I know my own parent better than any message does
            n = fresh.get(x)
            if n is None:
                break
            x = n.parent
        return out

    def _align(self, msgs: dict[int, Message], rd: Readings) -> None:
        """Learn my turn into the root's frame from neighbours' probes of me, and probe a
        neighbour in turn (first those without a theta). A probe was measured when its
        message was sent, so it pairs with my reading of the prober from the round before;
        during the election nobody moves, and later only pairs that barely changed count.
        Each pair gives a sample; theta is their circular mean weighted by the squared
        distance to the prober, as a bearing to a far robot is the least noisy."""
        if self._theta_root != self.root:
            self.theta, self._theta_root, self._theta_sum = None, self.root, (0.0, 0.0)
        if self.key == self.root:
            self.theta = 0.0
        else:
            for sn in sorted(msgs):
                m = msgs[sn]
                if (
                    m.probe_to != self.sn
                    or m.theta is None
                    or m.probe_at is None
                    or m.root != self.root
                    or self.heard[sn][1] != self.round
                ):
                    continue
                before = self._last_nb.get(sn)
                now = rd.neighbours.get(sn)
                if before is None or now is None:
                    continue
                still = not (self.go or m.go) or math.dist(before, now) < self.opts.still
                if not still:
                    continue
                sample = theta_from(before, m.probe_at, m.theta)
                if sample is None:
                    continue
                w = before[0] ** 2 + before[1] ** 2
                c, s = self._theta_sum
                self._theta_sum = (c + w * math.cos(sample), s + w * math.sin(sample))
                self.theta = math.atan2(self._theta_sum[1], self._theta_sum[0])
        self.probe_to, self.probe_at = NONE, None
        if self.theta is not None:
            near = [sn for sn, m in msgs.items() if m.root == self.root and sn in rd.neighbours]
            want = sorted(sn for sn in near if msgs[sn].theta is None) or sorted(near)
            if want:
                self.probe_to = want[self.round % len(want)]
                self.probe_at = rd.neighbours[self.probe_to]
        self._last_nb = dict(rd.neighbours)

    def _walk(self, first: int, down: bool, rd: Readings) -> tuple[Message, int, Key] | None:
        """The farthest robot I sense along the tree from ``first`` (my parent, or my path
        successor with ``down``), following the parent (successor) pointers of the
        messages I heard, its hop count from me, and the largest key on the way: rank,
        length and the vectors to the ends then travel many hops a round, not one, and
        cross fewer noisy hops."""
        nb = rd.neighbours
        fresh = self._fresh_msgs()
        m = fresh.get(first)
        if m is None or first not in nb:
            return None
        hops, seen, top = 1, {self.sn, first}, m.key
        while True:
            nxt = m.fparent if down else m.parent
            if nxt == NONE or nxt in seen or nxt not in nb:
                return m, hops, top
            n = fresh.get(nxt)
            if n is None or not n.go or (down and not n.on_path):
                return m, hops, top
            seen.add(nxt)
            m, hops, top = n, hops + 1, max(top, n.key)

    def _chain(self, msgs: dict[int, Message], rd: Readings) -> None:
        """Rank, path length and vectors to both ends in the root's frame, from the
        farthest robots I sense up and down the tree. Unknown (None / 0) where the chain
        is cut."""
        nb = rd.neighbours
        self._off_path = 0 if self.on_path else self._off_path + 1
        fm = self._fresh(self.fparent) if self.fparent != NONE else None
        self.succ_key = fm.key if fm is not None else None
        th = self.theta
        self.to_min = None
        # a round without word from up the tree keeps my count of rounds going
        closing = onward(self.closing)
        self.top = self.key
        if self.parent == NONE:
            self.to_min = ZERO
        else:
            up = self._walk(self.parent, False, rd)
            if up is not None:
                a, hops, top = up
                closing = onward(a.closing)  # its word is a round old
                if self.shaped and self.on_path:
                    self.top = max(self.key, top, a.top if a.top is not None else top)
                self.dist = a.dist + hops
                if a.to_min is not None and th is not None:
                    ex, ey = turn(nb[a.sn], th)
                    self.to_min = (ex + a.to_min[0], ey + a.to_min[1])
        if self.shaped and self.to_min is not None and th is not None:
            self.last_min = turn(self.to_min, -th)
        self.to_max, self.length = None, 0
        if self.key == self.gmax:
            self.to_max, self.length = ZERO, self.dist + 1
        elif self.on_path and fm is not None and fm.parent == self.sn:
            down = self._walk(self.fparent, True, rd)
            if down is not None:
                z, _, _ = down
                self.length = z.length
                if z.to_max is not None and th is not None:
                    ex, ey = turn(nb[z.sn], th)
                    self.to_max = (ex + z.to_max[0], ey + z.to_max[1])
        # the length the path last had, for a spiral's stretch (``motion._stretch``): a
        # path robot's own, kept through a round its chain is cut (with a slot a hop for
        # that round, it turned back toward the min), a branch robot's its parent's
        if self.shaped and self.length > 0:
            self.span = self.length
        elif self.shaped and not self.on_path and self.parent != NONE:
            pm = self._fresh(self.parent)
            if pm is not None and pm.on_path and pm.length > 0:
                self.span = pm.length
        if self.shaped and self.parent == NONE and self.heading is None:
            # the shape reaches out toward where the max is when motion starts; the max
            # holds still until it hears this heading, so it is where it was placed. A
            # root elected after a fault keeps the heading of the shape the swarm has
            # been building (in my frame, which is the root's now)
            tm = self.to_max
            if self.kept_heading is not None:
                self.heading = self.kept_heading
            elif tm is not None and math.hypot(*tm) > 1e-9:
                self.heading = math.atan2(tm[1], tm[0])
        if self.shaped:
            self._nearing()
            if self.parent == NONE:
                whole = 0 < self.count <= self.length
                # a spiral closes round the robots in it: while some are still far from
                # their slots (``_count``), it does not start to close, for up to
                # ``CLOSE_PATIENCE`` rounds
                wait = (
                    self.stray_word > 0
                    and self.closing == CLOSE_HOLD
                    and self._close_wait < CLOSE_PATIENCE
                )
                self._close_wait = self._close_wait + 1 if whole and wait else 0
                closing = (self.closing if wait else self.closing + 1) if whole else 0
            self.closing = closing
            self.factor = self.close_up(closing)

    def _nearing(self) -> None:
        """Count the rounds I, on the path, get no nearer my slot (``_stray_wait``): a
        stray holds the closing up only while it still comes nearer, not for a fixed
        patience. On spiral-1000 seed 9 the path was whole at round 2,248 with its robots
        66 from their loose slots (the median), still on their way; the root's 200 rounds
        ran out and the spiral closed round them, and 387 inversions were left at round
        5,000. A stray that is stuck stops holding it up after ``STRAY_STUCK`` rounds. The
        count starts again when my slot moves (my rank changes, or the slot jumps)."""
        est = self._goal_est
        if not self.on_path or est is None:
            self._stray_best, self._stray_last, self._stray_wait = math.inf, math.inf, 0
            return
        d = math.hypot(*est)
        moved = self.dist != self._stray_rank or d - self._stray_last > 2 * self.hw.speed
        if moved or d < self._stray_best - self.opts.lane_progress:
            self._stray_best, self._stray_wait, self._stray_rank = d, 0, self.dist
        else:
            self._stray_wait += 1
        self._stray_last = d

    def close_up(self, closing: int) -> float:
        """The factor on the shape's spacing, ``closing`` rounds after the root learnt the
        path holds every robot: ``shapes.LOOSE`` before and for ``CLOSE_HOLD`` rounds
        more (an insertion moves every robot beyond it one loose slot on), then down to 1
        at a pace that moves the outermost slot at ``CLOSE_PACE`` of a robot's speed. The
        root counts the rounds and the count travels down the tree with the vector to the
        min, so the shape closes up from the inside out: a robot starts a little after the
        robots inside it, never before, and cannot shut one of them out of its slot."""
        top = loose(self.opts.shape)
        if top == 1.0 or closing == 0:
            return top
        n = self.count
        out = math.hypot(*slot_point(self.opts.shape, n - 1, n, self.opts.spacing))
        rate = CLOSE_PACE * self.hw.speed / max(out, 1e-9)
        return max(1.0, top - max(0, closing - CLOSE_HOLD) * rate)
