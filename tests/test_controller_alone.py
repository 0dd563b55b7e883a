"""A controller is built from and driven with only its own data: no world at all."""

import inspect
import math

from harness import HandSwarm

from controllers.sorting import SortingController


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
