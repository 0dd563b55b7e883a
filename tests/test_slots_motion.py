"""The slots rule's motion aids, each driven by hand: the tug (who follows whom, for how
long, and the room left on the edge), the hold after go, creeping straight into a tight
place, keeping cut-off neighbours in range, which way a wall is followed, and where an
approach aims."""

import dataclasses
import math

import numpy as np
import pytest
from harness import HandSwarm

from controllers.bug import BoundaryFollower
from controllers.fgm import FollowTheGap
from controllers.params import RobotParams
from controllers.readings import Readings, Segment
from controllers.shapes import LOOSE, slot_point
from controllers.sorting import FOLLOW_GIVE, GO_HOLD, TUG_MEMORY, TUG_SLACK
from controllers.sorting.trees import CLOSE_HOLD, STRAY, STRAY_STUCK, STRAY_WORD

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
    # the max: "you hold me back, and I have farther to go than you"
    sw.outbox[2] = dataclasses.replace(sw.outbox[2], tug=(1,), need=50.0)
    sw.step()
    tugged = sw.decisions[1].goal_step
    assert _cos(tugged, to_max) > 0.999 and math.hypot(*tugged) > 0.5


def test_of_two_robots_that_hold_each_other_back_the_one_with_farther_to_go_leads():
    # both say "you hold me back": followed both ways, they would swap every round (a tug
    # of war that kept a robot in a U for good); only the one with farther to go leads
    sw = _path_of_three()
    to_max = (24.0 - 2.0, 0.0 + 6.0)
    mine = sw.ctrl[1].need
    assert mine > 1.0
    sw.outbox[2] = dataclasses.replace(sw.outbox[2], tug=(1,), need=mine / 2)
    sw.step()
    assert _cos(sw.decisions[1].goal_step, to_max) < 0.98  # its own way
    sw.outbox[2] = dataclasses.replace(sw.outbox[2], tug=(1,), need=mine * 2)
    sw.step()
    assert _cos(sw.decisions[1].goal_step, to_max) > 0.999  # the tugger's way


def test_a_tug_from_behind_a_wall_is_followed_until_it_is_old():
    # a tug is heard once. In the open it is followed that round only; with a wall across
    # the straight way to the tugger, on for TUG_MEMORY rounds, then back to its own way
    sw = _path_of_three()
    to_max = (24.0 - 2.0, 0.0 + 6.0)
    sw.outbox[2] = dataclasses.replace(sw.outbox[2], tug=(1,), need=50.0)
    sw.step()
    assert _cos(sw.decisions[1].goal_step, to_max) > 0.999
    sw.step()
    assert _cos(sw.decisions[1].goal_step, to_max) < 0.98
    sw.readings = _walled_toward_max(sw)  # a wall 1.5 away, across the way to the max
    sw.outbox[2] = dataclasses.replace(sw.outbox[2], tug=(1,), need=50.0)
    for _ in range(TUG_MEMORY):
        sw.step()
        assert sw.ctrl[1].following == 2
        assert _cos(sw.decisions[1].goal_step, to_max) > 0.999
    for _ in range(2):
        sw.step()
    assert sw.ctrl[1].following == -1


def test_room_is_left_on_the_edge_to_a_robot_going_round_a_wall_to_me():
    sw = _path_of_three()
    d = sw.decisions[2]
    slack = dict(zip(d.keep_ids, (k[2] for k in d.keep), strict=True))
    assert slack[1] == 0.0
    sw.outbox[1] = dataclasses.replace(sw.outbox[1], follows=2)
    sw.step()
    d = sw.decisions[2]
    slack = dict(zip(d.keep_ids, (k[2] for k in d.keep), strict=True))
    assert slack[1] == FOLLOW_GIVE
    # a follower that another edge holds back cannot take the room: it would only shorten
    # the rope it hangs on (a robot next to the min, which never moves)
    sw.outbox[1] = dataclasses.replace(sw.outbox[1], follows=2, tug=(0,))
    sw.step()
    d = sw.decisions[2]
    slack = dict(zip(d.keep_ids, (k[2] for k in d.keep), strict=True))
    assert slack[1] == 0.0


