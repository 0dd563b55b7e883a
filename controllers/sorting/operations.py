"""Insertion, deletion, navigation, and the ``slots`` rule's jumps and re-attachments (of the
max, and of a robot leaving the path: ``detour.py``) (SPEC §4.2), each agreed in a
two-message handshake: a robot asks the partner of an operation, the partner accepts, and
only then does the asker change its parent."""

from __future__ import annotations

import math
from dataclasses import dataclass

from controllers.messages import (
    ANCESTOR_OPS,
    DELETE,
    INSERT,
    JUMP,
    NAV_MAX,
    NAV_MIN,
    NONE,
    REATTACH,
    SIBLING_OPS,
    Key,
    Message,
)
from controllers.readings import Readings, Vec
from controllers.shapes import closed
from controllers.sorting.detour import (
    DETOUR_ROUNDS,
    FOLD_AFTER,
    REHANG_AFTER,
    ROPE_AFTER,
    ROPE_GAIN,
    SHUT_ROUNDS,
)

# a jump back (``_back``) skips at least this many places of the path (hops to the min,
# ``dist``); nearer, the paper's navigation to the parent's parent does. Of 5 and 10, 10
# formed as many closed shapes as the code without jumps back, and 5 two fewer (125,
# 123 and 125 of 132 runs: ring-120, square-80, ring-150, square-100/150/200 at seeds
# 0-11, the rings and squares of ``scenarios/shapes/checks`` at seeds 4-7)
BACK_HOPS = 10

# a path robot whose parent has stood more than this many spacings from it for
# ``FOLD_AFTER`` rounds looks for a short cut to the path below (``_shortcut``)
SHORTCUT_FAR = 6.0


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


