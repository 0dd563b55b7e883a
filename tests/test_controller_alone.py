"""A controller is built from and driven with only its own data: no world at all."""

import inspect
import math

import pytest
from harness import HandSwarm

from controllers.sorting import SortingController

pytestmark = pytest.mark.usefixtures("either_engine")


def test_constructor_takes_only_own_data():
    params = list(inspect.signature(SortingController.__init__).parameters)
    assert params == ["self", "sn", "value", "params", "rng"]
    step = list(inspect.signature(SortingController.step).parameters)
    assert step == ["self", "inbox", "readings"]


def test_three_robots_elect_and_the_middle_one_heads_for_the_midpoint():
    # values 7 (min-to-be is robot 2), positions off the line
    sw = HandSwarm({0: (5.0, (10.0, 0.0)), 1: (9.0, (20.0, 0.0)), 2: (1.0, (0.0, 0.0))})
    sw.pos[0] = (10.0, 6.0)
    for _ in range(40):
        sw.step()
    c = sw.ctrl
    assert all(x.root == (1.0, 2) for x in c.values())
    assert c[0].parent == 2 and c[1].parent == 0  # tree: min <- 0 <- max
    assert c[0].on_path and c[0].fparent == 1
    gx, gy = sw.decisions[0].goal_step  # toward (10, 0), the midpoint of 2 and 1
    assert gx == 0.0 or abs(gx) < 1e-9
    assert gy < 0 and math.isclose(math.hypot(gx, gy), 1.0)
    assert sw.decisions[2].goal_step == (0.0, 0.0)  # the min holds still
    assert sw.decisions[1].goal_step == (0.0, 0.0)  # and so does the max


class _TurnedSwarm(HandSwarm):
    """The same swarm, each robot's sensors turned by its own heading."""

    def __init__(self, robots, headings):
        super().__init__(robots)
        self.headings = headings

    def readings(self, sn):
        rd = super().readings(sn)
        c, s = math.cos(-self.headings[sn]), math.sin(-self.headings[sn])
        return type(rd)({o: (c * x - s * y, s * x + c * y) for o, (x, y) in rd.neighbours.items()})


def test_decisions_depend_on_the_robot_s_own_frame_only():
    # the same swarm twice, once with every robot turned: each goal step turns with its
    # robot, and every parent choice is the same; a controller that used anything but its
    # own readings and inbox (a global axis, a true position) would break this
    robots = {i: (float((7 * i) % 11), (3.0 * i, 2.0 * ((i * 5) % 7))) for i in range(8)}
    heads = {i: 0.37 * i - 1.0 for i in robots}
    a, b = HandSwarm(robots), _TurnedSwarm(robots, heads)
    moved = 0
    for _ in range(60):
        a.step()
        b.step()
        assert a.parents() == b.parents()
        for sn in robots:
            (ax, ay), (bx, by) = a.decisions[sn].goal_step, b.decisions[sn].goal_step
            c, s = math.cos(-heads[sn]), math.sin(-heads[sn])
            assert math.isclose(c * ax - s * ay, bx, abs_tol=1e-9)
            assert math.isclose(s * ax + c * ay, by, abs_tol=1e-9)
            moved += math.hypot(ax, ay) > 1e-6
    assert moved > 0  # the robots did want to move
