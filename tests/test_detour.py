"""The detour off the path, driven by hand: the robot next to the min, held back by the
min's edge while it follows a wall, leaves the path (its child takes the min), hangs as
a leaf from another robot, goes its own way to its slot, and is back on the path there;
and so does a path robot shut in behind a wall, once it gets no nearer its slot."""

import dataclasses
import math

from harness import HandSwarm

from controllers.params import RobotParams
from controllers.sorting.detour import DETOUR_DONE, FOLD_AFTER, LEAVE_AFTER

SLOTS = RobotParams.of(rule="slots")


def _is_tree(parents: dict[int, int], root: int) -> bool:
    for sn in parents:
        seen, at = set(), sn
        while at != root:
            if at in seen or at == -1:
                return False
            seen.add(at)
            at = parents[at]
    return True


def _swarm(x2: float = 20.0) -> HandSwarm:
    # path 0 (min) <- 1 <- 2 <- 3 (max) along y = 0; robot 1 is 8 off its slot at (10, 0)
    robots = {0: (0.0, (0.0, 0.0)), 1: (1.0, (10.0, 8.0)), 2: (2.0, (x2, 0.0))}
    robots[3] = (3.0, (30.0, 0.0))
    sw = HandSwarm(robots, {0: -1, 1: 0, 2: 1, 3: 2}, SLOTS)
    for _ in range(40):  # frames, ranks and both ends travel along the path
        sw.step()
    assert sw.ctrl[1].on_path and sw.ctrl[1]._goal_est is not None
    return sw


def _held(sw: HandSwarm, by: int, walled: bool, rounds: int) -> bool:
    """Robot 1 stands still, its step cut by robot ``by``'s edge; whether it left."""
    for _ in range(rounds):
        sw.step()
        sw.outbox[1] = sw.ctrl[1].moved((0.0, 0.0), (by,), walled)
        if sw.ctrl[1].leaving or not sw.ctrl[1].on_path:
            return True
    return False


def test_the_min_holding_me_back_beside_a_wall_makes_me_leave_the_path():
    sw = _swarm()
    _held(sw, 0, True, LEAVE_AFTER - 1)  # the min's edge, beside a wall
    assert not sw.outbox[1].leaving  # not yet
    _held(sw, 0, True, 1)
    assert sw.outbox[1].leaving
    # its child takes the min (the paper's deletion), then it hangs from robot 2, the
    # nearest that is neither an end nor leaving; the parents stay one tree throughout
    for _ in range(40):
        sw.step()
        assert _is_tree(sw.parents(), 0)
        if sw.ctrl[1].parent == 2:
            break
    assert sw.ctrl[2].parent == 0 and sw.ctrl[1].parent == 2
    assert sw.ctrl[1].detour > 0 and not sw.ctrl[1].on_path


def test_a_robot_without_a_wall_does_not_leave():
    assert not _held(_swarm(), 0, False, 2 * FOLD_AFTER)


def test_held_by_its_child_beside_a_wall_i_leave_only_once_i_get_no_nearer_my_slot():
    # my child can follow me, so the min's rule does not apply; but FOLD_AFTER rounds no
    # nearer my slot, beside a wall, I am shut in: I leave, and my child takes the min
    sw = _swarm()
    assert not _held(sw, 2, True, FOLD_AFTER)  # its first round only sets the mark
    assert _held(sw, 2, True, 1)
    assert sw.outbox[1].leaving


def test_shut_in_i_stay_when_my_child_could_not_take_my_parent():
    # robots 0 and 2 are farther apart than a tree edge: my leaving would break the path
    sw = _swarm(x2=25.0)
    assert not _held(sw, 2, True, 2 * FOLD_AFTER)


def _pinned_behind(sw: HandSwarm, rounds: int, parent_held: bool) -> None:
    """Robot 2 stands still beside a wall, its step cut by its parent's edge (robot 1's),
    while robot 1 says its own parent's edge (the min's) holds it back, or not."""
    for _ in range(rounds):
        # what robot 1 says, as robot 2 hears it this round
        sw.outbox[1] = dataclasses.replace(sw.outbox[1], tug=(0,) if parent_held else ())
        sw.step()
        sw.outbox[2] = sw.ctrl[2].moved((0.0, 0.0), (1,), True)


def test_a_parent_held_back_by_its_own_parent_makes_me_leave_the_path_too():
    # robot 1 cannot follow robot 2: the min's edge holds it back. The rope is as short
    # as if robot 2 hung from the min itself
    sw = _swarm()
    assert sw.ctrl[2].on_path and sw.ctrl[2]._goal_est is not None
    _pinned_behind(sw, LEAVE_AFTER - 1, parent_held=True)
    assert not sw.outbox[2].leaving  # not yet
    _pinned_behind(sw, 1, parent_held=True)
    assert sw.outbox[2].leaving and not sw.outbox[1].leaving


def test_a_parent_free_to_follow_me_keeps_me_on_the_path():
    sw = _swarm()
    _pinned_behind(sw, 2 * LEAVE_AFTER, parent_held=False)
    assert not sw.outbox[2].leaving


def _on_detour() -> HandSwarm:
    """Robot 1 has left the path and hangs from robot 2, on its own way round."""
    sw = _swarm()
    _held(sw, 0, True, LEAVE_AFTER)
    for _ in range(40):
        sw.step()
        if sw.ctrl[1].parent == 2:
            break
    assert sw.ctrl[1].detour > 0
    return sw


def test_on_its_detour_a_robot_goes_to_its_slot_and_is_back_on_the_path_there():
    sw = _on_detour()
    c = sw.ctrl[1]
    # it heads for its slot, and takes no parent on the way
    for _ in range(30):
        sw.step()
        g = sw.decisions[1].goal_step
        x, y = sw.pos[1]
        to_slot = (10.0 - x, 0.0 - y)
        if math.hypot(*to_slot) > DETOUR_DONE:
            assert c.parent == 2
            cos = (g[0] * to_slot[0] + g[1] * to_slot[1]) / (math.hypot(*g) * math.hypot(*to_slot))
            assert cos > 0.99
        sw.pos[1] = (x + g[0], y + g[1])
        sw.outbox[1] = c.moved(g)
        if c.detour == 0:
            break
    # at its slot it jumps back on the path beside the min, and 2 takes it back in
    for _ in range(40):
        sw.step()
        assert _is_tree(sw.parents(), 0)
        if sw.ctrl[2].parent == 1:
            break
    assert sw.parents() == {0: -1, 1: 0, 2: 1, 3: 2}
    assert math.dist(sw.pos[1], (10.0, 0.0)) < DETOUR_DONE


def test_on_its_detour_at_a_slot_the_path_has_left_a_robot_goes_on_as_a_branch_robot():
    """Its slot as it knew it on leaving, with no one there to jump to (the path moved on
    while it was away): it does not wait out its whole detour there."""
    sw = _on_detour()
    c = sw.ctrl[1]
    sw.pos[1] = (40.0, 8.0)  # out of reach of the min, the only robot it could jump to
    c._goal_est = (0.5, 0.0)
    rounds = 0
    while c.detour > 0 and rounds < 3 * LEAVE_AFTER:
        sw.step()
        sw.outbox[1] = c.moved((0.0, 0.0))
        c._goal_est = (0.5, 0.0)
        rounds += 1
    assert c.detour == 0 and c.parent != 0
    assert LEAVE_AFTER - 2 <= rounds <= LEAVE_AFTER + 2
