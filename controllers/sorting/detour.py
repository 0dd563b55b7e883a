"""Leaving the path to get round a wall (slots rule).

The min never moves (SPEC §4.3), so the robot next to it in key order can never be more
than one link from it. Behind a wall from its slot, where the way round is longer than
that, it would stay for good, and so would the path beyond it (a U with that robot
inside). Instead it leaves the path: it asks its children to take its parent (the
paper's deletion, asked for rather than found), and once it is a leaf it hangs from the
nearest other robot, which can follow it, goes its own way round to its slot, and jumps
back on the path there. A leaf's new parent cannot be below it, so no cycle can close.
The same holds one hop on: a robot whose parent is held back by its own parent's edge
(the parent's ``tug`` names its parent) cannot be followed either, so it leaves the path
too (the robot ranked 2 on a U's floor, with the robot ranked 1 outside, taut to the min).

Its new parent may be held by its own edge in turn, a rope too short to follow the leaf
round the wall: the robot ranked 2, hanging from the min, with the robot ranked 1 inside
a U. A branch robot that its parent's edge holds back for ``ROPE_AFTER`` rounds while it
follows a child of its own takes the path robot in reach nearest that child as parent,
if it is ``ROPE_GAIN`` nearer the child than my parent (``operations._reattach``): the
rope is anchored farther along the line. Only a path robot, which cannot be below me, so
no cycle can close either; and each new parent is nearer the child, so it cannot go back.

Any path robot, not only one next to the min, can be shut in behind a wall: in a U that
a random layout put it in, its path neighbours outside, held on the line by theirs. So on
the line a path robot also leaves when it has followed a wall, held back by a tree edge,
and got no nearer its slot for ``FOLD_AFTER`` rounds, with its two path neighbours within
reach of each other (so its child can take its parent): the rule of the fold below.

In a corridor too narrow for a second lane, a path robot on the wrong side of the line
goes round its end (``motion._corridor_lane``). Where that way is longer than a link, its
path neighbours' edges hold it short of the end, at full length (narrow-30-w6 seed 0: the
robots ranked 21 and 26, their slots 27 and 34 along the line from the min, for 3,700
rounds). Held so, no nearer its slot for ``FOLD_AFTER`` rounds, with its path neighbours
within reach of each other, it leaves the path as a fold does. On its detour it goes by
the lanes as before (``_end_trip``), hanging from whoever is near; the line's direction it
takes from its parent on the path (``motion._ends``). A branch robot goes round the end
too, to the lane on its way's side (``motion._banded``), hanging from its parent all the
way; held back by that edge for ``ROPE_AFTER`` rounds, not only in a row, it takes the
path robot in reach nearest that end, if that one is ``ROPE_GAIN`` nearer it than its
parent, as the rope above is anchored farther along (``operations._reattach``).

A branch robot can be shut in too: placed inside a U, it hangs from a parent outside,
through the wall, and following the wall toward the opening it is held by their edge at
full length; it steps out, the link guard pulls it back, round after round. A leaf whose
parent's edge holds it so for ``LEAVE_AFTER`` rounds beside a wall, while its parent stays
(not leaving, not on its own way round) and someone else is within a link to hang from,
goes as a leaf to where its parent is: it says it is leaving, so no one takes it as
parent, and hangs from the robot in reach nearest where it is going (``_reattach``), not
nearest itself, which held it back the wrong way round a triangle. Held back by its new
parent for ``REHANG_AFTER`` rounds it takes another the same way (``_rehang_to``); held
for ``LEAVE_AFTER`` with no one to take, or after ``SHUT_ROUNDS``, it is a branch robot
again.

A robot on its own way round goes to its slot as it knew it when it left the path, and
jumps back on there. While it is away the path can move on (the U's other robots come
out and are inserted, and every slot shifts), so that no path robot it could jump to is
in reach: at that slot for ``LEAVE_AFTER`` rounds, as long as a jump takes, it ends its
detour and goes on as any branch robot does.

On a ring or a square the path can also hang across the shape like a rope: a robot that
was outside the shape when robots inside it became its path neighbours, and the shape
closed between them. Its edges are at full length, its way to its slot is round the
outside, which would stretch them, and the way to its neighbours is through the shape's
robots. It leaves the path the same way, when its two path neighbours are within reach of
each other (it is the fold of the rope, and its child can take its parent), and comes back
as any branch robot does: hanging from the robots of the shape, on its own side of it,
until it is inserted at its place.

A rope can also hang round the shape with every edge at full length, its robots inside
and outside the shape in turn: then no robot's path neighbours are within reach of each
other, and none can fold (ring-150 seeds 4 and 8: the last seven or eight ranks, 25 to 60
from their slots for 3,600 rounds). A robot stuck on such a rope (``_taut``) goes to the
midpoint of its path neighbours, the paper's step, instead of to its slot: the rope
shortens, its robots come nearer their slots, and a fold becomes possible.
"""