def test_a_follower_never_has_farther_to_go_than_its_tugger():
    # going the tugger's way takes a robot from its own goal: were its need its own
    # distance, it would soon outbid the tugger, turn back, and follow again, by turns.
    # Behind a wall a tug is followed on after the tugger's need has fallen below mine
    sw = _path_of_three()
    sw.readings = _walled_toward_max(sw)
    sw.outbox[2] = dataclasses.replace(sw.outbox[2], tug=(1,), need=50.0)
    sw.step()
    for _ in range(3):
        sw.outbox[2] = dataclasses.replace(sw.outbox[2], tug=(), need=0.5)
        sw.step()
        c = sw.ctrl[1]
        assert c.following == 2
        assert math.hypot(*c._own_goal(c._recall(sw.readings(1)), (0, 0), False)) > 1.0
        assert (c.need, c.key) < (0.5, sw.outbox[2].key)


def _walled_toward_max(sw):
    """Robot 1's readings with a wall 1.5 away across its straight way to the max."""
    to_max = (24.0 - 2.0, 0.0 + 6.0)
    ux, uy = to_max[0] / math.hypot(*to_max), to_max[1] / math.hypot(*to_max)
    cx, cy = 1.5 * ux, 1.5 * uy
    wall = (Segment((cx - 2 * uy, cy + 2 * ux), (cx + 2 * uy, cy - 2 * ux)),)
    plain = sw.readings

    def walled(sn):
        rd = plain(sn)
        return Readings(rd.neighbours, rd.discs, wall) if sn == 1 else rd

    return walled


def test_an_approach_aims_a_step_in_the_open_and_the_whole_way_behind_a_wall():
    # a step is a disc's length, at which the boundary follower counts me as there: an
    # approach inside a U stood at its wall for good. Behind a wall the aim is the partner
    sw = _path_of_three()
    c = sw.ctrl[1]
    c.approach = 2
    open_rd, walled_rd = sw.readings(1), _walled_toward_max(sw)(1)
    pp = open_rd.neighbours[0]
    step = c._own_goal(open_rd, pp, lanes=False)
    assert math.hypot(*step) == pytest.approx(sw.params.hardware.speed)
    assert _cos(step, open_rd.neighbours[2]) > 0.999
    assert c._own_goal(walled_rd, pp, lanes=False) == open_rd.neighbours[2]


def test_the_ends_hold_still_even_when_tugged():
    sw = _path_of_three()
    assert sw.decisions[0].goal_step == (0.0, 0.0)
    assert sw.decisions[2].goal_step == (0.0, 0.0)
    # 1 tells both ends it is held back by them: they still do not move (SPEC §4.3)
    sw.outbox[1] = dataclasses.replace(sw.outbox[1], tug=(2,))
    sw.step()
    assert sw.decisions[2].goal_step == (0.0, 0.0)
    sw.outbox[1] = dataclasses.replace(sw.outbox[1], tug=(0,))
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
        sw.outbox[2] = dataclasses.replace(sw.outbox[2], tug=(3,))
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


def test_a_neighbour_cut_off_from_the_root_is_kept_in_range():
    # 3 hangs from 2 and, as far as 1 can tell, has heard nothing from the root for long
    # (its seq stands still): its parent may be gone, and no tree edge of 1's keeps it;
    # the swarm once walked away from such a subtree before it could re-attach
    robots = {0: (0.0, (0.0, 0.0)), 1: (1.0, (10.0, 0.0)), 2: (2.0, (20.0, 0.0))}
    robots[3] = (3.0, (12.0, 8.0))
    sw = HandSwarm(robots, {0: -1, 1: 0, 2: 1, 3: 2}, SLOTS)
    for _ in range(30):
        sw.step()
    assert 3 not in sw.decisions[1].keep_ids
    lag = sw.ctrl[1].seq - sw.params.sorting.seq_margin - 1
    sw.outbox[3] = dataclasses.replace(sw.outbox[3], seq=lag)
    sw.step()
    assert 3 in sw.decisions[1].keep_ids


def test_on_a_shape_a_neighbour_is_cut_off_when_it_says_it_is_stale():
    # the root's seq comes a few hops a round, so the far end of a long path lags by more
    # than seq_margin; a spiral of 120 once had two robots hold themselves in range of the
    # max for good. On a shape, only a neighbour that says it is stale is kept
    robots = {0: (0.0, (0.0, 0.0)), 1: (1.0, (10.0, 0.0)), 2: (2.0, (20.0, 0.0))}
    robots[3] = (3.0, (12.0, 8.0))
    sw = HandSwarm(robots, {0: -1, 1: 0, 2: 1, 3: 2}, RobotParams.of(rule="slots", shape="spiral"))
    for _ in range(30):
        sw.step()
    lag = sw.ctrl[1].seq - sw.params.sorting.seq_margin - 1
    sw.outbox[3] = dataclasses.replace(sw.outbox[3], seq=lag)
    sw.step()
    assert 3 not in sw.decisions[1].keep_ids
    sw.outbox[3] = dataclasses.replace(sw.outbox[3], seq=lag, stale=True)
    sw.step()
    assert 3 in sw.decisions[1].keep_ids


