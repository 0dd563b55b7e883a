"""Zhou et al.'s topological sorting, as it runs on one robot (SPEC §4): the robot's state,
its round, and its message.

The controller is built from its own serial number, value and parameters, and is called
with only its inbox and its own sensor readings. Everything else it knows, it was told.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from controllers.connectivity import Kept
from controllers.messages import NONE, Key, Message
from controllers.params import RobotParams
from controllers.readings import Readings, Vec
from controllers.slots import ZERO, turn
from controllers.sorting.detour import Detour
from controllers.sorting.election import Election
from controllers.sorting.motion import Motion
from controllers.sorting.operations import Operations, _Accepted, _Request
from controllers.sorting.recovery import Recovery
from controllers.sorting.trees import Trees


@dataclass(frozen=True, slots=True)
class Decision:
    """What the sort wants this round; the message goes out after the step is known
    (``moved``), so none is built here."""

    goal_step: Vec  # where the sorting rule wants to go this round, own frame, <= speed
    # tree neighbours (own frame, slack for a position last heard some rounds ago) that the
    # step must stay in range of
    keep: tuple[Kept, ...]
    keep_ids: tuple[int, ...] = ()  # the serial number of each kept neighbour


class SortingController(Election, Trees, Operations, Recovery, Motion, Detour):
    """One robot's sort, one phase per mixin: election, trees, operations and handshake,
    recovery, motion, and the detour off the path (one file each in this package)."""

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
        self._fresh_for: tuple = ()  # the (round, epoch, root) of ``_fresh_table``
        self._fresh_table: dict[int, Message] = {}
        # where each comm neighbour was when last heard (own frame, moved with my own
        # steps since) and that round: a lost message hides its sender for a round or two
        self._seen: dict[int, tuple[float, float, int]] = {}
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
        self._beat_best = 0  # the election: the highest seq the root has sent me
        self._beat_round = 0  # and the round it came (``election._root_gone``)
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
        self.span = 0  # the path's length as I last knew it (``trees._chain``)
        self.top: Key = self.key  # the largest key from the root down to me (``trees._chain``)
        self._goal_est: Vec | None = None  # my slot, filtered over rounds (own frame)
        self._hold_n = 0  # readings in that mean, with a noisy sensor (``_noisy_goal``)
        self._scatter = 0.0  # and their mean square distance from it
        self._lane_best = math.inf  # nearest I have come to my slot lately
        self._lane_wait = 0  # rounds without getting nearer
        self._lane_from = math.inf  # how far my slot was when I last took a lane
        self._lane_not = 0.0  # the side of a lane that brought me no nearer (0: none)
        self._lane_rounds = 0  # rounds left in the lane beside the line
        self._lane_side = 0.0
        self._lane_end = 0.0  # the end of the line I go round to the other side (-1 min, +1 max)
        self._end_trip = False  # off the path for that way round (``detour.py``)
        self._band_end = 0.0  # as a branch robot: the end I go round (2x: crossing over)
        self._band_best, self._band_wait = math.inf, 0
        self._band_held = 0  # rounds my parent's edge held me back on that way round
        self._off_path = 0  # rounds in a row off the main path
        self._accepted_at = -100  # round I last accepted a request
        self.held_by: tuple[int, ...] = ()  # the tree neighbours whose edge cut my step (tug)
        self._tuggers: list[int] = []  # tree neighbours that told me I hold them back
        # how far my own goal is: of two robots that hold each other back, the one with
        # the farther to go is followed, and the other waits (no tug of war)
        self.need = 0.0
        self._tug: tuple[int, int] = (NONE, 0)  # whom I follow, and until which round
        self.following = NONE  # the tugger my aim is this round (NONE: my own goal)
        self.going_round = NONE  # the tugger I go round a wall to (it leaves me room)
        self._keep_ids: tuple[int, ...] = ()
        # a robot the min holds back from behind a wall leaves the path (detour.py)
        self._pinned = 0  # rounds in a row the min's edge cut my step beside a wall
        self._shut_in = 0  # rounds my parent's edge cut my step beside a wall, off the path
        self._detour_to: Vec | None = None  # off the path: where my detour goes (own frame)
        self._rehang = 0  # rounds in a row my parent's edge held me back on my detour
        self._at_slot = 0  # rounds in a row on my own way round, at my slot as I knew it
        self._roped = 0  # rounds in a row my parent's edge held me back as I followed a child
        self._rope_child = NONE  # that child
        self._far_since = -1  # round since which my path parent stood far off (-1: it does not)
        self._far_parent = NONE  # that parent
        self.leaving = 0  # rounds left asking my children to take my parent (0: not)
        self.detour = 0  # rounds left on my own way round, hanging from a new parent
        self._go_round: int | None = None  # the round I joined a tree that goes
        # a path robot hanging across a shape leaves the path too (detour.py)
        self._fold_best = math.inf  # nearest I have come to my slot lately
        self._fold_wait = 0  # rounds without getting nearer
        self._folded = False  # my path neighbours are within reach of each other (this round)
        self.rejoin = False  # leaving as that fold: back as a branch robot, not on a detour
        # a formation other than the line (controllers/shapes.py): the robots in my
        # subtree, in the tree (the root's count, copied down), and the shape's heading in
        # the root's frame, which the root fixes once it knows where the max is
        self.shaped = self.slots and self.opts.shape != "line"
        self.size = 1
        self.count = 0
        self.heading: float | None = None
        self.kept_heading: float | None = None  # the shape's, in my frame, from before a fault
        self.last_min: Vec | None = None  # where I last knew the min to be (own frame, shapes)
        self.kept_anchor: Vec | None = None  # and where it was, should I be the new root
        self.anchor_best = math.inf  # the nearest the new root has got to it
        self.anchor_wait = 0  # rounds it has got no nearer
        self._size_since = 0  # the round the root's subtree size last changed
        self.factor = 1.0  # on the shape's spacing this round (trees.close_up)
        self.closing = 0  # rounds since the path came to hold every robot (0: it does not)
        self.stray_word = 0  # rounds left to the word of a stray at or below me (trees._count)
        self._close_wait = 0  # the root: rounds in a row the closing has waited for strays
        self._stray_best = math.inf  # nearest I have come to my slot since it last moved
        self._stray_last = math.inf  # how far from it I was a round ago
        self._stray_rank = NONE  # my rank when it last moved
        self._stray_wait = 0  # rounds without getting nearer (trees._nearing)
        self._stalled = 0  # rounds in a row I followed a tugger without moving (shapes)
        self._untugged_until = 0  # till this round I go my own way, tugged or not
        # experimental line-of-sight rule: on, and rounds an operation has been held up by it
        self._sight = self.opts.line_of_sight
        self._sight_wait = 0

    @property
    def anchored(self) -> bool:
        """The min and the max hold still once the tree is built (SPEC §4.3): a stretched
        edge to them is for the other end to shrink. A shape other than the line has the
        max in a slot of its own, so only the min is anchored."""
        return self.go and (self.parent == NONE or (self.key == self.gmax and not self.shaped))

    def moved(self, step: Vec, held_by: tuple[int, ...] = (), walled: bool = False) -> Message:
        """My own commanded step this round, and the message that goes out after it.

        Remembered neighbours shift the other way. My vectors to the ends are corrected by
        the step too: a receiver adds them to where it senses me next round, after this
        step, so the chain along the path is exact instead of one round behind per hop.
        """
        self.held_by = held_by if self.slots else ()
        if self.slots:
            self._pin(walled)
        if self.shaped:
            self._tug_stalled(step)
        sx, sy = step
        if sx == 0.0 and sy == 0.0:
            return self._message()
        self._seen = {sn: (x - sx, y - sy, t) for sn, (x, y, t) in self._seen.items()}
        if self._goal_est is not None:
            self._goal_est = (self._goal_est[0] - sx, self._goal_est[1] - sy)
        if self._detour_to is not None:
            self._detour_to = (self._detour_to[0] - sx, self._detour_to[1] - sy)
        if self.last_min is not None:
            self.last_min = (self.last_min[0] - sx, self.last_min[1] - sy)
        if self.kept_anchor is not None:
            self.kept_anchor = (self.kept_anchor[0] - sx, self.kept_anchor[1] - sy)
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
        for sn in [sn for sn, v in seen.items() if v[2] < horizon]:
            del seen[sn]
        if len(seen) == len(readings.neighbours):
            return readings
        nb = {sn: (v[0], v[1]) for sn, v in seen.items()}
        return Readings(nb, readings.discs, readings.walls)

    def age(self, sn: int) -> int:
        """Rounds since I last heard ``sn`` (0 for a robot I have no position of)."""
        v = self._seen.get(sn)
        return 0 if v is None else self.round - v[2]

    def step(self, inbox: list[Message], readings: Readings) -> Decision:
        self.round += 1
        self.aim = ZERO  # where I am heading this round, own frame, not cut to one step
        self.following = self.going_round = NONE
        self._folded = False
        readings = self._recall(readings)
        for m in inbox:
            self.heard[m.sn] = (m, self.round)
        if self.round % 4 == 0:  # forgetting need not be exact to the round
            horizon = self.round - self.opts.neighbour_timeout
            self.heard = {sn: mt for sn, mt in self.heard.items() if mt[1] >= horizon}
        newest = self.epoch
        for m, _ in self.heard.values():
            if m.epoch > newest:
                newest = m.epoch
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
                if self.sn in m.tug
                and t >= now - 1
                and m.epoch == self.epoch
                and (m.need, m.key) > (self.need, self.key)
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
        return Decision(goal, keep, self._keep_ids)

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
            need=self.need,
            follows=self.going_round,
            leaving=self.leaving > 0 or self.detour > 0,  # a leaf to be, or one on its way
            size=self.size if self.shaped else 0,
            count=self.count if self.shaped else 0,
            heading=self.heading if self.shaped else None,
            closing=self.closing if self.shaped else 0,
            stray_word=self.stray_word if self.shaped else 0,
            top=self.top if self.shaped else None,
        )
