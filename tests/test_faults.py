"""Faults the swarm survives: message loss, latency, sensing noise (scenarios/faults/)."""

import numpy as np
import pytest
from physical import sorted_on_line, straight_sorted_line

from sim import scenario as sc
from sim.loop import Simulation, run


def _check(r: dict) -> None:
    assert r["converged"] and sorted_on_line(r)
    assert r["tree_breaks"] == 0 and r["disconnections"] == 0 and r["tree_violations"] == 0
    assert r["contacts"] == {"robot_robot": 0, "robot_obstacle": 0}


@pytest.mark.parametrize("name", ["drop-0.1", "drop-0.3", "delay-1", "delay-2"])
def test_unreliable_bus(name):
    s = sc.load(f"scenarios/faults/{name}.yaml")
    r = run(s).to_dict()
    _check(r)
    if s.bus.drop > 0:
        share = r["messages"]["dropped"] / (r["messages"]["delivered"] + r["messages"]["dropped"])
        assert abs(share - s.bus.drop) < 0.02


def test_a_slow_bus_breaks_no_edge_when_the_tree_goes():
    # seed 7 broke a tree edge: a robot chose a parent whose go was still on its way to it,
    # and the parent moved off before it heard of its new child
    r = run(sc.load("scenarios/faults/delay-2.yaml").with_overrides(seed=7)).to_dict()
    _check(r)
    assert not straight_sorted_line(r)


@pytest.mark.parametrize("seed", range(5))
def test_noisy_sensing_still_no_contact(seed):
    r = run(sc.load("scenarios/faults/noise-0.02.yaml").with_overrides(seed=seed)).to_dict()
    _check(r)


# ------------------------------------------------------------- robots removed and added
EVENT_FILES = ["remove-one", "remove-several", "add-one", "remove-min", "remove-max", "add-min"]


def _recovered(r: dict) -> None:
    """Converged and sorted by true positions, with no cycle ever and no disconnection."""
    assert r["converged"] and sorted_on_line(r)
    assert r["tree_cycles"] == 0 and r["tree_breaks"] == 0 and r["disconnections"] == 0
    live = [x["id"] for x in r["robots"] if not x.get("removed")]
    assert sorted(r["path"]) == sorted(live)  # one path through every live robot


def _live_at_end(s: sc.Scenario) -> int:
    gone = sum(len(e.remove) + len(e.remove_rank) for e in s.events)
    return s.n + sum(len(e.add) for e in s.events) - gone


@pytest.mark.parametrize("name", EVENT_FILES)
def test_swarm_recovers_from_robots_removed_or_added(name):
    s = sc.load(f"scenarios/faults/{name}.yaml")
    r = run(s).to_dict()
    _recovered(r)
    assert r["contacts"] == {"robot_robot": 0, "robot_obstacle": 0}
    assert r["n"] == _live_at_end(s)
    removed = {x["value"] for x in r["robots"] if x.get("removed")}
    values = [x["value"] for x in r["robots"]]
    if name == "remove-min":
        assert removed == {min(values)}  # the robot at the end of the line went away ...
    if name == "remove-max":
        assert removed == {max(values)}
    if name in ("remove-min", "add-min"):  # ... and the robots elected a new root
        live = [x for x in r["robots"] if not x.get("removed")]
        assert r["path"][0] == min(live, key=lambda x: (x["value"], x["id"]))["id"]


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("name", EVENT_FILES)
def test_point_robots_recover_on_other_seeds(name, seed):
    """The recovery logic without the jams of solid discs (seed 3 of remove-several
    splits the communication graph, which no algorithm can undo: skipped)."""
    if (name, seed) == ("remove-several", 3):
        pytest.skip("the removal itself disconnects the swarm")
    s = sc.load(f"scenarios/faults/{name}.yaml").with_overrides(
        seed=seed, **{"avoidance.method": "none", "physics.solid": False}
    )
    _recovered(run(s).to_dict())


