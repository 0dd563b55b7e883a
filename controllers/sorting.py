"""Zhou et al.'s topological sorting, as it runs on one robot (SPEC §4).

The controller is built from its own serial number, value and parameters, and is called
with only its inbox and its own sensor readings. Everything else it knows, it was told.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from controllers.connectivity import Kept
from controllers.messages import (
    ANCESTOR_OPS,
    DELETE,
    INSERT,
    JUMP,
    NAV_MAX,
    NAV_MIN,
    NONE,
    SIBLING_OPS,
    Key,
    Message,
)
from controllers.params import RobotParams
from controllers.readings import Readings, Vec
from controllers.slots import ZERO, beside_gap, slot, theta_from, turn

GO_HOLD = 4  # rounds a robot holds still after its tree goes (covers a bus delay of 3)
TUG_SLACK = 3.0  # a tugged robot gives its tugger this much room inside the safe link


@dataclass(frozen=True, slots=True)
class Decision:
    message: Message
    goal_step: Vec  # where the sorting rule wants to go this round, own frame, <= speed
    # tree neighbours (own frame, slack for a position last heard some rounds ago) that the
    # step must stay in range of
    keep: tuple[Kept, ...]
    keep_ids: tuple[int, ...] = ()  # the serial number of each kept neighbour


@dataclass(slots=True)
class _Request:
    target: int
    op: int
    rid: int
    since: int


@dataclass(slots=True)
class _Accepted:
    child: int
    rid: int
    since: int


class SortingController:
    def __init__(
        self, sn: int, value: float, params: RobotParams, rng: np.random.Generator
    ) -> None:
        self.sn = sn
        self.key: Key = (float(value), sn)
        self.p = params
        self.hw = params.hardware  # the body and radio
        self.opts = params.sorting  # the rule's own parameters
        self.rng = rng
        self.round = 0
        self.heard: dict[int, tuple[Message, int]] = {}
        # where each comm neighbour was when last heard (own frame, moved with my own
        # steps since) and that round: a lost message hides its sender for a round or two
        self._seen: dict[int, tuple[float, float, int]] = {}
        self.age: dict[int, int] = {}
        # election / primary tree
        self.root: Key = self.key
        self.dist = 0
        self.parent = NONE
        self.stable = 0
        self.complete = False
        self.go = False
        # feedback tree
        self.children: list[int] = []
        self.sub_max: Key = self.key
        self.gmax: Key = self.key
        self.on_path = False
        self.fparent = NONE
        # handshake
        self.request: _Request | None = None
        self.accepted: _Accepted | None = None
        self.quiet_until = 0
        self.switches = 0
        self.approach = NONE  # wanted partner of an operation, out of reach: go nearer
        # fault recovery
        self.epoch = 0
        self.seq = 0
        self.stale = False
        self.lagging = False  # a neighbour is still in an older epoch
        self._fresh_seq = 0
        self._fresh_round = 0
        self._hold = 0  # after a restart, choose no parent before this round
        # slots rule: what I know of the path beyond my sensors, passed along it
        self.slots = self.opts.rule == "slots"
        self.theta: float | None = None  # turn from my frame into the root's
        self._theta_root: Key = self.key  # the root that theta refers to
        self._theta_sum = (0.0, 0.0)  # weighted sum of theta samples, as a vector
        self._last_nb: dict[int, Vec] = {}  # last round's readings: the time of a probe
        self.probe_to = NONE
        self.probe_at: Vec | None = None
        self.succ_key: Key | None = None
        self.to_min: Vec | None = None
        self.to_max: Vec | None = None
        self.length = 0
        self._goal_est: Vec | None = None  # my slot, filtered over rounds (own frame)
        self._lane_best = math.inf  # nearest I have come to my slot lately
        self._lane_wait = 0  # rounds without getting nearer
        self._lane_rounds = 0  # rounds left in the lane beside the line
        self._lane_side = 0.0
        self._off_path = 0  # rounds in a row off the main path
        self._accepted_at = -100  # round I last accepted a request
        self.held_by = NONE  # the tree neighbour whose edge cut my last step (tug)
        self._tuggers: list[int] = []  # tree neighbours that told me I hold them back
        self._keep_ids: tuple[int, ...] = ()
        self._go_round: int | None = None  # the round I joined a tree that goes
        # experimental line-of-sight rule: on, and rounds an operation has been held up by it
        self._sight = self.opts.line_of_sight
        self._sight_wait = 0

    # ------------------------------------------------------------------ round
    @property
    def anchored(self) -> bool:
        """The min and the max hold still once the tree is built (SPEC §4.3): a stretched
        edge to them is for the other end to shrink."""
        return self.go and (self.parent == NONE or self.key == self.gmax)

    def moved(self, step: Vec, held_by: int = NONE) -> Message:
        """My own commanded step this round, and the message that goes out after it.

        Remembered neighbours shift the other way. My vectors to the ends are corrected by
        the step too: a receiver adds them to where it senses me next round, after this
        step, so the chain along the path is exact instead of one round behind per hop.
        """
        self.held_by = held_by if self.slots else NONE
        sx, sy = step
        if sx == 0.0 and sy == 0.0:
            return self._message()
        self._seen = {sn: (x - sx, y - sy, t) for sn, (x, y, t) in self._seen.items()}
        if self._goal_est is not None:
            self._goal_est = (self._goal_est[0] - sx, self._goal_est[1] - sy)
        if self.slots and self.theta is not None:
            wx, wy = turn(step, self.theta)
            if self.to_min is not None:
                self.to_min = (self.to_min[0] - wx, self.to_min[1] - wy)
            if self.to_max is not None:
                self.to_max = (self.to_max[0] - wx, self.to_max[1] - wy)
        return self._message()

    def _recall(self, readings: Readings) -> Readings:
        """This round's comm neighbours, plus those heard within ``neighbour_memory`` rounds
        at their last known place; ``age`` says how old each position is."""
        now = self.round
        seen = self._seen
        for sn, (x, y) in readings.neighbours.items():
            seen[sn] = (x, y, now)
        horizon = now - self.opts.neighbour_memory
        self._seen = seen = {sn: v for sn, v in seen.items() if v[2] >= horizon}
        self.age = {sn: now - v[2] for sn, v in seen.items()}
        if len(seen) == len(readings.neighbours):
            return readings
        nb = {sn: (v[0], v[1]) for sn, v in seen.items()}
        return Readings(nb, readings.discs, readings.walls)

    def step(self, inbox: list[Message], readings: Readings) -> Decision:
        self.round += 1
        self.aim = ZERO  # where I am heading this round, own frame, not cut to one step
        readings = self._recall(readings)
        for m in inbox:
            self.heard[m.sn] = (m, self.round)
        if self.round % 4 == 0:  # forgetting need not be exact to the round
            horizon = self.round - self.opts.neighbour_timeout
            self.heard = {sn: mt for sn, mt in self.heard.items() if mt[1] >= horizon}
        newest = max((m.epoch for m, _ in self.heard.values()), default=self.epoch)
        if newest > self.epoch:
            self._restart(newest)
        msgs = {sn: m for sn, (m, _) in self.heard.items() if m.epoch == self.epoch}
        self.lagging = len(msgs) < len(self.heard)

        if self.slots:
            self._align(msgs, readings)
            now = self.round
            self._tuggers = [
                sn
                for sn, (m, t) in self.heard.items()
                if m.tug == self.sn and t >= now - 1 and m.epoch == self.epoch
            ]
        if not self.go:
            self._elect(msgs, readings)
        if self.go:
            self._feedback(msgs)
            self._freshness(msgs, readings)
        if self.go and self._go_round is None:
            self._go_round = self.round
        if self.go:
            self._handshake(msgs, readings)
            self._feedback(msgs)
            if self.slots:
                self._chain(msgs, readings)
            goal, keep = self._motion(readings)
        else:
            goal, keep, self._keep_ids = self._toward(self.approach, readings), (), ()
        return Decision(self._message(), goal, keep, self._keep_ids)

    # ---------------------------------------------------------- fault recovery
    def _restart(self, epoch: int) -> None:
        """Forget the tree and join (or start) the election of ``epoch``."""
        self.epoch = epoch
        self.root, self.dist, self.parent = self.key, 0, NONE
        self.stable, self.complete, self.go = 0, False, False
        self._go_round = None
        self.children = []
        self.sub_max = self.gmax = self.key
        self.on_path, self.fparent = False, NONE
        self.request = self.accepted = None
        self.approach = NONE
        self._sight, self._sight_wait = self.opts.line_of_sight, 0
        self.seq = self._fresh_seq = 0
        self.stale = False
        self._fresh_round = self.round
        # I may still be coasting from my last step: a parent chosen now could end up just
        # beyond range, so wait until I have stood still
        self._hold = self.round + 2

    def _freshness(self, msgs: dict[int, Message], rd: Readings) -> None:
        """Only the live root advances ``seq``; a robot whose seq stands still is cut off.

        Every robot copies its parent's seq as it hears it, lower or higher: a new parent
        deeper in the tree carries an older seq, and that is no sign of being cut off.
        A cut-off robot adopts a live neighbour whose seq is ahead of its own by more than
        ``seq_margin``. Its own descendants cannot be that far ahead (their seq is copied
        from it, a few rounds late at most), so adoption never closes a cycle. A robot cut
        off for long with nobody live in reach (the min is gone) starts a new election.
        """
        if self.parent == NONE:
            self.seq += 1
        else:
            pm = msgs.get(self.parent)
            if pm is not None:
                self.seq = self._newest_seq(pm)
        if self.seq != self._fresh_seq:
            self._fresh_seq, self._fresh_round = self.seq, self.round
        silent = self.round - self._fresh_round
        self.stale = silent > self.opts.stale_rounds
        if not self.stale:
            return
        live = [
            m
            for m in msgs.values()
            if m.go
            and not m.stale
            and m.root == self.root
            and m.seq > self.seq + self.opts.seq_margin
            and self.sn not in self._ancestors(m.parent)  # one that just joined me is below
        ]
        near = [
            (math.hypot(*rd.neighbours[m.sn]), m.sn, m) for m in live if self._in_reach(m.sn, rd)
        ]
        if near:
            _, _, m = min(near)
            self._attach(m)
            self.switches += 1
        elif silent > self.opts.stale_rounds + self.opts.neighbour_timeout:
            self._restart(self.epoch + 1)

    def _newest_seq(self, pm: Message) -> int:
        """My parent's seq, or newer: the largest seq among my ancestors whose messages I
        heard lately. Copied one hop per delivered message, the root's count can stand
        still for rounds deep down a long path on a lossy bus; read off the farthest
        ancestor I hear, it does not, while a subtree cut from the root still freezes
        (its walk ends at the robot that is gone)."""
        best = pm.seq
        seen = {self.sn, pm.sn}
        x = pm.parent
        while x != NONE and x not in seen:
            seen.add(x)
            m = self._fresh(x)
            if m is None:
                break
            best = max(best, m.seq)
            x = m.parent
        return best

    def _attach(self, m: Message) -> None:
        self.parent, self.root, self.dist = m.sn, m.root, m.dist + 1
        self.seq = self._fresh_seq = m.seq
        self._fresh_round = self.round
        self.stale = False
        self.go = True
        self.request = self.accepted = None
        self.approach = NONE
        self._sight = self.opts.line_of_sight
        self.quiet_until = self.round + 2

    def _join(self, msgs: dict[int, Message], rd: Readings) -> bool:
        """A robot that arrives after the election (all its neighbours already go) attaches
        to the nearest live one; if it is smaller than their root, it calls a new election."""
        if not msgs or not all(m.go for m in msgs.values()) or self.lagging:
            return False
        if any(self.key < m.root for m in msgs.values()):
            self._restart(self.epoch + 1)
            return True
        live = [m for m in msgs.values() if not m.stale]
        near = sorted(
            (math.hypot(*rd.neighbours[m.sn]), m.sn) for m in live if m.sn in rd.neighbours
        )
        self.approach = NONE
        for _, sn in near:
            if self._in_reach(sn, rd):
                self._attach(msgs[sn])
                return True
        if near:
            self.approach = near[0][1]  # out of reach: go nearer first
        return True

    def _toward(self, sn: int, rd: Readings) -> Vec:
        rel = rd.neighbours.get(sn) if sn != NONE else None
        if rel is None:
            return (0.0, 0.0)
        d = math.hypot(*rel)
        return (rel[0] / d * self.hw.speed, rel[1] / d * self.hw.speed) if d > 1e-9 else (0.0, 0.0)

    # --------------------------------------------------------------- election
    def _elect(self, msgs: dict[int, Message], rd: Readings) -> None:
        pm = msgs.get(self.parent) if self.parent != NONE else None
        if pm is not None and pm.go and pm.root == self.root:
            self.go = True
            return
        if pm is None and self._join(msgs, rd):
            return
        if self.round < self._hold:
            return
        best = (self.key, 0, NONE)
        for sn, m in msgs.items():
            if m.go and sn != self.parent:
                continue  # a moving tree's hop counts are no longer BFS distances
            if sn not in rd.neighbours and sn != self.parent:
                # heard a while ago, out of range now (a re-election after moving); my own
                # parent stays until the neighbour timeout, as a lost message or two must
                # not split the tree
                continue
            cand = (m.root, m.dist + 1, sn)
            if cand < best:
                best = cand
        if best != (self.root, self.dist, self.parent):
            self.root, self.dist, self.parent = best
            self.stable = 0
        else:
            self.stable += 1
        self.children = [
            sn for sn, m in msgs.items() if m.parent == self.sn and m.root == self.root
        ]
        agree = not self.lagging and all(m.root == self.root for m in msgs.values())
        self.sub_max = max([self.key, *(msgs[c].sub_max for c in self.children)])
        self.complete = (
            agree
            and (self.theta is not None or not self.slots)  # slots: frames aligned first
            and self.stable >= self.opts.settle_rounds
            and all(msgs[c].complete for c in self.children)
        )
        if self.parent == NONE and self.complete and msgs:
            self.go = True
            self.gmax = self.sub_max

    # ---------------------------------------------------------- feedback tree
    def _feedback(self, msgs: dict[int, Message]) -> None:
        """Continuous convergecast of subtree maxima; on path iff the max is below me."""
        self.children = [
            sn for sn, m in msgs.items() if m.parent == self.sn and m.root == self.root
        ]
        best = self.key
        for c in self.children:
            if msgs[c].sub_max > best:
                best = msgs[c].sub_max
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
        self.fparent = NONE
        if self.on_path and self.key != self.gmax:
            for c in self.children:
                if msgs[c].sub_max == self.gmax:
                    self.fparent = c
                    break

    # ------------------------------------------------------------ slots rule
    def _fresh(self, sn: int) -> Message | None:
        got = self.heard.get(sn)
        if got is None or got[1] < self.round - self.opts.fresh_rounds:
            return None
        m = got[0]
        return m if m.epoch == self.epoch and m.root == self.root else None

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

    def _walk(self, first: int, down: bool, rd: Readings) -> tuple[Message, int] | None:
        """The farthest robot I sense along the tree from ``first`` (my parent, or my path
        successor with ``down``), following the parent (successor) pointers of the
        messages I heard, and its hop count from me: rank, length and the vectors to the
        ends then travel many hops a round, not one, and cross fewer noisy hops."""
        nb = rd.neighbours
        m = self._fresh(first)
        if m is None or first not in nb:
            return None
        hops, seen = 1, {self.sn, first}
        while True:
            nxt = m.fparent if down else m.parent
            if nxt == NONE or nxt in seen or nxt not in nb:
                return m, hops
            n = self._fresh(nxt)
            if n is None or not n.go or (down and not n.on_path):
                return m, hops
            seen.add(nxt)
            m, hops = n, hops + 1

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
        if self.parent == NONE:
            self.to_min = ZERO
        else:
            up = self._walk(self.parent, False, rd)
            if up is not None:
                a, hops = up
                self.dist = a.dist + hops
                if a.to_min is not None and th is not None:
                    ex, ey = turn(nb[a.sn], th)
                    self.to_min = (ex + a.to_min[0], ey + a.to_min[1])
        self.to_max, self.length = None, 0
        if self.key == self.gmax:
            self.to_max, self.length = ZERO, self.dist + 1
        elif self.on_path and fm is not None and fm.parent == self.sn:
            down = self._walk(self.fparent, True, rd)
            if down is not None:
                z, _ = down
                self.length = z.length
                if z.to_max is not None and th is not None:
                    ex, ey = turn(nb[z.sn], th)
                    self.to_max = (ex + z.to_max[0], ey + z.to_max[1])

    def _slot_goal(self) -> Vec | None:
        """My slot on the min-max segment, if I know my rank, the length and both ends."""
        n, k = self.length, self.dist
        if self.to_min is None or self.to_max is None or self.theta is None:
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
        if est is None or math.hypot(gx - est[0], gy - est[1]) > p.sorting.goal_jump:
            est = (gx, gy)
        else:
            a = p.sorting.goal_smoothing
            est = (est[0] + a * (gx - est[0]), est[1] + a * (gy - est[1]))
        self._goal_est = est
        if math.hypot(*est) < p.sorting.deadband:
            return ZERO
        return est

    def _ancestors(self, x: int) -> set[int]:
        """The robots above ``x`` (a robot's parent) as far as the messages I heard lately
        tell, ``x`` included."""
        out: set[int] = set()
        while x != NONE and x not in out:
            out.add(x)
            if x == self.sn:
                break  # I know my own parent better than any message does
            n = self._fresh(x)
            if n is None:
                break
            x = n.parent
        return out

    def _may_jump(self) -> bool:
        """Off the path by every sign I have: my convergecast says so, has said so for a
        few rounds, I accepted no one lately, and no path robot I hear names me as its
        parent (lost messages can leave my subtree maximum stale)."""
        if self.on_path or self._off_path < 3:
            return False
        if self.round - self._accepted_at <= self.opts.jump_lock:
            return False  # an insertion I accepted may have made me a path robot already
        for m, _ in self.heard.values():
            if m.parent == self.sn and (m.on_path or m.sub_max == self.gmax):
                return False
        return True

    def _jump(self, msgs: dict[int, Message], rd: Readings, pm: Message | None) -> int | None:
        """The path robot to jump to: the largest key below mine among the path robots I
        hear and can reach, if it is nearer my place than my parent is. I am off the path,
        so no path robot is in my subtree and the jump cannot close a cycle; to be sure my
        own view is not stale, I must have been off the path a few rounds and not have
        accepted a request lately."""
        if not self._may_jump():
            return None
        best: Message | None = None
        bracket: Message | None = None
        for sn in msgs:
            m = self._fresh(sn)
            if (
                m is None
                or not (m.go and m.on_path and m.key < self.key)
                or sn == self.parent
                or m.requesting
                or (m.succ_key is not None and m.succ_key < m.key)  # about to be repaired
                or not self._in_reach(sn, rd, True, True)
                or self.sn in self._ancestors(m.parent)
            ):
                continue
            brackets_me = m.succ_key is not None and self.key < m.succ_key
            if brackets_me and (bracket is None or m.key > bracket.key):
                bracket = m
            if best is None or m.key > best.key:
                best = m
        best = bracket or best
        if best is None:
            return None
        parent_ok = pm is not None and pm.on_path and pm.key < self.key
        if parent_ok and best.key <= pm.key:
            return None  # my parent is already the nearest below me that I can reach
        if parent_ok and pm.succ_key is not None and self.key < pm.succ_key:
            return None  # I am where I belong: between my parent and its successor
        return best.sn

    # -------------------------------------------------------------- handshake
    def _handshake(self, msgs: dict[int, Message], rd: Readings) -> None:
        switched = False
        req = self.request
        if req is not None:
            tm = msgs.get(req.target)
            if tm is not None and tm.accept_to == self.sn and tm.accept_id == req.rid:
                self.request = None
                # never under a robot that, by its own fresh message, is below me
                safe = self.sn not in self._ancestors(tm.parent)
                if safe and self._valid(req.op, req.target, msgs, rd):  # with sight as asked
                    self.parent = req.target
                    self.switches += 1
                    switched = True
                self._sight = self.opts.line_of_sight
                self.quiet_until = self.round + 2
            elif self.round - req.since > self.opts.handshake_timeout:
                self.request = None
                self._sight = self.opts.line_of_sight
                self.quiet_until = self.round + 1 + int(self.rng.integers(0, 4))

        acc = self.accepted
        if acc is not None:
            cm = msgs.get(acc.child)
            gone = cm is None or cm.request_to != self.sn or cm.request_id != acc.rid
            if gone or self.round - acc.since > 4 * self.opts.handshake_timeout:
                self.accepted = None

        if switched or self.request is not None or self.accepted is not None:
            return
        if self.slots and self.on_path and self.round >= self.quiet_until:
            # repairs of the path itself come before serving branch robots: a path robot
            # kept busy accepting requests never fixes the inversion they all depend on
            own = self._candidates(msgs, rd)
            if any(op == DELETE for op, _ in own):
                choice = self._choose(msgs, rd)
                if choice is not None:
                    self.request = _Request(choice[1], choice[0], self.round, self.round)
                    return
        for sn in sorted(msgs):
            m = msgs[sn]
            if m.request_to == self.sn and self._can_accept(m, msgs, rd):
                self.accepted = _Accepted(sn, m.request_id, self.round)
                self._accepted_at = self.round
                return
        self.approach = NONE
        if self.round < self.quiet_until or self.parent == NONE:
            return
        choice = self._choose(msgs, rd)
        if choice is not None:
            op, target = choice
            self.request = _Request(target, op, self.round, self.round)

    def _in_reach(self, sn: int, rd: Readings, strict: bool = True, sight: bool = False) -> bool:
        """Close enough to switch to (``strict``), or merely a comm neighbour; with
        ``sight`` and the line-of-sight rule on, also in plain view."""
        rel = rd.neighbours.get(sn)
        if rel is None:
            return False
        if not strict:
            return True
        if math.hypot(*rel) + self.age.get(sn, 0) * self.hw.speed > self.p.safe_link:
            return False
        return not (sight and self._sight) or self._in_sight(sn, rel, rd)

    def _in_sight(self, sn: int, rel: Vec, rd: Readings) -> bool:
        """No path robot within sensing range, other than my parent and the partner, lies
        across the segment to the partner. Discs cannot straighten a path edge that crosses
        another stretch of the path: the robots of that stretch are in the way."""
        wide = 2 * self.hw.radius + self.p.avoidance.clearance
        tx, ty = rel
        tt = tx * tx + ty * ty
        for other, (x, y) in rd.neighbours.items():
            if other in (sn, self.parent) or x * x + y * y > self.hw.sense_range**2:
                continue
            heard = self.heard.get(other)
            if heard is None or not heard[0].on_path:
                continue
            t = max(0.0, min(1.0, (x * tx + y * ty) / tt)) if tt > 0 else 0.0
            if math.hypot(x - t * tx, y - t * ty) < wide:
                return False
        return True

    def _peer(self, sn: int, msgs: dict[int, Message]) -> Message | None:
        m = msgs.get(sn)
        return m if m is not None and m.go and m.root == self.root else None

    def _candidates(
        self, msgs: dict[int, Message], rd: Readings, strict: bool = True
    ) -> list[tuple[int, int]]:
        """Operations whose conditions hold now, in order of preference, as (op, target)."""
        pm = self._peer(self.parent, msgs)
        out: list[tuple[int, int]] = []
        if self.slots and strict:
            target = self._jump(msgs, rd, pm)
            if target is not None:
                out.append((JUMP, target))
        if pm is None or not pm.on_path:
            return out
        gm = self._peer(pm.parent, msgs) if pm.parent != NONE else None
        grand_ok = gm is not None and gm.on_path and self._in_reach(gm.sn, rd, strict, True)
        siblings = [
            m
            for sn, m in msgs.items()
            if sn != self.sn and m.parent == self.parent and m.go and m.root == self.root
        ]
        if self.on_path:
            if grand_ok and (gm.key > pm.key or pm.key > self.key):
                out.append((DELETE, gm.sn))
            ins = [s for s in siblings if not s.on_path and pm.key < s.key < self.key]
            for s in sorted(ins, key=lambda m: m.key, reverse=True):
                if self._in_reach(s.sn, rd, strict, True):
                    out.append((INSERT, s.sn))
        else:
            if grand_ok and self.key < pm.key:
                out.append((NAV_MIN, gm.sn))
            if self.key > pm.key:
                for s in siblings:
                    if s.on_path and self.key > s.key and self._in_reach(s.sn, rd, strict, True):
                        out.append((NAV_MAX, s.sn))
        return out

    def _choose(self, msgs: dict[int, Message], rd: Readings) -> tuple[int, int] | None:
        for op, target in self._candidates(msgs, rd):
            tm = msgs.get(target)
            if tm is not None and not tm.requesting:
                return op, target
        if self._sight:
            blocked = self._blocked(msgs, rd)
            if blocked is not None:
                return blocked
        # The paper assumes partners are neighbours; on a sparse path two hops can exceed
        # the range. Then walk toward the partner instead of the geometric goal.
        wanted = self._candidates(msgs, rd, strict=False)
        if wanted:
            self.approach = wanted[0][1]
        return None

    def _blocked(self, msgs: dict[int, Message], rd: Readings) -> tuple[int, int] | None:
        """An operation held up only by the line-of-sight rule goes ahead after
        ``sight_patience`` rounds: the rule may delay sorting, never stop it."""
        self._sight = False
        held = [(op, t) for op, t in self._candidates(msgs, rd) if not msgs[t].requesting]
        if not held:
            self._sight, self._sight_wait = True, 0
            return None
        self._sight_wait += 1
        if self._sight_wait <= self.opts.sight_patience:
            self._sight = True
            return None
        self._sight_wait = 0
        return held[0]  # sight stays off until this request is over

    def _valid(self, op: int, target: int, msgs: dict[int, Message], rd: Readings) -> bool:
        if op == JUMP:  # still off the path, and the target still a path robot below me
            m = self._fresh(target)
            return (
                self._may_jump()
                and m is not None
                and m.on_path
                and m.key < self.key
                and self._in_reach(target, rd)
                and self.sn not in self._ancestors(m.parent)
            )
        return (op, target) in self._candidates(msgs, rd)

    def _can_accept(self, m: Message, msgs: dict[int, Message], rd: Readings) -> bool:
        if not (m.go and m.root == self.root) or m.sn == self.parent:
            return False
        if not self._in_reach(m.sn, rd):
            return False
        if m.request_op in SIBLING_OPS:
            return self.parent != NONE and m.parent == self.parent
        if m.request_op == JUMP:  # I am on the path, the requester is not and is above me
            return (
                self.on_path
                and not m.on_path
                and m.sub_max < self.gmax
                and self.key < m.key
                and m.sn not in (self.parent, self.fparent)
                and m.sn not in self._ancestors(self.parent)  # not, as I can tell, above me
            )
        if m.request_op in ANCESTOR_OPS:
            pm = msgs.get(m.parent)
            return pm is not None and pm.parent == self.sn and not pm.requesting
        return False

    # ----------------------------------------------------------------- motion
    def _motion(self, rd: Readings) -> tuple[Vec, tuple[Vec, ...]]:
        nb = rd.neighbours
        tree = {self.parent, *self.children}
        if self.request is not None:
            tree.add(self.request.target)
        if self.accepted is not None:
            tree.add(self.accepted.child)
        tree.discard(NONE)
        speed = self.hw.speed
        self._keep_ids = ids = tuple(sn for sn in tree if sn in nb)
        keep = tuple((*nb[sn], self.age.get(sn, 0) * speed) for sn in ids)
        if self.slots and self.round - self._go_round < GO_HOLD:
            # a robot that chose me as parent while my go was on its way to it is my child
            # before its message says so, over a slow bus: hold still until I hear it
            return (0.0, 0.0), keep
        tuggers = [sn for sn in self._tuggers if sn in ids]
        end = self.parent == NONE or self.key == self.gmax
        if end and not tuggers:
            return (0.0, 0.0), keep  # the min and the max hold still
        pp = nb.get(self.parent)
        if pp is None and not end:
            return (0.0, 0.0), keep
        target = self.approach
        if tuggers:  # a tree neighbour is held back by our edge: go its way (even an end)
            tx, ty = nb[max(tuggers, key=lambda sn: math.hypot(*nb[sn]))]
            d = math.hypot(tx, ty)
            near = self.p.safe_link - TUG_SLACK
            f = max(0.0, d - near) / d if d > 1e-9 else 0.0
            gx, gy = tx * f, ty * f
        elif target != NONE and target in nb:
            gx, gy = self._toward(target, rd)
        elif self.on_path:
            goal = self._slot_goal() if self.slots else None
            if goal is not None:
                gx, gy = self._by_lane(goal, rd)
            else:
                fp = nb.get(self.fparent)
                if fp is None:
                    return (0.0, 0.0), keep
                gx, gy = (pp[0] + fp[0]) / 2, (pp[1] + fp[1]) / 2
                if self.opts.goal_pairs > 1:
                    gx, gy = self._wide_goal(rd, (gx, gy))
        else:
            gx, gy = self._waiting_point(pp, nb) if self.slots else self._beside_parent(pp, nb)
        self.aim = (gx, gy)
        n = math.hypot(gx, gy)
        if n > self.hw.speed:
            gx, gy = gx / n * self.hw.speed, gy / n * self.hw.speed
        return (gx, gy), keep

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
        away.
        """
        d = math.hypot(*goal)
        if d < self._lane_best - self.opts.lane_progress:
            self._lane_best, self._lane_wait = d, 0
        else:
            self._lane_wait += 1
        if self._lane_rounds == 0 and self._lane_wait >= self.opts.lane_patience and d > 1.0:
            self._lane_rounds, self._lane_side = self.opts.lane_rounds, 0.0
        if self._lane_rounds == 0 or self.to_min is None or self.to_max is None:
            return goal
        self._lane_rounds -= 1
        ax, ay = turn(
            (self.to_max[0] - self.to_min[0], self.to_max[1] - self.to_min[1]), -self.theta
        )
        norm = math.hypot(ax, ay)
        if norm < 1e-9:
            return goal
        ax, ay = ax / norm, ay / norm
        nx, ny = -ay, ax
        mx, my = -goal[0], -goal[1]  # me, relative to my slot
        along, across = mx * ax + my * ay, mx * nx + my * ny
        if self._lane_side == 0.0:
            plus, minus = self._walled((nx, ny), across, rd)
            if plus != minus:  # a lane against a wall would be no lane at all
                self._lane_side = -1.0 if plus else 1.0
            elif abs(across) < 0.5:
                self._lane_side = self._freer_side((nx, ny), rd)
            else:
                self._lane_side = 1.0 if across > 0 else -1.0
        lane = self._lane_side * self.opts.lane
        if abs(along) < 0.3:  # beside my slot: merge in
            self._lane_rounds = 0
            self._lane_best, self._lane_wait = d, 0
            return goal
        # out into the lane first, blending into travel along it: the farther from the
        # lane, the less of the step goes along (no switching back and forth)
        off = lane - across
        w = max(0.0, min(1.0, 1.0 - abs(off) / 1.2))
        return (-ax * along * w + nx * off, -ay * along * w + ny * off)

    def _walled(self, n: Vec, across: float, rd: Readings) -> tuple[bool, bool]:
        """Whether a sensed boundary leaves no room for a lane on the + and - sides of
        the line (``n`` its normal, ``across`` my offset from it)."""
        room = self.opts.lane + self.hw.radius + self.p.avoidance.clearance + 0.3
        plus = minus = False
        for seg in rd.walls:
            (ax, ay), (bx, by) = seg.a, seg.b
            for t in (0.0, 0.25, 0.5, 0.75, 1.0):
                c = across + (ax + (bx - ax) * t) * n[0] + (ay + (by - ay) * t) * n[1]
                plus = plus or 0 < c < room
                minus = minus or -room < c <= 0
        return plus, minus

    def _freer_side(self, n: Vec, rd: Readings) -> float:
        """+1 or -1 along ``n``: the side with fewer sensed discs and boundary points."""
        score = 0.0
        for x, y in rd.discs:
            score += 1.0 if x * n[0] + y * n[1] > 0 else -1.0
        for seg in rd.walls:
            for x, y in (seg.a, seg.b):
                score += 2.0 if x * n[0] + y * n[1] > 0 else -2.0
        return -1.0 if score > 0 else 1.0

    def _waiting_point(self, pp: Vec, nb: dict[int, Vec]) -> Vec:
        """Slots rule: a branch robot between its parent and the parent's successor in key
        order waits beside the middle of that edge, where it will be inserted."""
        pm = self.heard[self.parent][0]
        succ = nb.get(pm.fparent) if pm.on_path and pm.fparent != NONE else None
        bracketed = pm.succ_key is not None and pm.key < self.key < pm.succ_key
        if succ is not None and bracketed:
            return beside_gap(pp, succ, self.opts.beside)
        th = self.theta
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

    # ---------------------------------------------------------------- message
    def _message(self) -> Message:
        req, acc = self.request, self.accepted
        return Message(
            sn=self.sn,
            key=self.key,
            root=self.root,
            dist=self.dist,
            parent=self.parent,
            complete=self.complete,
            go=self.go,
            sub_max=self.sub_max,
            gmax=self.gmax,
            on_path=self.on_path,
            fparent=self.fparent,
            requesting=req is not None,
            request_to=req.target if req else NONE,
            request_op=req.op if req else 0,
            request_id=req.rid if req else 0,
            accept_to=acc.child if acc else NONE,
            accept_id=acc.rid if acc else 0,
            epoch=self.epoch,
            seq=self.seq,
            stale=self.stale,
            succ_key=self.succ_key if self.slots else None,
            # theta refers to the root it was learnt for; the election may just have moved on
            theta=self.theta if self.slots and self._theta_root == self.root else None,
            probe_to=self.probe_to if self._theta_root == self.root else NONE,
            probe_at=self.probe_at if self._theta_root == self.root else None,
            to_min=self.to_min if self.slots else None,
            to_max=self.to_max if self.slots else None,
            length=self.length if self.slots else 0,
            tug=self.held_by,
        )
