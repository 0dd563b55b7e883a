"""Follow-the-gap geometry (SPEC §5), including property-based checks."""

import math

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from controllers.fgm import FollowTheGap, gap_centre
from controllers.params import RobotParams
from controllers.readings import Readings, Segment

P = RobotParams()
FGM = FollowTheGap()
R = 2 * P.hardware.radius + FGM.margin

coord = st.floats(-5, 5, allow_nan=False)
discs = st.lists(st.tuples(coord, coord), max_size=8)
steps = st.tuples(st.floats(-1, 1, allow_nan=False), st.floats(-1, 1, allow_nan=False))


def _readings(ds):
    arr = np.array(ds, dtype=float).reshape(-1, 2)
    arr = arr[np.hypot(arr[:, 0], arr[:, 1]) <= P.hardware.sense_range]
    return Readings({}, arr)


def _enters(step, ds):
    """Does the straight move from 0 to ``step`` come within R of any disc centre?"""
    sx, sy = step
    ss = sx * sx + sy * sy
    for x, y in ds:
        t = 0.0 if ss == 0 else max(0.0, min(1.0, (x * sx + y * sy) / ss))
        if math.hypot(x - t * sx, y - t * sy) < R - 1e-7:
            return True
    return False


@settings(max_examples=300, deadline=None)
@given(ds=discs, step=steps)
def test_step_never_enters_an_inflated_disc(ds, step):
    ds = [d for d in ds if math.hypot(*d) >= R]  # start outside every inflated disc
    out = FGM(step, _readings(ds), P).step
    assert not _enters(out, [d for d in ds if math.hypot(*d) <= P.hardware.sense_range])
    assert math.hypot(*out) <= math.hypot(*step) + 1e-9


def _closest_approach(p0, v0, p1, v1) -> float:
    """Smallest distance between two points moving at constant velocity over t in [0, 1]."""
    dp, dv = np.asarray(p1) - np.asarray(p0), np.asarray(v1) - np.asarray(v0)
    vv = float(dv @ dv)
    t = 0.0 if vv == 0 else min(1.0, max(0.0, -float(dp @ dv) / vv))
    return float(np.linalg.norm(dp + t * dv))


@settings(max_examples=300, deadline=None)
@given(ds=discs, step=steps, other_step=steps)
def test_two_robots_that_both_obey_never_touch(ds, step, other_step):
    # the reciprocal rule: each claims at most half of the free gap toward the other, so
    # two robots moving at the same time never come within R, at any moment of the round
    ds = [d for d in ds if R <= math.hypot(*d) <= P.hardware.sense_range]
    assume(ds)
    mine = np.array(FGM(step, _readings(ds), P).step)
    for d in ds:
        other = np.array(d)
        theirs = np.array(FGM(other_step, _readings([tuple(-other)]), P).step)
        assert _closest_approach((0, 0), mine, other, theirs) >= R - 1e-7


@settings(max_examples=200, deadline=None)
@given(ds=discs, step=steps)
def test_a_step_with_room_to_spare_is_returned_unchanged(ds, step):
    # every disc farther than R + 2 |step| from the robot: no reason to deviate at all
    length = math.hypot(*step)
    assume(length > 1e-6)
    ds = [d for d in ds if math.hypot(*d) > R + 2 * length + 1e-6]
    assert FGM(step, _readings(ds), P).step == step


def test_a_step_that_would_hit_is_changed():
    # a disc straight ahead at 1.5: a full step of 1 along +x would end 0.5 from its
    # centre, inside the inflated radius 1.1: the filter must not return it unchanged
    out = FGM((1.0, 0.0), _readings([(1.5, 0.0)]), P).step
    assert out != (1.0, 0.0)
    assert not _enters(out, [(1.5, 0.0)])


@settings(max_examples=200, deadline=None)
@given(ds=discs, length=st.floats(0.1, 1.0))
def test_mirrored_configuration_gives_mirrored_heading(ds, length):
    # goal along +x; mirror every disc about the x axis: the step mirrors too.
    # A configuration that is its own mirror image has tied gaps: no mirror to expect.
    assume(all(abs(y) > 1e-6 for _, y in ds))
    a = FGM((length, 0.0), _readings(ds), P)
    b = FGM((length, 0.0), _readings([(x, -y) for x, y in ds]), P)
    assert a.waited == b.waited
    assert math.isclose(a.step[0], b.step[0], abs_tol=1e-7)
    assert math.isclose(a.step[1], -b.step[1], abs_tol=1e-7)


def test_no_gap_gives_zero_step_and_a_wait():
    ring = [(1.2 * math.cos(a), 1.2 * math.sin(a)) for a in np.linspace(0, 2 * math.pi, 12, False)]
    f = FGM((1.0, 0.0), _readings(ring), P)
    assert f.step == (0.0, 0.0) and f.waited