def test_a_removal_that_splits_the_swarm_is_reported():
    from sim.loop import Simulation

    # a chain 0 - 1 - 2 - 3 with 20 between neighbours: removing 1 cuts 0 off
    robots = [{"id": i, "value": float(v), "position": [10.0 + 20 * i, 50.0]}
              for i, v in enumerate([2, 0, 3, 1])]  # fmt: skip
    s = sc.from_dict({"robots": {"list": robots}, "events": [{"round": 5, "remove": [1]}]})
    sim = Simulation(s)
    while sim.round < 6:
        sim.step()
    assert any("removing [1] splits the communication graph" in w for w in sim.warnings)
    assert sim.disconnections == 1


def test_a_robot_added_out_of_range_is_reported():
    from sim.loop import Simulation

    robots = [{"id": i, "value": float(i), "position": [10.0 + 5 * i, 10.0]} for i in range(4)]
    add = [{"id": 9, "value": 1.5, "position": [90.0, 90.0]}]
    s = sc.from_dict({"robots": {"list": robots}, "events": [{"round": 3, "add": add}]})
    sim = Simulation(s)
    while sim.round < 4:
        sim.step()
    assert any("adding [9] splits the communication graph" in w for w in sim.warnings)


def _infeasible_after_event(s: sc.Scenario, says: str) -> None:
    """Feasible at the start, and no longer once the event of round 3 has happened, with
    a warning that says why."""
    from sim.loop import Simulation

    sim = Simulation(s)
    assert sim.feasible
    while sim.round < 4:
        sim.step()
    assert not sim.feasible
    assert any(says in w for w in sim.warnings)


def test_an_event_that_leaves_no_room_for_the_line_is_reported():
    # a new minimum right beside the maximum: 6 discs cannot fit between them
    robots = [{"id": i, "value": float(i), "position": [10.0 + 5 * i, 10.0]} for i in range(5)]
    add = [{"id": 9, "value": -1.0, "beside_rank": -1}]
    s = sc.from_dict({"robots": {"list": robots}, "events": [{"round": 3, "add": add}]})
    _infeasible_after_event(s, "cannot fit on one line")