def _spiral_chain(gap: float) -> HandSwarm:
    """Path 0 <- 1 <- 2 <- 3 on a spiral, ``gap`` apart in a row and held still, so every
    robot but the min stays far from its slot: a stray."""
    robots = {k: (float(k), (gap * k, 0.0)) for k in range(4)}
    return HandSwarm(
        robots, {0: -1, 1: 0, 2: 1, 3: 2}, RobotParams.of(rule="slots", shape="spiral")
    )


def _until_the_hold(sw: HandSwarm, step=lambda: None) -> None:
    for _ in range(100):
        sw.step()
        step()
        if sw.ctrl[0].closing == CLOSE_HOLD:
            return
    raise AssertionError("the root never held its closing count")


def test_while_the_root_waits_for_strays_no_robot_down_the_path_starts_to_close():
    # each robot hears only its path neighbours (20 apart, the radio reaches 25). The root
    # holds its closing count at CLOSE_HOLD while strays remain; counted on a round a
    # hop, robot 3 was 3 rounds past the hold and closing while the root waited
    sw = _spiral_chain(20.0)
    _until_the_hold(sw)
    for _ in range(20):
        sw.step()
    assert sw.ctrl[0].count == 4 and sw.ctrl[0].stray_word > 0
    assert [sw.ctrl[k].closing for k in range(4)] == [CLOSE_HOLD] * 4
    assert [sw.ctrl[k].factor for k in range(4)] == [LOOSE["spiral"]] * 4


def test_strays_that_get_no_nearer_their_slots_stop_holding_the_closing_up():
    # held still, the three strays get no nearer their slots: after STRAY_STUCK rounds
    # they stop saying so and the word dies out, and the spiral closes. A fixed patience
    # (200 rounds) closed it round robots still on their way (spiral-1000 seed 9)
    sw = _spiral_chain(20.0)
    _until_the_hold(sw)
    for _ in range(STRAY_STUCK + STRAY_WORD + 10):
        sw.step()
    assert sw.ctrl[0].closing > CLOSE_HOLD
    assert sw.ctrl[3].factor < LOOSE["spiral"]


def test_a_stray_on_its_way_to_its_slot_holds_the_closing_up():
    # robot 3 goes toward its slot at 0.4 a round, the others are held still: it is a
    # stray that gets nearer, and the root waits for it past the time a stuck one is given
    sw = _spiral_chain(20.0)

    def walk_3() -> None:
        est = sw.ctrl[3]._goal_est
        if est is not None and math.hypot(*est) > 0.4:
            d, (x, y) = math.hypot(*est), sw.pos[3]
            sw.pos[3] = (x + est[0] / d * 0.4, y + est[1] / d * 0.4)

    _until_the_hold(sw, walk_3)
    for _ in range(STRAY_STUCK + STRAY_WORD + 10):
        sw.step()
        walk_3()
    assert math.hypot(*sw.ctrl[3]._goal_est) > STRAY
    assert sw.ctrl[0].closing == CLOSE_HOLD
    assert sw.ctrl[3].factor == LOOSE["spiral"]


def test_the_root_hears_of_a_stray_from_any_path_robot_farther_down():
    # the min hears robot 3, three hops down the path, directly (7 apart in a row). Its
    # child says it knows of no stray, robot 3 that it is one: the min knows of it at
    # once, not when the word has come up the path a hop a round; and once no robot
    # says so, the word is gone
    sw = _spiral_chain(7.0)
    for _ in range(60):
        sw.step()
    assert all(sw.ctrl[k].on_path for k in range(4))

    def say(word_of_3: int) -> None:
        for k in (1, 2):
            sw.outbox[k] = dataclasses.replace(sw.outbox[k], stray_word=0)
        sw.outbox[3] = dataclasses.replace(sw.outbox[3], stray_word=word_of_3)
        sw.step()

    say(STRAY_WORD)
    assert sw.ctrl[0].stray_word == STRAY_WORD - 1
    say(0)
    assert sw.ctrl[0].stray_word == 0


def _follow(walls: tuple[Segment, ...], aim: tuple[float, float]) -> tuple[float, float]:
    f = BoundaryFollower()
    step = f.step(aim, Readings({}, walls=walls), RobotParams(), tether=True)
    assert step is not None and f.active
    return step


