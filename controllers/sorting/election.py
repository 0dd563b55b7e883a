"""The election (SPEC §4.1): flood the smallest key, build the primary tree toward it, and
declare it complete once every subtree has settled; the root's "go" starts the sort."""

from __future__ import annotations

from controllers.messages import NONE, Message
from controllers.readings import Readings


class Election:
    """Mixed into ``SortingController`` (``controller.py``), whose state it reads and writes."""

    def _elect(self, msgs: dict[int, Message], rd: Readings) -> None:
        pm = msgs.get(self.parent) if self.parent != NONE else None
        if pm is not None and pm.go and pm.root == self.root:
            self.go, self.seq = True, 0  # the sort's seq counts from go (recovery.py)
            return
        # a parent I no longer hear may have gone on without me: the election may be over
        lost = pm is None or self.heard[self.parent][1] < self.round - self.opts.fresh_rounds
        if lost and self._join(msgs, rd):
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
        new_root = best[0] != self.root
        if best != (self.root, self.dist, self.parent):
            self.root, self.dist, self.parent = best
            self.stable = 0
        else:
            self.stable += 1
        if self._root_gone(msgs, new_root):
            self._restart(self.epoch + 1)
            return
        self.children = [
            sn for sn, m in msgs.items() if m.parent == self.sn and m.root == self.root
        ]
        if self.shaped:
            self._count(msgs)
        agree = not self.lagging and all(m.root == self.root for m in msgs.values())
        self.sub_max = max([self.key, *(msgs[c].sub_max for c in self.children)])
        self.complete = (
            agree
            and (self.theta is not None or not self.slots)  # slots: frames aligned first
            and self.stable >= self.opts.settle_rounds
            and all(msgs[c].complete for c in self.children)
        )
        if self.parent == NONE and self.complete and msgs:
            self.go, self.seq = True, 0
            self.gmax = self.sub_max
            if self.shaped:
                # every subtree reported complete with its size: the count is exact now,
                # and the sort's changes of parent may keep it from standing still later
                self.count = self.size

    def _root_gone(self, msgs: dict[int, Message], new_root: bool) -> bool:
        """Whether the root I follow has gone during the election: its heartbeat stopped.

        A candidate root counts ``seq`` up every round, and everyone copies the parent's,
        as after go (``recovery.py``), so a live root's count reaches me a hop a round.
        Without it, a min removed before its "go" was never missed: its key went on being
        offered, a hop farther every round (count to infinity), and nobody went, for good
        (40 robots, the min removed at round 20: 0 of 4 seeds elected in 4,000 rounds).
        """
        if self.parent == NONE:
            self.seq += 1
        else:
            pm = msgs.get(self.parent)
            if pm is not None:
                self.seq = pm.seq
        if new_root or self.seq > self._beat_best:
            self._beat_best, self._beat_round = self.seq, self.round
        silent = self.round - self._beat_round
        return self.parent != NONE and silent > self.opts.stale_rounds + self.opts.neighbour_timeout
