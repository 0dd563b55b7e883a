"""Parameter groups: hardware, sorting and avoidance, and where line_of_sight is read."""

import pytest

from controllers.params import BODY_LENGTHS, RobotParams, SortingParams
from sim import scenario as sc
from sim.loop import Simulation


def test_flat_names_go_to_their_groups():
    p = RobotParams.of(speed=2.0, goal_pairs=4, clearance=0.2)
    assert p.hardware.speed == 2.0 and p.sorting.goal_pairs == 4
    assert p.avoidance.clearance == 0.2
    assert p.safe_link == p.hardware.comm_range - 2.0 - p.sorting.link_margin
    with pytest.raises(TypeError):
        RobotParams.of(sped=2.0)


@pytest.mark.parametrize(
    "doc, sight",
    [
        ({}, False),
        ({"avoidance": {"line_of_sight": True}}, True),  # where older files set it
        ({"sorting": {"line_of_sight": True}}, True),
        ({"avoidance": {"line_of_sight": True}, "sorting": {"line_of_sight": False}}, False),
    ],
)
def test_line_of_sight_is_a_sorting_parameter(doc, sight):
    s = sc.from_dict({"robots": {"count": 6}, "world": {"size": [30, 30]}, **doc})
    assert s.line_of_sight is sight
    assert Simulation(s).params.sorting.line_of_sight is sight


def test_the_rule_s_lengths_grow_with_the_robot_s_body():
    # measured on discs of radius 0.5: those keep them to the bit
    assert SortingParams().for_body(0.5) == SortingParams()
    big = SortingParams().for_body(1.0)
    for name in BODY_LENGTHS:
        assert getattr(big, name) == 2 * getattr(SortingParams(), name)
    s = sc.from_dict({"robots": {"count": 6, "radius": 1.0}, "world": {"size": [40, 40]}})
    assert Simulation(s).params.sorting.lane == 2 * SortingParams().lane