def test_a_lost_min_whose_new_line_crosses_a_wall_is_reported():
    # min and max below a wall, the next smallest above it: once the min is gone, the
    # segment from the new min to the max runs through the wall, and no rule can put a
    # robot on the part of it inside
    spots = [(20, 40), (80, 40), (30, 62), (40, 40), (50, 40), (60, 40), (30, 40), (70, 40)]
    values = [0.0, 10.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
    robots = [
        {"id": i, "value": v, "position": list(p)}
        for i, (v, p) in enumerate(zip(values, spots, strict=True))
    ]
    wall = {"polygon": [[10, 48], [90, 48], [90, 52], [10, 52]]}
    events = [{"round": 3, "remove_rank": [0]}]
    s = sc.from_dict({"robots": {"list": robots}, "obstacles": [wall], "events": events})
    _infeasible_after_event(s, "crosses an obstacle")


@pytest.mark.parametrize("bus", [{"bus.drop": 0.3}, {"bus.delay": 2}])
@pytest.mark.parametrize("name", EVENT_FILES)
def test_recovery_survives_an_unreliable_bus(name, bus):
    """Seed 2 with a 2-round delay once let an orphaned subtree drift out of range before
    it noticed it was cut off."""
    s = sc.load(f"scenarios/faults/{name}.yaml").with_overrides(
        seed=2, **{"avoidance.method": "none", "physics.solid": False, **bus}
    )
    _recovered(run(s).to_dict())


# ------------------------------------------------------------- a line with no room
def _ends(r: dict) -> tuple[np.ndarray, np.ndarray]:
    live = sorted((x for x in r["robots"] if not x.get("removed")), key=lambda x: x["value"])
    return tuple(np.array([x["x"], x["y"]]) for x in (live[0], live[-1]))  # type: ignore[return-value]


def test_a_line_too_short_for_its_robots_grows_from_the_max():
    """Placed 3 apart, the min and the max leave 12 discs no line: the run still says so,
    the min stays put, and the max walks away from it until the line has room."""
    rng = np.random.default_rng(5)
    spots = [(50.0 + 1.5 * (k % 4), 46.0 + 1.5 * (k // 4)) for k in range(12)]
    values = [0.0, 11.0, *rng.permutation(np.arange(1.0, 11.0)).tolist()]
    spots[0], spots[1] = (50.0, 50.0), (53.0, 50.0)
    pairs = zip(values, spots, strict=True)
    robots = [{"id": i, "value": v, "position": list(p)} for i, (v, p) in enumerate(pairs)]
    s = sc.from_dict({"robots": {"list": robots}, "stop": {"until": "line", "max_rounds": 1500}})
    r = run(s).to_dict()
    assert not r["feasible"]
    assert straight_sorted_line(r) == ""
    lo, hi = _ends(r)
    assert np.hypot(*(lo - (50.0, 50.0))) < 1e-9
    assert np.hypot(*(hi - lo)) >= 11 * 1.1 - 1e-6
    assert r["contacts"] == {"robot_robot": 0, "robot_obstacle": 0}


def test_a_lost_min_that_leaves_the_line_too_short_still_ends_on_a_line():
    """The min is lost at round 40: the new min and the max stand 12.9 apart, where 24
    robots need 25.3 (before the max made room, the run stood so for good)."""
    s = sc.load("scenarios/checks-4/lostmin-25-early.yaml").with_overrides(seed=1)
    r = run(s).to_dict()
    assert not r["feasible"] and r["line"]["formed"]
    assert straight_sorted_line(r) == ""
    lo, hi = _ends(r)
    assert np.hypot(*(hi - lo)) >= 23 * 1.1 - 1e-6
    assert r["contacts"] == {"robot_robot": 0, "robot_obstacle": 0}


def test_a_max_making_room_in_a_corridor_keeps_off_its_walls():
    """A lost min leaves 49 robots in a corridor 12 wide a line too short: the max, 1.9
    from a wall at the start, walks out along the corridor and off the wall to a lane's
    room (2.5), not up to it; it walked to 1.1 from the wall before, and a robot stood in
    the wedge between the line's end and the wall for good. (Random placement now keeps
    the ends off the walls: the layout is cor-50-w12-lostmin seed 5 as it drew it before.)"""
    s = sc.load("tests/scenarios/max-near-wall.yaml")
    start = Simulation(s)
    keys = start.keys()
    y0 = start.positions_by_id()[max(keys, key=keys.get)][1]
    r = run(s).to_dict()
    assert not r["feasible"]
    assert straight_sorted_line(r) == ""
    lo, hi = _ends(r)
    assert np.hypot(*(hi - lo)) >= 48 * 1.1 - 1e-6
    assert 1.5 < y0 < 2.0  # the wall is within a lane's room at the start
    assert min(hi[1], s.world.size[1] - hi[1]) >= 2.4
    assert r["contacts"] == {"robot_robot": 0, "robot_obstacle": 0}


@pytest.mark.parametrize("name", ["lossy-50-drop-0.5", "delay-45-d3"])
def test_a_slow_election_on_a_bad_bus_is_not_taken_for_a_lost_min(name):
    """The election's heartbeat (``election._root_gone``) must not fire while the min
    lives: half of all messages lost, or every one three rounds late, and still one
    election, the first, in which every robot goes."""
    from sim.loop import Simulation

    sim = Simulation(sc.load(f"scenarios/checks-6/{name}.yaml"), engine="objects")
    for _ in range(150):
        sim.step()
    brains = [r.brain for r in sim.robots.values()]
    assert all(b.epoch == 0 and b.go for b in brains)
