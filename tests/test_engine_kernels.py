"""The array engine's compiled pieces against the Python they stand for, float for float."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from controllers.arrays.avoid import follow_the_gap, freest_turns, limit_step, obstacles, pull_back
from controllers.arrays.pymath import hypot
from controllers.arrays.records import HEARD, SEEN
from controllers.arrays.sort import find, index
from controllers.connectivity import limit_step as py_limit_step
from controllers.connectivity import pull_back as py_pull_back
from controllers.fgm import FollowTheGap
from controllers.params import RobotParams
from controllers.readings import Readings, Segment

P = RobotParams()
finite = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False)
coord = st.floats(-6, 6, allow_nan=False)


@settings(max_examples=2000, deadline=None)
@given(x=finite, y=finite, scale=st.sampled_from([1.0, 1e-8, 1e-3, 3.0, 1e4]))
def test_hypot_is_cpython_s_to_the_last_bit(x, y, scale):
    assert hypot(x * scale, y * scale) == math.hypot(x * scale, y * scale)


def test_hypot_of_many_random_pairs():
    rng = np.random.default_rng(0)
    xy = rng.normal(size=(20000, 2)) * 10 ** rng.uniform(-6, 3, (20000, 1))
    assert all(hypot(x, y) == math.hypot(x, y) for x, y in xy.tolist())


scenes = st.lists(st.tuples(coord, coord), max_size=10)
walls = st.lists(st.tuples(coord, coord, coord, coord), max_size=2)
steps = st.tuples(st.floats(-1, 1, allow_nan=False), st.floats(-1, 1, allow_nan=False))


@settings(max_examples=400, deadline=None)
@given(ds=scenes, ws=walls, step=steps, escape=st.sampled_from(["", "escape", "escape_free"]))
def test_follow_the_gap_takes_the_same_step(ds, ws, step, escape):
    discs = np.array(ds, dtype=float).reshape(-1, 2)
    segs = np.array(ws, dtype=float).reshape(-1, 4)
    rd = Readings({}, discs, tuple(Segment((a, b), (c, d)) for a, b, c, d in ws))
    f = FollowTheGap()
    f = getattr(f, escape) if escape else f
    want = f(step, rd, P)
    hw = P.hardware
    obs = obstacles(discs, segs, hw.radius, hw.sense_range, f.margin)
    turns = freest_turns(obs, f.freest, f.freest_pressed)
    got = follow_the_gap(*step, obs, f.alpha, f.beta, f.fov_deg, hw.sense_range, turns)
    assert (got[0], got[1]) == want.step and got[2] == want.waited


def test_a_robot_pinned_between_two_neighbours_slides_out_the_same_way_on_both():
    # the case in test_fgm: every bearing blocked, a sideways step still safe
    discs = np.array([[0.05, -1.1], [0.08, 1.1], [-1.0, -0.9]])
    f = FollowTheGap().escape_free
    want = f((0.3, 1.0), Readings({}, discs), P)
    obs = obstacles(discs, np.zeros((0, 4)), P.hardware.radius, P.hardware.sense_range, f.margin)
    got = follow_the_gap(0.3, 1.0, obs, f.alpha, f.beta, f.fov_deg, P.hardware.sense_range, 32)
    assert (got[0], got[1]) == want.step != (0.0, 0.0) and not got[2]


keep = st.lists(st.tuples(coord, coord, st.floats(0, 3)), max_size=4)


@settings(max_examples=400, deadline=None)
@given(step=steps, kept=keep)
def test_link_guard_keeps_the_same_part_of_a_step(step, kept):
    arr = np.array(kept, dtype=float).reshape(-1, 3)
    assert limit_step(*step, arr, P.safe_link, 1.0) == py_limit_step(step, kept, P.safe_link, 1.0)
    back = py_pull_back(kept, 4.0, 1.0)
    got = pull_back(arr, 4.0, 1.0)
    assert (got[1], got[2]) == back if back is not None else not got[0]


@settings(max_examples=300, deadline=None)
@given(
    sns=st.lists(st.integers(0, 2**31 - 1) | st.integers(0, 40), max_size=80),
    asked=st.lists(st.integers(-1, 2**31 - 1) | st.integers(0, 40), max_size=40),
    dtype=st.sampled_from([HEARD, SEEN]),
)
def test_the_hash_index_finds_what_a_scan_finds(sns, asked, dtype):
    """``sort.index`` / ``find`` stand for a scan of a robot's table: the first row with
    the serial number asked for, -1 if none; duplicates and the rows past ``n`` (room the
    table has not filled) included."""
    table = np.zeros(len(sns) + 5, dtype)
    table["sn"][: len(sns)] = sns
    table["sn"][len(sns) :] = asked[0] if asked else 7
    n = len(sns)
    index(table, n)
    for sn in asked + sns:
        want = next((i for i, s in enumerate(sns) if s == sn), -1)
        assert find(table, n, sn) == want
