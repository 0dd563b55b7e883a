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
            self.go = True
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
        if best != (self.root, self.dist, self.parent):
            self.root, self.dist, self.parent = best
            self.stable = 0
        else:
            self.stable += 1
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
            self.go = True
            self.gmax = self.sub_max
            if self.shaped:
                # every subtree reported complete with its size: the count is exact now,
                # and the sort's changes of parent may keep it from standing still later
                self.count = self.size
