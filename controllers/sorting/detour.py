"""Leaving the path to get round a wall (slots rule).

The min never moves (SPEC §4.3), so the robot next to it in key order can never be more
than one link from it. Behind a wall from its slot, where the way round is longer than
that, it would stay for good, and so would the path beyond it (a U with that robot
inside). Instead it leaves the path: it asks its children to take its parent (the
paper's deletion, asked for rather than found), and once it is a leaf it hangs from the
nearest other robot, which can follow it, goes its own way round to its slot, and jumps
back on the path there. A leaf's new parent cannot be below it, so no cycle can close.
"""

from __future__ import annotations

import math

from controllers.messages import NONE

LEAVE_AFTER = 30  # rounds the min's edge holds me back beside a wall before I leave
LEAVE_ROUNDS = 200  # rounds my children have to take my parent before I give up
DETOUR_ROUNDS = 2000  # longest way round on my own
DETOUR_DONE = 3.0  # this near my slot, I jump back on the path


class Detour:
    """Mixed into ``SortingController`` (``controller.py``), whose state it reads and writes."""

    def _pin(self, walled: bool) -> None:
        """After my step: count the rounds the root's edge held me back while I followed
        a wall, and start leaving the path when they are too many."""
        if self.detour > 0:
            self.detour -= 1
        if self.leaving > 0:
            self.leaving -= 1
            return
        pm = self._fresh(self.parent) if self.parent != NONE else None
        pinned = (
            walled
            and self.on_path
            and pm is not None
            and pm.parent == NONE
            and self.parent in self.held_by
        )
        self._pinned = self._pinned + 1 if pinned else 0
        if self._pinned >= LEAVE_AFTER and self.detour == 0 and self._goal_est is not None:
            self.leaving, self._pinned = LEAVE_ROUNDS, 0

    @property
    def _detour_done(self) -> bool:
        """Near enough my slot to jump back on the path."""
        est = self._goal_est
        return est is not None and math.hypot(*est) < DETOUR_DONE
