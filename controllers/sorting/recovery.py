"""Fault recovery (SPEC §4.4): a robot cut off from the root re-attaches to a live neighbour,
a robot that arrives late joins the tree, and a lost minimum starts a new election in a new
epoch."""

from __future__ import annotations

import math

from controllers.messages import NONE, Message
from controllers.readings import Readings
from controllers.slots import wrap


class Recovery:
    """Mixed into ``SortingController`` (``controller.py``), whose state it reads and writes."""

    def _restart(self, epoch: int) -> None:
        """Forget the tree and join (or start) the election of ``epoch``."""
        self.epoch = epoch
        self.root, self.dist, self.parent = self.key, 0, NONE
        self.stable, self.complete, self.go = 0, False, False
        self._go_round = None
        if self.heading is not None and self.theta is not None:
            # the shape's heading in my own frame: should I be the new root, the shape
            # keeps its orientation instead of turning toward wherever the max is now
            self.kept_heading = wrap(self.heading - self.theta)
        if self.last_min is not None:
            # and its anchor: a new root goes there, so that the shape stays where it was
            # placed, inside the world, instead of hanging from wherever I am
            self.kept_anchor = self.last_min
            self.anchor_best, self.anchor_wait = math.inf, 0
        self.count, self.heading = 0, None
        self.children = []
        self.sub_max = self.gmax = self.key
        self.on_path, self.fparent = False, NONE
        self.request = self.accepted = None
        self.approach = NONE
        self._pinned = self._roped = self.leaving = self.detour = 0
        self._shut_in = self._rehang = 0
        self._detour_to = None
        self._sight, self._sight_wait = self.opts.line_of_sight, 0
        self.seq = self._fresh_seq = 0
        self._beat_best, self._beat_round = 0, self.round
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
        pm = None
        if self.parent == NONE:
            self.seq += 1
        else:
            # only a parent heard lately: the last word of one that is gone names its own
            # parent, whom I may hear, and whose seq would make me think I am still on
            pm = self._fresh(self.parent)
            if pm is not None:
                self.seq = self._newest_seq(pm)
        if self.seq != self._fresh_seq:
            self._fresh_seq, self._fresh_round = self.seq, self.round
        silent = self.round - self._fresh_round
        # The cut is where a parent falls silent; below it, a robot is cut off once its
        # parent says it is. A seq that stands still is not enough by itself: down a path
        # of hundreds it arrives in waves, and stood still for 10 rounds at 250 robots,
        # which cut a healthy path and unzipped it.
        self.stale = silent > self.opts.stale_rounds and (pm is None or pm.stale)
        if not self.stale:
            return
        if self.round - self._accepted_at <= self.opts.jump_lock:
            # a robot I accepted lately may be my child already, its message saying so
            # still on its way: adopted for its seq, it closed a cycle over a slow bus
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
        fresh = self._fresh_msgs()
        x = pm.parent
        while x != NONE and x not in seen:
            seen.add(x)
            m = fresh.get(x)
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
        """A robot that arrives after the election (a neighbour already goes, and I hear no
        parent) attaches to the nearest live robot of the tree; if it is smaller than their
        root, it calls a new election. Robots left behind together wait for none of each
        other: four cut off from the swarm by a lost minimum over a slow bus had each
        waited for the others to go, for ever."""
        if not msgs or not any(m.go for m in msgs.values()) or self.lagging:
            return False
        if any(self.key < m.root for m in msgs.values()):
            self._restart(self.epoch + 1)
            return True
        # the live tree, not the robots left behind with me
        live = [m for m in msgs.values() if m.go and not m.stale]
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
