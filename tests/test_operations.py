"""Each topological operation on a small hand-built tree, before and after (SPEC §4.2)."""

import math

import pytest
from harness import NONE, HandSwarm

from controllers.params import RobotParams

pytestmark = pytest.mark.usefixtures("either_engine")


def line(*xs):
    return [(float(x), 0.0) for x in xs]


def test_insertion_branch_sibling_joins_path():
    # path A(1) - U(5) - M(9); S(3) a branch child of A: p < s < u, so U takes S
    a, u, m, s = line(0, 10, 20, 5)
    sw = HandSwarm(
        {0: (1, a), 1: (5, u), 2: (9, m), 3: (3, s)},
        parents={0: NONE, 1: 0, 2: 1, 3: 0},
    )
    assert sw.run_until_change() == (1, 0, 3)
    for _ in range(3):
        sw.step()
    assert sw.ctrl[3].on_path and sw.ctrl[1].on_path


def test_deletion_when_parent_larger():
    # path A(1) - P(8) - U(5) - M(9): p > u, so U takes its grandparent A and P leaves
    a, p, u, m = line(0, 5, 10, 15)
    sw = HandSwarm(
        {0: (1, a), 1: (8, p), 2: (5, u), 3: (9, m)},
        parents={0: NONE, 1: 0, 2: 1, 3: 2},
    )
    assert sw.run_until_change() == (2, 1, 0)
    for _ in range(3):
        sw.step()
    assert not sw.ctrl[1].on_path


def test_deletion_when_grandparent_larger():
    # path A(0) - G(6) - P(2) - U(7) - M(9): g > p, so U takes G.
    # A is out of P's reach so P cannot delete itself first.
    a, g, p, u, m = line(0, 20, 30, 35, 40)
    sw = HandSwarm(
        {0: (0, a), 1: (6, g), 2: (2, p), 3: (7, u), 4: (9, m)},
        parents={0: NONE, 1: 0, 2: 1, 3: 2, 4: 3},
    )
    assert sw.run_until_change() == (3, 2, 1)


def test_navigation_to_minimum():
    # path A(1) - P(5) - M(9); U(3) a branch child of P with u < p: U takes A
    a, p, m, u = line(0, 10, 20, 12)
    sw = HandSwarm(
        {0: (1, a), 1: (5, p), 2: (9, m), 3: (3, u)},
        parents={0: NONE, 1: 0, 2: 1, 3: 1},
    )
    assert sw.run_until_change() == (3, 1, 0)


def test_navigation_to_maximum():
    # path A(1) - S(4) - M(9); U(6) a branch child of A with u > p and u > s: U takes S
    a, s, m, u = line(0, 10, 20, 3)
    sw = HandSwarm(
        {0: (1, a), 1: (4, s), 2: (9, m), 3: (6, u)},
        parents={0: NONE, 1: 0, 2: 1, 3: 0},
    )
    assert sw.run_until_change() == (3, 0, 1)


def test_two_requests_one_parent_one_acceptance():
    # U1(3) and U2(2), branch children of P(5), both navigate to A in the same round
    a, p, m, u1, u2 = line(0, 10, 20, 12, 8)
    sw = HandSwarm(
        {0: (1, a), 1: (5, p), 2: (9, m), 3: (3, u1), 4: (2, u2)},
        parents={0: NONE, 1: 0, 2: 1, 3: 1, 4: 1},
    )
    for _ in range(5):
        sw.step()
        requests = {sn: m.request_to for sn, m in sw.outbox.items()}
        if requests[3] != NONE or requests[4] != NONE:
            break
    assert requests[3] == 0 and requests[4] == 0  # both ask A in the same round
    sw.step()
    assert sw.outbox[0].accept_to in (3, 4)  # A answers exactly one of them
    accepted = sw.outbox[0].accept_to
    sw.step()
    moved = {sn for sn in (3, 4) if sw.ctrl[sn].parent == 0}
    assert moved == {accepted}


def test_no_operation_without_go():
    a, u, m, s = line(0, 10, 20, 5)
    sw = HandSwarm({0: (1, a), 1: (5, u), 2: (9, m), 3: (3, s)})
    sw.step()
    assert all(d.goal_step == (0.0, 0.0) for d in sw.decisions.values())


def test_an_insertion_on_a_shape_leaves_no_robot_above_it_off_the_path():
    # path R(0) - Q(1) - A(2) - U(6) - M(9); S(4) a branch child of A: U takes S. The
    # word that the max is below S comes a round after U's; on the line, A and then Q
    # each leave the path for a round, and a shape's growth waited on that
    value = {0: 0, 1: 1, 2: 2, 3: 6, 4: 9, 5: 4}
    x = {0: 0, 1: 6, 2: 12, 3: 18, 4: 24, 5: 15}
    sw = HandSwarm(
        {k: (value[k], (float(x[k]), 0.0)) for k in value},
        parents={0: NONE, 1: 0, 2: 1, 3: 2, 4: 3, 5: 2},
        params=RobotParams.of(rule="slots", shape="spiral"),
    )
    assert sw.run_until_change() == (3, 2, 5)
    for _ in range(6):
        sw.step()
        assert all(sw.ctrl[k].on_path for k in (0, 1, 2, 3, 4, 5))


def _hung_ahead(shape: str) -> HandSwarm:
    # path R(0) - P1(10) - ... - P12(120) round a loop (radius 40) whose ends P1 and P12
    # stand near each other; U(5) hangs from P12, far ahead of its place (after R). In
    # U's reach: P1 and P12 only, so no path robot below its key to jump to, nor its
    # grandparent P11
    at = [(10.0, -20.0)] + [
        (40 * math.cos(math.radians(a)), 40 + 40 * math.sin(math.radians(a)))
        for a in range(-90, 250, 30)
    ]
    robots = {k: (10 * k, p) for k, p in enumerate(at)}
    robots[13] = (5, (-8.0, -3.0))
    parents = {k: k - 1 for k in range(13)} | {0: NONE, 13: 12}
    return HandSwarm(robots, parents=parents, params=RobotParams.of(rule="slots", shape=shape))


def test_on_a_ring_a_robot_far_ahead_of_its_place_jumps_back():
    # to the smallest key above its own in reach, P1, eleven places back of its parent;
    # the paper's navigation would take P11, one place back, once in its reach
    assert _hung_ahead("ring").run_until_change() == (13, 12, 1)


def test_on_the_line_a_robot_ahead_of_its_place_does_not_jump_back():
    assert _hung_ahead("line").run_until_change() is None
