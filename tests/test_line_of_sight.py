"""The experimental line-of-sight rule: no parent switch across another path robot."""

import math

import pytest
from harness import NONE, HandSwarm

from controllers.params import RobotParams

pytestmark = pytest.mark.usefixtures("either_engine")

# path A(1) - P(8) - U(5) - M(9), with M lying on the segment from U to its grandparent A
ROBOTS = {0: (1, (0.0, 0.0)), 1: (8, (2.0, 3.0)), 2: (5, (4.0, 0.0)), 3: (9, (2.0, 0.0))}
PARENTS = {0: NONE, 1: 0, 2: 1, 3: 2}


def _crossing_switches(sight: bool) -> list[tuple[int, int]]:
    sw = HandSwarm(ROBOTS, PARENTS, RobotParams.of(line_of_sight=sight))
    wide = 2 * sw.params.hardware.radius + sw.params.avoidance.clearance
    out = []
    for _ in range(20):
        before = sw.parents()
        on_path = {sn for sn, c in sw.ctrl.items() if c.on_path}
        sw.step()
        for sn, new in sw.parents().items():
            if new == before[sn] or new == NONE:
                continue
            (ax, ay), (bx, by) = sw.pos[sn], sw.pos[new]
            for other in on_path - {sn, new, before[sn]}:
                x, y = sw.pos[other]
                t = ((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / (
                    (bx - ax) ** 2 + (by - ay) ** 2
                )
                t = max(0.0, min(1.0, t))
                if math.dist((x, y), (ax + t * (bx - ax), ay + t * (by - ay))) < wide:
                    out.append((sn, new))
    return out


@pytest.mark.parametrize("sight", [False, True])
def test_switches_cross_a_path_robot_only_without_the_rule(sight):
    crossing = _crossing_switches(sight)
    assert crossing == ([] if sight else [(2, 0)])


def _round_of_switch(params: RobotParams) -> int | None:
    # as above, but M's own operation (to P) is out of reach, so U's is the only one
    robots = {**ROBOTS, 1: (8, (2.0, 23.6))}
    sw = HandSwarm(robots, PARENTS, params)
    for k in range(1, 80):
        sw.step()
        if sw.parents()[2] != 1:
            assert sw.parents()[2] == 0
            return k
    return None


def test_a_held_up_operation_goes_ahead_after_the_patience():
    plain = _round_of_switch(RobotParams())
    held = _round_of_switch(RobotParams.of(line_of_sight=True, sight_patience=20))
    assert plain is not None and held is not None
    assert held >= plain + 20