class Operations:
    """Mixed into ``SortingController`` (``controller.py``), whose state it reads and writes."""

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
                    # a leaf that left the path goes round on its own; a jump ends that
                    # (the fold of a path across a shape comes back as a branch robot)
                    leaving = req.op == REATTACH and self.leaving > 0 and not self.rejoin
                    rehung = req.op == REATTACH and self.detour > 0  # on my way still
                    way = SHUT_ROUNDS if self._detour_to is not None else DETOUR_ROUNDS
                    self.detour = way if leaving else self.detour if rehung else 0
                    self.leaving = self._band_held = 0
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
            # kept busy accepting requests never fixes the inversion they all depend on.
            # On a shape, so does its growth: jumps kept the path robots of a 250-robot
            # spiral busy, and it grew by a third of a robot a round. (On the line, a
            # path that grows as fast takes in robots still behind an obstacle, hung
            # across it: 68 of 72 obstacle runs formed, against 71.)
            own = self._candidates(msgs, rd)
            if any(op == DELETE or (op == INSERT and self.shaped) for op, _ in own):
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
        if math.hypot(*rel) + self.age(sn) * self.hw.speed > self.p.safe_link:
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
        if self.detour > 0:  # on my own way round: back on the path only at my slot
            if strict and self._rehang >= REHANG_AFTER:
                target = self._rehang_to(msgs, rd)
                if target is not None:
                    return [(REATTACH, target)]
            target = self._jump(msgs, rd, pm) if strict and self._detour_done else None
            return [(JUMP, target)] if target is not None else []
        if self.slots and strict:
            target = self._reattach(msgs, rd)
            if target is None:
                target = self._shortcut(msgs, rd)
            if target is not None:
                return [(REATTACH, target)]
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
            wrong = gm is not None and gm.key > pm.key
            if grand_ok and (
                wrong or pm.leaving or (pm.key > self.key and not self._yield(gm, rd))
            ):
                out.append((DELETE, gm.sn))
            # none that would sit behind a descent: the path there is to go, not to grow
            ins = [
                s
                for s in siblings
                if not s.on_path and pm.key < s.key < self.key and not _behind(pm.top, s.key)
            ]
            for s in sorted(ins, key=lambda m: m.key, reverse=True):
                if self._in_reach(s.sn, rd, strict, True):
                    out.append((INSERT, s.sn))
        else:
            if grand_ok and (self.key < pm.key or pm.leaving):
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
        elif self._at_descent(rd):
            self.approach = self.parent
        return None

    def _at_descent(self, rd: Readings) -> bool:
        """On a shape, a path robot at a descent (below its parent, or after a parent that
        is behind one) closes in on its parent: the path spread over a spiral puts two
        hops 30 apart, beyond the reach of a switch, so no robot at the junction could take
        its grandparent, and a descent left by the first tree stayed for 900 rounds
        (spiral-1000 seed 0). Closed in, the junction's deletions go ahead."""
        if not (self.shaped and self.on_path) or self.parent == NONE:
            return False
        pm = self._fresh(self.parent)
        rel = rd.neighbours.get(self.parent)
        if pm is None or not pm.on_path or rel is None:
            return False
        at = self.key < pm.key or _behind(pm.top, pm.key)
        return at and math.hypot(*rel) > self.p.safe_link / 3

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
        if op == REATTACH:
            m = self._fresh(target)
            return m is not None and m.go and self._in_reach(target, rd)
        if op == JUMP:  # still off the path, and the target still a path robot below me
            m = self._fresh(target)
            return (
                self._may_jump()
                and m is not None
                and m.on_path
                and (m.key < self.key or self._backs_to(m, self._peer(self.parent, msgs), rd))
                and not _behind(m.top, m.key)
                and self._in_reach(target, rd)
                and self.sn not in self._ancestors(m.parent)
            )
        return (op, target) in self._candidates(msgs, rd)

    def _can_accept(self, m: Message, msgs: dict[int, Message], rd: Readings) -> bool:
        if not (m.go and m.root == self.root) or m.sn == self.parent:
            return False
        if self.leaving or self.detour:  # I am to be a leaf: no new children
            return False
        if not self._in_reach(m.sn, rd):
            return False
        # the asker is a leaf, or a path robot below me taking a short cut (``_shortcut``):
        # it cannot be above me
        if m.request_op == REATTACH:
            return True
        if m.request_op in SIBLING_OPS:
            return self.parent != NONE and m.parent == self.parent
        if m.request_op == JUMP:  # I am on the path, the requester is not and is above me
            return (
                self.on_path
                and not _behind(self.top, self.key)
                and not m.on_path
                and m.sub_max < self.gmax
                # below me, or on a ring or a square jumping back (``_back``)
                and (self.key < m.key or (self.shaped and closed(self.opts.shape)))
                and m.sn not in (self.parent, self.fparent)
                and m.sn not in self._ancestors(self.parent)  # not, as I can tell, above me
            )
        if m.request_op in ANCESTOR_OPS:
            pm = msgs.get(m.parent)
            return pm is not None and pm.parent == self.sn and not pm.requesting
        return False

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
        hear and can reach, if it is nearer my place than my parent is (if there is none,
        on a ring or a square, one to jump back to: ``_back``). I am off the path,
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
                or _behind(m.top, m.key)  # behind a descent: to leave, not to grow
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
            return self._back(msgs, rd, pm)
        parent_ok = (
            pm is not None and pm.on_path and pm.key < self.key and not _behind(pm.top, pm.key)
        )
        if parent_ok and best.key <= pm.key:
            return None  # my parent is already the nearest below me that I can reach
        if parent_ok and pm.succ_key is not None and self.key < pm.succ_key:
            return None  # I am where I belong: between my parent and its successor
        return best.sn

    def _back(self, msgs: dict[int, Message], rd: Readings, pm: Message | None) -> int | None:
        """On a ring or a square, a branch robot that hangs from a path robot above its
        own key, with no path robot below its key in reach, jumps back: to the path robot
        in reach with the smallest key above its own, at least ``BACK_HOPS`` places back.
        The paper's navigation takes the parent's parent, a place a handshake: on a ring
        of 500, the last robots off the path, 100 to 200 places ahead of their own, came
        back about a place every five rounds. A jump back cannot close a cycle for the
        reason a jump cannot (``_jump``)."""
        best: Message | None = None
        for sn in msgs:
            m = self._fresh(sn)
            if (
                m is None
                or sn == self.parent
                or m.requesting
                or not self._backs_to(m, pm, rd)
                or self.sn in self._ancestors(m.parent)
            ):
                continue
            if best is None or m.key < best.key:
                best = m
        return best.sn if best is not None else None

    def _backs_to(self, m: Message, pm: Message | None, rd: Readings) -> bool:
        """Whether I may jump back to ``m`` (``_back``), my parent's message ``pm``: a
        path robot between my key and my parent's, in reach, not across the shape (where
        ``_reattach`` would take me away again), nor about to be repaired or behind a
        descent."""
        if not (self.shaped and closed(self.opts.shape)):
            return False
        if pm is None or not pm.on_path or not (m.go and m.on_path):
            return False
        return (
            self.key < m.key < pm.key
            and m.dist <= pm.dist - BACK_HOPS
            and not (m.succ_key is not None and m.succ_key < m.key)
            and not _behind(m.top, m.key)
            and self._in_reach(m.sn, rd, True, True)
            and not self._across(rd.neighbours[m.sn])
        )

    def _yield(self, gm: Message, rd: Readings) -> bool:
        """On a shape, I leave the deletion of my parent to my path successor, which then
        deletes me, when my parent and its parent are both above me: I am the head of a
        stretch behind a descent (or a lone dip), and taking my grandparent would repair
        nothing. The paper's deletion ate such a junction from the other side, one robot
        of the part before it every few rounds, while insertions on both sides grew the
        keys they share: on spiral-1000 seed 0 a descent from 868 to 441 left by the first
        tree lasted from round 65 to past 3,000. Only while my successor can take my
        parent (both within reach of each other as I sense them)."""
        if not self.shaped or not self.key < gm.key or self.fparent == NONE:
            return False
        nb = rd.neighbours
        fm = self._fresh(self.fparent)
        if fm is None or not fm.on_path or self.parent not in nb or self.fparent not in nb:
            return False
        (px, py), (cx, cy) = nb[self.parent], nb[self.fparent]
        return math.hypot(px - cx, py - cy) + 2 * self.hw.speed <= self.p.safe_link

    def _reattach(self, msgs: dict[int, Message], rd: Readings) -> int | None:
        """The max holds still (SPEC §4.3); when it holds its parent back, it takes the
        nearest other robot it can reach as parent instead.

        Otherwise its parent could never go farther than one link from a robot that never
        moves: behind an obstacle from its slot, it stayed there. The sort puts it back
        beside the max once it is out. Only a leaf re-attaches: with nobody below it, no
        choice of parent can close a cycle. Nobody is below me when no message names me
        as parent and I accepted no request lately (a child's message may be on its way).
        A robot leaving the path (``detour.py``) re-attaches the same way once its
        children have taken its parent, to anyone but an end or another leaving robot.
        A branch robot whose parent's edge holds it back as it follows a child (a rope too
        short, ``detour.py``) re-attaches with its children, to a path robot only.
        """
        leaving = self.leaving > 0
        # on a shape the max is not anchored: it follows its parent like any path robot,
        # and a new parent would cut the path short
        anchored_max = self.key == self.gmax and not self.shaped
        if self.parent == NONE:
            return None
        # a branch robot tied to its parent across a ring or a square can only wait there:
        # it takes a robot on its own side instead, and goes along the shape from there
        pp = rd.neighbours.get(self.parent)
        across = self.shaped and not self.on_path and pp is not None and self._across(pp)
        # a branch robot held back by its parent's edge while it follows a child of its own
        # (a rope too short to get the child round a wall): it takes the path robot in reach
        # nearest that child, if that is ``ROPE_GAIN`` nearer it than my parent. Robots
        # below me cannot be on the path, so no cycle can close
        child = rd.neighbours.get(self._rope_child) if self._roped >= ROPE_AFTER else None
        roped = child is not None and pp is not None and not across
        if not roped and pp is not None and self._band_held >= ROPE_AFTER and not self.on_path:
            # the same on my way round the end of the line in a narrow corridor
            # (``motion._banded``): the rope to my parent is too short to get me round, and
            # I take the path robot in reach nearest that end (narrow-30-w6 seed 3: the
            # robot ranked 1, its parent 24 along the line, held 2 short of the max's end
            # from round 500 to 4,000)
            child = self._band_end_at(pp)
            roped = child is not None
        if not (leaving or across or roped or (anchored_max and self.parent in self._tuggers)):
            return None
        if self.round - self._accepted_at <= self.opts.jump_lock:
            return None
        if not roped and not self._leaf():
            return None
        if roped:
            short = math.hypot(pp[0] - child[0], pp[1] - child[1]) - ROPE_GAIN
        # out from behind a wall, I hang from the robot nearest where I am going (it holds
        # me on my way, not back); else from the robot nearest me
        ox, oy = self._detour_to if leaving and self._detour_to is not None else (0.0, 0.0)
        best: tuple[float, int] | None = None
        for sn, m in msgs.items():
            if (
                not self._switchable(sn, m)
                or m.parent == NONE
                or (leaving and (m.key == m.gmax or m.leaving))  # the max holds still
                or not self._in_reach(sn, rd)
                or (across and self._across(rd.neighbours[sn]))
                or (roped and not m.on_path)
            ):
                continue
            x, y = rd.neighbours[sn]
            d = math.hypot(x - child[0], y - child[1]) if roped else math.hypot(x - ox, y - oy)
            if roped and d >= short:
                continue
            if best is None or d < best[0]:
                best = (d, sn)
        return best[1] if best is not None else None

    def _band_end_at(self, pp: Vec) -> Vec | None:
        """The end of the line I go round as a branch robot (own frame), as my parent on
        the path knows it; None: I go round none, or my parent does not know."""
        got = self.heard.get(self.parent)
        pm = got[0] if got is not None else None
        if abs(self._band_end) != 1.0 or pm is None or not pm.on_path or self.theta is None:
            return None
        if pm.to_min is None or pm.to_max is None:
            return None
        return self._end_point(pm, self._band_end, pp)

    def _leaf(self) -> bool:
        """Nobody below me: no child of mine, and no message I hold names me as parent
        (any epoch, any root; a child's word may be on its way)."""
        return not (self.children or any(m.parent == self.sn for m, _ in self.heard.values()))

    def _rehang_to(self, msgs: dict[int, Message], rd: Readings) -> int | None:
        """On my detour, held back by my parent's edge: another robot in reach to hang from
        instead, neither an end nor a leaf to be, the nearest me (on my way to my slot) or
        the nearest where I am going (out from behind a wall); None: none. I am a leaf (no
        one takes a robot on its detour as parent), so no choice closes a cycle; and
        hanging from whoever is near, not from the robot I left, the way round can be
        longer than a tree edge (a U that opens away from the line)."""
        if self.round - self._accepted_at <= self.opts.jump_lock:
            return None
        ox, oy = self._detour_to if self._detour_to is not None else (0.0, 0.0)
        best: tuple[float, int] | None = None
        for sn, m in msgs.items():
            if (
                not self._switchable(sn, m)
                or m.parent == NONE
                or m.key == m.gmax
                or m.leaving
                or not self._in_reach(sn, rd)
            ):
                continue
            x, y = rd.neighbours[sn]
            d = math.hypot(x - ox, y - oy)
            if best is None or (d, sn) < best:
                best = (d, sn)
        return best[1] if best is not None else None

    def _switchable(self, sn: int, m: Message) -> bool:
        """A robot that ``_reattach`` or ``_shortcut`` may take as parent: not my parent,
        in my tree and going, its word fresh, and not asking anyone itself."""
        return (
            sn != self.parent and m.go and m.root == self.root and not m.stale and not m.requesting
        )

    def _shortcut(self, msgs: dict[int, Message], rd: Readings) -> int | None:
        """On a ring or a square: a path robot below mine, nearer me than half my parent's
        distance and at least two places back, to take as parent; None: none.

        A path can wrap round the shape: in square-80 seed 1 (with waiting points on the
        robot's side of the shape) ranks 51 to 53 hung round the whole square, outside
        it, 16 to 20 apart, while ranks 50 and 54 stood 4.8 apart. None of the three can
        fold (its path neighbours are out of each other's reach), nor shorten the rope (its
        midpoint is inside the square). After my parent has stood ``SHORTCUT_FAR`` spacings
        off for ``FOLD_AFTER`` rounds, I take the robot back along the path instead, and
        the wrapped loop leaves the path at once, to be inserted again as branch robots.
        Only a path robot below my key, that as far as I can tell is not below me, is a
        short cut: it is my ancestor, and taking it closes no cycle."""
        whole = self.count > 0 and self.length >= self.count  # nobody left to insert
        if not (self.shaped and closed(self.opts.shape) and self.on_path and whole):
            self._far_since = -1
            return None
        pp = rd.neighbours.get(self.parent) if self.parent != NONE else None
        far = math.hypot(*pp) if pp is not None else 0.0
        if far <= SHORTCUT_FAR * self.opts.spacing:
            self._far_since = -1
            return None
        if self._far_since < 0 or self._far_parent != self.parent:
            self._far_since, self._far_parent = self.round, self.parent
        if self.round - self._far_since < FOLD_AFTER:
            return None
        if self.round - self._accepted_at <= self.opts.jump_lock:
            return None
        best: tuple[int, int] | None = None
        for sn, m in msgs.items():
            if (
                not self._switchable(sn, m)
                or not m.on_path
                or not m.key < self.key
                or m.dist >= self.dist - 1
                or not self._in_reach(sn, rd)
                or math.hypot(*rd.neighbours[sn]) >= far / 2
                or self.sn in self._ancestors(m.parent)
            ):
                continue
            if best is None or (m.dist, -sn) > best:  # the nearest place back; ties by sn
                best = (m.dist, -sn)
        return -best[1] if best is not None else None


def _behind(top: Key | None, key: Key) -> bool:
    """Whether ``key`` sits behind a descent just below a path robot whose ``top`` (the
    largest key from the root down to it; None: not known) is larger. On a shape, no one
    is taken onto the path there, and no one jumps to a path robot behind one: a descent
    left by the first tree stayed put while the path on both sides of it filled in the
    keys between, and each key on both sides was one more deletion, in series, at the
    junction (spiral-1000 seed 0: hundreds)."""
    return top is not None and key < top
