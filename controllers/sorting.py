"""Zhou et al.'s topological sorting, as it runs on one robot (SPEC §4).

The controller is built from its own serial number, value and parameters, and is called
with only its inbox and its own sensor readings. Everything else it knows, it was told.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from controllers.messages import (
    ANCESTOR_OPS,
    DELETE,
    INSERT,
    NAV_MAX,
    NAV_MIN,
    NONE,
    SIBLING_OPS,
    Key,
    Message,
)
from controllers.readings import Readings, RobotParams, Vec


@dataclass(frozen=True, slots=True)
class Decision:
    message: Message
    goal_step: Vec  # where the sorting rule wants to go this round, own frame, <= speed
    keep: tuple[Vec, ...]  # tree neighbours (own frame) the step must stay in range of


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
        self.rng = rng
        self.round = 0
        self.heard: dict[int, tuple[Message, int]] = {}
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
        # experimental line-of-sight rule: on, and rounds an operation has been held up by it
        self._sight = params.line_of_sight
        self._sight_wait = 0

    # ------------------------------------------------------------------ round
    def step(self, inbox: list[Message], readings: Readings) -> Decision:
        self.round += 1
        for m in inbox:
            self.heard[m.sn] = (m, self.round)
        if self.round % 4 == 0:  # forgetting need not be exact to the round
            horizon = self.round - self.p.neighbour_timeout
            self.heard = {sn: mt for sn, mt in self.heard.items() if mt[1] >= horizon}
        newest = max((m.epoch for m, _ in self.heard.values()), default=self.epoch)
        if newest > self.epoch:
            self._restart(newest)
        msgs = {sn: m for sn, (m, _) in self.heard.items() if m.epoch == self.epoch}
        self.lagging = len(msgs) < len(self.heard)

        if not self.go:
            self._elect(msgs, readings)
        if self.go:
            self._feedback(msgs)
            self._freshness(msgs, readings)
        if self.go:
            self._handshake(msgs, readings)
            self._feedback(msgs)
            goal, keep = self._motion(readings)
        else:
            goal, keep = self._toward(self.approach, readings), ()
        return Decision(self._message(), goal, keep)

    # ---------------------------------------------------------- fault recovery
    def _restart(self, epoch: int) -> None:
        """Forget the tree and join (or start) the election of ``epoch``."""
        self.epoch = epoch
        self.root, self.dist, self.parent = self.key, 0, NONE
        self.stable, self.complete, self.go = 0, False, False
        self.children = []
        self.sub_max = self.gmax = self.key
        self.on_path, self.fparent = False, NONE
        self.request = self.accepted = None
        self.approach = NONE
        self._sight, self._sight_wait = self.p.line_of_sight, 0
        self.seq = self._fresh_seq = 0
        self.stale = False
        self._fresh_round = self.round
        # I may still be coasting from my last step: a parent chosen now could end up just
        # beyond range, so wait until I have stood still
        self._hold = self.round + 2

    def _freshness(self, msgs: dict[int, Message], rd: Readings) -> None:
        """Only the live root advances ``seq``; a robot whose seq stands still is cut off.

        A cut-off robot adopts a live neighbour whose seq is ahead of its own by more than
        ``seq_margin``. Its own descendants cannot be that far ahead (their seq is copied
        from it, a few rounds late at most), so adoption never closes a cycle. A robot cut
        off for long with nobody live in reach (the min is gone) starts a new election.
        """
        if self.parent == NONE:
            self.seq += 1
        else:
            pm = msgs.get(self.parent)
            if pm is not None and pm.seq > self.seq:
                self.seq = pm.seq
        if self.seq > self._fresh_seq:
            self._fresh_seq, self._fresh_round = self.seq, self.round
        silent = self.round - self._fresh_round
        self.stale = silent > self.p.stale_rounds
        if not self.stale:
            return
        live = [
            m
            for m in msgs.values()
            if m.go and not m.stale and m.root == self.root and m.seq > self.seq + self.p.seq_margin
        ]
        near = [
            (math.hypot(*rd.neighbours[m.sn]), m.sn, m) for m in live if self._in_reach(m.sn, rd)
        ]
        if near:
            _, _, m = min(near)
            self._attach(m)
            self.switches += 1
        elif silent > self.p.stale_rounds + self.p.neighbour_timeout:
            self._restart(self.epoch + 1)

    def _attach(self, m: Message) -> None:
        self.parent, self.root, self.dist = m.sn, m.root, m.dist + 1
        self.seq = self._fresh_seq = m.seq
        self._fresh_round = self.round
        self.stale = False
        self.go = True
        self.request = self.accepted = None
        self.approach = NONE
        self._sight = self.p.line_of_sight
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
        return (rel[0] / d * self.p.speed, rel[1] / d * self.p.speed) if d > 1e-9 else (0.0, 0.0)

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
            if sn not in rd.neighbours:
                continue  # heard a while ago, out of range now (a re-election after moving)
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
            and self.stable >= self.p.settle_rounds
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

    # -------------------------------------------------------------- handshake
    def _handshake(self, msgs: dict[int, Message], rd: Readings) -> None:
        switched = False
        req = self.request
        if req is not None:
            tm = msgs.get(req.target)
            if tm is not None and tm.accept_to == self.sn and tm.accept_id == req.rid:
                self.request = None
                if self._valid(req.op, req.target, msgs, rd):  # with sight as requested
                    self.parent = req.target
                    self.switches += 1
                    switched = True
                self._sight = self.p.line_of_sight
                self.quiet_until = self.round + 2
            elif self.round - req.since > self.p.handshake_timeout:
                self.request = None
                self._sight = self.p.line_of_sight
                self.quiet_until = self.round + 1 + int(self.rng.integers(0, 4))

        acc = self.accepted
        if acc is not None:
            cm = msgs.get(acc.child)
            gone = cm is None or cm.request_to != self.sn or cm.request_id != acc.rid
            if gone or self.round - acc.since > 4 * self.p.handshake_timeout:
                self.accepted = None

        if switched or self.request is not None or self.accepted is not None:
            return
        for sn in sorted(msgs):
            m = msgs[sn]
            if m.request_to == self.sn and self._can_accept(m, msgs, rd):
                self.accepted = _Accepted(sn, m.request_id, self.round)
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
        if math.hypot(*rel) > self.p.safe_link:
            return False
        return not (sight and self._sight) or self._in_sight(sn, rel, rd)

    def _in_sight(self, sn: int, rel: Vec, rd: Readings) -> bool:
        """No path robot within sensing range, other than my parent and the partner, lies
        across the segment to the partner. Discs cannot straighten a path edge that crosses
        another stretch of the path: the robots of that stretch are in the way."""
        wide = 2 * self.p.radius + self.p.clearance
        tx, ty = rel
        tt = tx * tx + ty * ty
        for other, (x, y) in rd.neighbours.items():
            if other in (sn, self.parent) or x * x + y * y > self.p.sense_range**2:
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
        if pm is None or not pm.on_path:
            return []
        out: list[tuple[int, int]] = []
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
        if self._sight_wait <= self.p.sight_patience:
            self._sight = True
            return None
        self._sight_wait = 0
        return held[0]  # sight stays off until this request is over

    def _valid(self, op: int, target: int, msgs: dict[int, Message], rd: Readings) -> bool:
        return (op, target) in self._candidates(msgs, rd)

    def _can_accept(self, m: Message, msgs: dict[int, Message], rd: Readings) -> bool:
        if not (m.go and m.root == self.root) or m.sn == self.parent:
            return False
        if not self._in_reach(m.sn, rd):
            return False
        if m.request_op in SIBLING_OPS:
            return self.parent != NONE and m.parent == self.parent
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
        keep = tuple(nb[sn] for sn in tree if sn in nb)
        if self.parent == NONE or self.key == self.gmax:
            return (0.0, 0.0), keep  # the min and the max hold still
        pp = nb.get(self.parent)
        if pp is None:
            return (0.0, 0.0), keep
        target = self.approach
        if target != NONE and target in nb:
            gx, gy = self._toward(target, rd)
        elif self.on_path:
            fp = nb.get(self.fparent)
            if fp is None:
                return (0.0, 0.0), keep
            gx, gy = (pp[0] + fp[0]) / 2, (pp[1] + fp[1]) / 2
            if self.p.goal_pairs > 1:
                gx, gy = self._wide_goal(rd, (gx, gy))
        else:
            gx, gy = self._beside_parent(pp, nb)
        n = math.hypot(gx, gy)
        if n > self.p.speed:
            gx, gy = gx / n * self.p.speed, gy / n * self.p.speed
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
        for k in range(2, self.p.goal_pairs + 1):
            a, b = by_dist.get(me - k), by_dist.get(me + k)
            if a is None or b is None:
                break
            sx += (a[0] + b[0]) / 2
            sy += (a[1] + b[1]) / 2
            n += 1
        return sx / n, sy / n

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
                off = self.p.beside
                return pp[0] + nx * off, pp[1] + ny * off
        d = math.hypot(*pp)
        stop = 2 * self.p.radius + self.p.clearance + self.p.standoff_extra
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
        )
