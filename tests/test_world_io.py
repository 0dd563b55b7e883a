"""The world's batched body I/O reads and drives the right bodies, as one-by-one calls would."""

from __future__ import annotations

import gc

import numpy as np

from sim import scenario as sc
from sim.loop import Simulation, collector_paused
from sim.world import World


def _world() -> World:
    return World((40.0, 40.0), 0.5, True, 0.1, 4, 0.2)


def _one_by_one(w: World) -> tuple[np.ndarray, np.ndarray]:
    pos = np.array([tuple(b.position) for b in w.bodies], dtype=float)
    return pos, np.array([b.angle for b in w.bodies], dtype=float)


def test_reads_follow_robots_that_come_and_go():
    w = _world()
    for rid in range(6):
        w.add_robot(rid, (3.0 + 4 * rid, 5.0 + rid), 0.3 * rid)
    w.remove_robot(2)
    w.add_robot(9, (20.0, 30.0), -1.0)
    w.remove_robot(0)
    pos, heads = _one_by_one(w)
    assert w.ids == [1, 3, 4, 5, 9]
    assert np.array_equal(w.positions(), pos) and np.array_equal(w.headings(), heads)
    assert np.allclose(w.positions()[-1], (20.0, 30.0)) and w.headings()[-1] == -1.0
    both = w.pose()
    assert np.array_equal(both[0], pos) and np.array_equal(both[1], heads)


def test_each_robot_gets_its_own_velocity_and_none_coasts_on():
    w = _world()
    for rid in range(4):
        w.add_robot(rid, (5.0 + 6 * rid, 10.0), 0.0)
    w.remove_robot(1)
    v = np.array([[1.0, 0.0], [0.0, -1.0], [-0.5, 0.5]])  # units per second
    before = w.positions()
    ended = w.step_round(v)
    assert np.array_equal(ended, _one_by_one(w)[0])
    moved = w.positions() - before
    # a free disc covers its whole step: velocity x round_dt
    assert np.allclose(moved, v * 0.1, atol=1e-9)
    assert all(tuple(b.velocity) == (0.0, 0.0) for b in w.bodies)
    assert [tuple(c.velocity) for c in w.controls] == [tuple(x) for x in v.tolist()]


def test_contacts_are_read_as_each_body_would_report_them():
    w = _world()
    w.add_robot(0, (10.0, 10.0), 0.0)
    w.add_robot(1, (10.9, 10.0), 0.0)  # overlapping: pymunk pushes them apart
    w.add_robot(2, (30.0, 30.0), 0.0)
    w.step_round(np.zeros((3, 2)))
    touching = w._touching()
    asked = []
    for b in w.bodies:
        found = []
        b.each_arbiter(found.append)
        asked.append(bool(found))
    assert touching.tolist() == asked == [True, True, False]


def test_a_run_pauses_the_collector_and_gives_it_back():
    assert gc.isenabled()
    with collector_paused():
        assert not gc.isenabled()
    assert gc.isenabled()
    gc.disable()
    try:
        with collector_paused():
            pass
        assert not gc.isenabled()  # a caller's own choice is kept
    finally:
        gc.enable()
    s = sc.load("scenarios/paper-15.yaml").with_overrides(**{"stop.max_rounds": 5})
    Simulation(s).run()
    assert gc.isenabled()