def test_a_wall_is_followed_round_its_nearer_end_when_that_end_is_in_sight():
    # a wall 1 above me from x = -3 (its end, in sight) to the edge of my sensing at the
    # right; the aim is beyond it, a little to the right. Bug2's tangent rule turns right,
    # where the wall goes on out of sight; round the end in sight is the short way, and
    # for a robot on a tether the only one
    reach = RobotParams().hardware.sense_range
    right = math.sqrt(reach**2 - 1.0)
    wall = (Segment((-3.0, 1.0), (right, 1.0)),)
    assert _follow(wall, (1.0, 20.0))[0] < 0
    # with no end in sight, it is the tangent toward the aim
    wall = (Segment((-right, 1.0), (right, 1.0)),)
    assert _follow(wall, (1.0, 20.0))[0] > 0


def test_a_robot_held_by_an_edge_hugs_the_wall_it_follows():
    # a wall 1.2 below me, followed to the right: loose, the kept distance (1.3) is about
    # where I am; held back by a tree edge, I close in, since a rope round a wall is
    # shortest along it
    wall = (Segment((-4.0, -1.2), (4.0, -1.2)),)
    rd, p = Readings({}, walls=wall), RobotParams()
    loose, taut = BoundaryFollower(), BoundaryFollower()
    a = loose.step((0.0, -20.0), rd, p, tether=True)
    b = taut.step((0.0, -20.0), rd, p, tether=True, taut=True)
    assert a is not None and b is not None and taut.keep > taut.taut_keep
    assert b[1] < a[1] - 0.1  # toward the wall
    assert b[1] < 0 <= a[1] + 0.1


def test_a_follower_held_back_by_its_tether_turns_round():
    # the way round a wall that a tree edge keeps cutting is longer than the rope: after
    # turn_after rounds of that, the other way; the next turn takes twice as long. Only
    # a robot that may turn does (a leaf on its detour)
    wall = (Segment((-4.0, -1.2), (4.0, -1.2)),)
    rd, p = Readings({}, walls=wall), RobotParams()
    f = BoundaryFollower()
    first = f.step((0.0, -20.0), rd, p, tether=True)
    side = f.side
    for _ in range(3 * f.turn_after):
        f.step((0.0, -20.0), rd, p, tether=True, taut=True)
    assert f.side == side
    for _ in range(f.turn_after - 1):
        f.step((0.0, -20.0), rd, p, tether=True, taut=True, may_turn=True)
    assert f.side == side
    turned = f.step((0.0, -20.0), rd, p, tether=True, taut=True, may_turn=True)
    assert f.side == -side and turned[0] * first[0] < 0  # along the wall the other way
    for _ in range(2 * f.turn_after - 1):
        f.step((0.0, -20.0), rd, p, tether=True, taut=True, may_turn=True)
    assert f.side == -side
    f.step((0.0, -20.0), rd, p, tether=True, taut=True, may_turn=True)
    assert f.side == side


def test_a_lane_that_brought_me_no_nearer_is_not_taken_again():
    # two robots on one side of the line, going opposite ways, both took the lane on
    # their side and met head on in it, time after time (paper-60 seed 35); the next
    # lane after one that brought no progress is on the other side
    sw = _path_of_three()
    c, opts = sw.ctrl[1], sw.params.sorting
    rd = c._recall(sw.readings(1))
    goal = (c._goal_est[0] + 4.0, c._goal_est[1])  # 4 along the line, off it to one side
    c._lane_from = math.inf  # standing still by hand, it took lanes already

    def new_lane(goal):
        c._lane_rounds, c._lane_wait = 0, opts.lane_patience
        c._by_lane(goal, rd)
        return c._lane_side

    first = new_lane(goal)
    assert first != 0.0
    assert new_lane(goal) == -first  # no nearer: the other side
    # one that brought me nearer: the side I am on, as ever
    nearer = (goal[0] - 2 * opts.lane_progress, goal[1])
    assert new_lane(nearer) == first


