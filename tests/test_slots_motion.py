"""The slots rule's motion aids, each driven by hand: the tug, the hold after go, and
creeping straight into a tight place."""

import dataclasses
import math

import numpy as np
from harness import HandSwarm

from controllers.fgm import FollowTheGap
from controllers.params import RobotParams
from controllers.readings import Readings
from controllers.sorting import GO_HOLD, TUG_SLACK

SLOTS = RobotParams.of(rule="slots")


def _cos(a, b) -> float:
    return (a[0] * b[0] + a[1] * b[1]) / (math.hypot(*a) * math.hypot(*b))


def _path_of_three():
    # min 0 at the origin, 1 below the line, max 2 far along it; path 0 <- 1 <- 2
    robots = {0: (0.0, (0.0, 0.0)), 1: (1.0, (2.0, -6.0)), 2: (2.0, (24.0, 0.0))}
    sw = HandSwarm(robots, {0: -1, 1: 0, 2: 1}, SLOTS)
    for _ in range(40):  # frames, ranks and both ends travel along the path
        sw.step()
    return sw


def test_a_tugged_robot_goes_toward_its_tugger():
    sw = _path_of_three()
    to_max = (24.0 - 2.0, 0.0 + 6.0)
    plain = sw.decisions[1].goal_step
    assert _cos(plain, to_max) < 0.98  # on its own it heads for its slot
    assert math.hypot(*to_max) > sw.params.safe_link - TUG_SLACK
    sw.outbox[2] = dataclasses.replace(sw.outbox[2], tug=1)  # the max: "you hold me back"
    sw.step()
    tugged = sw.decisions[1].goal_step
    assert _cos(tugged, to_max) > 0.999 and math.hypot(*tugged) > 0.5


def test_the_ends_hold_still_even_when_tugged():
    sw = _path_of_three()
    assert sw.decisions[0].goal_step == (0.0, 0.0)
    assert sw.decisions[2].goal_step == (0.0, 0.0)
    # 1 tells both ends it is held back by them: they still do not move (SPEC §4.3)
    sw.outbox[1] = dataclasses.replace(sw.outbox[1], tug=2)
    sw.step()
    assert sw.decisions[2].goal_step == (0.0, 0.0)
    sw.outbox[1] = dataclasses.replace(sw.outbox[1], tug=0)
    sw.step()
    assert sw.decisions[0].goal_step == (0.0, 0.0)


def test_a_robot_holds_still_for_a_while_after_its_tree_goes():
    robots = {0: (0.0, (0.0, 0.0)), 1: (1.0, (3.0, -4.0)), 2: (2.0, (10.0, 0.0))}
    sw = HandSwarm(robots, params=SLOTS)
    went = None
    for r in range(80):
        sw.step()
        c = sw.ctrl[1]
        if c.go and went is None:
            went = r
        if went is not None and r - went < GO_HOLD - 1:
            assert sw.decisions[1].goal_step == (0.0, 0.0), r
    assert went is not None
    assert math.hypot(*sw.decisions[1].goal_step) > 0  # and then it moves


def test_creeping_takes_the_free_part_of_the_straight_way_or_slides_along():
    fgm, p = FollowTheGap(), RobotParams()
    reach = 2 * p.hardware.radius + fgm.margin
    # a robot straight ahead, 1.5 reach away: the half-gap rule leaves a quarter reach
    ahead = Readings({}, np.array([[1.5 * reach, 0.0]]))
    out = fgm.straight((1.0, 0.0), ahead, p).step
    assert out[1] == 0.0 and 0 < out[0] <= 0.25 * reach + 1e-9
    # just clear of it, a step half toward it slides along it instead
    touching = Readings({}, np.array([[1.001 * reach, 0.0]]))
    out = fgm.straight((0.7, 0.7), touching, p).step
    assert abs(out[0]) < 1e-9 and out[1] > 0.1


def _held_max():
    # path 0 <- 1 <- 2 <- 3 (the max); 2 will say the max holds it back
    robots = {0: (0.0, (0.0, 0.0)), 1: (1.0, (10.0, 0.0)), 2: (2.0, (20.0, 0.0))}
    robots[3] = (3.0, (18.0, 6.0))
    return HandSwarm(robots, {0: -1, 1: 0, 2: 1, 3: 2}, SLOTS)


def test_the_max_takes_another_parent_when_it_holds_its_parent_back():
    sw = _held_max()
    for _ in range(20):
        sw.step()
    assert sw.ctrl[3].parent == 2  # untugged, it keeps its parent
    for _ in range(30):
        sw.outbox[2] = dataclasses.replace(sw.outbox[2], tug=3)
        sw.step()
        assert sw.decisions[3].goal_step == (0.0, 0.0)  # and it never moves
        if sw.ctrl[3].parent != 2:
            break
    assert sw.ctrl[3].parent == 1  # the nearest it can reach that is not an end


def test_the_max_keeps_its_parent_while_a_child_hangs_on_it():
    # with a robot below it, a new parent could close a cycle: only a leaf re-attaches
    sw = _held_max()
    for _ in range(20):
        sw.step()
    c = sw.ctrl[3]
    c._tuggers = [2]
    msgs = {sn: m for sn, m in sw.outbox.items() if sn != 3}
    rd = c._recall(sw.readings(3))
    assert c._reattach(msgs, rd) == 1
    c.children = [4]
    assert c._reattach(msgs, rd) is None