def test_a_robot_pressed_between_two_neighbours_slides_out_when_jammed():
    # two neighbours at the margin, a little less than a disc's room apart, and a third
    # behind: every bearing is blocked (a neighbour at the margin blocks a half-plane of
    # them), so following the gap waits for ever; the escape steps out sideways, away
    # from both, and stays clear of all three at every moment of the step (on a shape
    # by any heading, on the line by one that still goes some way toward the goal)
    ds = [(0.05, -1.1), (0.08, 1.1), (-1.0, -0.9)]
    assert all(math.hypot(*d) >= R for d in ds)
    goal = (0.3, 1.0)
    stuck = FollowTheGap(alpha=1.0, beta=0.0, fov_deg=360.0)(goal, _readings(ds), P)
    assert stuck.step == (0.0, 0.0) and stuck.waited
    free = FGM.escape_free(goal, _readings(ds), P)
    assert math.hypot(*free.step) > 0.05 and not free.waited
    assert not _enters(free.step, ds)
    after = [math.hypot(x - free.step[0], y - free.step[1]) for x, y in ds[:2]]
    assert min(after) > min(math.hypot(*d) for d in ds[:2])  # farther from both
    ahead = FGM.escape(goal, _readings(ds), P)
    assert math.hypot(*ahead.step) > 0.01 and not ahead.waited
    assert not _enters(ahead.step, ds)
    assert ahead.step[0] * goal[0] + ahead.step[1] * goal[1] > 0
    ring = [(R * math.cos(a), R * math.sin(a)) for a in np.linspace(0, 2 * math.pi, 12, False)]
    assert FGM.escape_free((1.0, 0.0), _readings(ring), P).step == (0.0, 0.0)  # no way out
    assert FGM.escape((1.0, 0.0), _readings(ring), P).step == (0.0, 0.0)


def test_a_robot_in_the_notch_between_two_line_discs_steps_out_past_a_far_wall():
    # cor-25-w8 seed 15, round 236, as robot 20 sensed it (own frame): the line's discs
    # run down its right, two of them at the margin either side of it, its goal down the
    # line, a wall 2.4 to its left. The two discs leave it the bearings to the left, and
    # the wall closes those, however far it is: the escape that follows the gap alone
    # stood still there (in the same run, from round 1,000 to 4,000, before this rule).
    # Pressed by a robot, the escape takes the freest heading toward its goal instead, a
    # step the wall leaves all the room for.
    ds = [
        (0.5206595511595347, 4.106770726054573),
        (0.7680240382856858, 1.8214740876781221),
        (0.6386216789983924, 2.9602509865753635),
        (0.8745459346761096, 0.6672115076169491),
        (0.9925080625149678, -0.4793082318622492),
        (1.3382892012639074, -3.915816873396926),
        (1.1113519491294983, -1.6262002678230183),
        (1.22075645792842, -2.7712610532166795),
    ]
    wall = Segment(
        (-2.8148015449303974, 4.132419661972562), (-2.049101660335659, -4.56083132615202)
    )
    rd = Readings({}, np.array(ds), (wall,))
    goal = (-0.018765513949765326, -0.999823912239651)
    before = FollowTheGap(alpha=1.0, beta=0.0, fov_deg=360.0)(goal, rd, P)
    assert math.hypot(*before.step) < 1e-3
    out = FGM.escape(goal, rd, P)
    assert not out.waited and math.hypot(*out.step) > 0.2
    assert not _enters(out.step, ds)
    assert out.step[0] < 0 and out.step[0] * goal[0] + out.step[1] * goal[1] > 0
    assert -out.step[0] < 2.0 - P.hardware.radius - FGM.margin  # well short of the wall


@settings(max_examples=300, deadline=None)
@given(ds=discs, step=steps)
def test_the_freest_step_never_enters_an_inflated_disc(ds, step):
    ds = [d for d in ds if math.hypot(*d) >= R]
    out = FGM.escape_free(step, _readings(ds), P).step
    assert not _enters(out, [d for d in ds if math.hypot(*d) <= P.hardware.sense_range])
    assert math.hypot(*out) <= math.hypot(*step) + 1e-9


def test_blocked_goal_is_passed_on_the_side_of_the_wider_gap():
    # a disc straight ahead and one to the left: the robot turns right (negative angle)
    f = FGM((1.0, 0.0), _readings([(1.5, 0.0), (1.0, 1.4)]), P)
    assert f.step[1] < 0 and not f.waited


def test_gap_centre_formula_is_the_chord_midpoint_bearing():
    rng = np.random.default_rng(0)
    for _ in range(200):
        a1, a2 = -rng.uniform(0.01, 1.5), rng.uniform(0.01, 1.5)
        d1, d2 = rng.uniform(0.5, 5, 2)
        mid = (
            d1 * np.array([math.cos(a1), math.sin(a1)])
            + d2 * np.array([math.cos(a2), math.sin(a2)])
        ) / 2
        assert math.isclose(gap_centre(a1, d1, a2, d2), math.atan2(mid[1], mid[0]), abs_tol=1e-9)
        assert math.isclose(gap_centre(a2, d2, a1, d1), math.atan2(mid[1], mid[0]), abs_tol=1e-9)
    assert gap_centre(0.2, 1.0, 0.6, 3.0) == 0.4  # same side: the mean (paper's eq. 1)


def test_walls_are_avoided():
    wall = Segment((1.0, -5.0), (1.0, 5.0))  # a wall 1 unit ahead, across the goal
    f = FGM((1.0, 0.0), Readings({}, np.empty((0, 2)), (wall,)), P)
    assert f.step[0] <= 1.0 - (P.hardware.radius + FGM.margin) + 1e-6