from __future__ import annotations

import math

from controllers.messages import NONE
from controllers.shapes import closed

ROPE_AFTER = 10  # rounds my parent's edge holds me back as I follow a child, before I
# take a parent nearer the child (``operations._reattach``)
ROPE_GAIN = 2.0  # how much nearer the child the new parent must be
LEAVE_AFTER = 30  # rounds a pinned parent's edge holds me back beside a wall before I leave
LEAVE_ROUNDS = 200  # rounds my children have to take my parent before I give up
DETOUR_ROUNDS = 2000  # longest way round on my own
SHUT_ROUNDS = 300  # longest way out from behind a wall to where my parent was
DETOUR_DONE = 3.0  # this near my slot, I jump back on the path
REHANG_AFTER = 3  # rounds my parent's edge holds me back on my detour before I take another
FOLD_AFTER = 60  # rounds a path robot held by a tree edge gets no nearer its slot (a fold on
# a shape; on the line, beside a wall)


class Detour:
    """Mixed into ``SortingController`` (``controller.py``), whose state it reads and writes."""

    def _pin(self, walled: bool) -> None:
        """After my step: count the rounds my parent's edge held me back while I followed
        a wall, my parent the root or held back by its own parent, and start leaving the
        path when they are too many. And count the rounds my parent's edge held me back
        while I followed a child of mine: the rope from the path to that child is too
        short, and ``_reattach`` lengthens it."""
        child = self.heard.get(self.following) if self.following != NONE else None
        roped = (
            not self.on_path
            and child is not None
            and child[0].parent == self.sn
            and self.parent in self.held_by
        )
        if roped and self.following == self._rope_child:
            self._roped += 1
        else:
            self._roped, self._rope_child = (1, self.following) if roped else (0, NONE)
        if self.detour > 0:
            self.detour -= 1
        # at my slot as I knew it when I left the path, and no jump back on in as long as
        # one takes: the path has moved on since (a U's robots came out and spread it), so
        # I go on as any branch robot does (u-trap-32-48x30 seed 3 stood 1,500 rounds so)
        at = self.detour > 0 and self._detour_to is None and self._detour_done
        self._at_slot = self._at_slot + 1 if at else 0
        if self._at_slot >= LEAVE_AFTER:
            self.detour, self._at_slot = 0, 0
        self._rehang = self._rehang + 1 if self.detour > 0 and self.parent in self.held_by else 0
        # held back by my parent's edge on my way round the end of the line as a branch
        # robot (``motion._banded``): counted over the rounds I hang from it, not only in
        # a row, since held I step out and am pulled back every other round or so; a new
        # parent starts the count again
        if self._band_end == 0.0 or self.on_path:
            self._band_held = 0
        elif self.parent in self.held_by:
            self._band_held += 1
        if self._detour_to is not None and self.leaving == 0:
            near = math.hypot(*self._detour_to) < DETOUR_DONE
            if self.detour == 0 or near or self._rehang >= LEAVE_AFTER:
                # there, out of time, or held back with no one else to hang from
                self.detour, self._detour_to = 0, None
        if self.detour == 0 and self.leaving == 0:
            self._end_trip = False
        if self.leaving > 0:
            self.leaving -= 1
            return
        if self.shaped and closed(self.opts.shape) and self._fold_stuck():
            self.leaving, self._fold_wait, self.rejoin = LEAVE_ROUNDS, 0, True
            return
        # shut in behind a wall, or on my way round the end of the line in a corridor too
        # narrow for a second lane, where that way is longer than a link
        if not self.shaped and self._fold_stuck() and (walled or self._lane_end != 0.0):
            self.leaving, self._fold_wait, self.rejoin = LEAVE_ROUNDS, 0, False
            self._end_trip = not walled
            return
        pm = self._fresh(self.parent) if self.parent != NONE else None
        pinned = (
            walled
            and self.on_path
            and pm is not None
            and (pm.parent == NONE or pm.parent in pm.tug)
            and self.parent in self.held_by
        )
        self._pinned = self._pinned + 1 if pinned else 0
        if self._pinned >= LEAVE_AFTER and self.detour == 0 and self._goal_est is not None:
            self.leaving, self._pinned, self.rejoin = LEAVE_ROUNDS, 0, False
            return
        # a branch robot shut in behind a wall from its parent, held back by their edge as
        # it follows the wall round (module docstring): it goes, as a leaf, to where its
        # parent is now; held round after round, but not always in a row (a step out, a
        # step back), so only leaving the wall starts the count again. Not from a parent
        # that is leaving or on its own way round: it is not where I am to go; and only
        # a leaf: children of mine inside could not take my parent outside
        free = pm is not None and not pm.leaving and self._leaf()
        shut = walled and not self.on_path and self.detour == 0 and self.parent in self.held_by
        self._shut_in = self._shut_in + 1 if shut and free else (self._shut_in if walled else 0)
        there = self._seen.get(self.parent)
        if (
            self._shut_in >= LEAVE_AFTER
            and free
            and there is not None
            and not self.anchored
            and self._someone_to_hang_from()
        ):
            self.leaving, self._shut_in, self.rejoin = LEAVE_ROUNDS, 0, False
            self._detour_to = (there[0], there[1])

    def _someone_to_hang_from(self) -> bool:
        """A robot other than my parent within a link of me, in my tree and staying: as a
        leaf I must hang from someone, and with my parent my only link, leaving changes
        nothing (behind a triangle's back, with the parent at its tip)."""
        for sn, m in self._fresh_msgs().items():
            at = self._seen.get(sn)
            if sn == self.parent or m.parent == NONE or m.leaving or at is None:
                continue
            if math.hypot(at[0], at[1]) <= self.p.safe_link:
                return True
        return False

    def _fold_stuck(self) -> bool:
        """Whether I am the fold of a path that hangs across the shape, or on the line is
        shut in behind a wall (module docstring): on the path, far from my slot, for
        ``FOLD_AFTER`` rounds no nearer to it, and held back by a tree edge now, with my
        two path neighbours within reach of each other."""
        est = self._goal_est
        if not self.on_path or self.detour > 0 or est is None or self.key == self.gmax:
            self._fold_best, self._fold_wait = math.inf, 0
            return False
        d = math.hypot(*est)
        if d < self._fold_best - self.opts.lane_progress:
            self._fold_best, self._fold_wait = d, 0
        else:
            self._fold_wait += 1
        return (
            self._fold_wait >= FOLD_AFTER
            and d > DETOUR_DONE
            and bool(self.held_by)
            and self._folded
        )

    @property
    def _taut(self) -> bool:
        """On a ring or a square: whether I am on a rope hung round the shape, where no
        robot can fold: on the path, far from my slot and for ``FOLD_AFTER`` rounds no
        nearer it, with my two path neighbours out of reach of each other. Then I go to
        their midpoint, the paper's step, and not to my slot (``motion._own_goal``)."""
        est = self._goal_est
        return (
            self.shaped
            and closed(self.opts.shape)
            and self._fold_wait >= FOLD_AFTER
            and not self._folded
            and est is not None
            and math.hypot(*est) > DETOUR_DONE
        )

    @property
    def _detour_done(self) -> bool:
        """Near enough my slot to jump back on the path."""
        est = self._goal_est
        return est is not None and math.hypot(*est) < DETOUR_DONE
