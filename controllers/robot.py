"""Everything that runs on one robot: sorting rule, then avoidance, then the link guard."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from controllers.avoidance import AvoidanceFilter, make_filter
from controllers.bug import BoundaryFollower
from controllers.connectivity import limit_step, pull_back
from controllers.messages import NONE, TUG, Message
from controllers.params import RobotParams
from controllers.readings import Readings, Vec
from controllers.sorting import Decision, SortingController

STUCK_ROUNDS = 3  # a robot this long without progress is jammed
ESCAPE_ROUNDS = 5  # and then follows the widest gap all around for this long
CREEP = 6.0  # within this many radii of its aim, a robot takes the free part of the way


@dataclass(frozen=True, slots=True)
class Command:
    message: Message
    step: Vec  # displacement wanted this round, own frame
    waited: bool


class Robot:
    def __init__(
        self,
        sn: int,
        value: float,
        params: RobotParams,
        avoidance: str | AvoidanceFilter,
        rng: np.random.Generator,
    ) -> None:
        self.params = params
        self.brain = SortingController(sn, value, params, rng)
        self.avoid = make_filter(avoidance) if isinstance(avoidance, str) else avoidance
        # a filter that can also get a robot out of a jam (see ``escape``)
        # (under the slots rule on a shape, one that slides out from between two neighbours
        # too; on the line it slowed the U traps and left one of 8 random Us unformed)
        so = params.sorting
        escape = "escape_free" if so.rule == "slots" and so.shape != "line" else "escape"
        self.escape = getattr(self.avoid, escape, None)
        # and one that can creep straight into a tight place (slots rule, see ``CREEP``)
        self.creep = getattr(self.avoid, "straight", None)
        # and one that wants the step finally taken, as its odometry (ORCA)
        self.odometry = getattr(self.avoid, "commanded", None)
        self.stuck = 0  # rounds in a row with a goal and (almost) no way toward it
        self.escaping = 0  # rounds left in escape mode
        # slots rule: behind a concave obstacle, follow its boundary (controllers/bug.py)
        self.follower = BoundaryFollower() if params.sorting.rule == "slots" else None
        self._following = NONE

    def step(self, inbox: list[Message], readings: Readings) -> Command:
        d = self.brain.step(inbox, readings)
        p = self.params
        goal = d.goal_step
        if self.follower is not None and self.brain.following != self._following:
            # a new aim (a tugger's way, or back to my own goal): the side I follow a wall
            # by was chosen for the old one
            self._following = self.brain.following
            self.follower = BoundaryFollower()
        if self.follower is not None and readings.walls:
            around = self.follower.step(
                self.brain.aim,
                readings,
                p,
                tether=self.brain.following != NONE,
                held=bool(self.brain.held_by) and self.brain.followed,
                taut=bool(self.brain.held_by),
                may_turn=self.brain.detour > 0,
            )
            if around is not None:
                goal = around
        elif self.follower is not None:
            self.follower.active = False
        avoid = self.avoid
        if self.escaping > 0 and self.escape is not None:
            self.escaping -= 1
            avoid = self.escape
        f = avoid(goal, readings, p)
        slots = self.follower is not None  # the follower exists only under the slots rule
        to_aim = math.hypot(*self.brain.aim)
        creeping = False
        if (
            slots
            and self.creep is not None
            and not self.follower.active
            and to_aim < CREEP * p.hardware.radius
        ):
            c = self.creep(goal, readings, p)
            if math.hypot(*c.step) >= 1e-3:  # slow, but on the way: not stuck
                f, creeping = c, True
        step = limit_step(f.step, d.keep, p.safe_link, p.hardware.speed)
        # who held me back, from the step I wanted: a pull-back below would hide it, and a
        # robot following a boundary would then step out and back for ever, untugged
        held_by = _holders(f.step, step, d, p) if slots else ()
        if step == (0.0, 0.0) and not self.brain.anchored:
            back = pull_back(list(d.keep), p.safe_link, p.hardware.speed)
            if back is not None:  # a stretched edge: step back toward it, avoiding as ever
                f = self.avoid(back, readings, p)
                step = limit_step(f.step, d.keep, p.safe_link, p.hardware.speed)
        want = math.hypot(*goal)
        got = math.hypot(*step)
        # within a disc of its aim, a robot is as good as there: escaping would only take
        # it away and back, over and over (slots rule; the paper's rule is unchanged)
        near = slots and to_aim < 2 * p.hardware.radius
        # a robot held back by a tree edge is waiting for its neighbour, not jammed: an
        # escape would only lead it away from where the neighbour is coming
        held = bool(held_by)
        if want > 0.05 and got < 0.1 * want and not (near or creeping or held):
            self.stuck += 1
            if self.stuck >= STUCK_ROUNDS and self.escape is not None:
                self.escaping, self.stuck = ESCAPE_ROUNDS, 0
        else:
            self.stuck = 0
        if self.odometry is not None:
            self.odometry(step)
        walled = self.follower is not None and self.follower.active
        return Command(self.brain.moved(step, held_by, walled), step, f.waited)


def _holders(wanted: Vec, got: Vec, d: Decision, p: RobotParams) -> tuple[int, ...]:
    """The tree neighbours whose edge alone cuts my step to less than half: all of them,
    since a robot held by two edges gets nowhere if only one comes its way (up to ``TUG``
    of them, the lowest serial numbers, in a message of fixed size)."""
    w = math.hypot(*wanted)
    if w < 0.05 or math.hypot(*got) > 0.5 * w:
        return ()
    return tuple(
        sorted(
            sn
            for sn, q in zip(d.keep_ids, d.keep, strict=True)
            if math.hypot(*limit_step(wanted, (q,), p.safe_link, p.hardware.speed)) < 0.5 * w
        )[:TUG]
    )