def test_a_short_path_on_a_spiral_reaches_out_to_the_slot_of_the_last_robot():
    # path 0 <- 1 <- 2 (the max), and two children of the min out of everyone else's
    # reach, not yet inserted: the count is 5, the path 3. The max heads for the last slot
    # of the spiral of five, not the third; a slot a hop drew the whole tree in round the
    # min while the path was short
    value = {0: 0.0, 1: 1.0, 2: 9.0, 3: 2.0, 4: 3.0}
    at = {0: (0.0, 0.0), 1: (6.0, 0.0), 2: (12.0, 0.0), 3: (-24.0, 0.0), 4: (0.0, -24.0)}
    sw = HandSwarm(
        {k: (value[k], at[k]) for k in value},
        {0: -1, 1: 0, 2: 1, 3: 0, 4: 0},
        RobotParams.of(rule="slots", shape="spiral"),
    )
    for _ in range(60):
        sw.step()
    assert all(sw.ctrl[k].on_path for k in (0, 1, 2)) and not sw.ctrl[3].on_path
    h, sp = sw.ctrl[2].heading, 1.1 * LOOSE["spiral"]

    def toward(rank: int) -> tuple[float, float]:
        sx, sy = slot_point("spiral", rank, 5, sp)
        x, y = math.cos(h) * sx - math.sin(h) * sy, math.sin(h) * sx + math.cos(h) * sy
        return (x - at[2][0], y - at[2][1])

    step = sw.decisions[2].goal_step
    assert _cos(step, toward(4)) > math.cos(math.radians(3))
    assert _cos(step, toward(2)) < math.cos(math.radians(10))


def _path_keys(sw: HandSwarm) -> list[float]:
    """Keys from the min to the max along the primary tree, as the robots' parents say."""
    top = max(sw.ctrl, key=lambda sn: sw.ctrl[sn].key)
    keys, sn = [], top
    while sn != -1:
        keys.append(sw.ctrl[sn].key[0])
        sn = sw.ctrl[sn].parent
    return keys[::-1]


def test_a_robot_behind_a_descent_is_deleted_rather_than_the_robot_before_it():
    # on a spiral, the path 0, 5, 8 | 1, 9 (a row, 5 apart: every robot hears every
    # other). Robot 3 (key 1) is behind the descent from 8: the paper's deletion has it
    # take robot 1 as parent, so that 8 leaves, and then 5; instead robot 4 takes robot 2,
    # and 1 leaves the path alone
    robots = {k: (v, (5.0 * k, 0.0)) for k, v in enumerate([0.0, 5.0, 8.0, 1.0, 9.0])}
    sw = HandSwarm(
        robots, {0: -1, 1: 0, 2: 1, 3: 2, 4: 3}, RobotParams.of(rule="slots", shape="spiral")
    )
    assert sw.run_until_change(60) == (4, 3, 2)
    assert _path_keys(sw) == [0.0, 5.0, 8.0, 9.0]


def test_no_robot_is_taken_onto_the_path_behind_a_descent():
    # the path 0, 8 | 1, 9 on a spiral, held still where no robot can take its
    # grandparent (robot 2 does not hear the min, the max is 24 from robot 1, beyond
    # the 23.5 a robot switches at), and a branch robot (key 5) hanging from robot 2.
    # The max may not insert it: it would sit behind 8, one more key for the junction
    # to delete; the paper's insertion took it in at once
    robots = {0: (0.0, (0.0, 0.0)), 1: (8.0, (12.0, 0.0)), 2: (1.0, (26.0, 0.0))}
    robots |= {3: (9.0, (36.0, 0.0)), 4: (5.0, (28.0, 4.0))}
    shape = RobotParams.of(rule="slots", shape="spiral")
    sw = HandSwarm(robots, {0: -1, 1: 0, 2: 1, 3: 2, 4: 2}, shape)
    for _ in range(100):
        sw.step()
        assert _path_keys(sw) == [0.0, 8.0, 1.0, 9.0]
    assert sw.ctrl[4].parent == 2 and not sw.ctrl[4].on_path


def test_a_path_robot_below_its_parent_closes_in_on_it():
    # the same path 0, 8 | 1, 9 held still: robot 2 (key 1) is below its parent, 14 away,
    # and hears no grandparent to take. It heads straight for its parent, not for its
    # slot, so that the junction's deletions come within reach
    robots = {0: (0.0, (0.0, 0.0)), 1: (8.0, (12.0, 0.0)), 2: (1.0, (26.0, 0.0))}
    robots |= {3: (9.0, (36.0, 0.0))}
    sw = HandSwarm(robots, {0: -1, 1: 0, 2: 1, 3: 2}, RobotParams.of(rule="slots", shape="spiral"))
    for _ in range(30):
        sw.step()
    gx, gy = sw.decisions[2].goal_step
    assert gx == pytest.approx(-sw.params.hardware.speed) and gy == pytest.approx(0.0)
