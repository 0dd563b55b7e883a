"""What the model grants a robot, and what the simulator measures, checked from the truth."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controllers.robot import Robot
from sim import obstacles
from sim import scenario as sc
from sim.loop import Simulation, run


def _capture_readings(monkeypatch) -> list:
    """Every robot's readings, as the object controllers get them (the array engine gets
    the same sensing as arrays, ``tests/test_engine_agreement.py``): run on objects."""
    seen: list = []
    original = Robot.step

    def spy(self, inbox, readings):
        seen.append(readings)
        return original(self, inbox, readings)

    monkeypatch.setattr(Robot, "step", spy)
    return seen


def test_no_reading_reaches_beyond_its_sensor(monkeypatch):
    # a swarm in a corner of a small world, beside a polygon: walls and obstacle edges are
    # long, but a robot sees only the part of them within sense_range
    s = sc.from_dict(
        {
            "robots": {"count": 12, "fit_line": False},
            "world": {"size": [30, 30]},
            "obstacles": [{"polygon": [[12, 12], [28, 12], [28, 28]]}],
        }
    )
    seen = _capture_readings(monkeypatch)
    Simulation(s, engine="objects").run(max_rounds=40)
    reach, comm = s.robots.sense_range, s.robots.comm_range
    walls = 0
    for rd in seen:
        for seg in rd.walls:
            walls += 1
            assert math.hypot(*seg.a) <= reach + 1e-9 and math.hypot(*seg.b) <= reach + 1e-9
        assert all(math.hypot(x, y) <= reach + 1e-9 for x, y in rd.discs)
        assert all(math.hypot(*v) <= comm + 1e-9 for v in rd.neighbours.values())
    assert walls > 0  # the check looked at real wall readings


def _shifted(dx: float, dy: float) -> sc.Scenario:
    rng = np.random.default_rng(7)
    pts = []
    while len(pts) < 10:
        p = rng.uniform(0, 20, 2)
        if all(np.hypot(*(p - q)) > 2.0 for q in pts):
            pts.append(p)
    robots = [
        {"id": i, "value": float(v), "position": [float(p[0] + dx), float(p[1] + dy)]}
        for i, (p, v) in enumerate(zip(pts, rng.permutation(10), strict=True))
    ]
    return sc.from_dict({"robots": {"list": robots}, "world": {"size": [200, 200]}, "seed": 3})


def test_a_swarm_moved_elsewhere_behaves_the_same():
    # no robot comes near a wall in either run, so if a controller read anything global
    # (a position, a wall corner), the two runs would differ
    a = run(_shifted(60.0, 60.0), max_rounds=150).to_dict()
    b = run(_shifted(97.5, 121.25), max_rounds=150).to_dict()
    pa = np.array([[r["x"], r["y"]] for r in a["robots"]])
    pb = np.array([[r["x"], r["y"]] for r in b["robots"]])
    assert a["sorted_round"] is not None
    assert np.allclose(pb - pa, [37.5, 61.25], atol=1e-6)
    assert a["parent_switches"] == b["parent_switches"] and a["path"] == b["path"]


def test_a_robot_knows_only_the_neighbours_it_heard(monkeypatch):
    base = sc.load("scenarios/paper-15.yaml")
    seen = _capture_readings(monkeypatch)
    r = Simulation(base.with_overrides(**{"bus.drop": 1.0}), engine="objects").run(max_rounds=30)
    assert all(not rd.neighbours for rd in seen) and r.messages["delivered"] == 0
    assert r.travel["total"] == 0.0  # nothing heard: no election ends, nobody moves

    seen.clear()
    sim = Simulation(base.with_overrides(**{"bus.drop": 0.5}), engine="objects")
    sim.run(max_rounds=20)
    heard = np.mean([len(rd.neighbours) for rd in seen[len(seen) // 2 :]])
    sim0 = Simulation(base, engine="objects")
    seen.clear()
    sim0.run(max_rounds=20)
    full = np.mean([len(rd.neighbours) for rd in seen[len(seen) // 2 :]])
    assert 0.35 * full < heard < 0.65 * full  # about half, as half the messages are lost


def test_tunnelling_settings_are_refused():
    with pytest.raises(sc.ScenarioError) as e:
        sc.from_dict({"robots": {"count": 5, "speed": 3.0}, "physics": {"substeps": 1}})
    assert e.value.key == "physics.substeps" and "robots.speed" in str(e.value)
    sc.from_dict({"robots": {"count": 5, "speed": 3.0}, "physics": {"substeps": 12}})


def test_point_robots_stay_inside_the_world_and_out_of_obstacles():
    s = sc.load("scenarios/obstacle-disc.yaml").with_overrides(
        **{"physics.solid": False, "avoidance.method": "none", "stop.max_rounds": 400}
    )
    r = run(s)
    pos = np.array([[x.x, x.y] for x in r.robots])
    gap = obstacles.obstacle_clearance(pos, s) - s.robots.radius
    # pressed against a surface a disc may sink in a little (contact resolution), but its
    # centre never crosses it, in any physics step
    r_disc = s.robots.radius
    assert gap.min() > -r_disc
    assert r.min_clearance_obstacle is not None and r.min_clearance_obstacle > -r_disc
    assert r.contacts["robot_obstacle"] > 0
    assert r.min_clearance_obstacle <= gap.min() + 1e-9
    assert r.contacts["robot_robot"] > 0  # and the discs still pass through each other


def test_contact_duration_is_counted_beside_contact_begins():
    s = sc.load("scenarios/paper-15.yaml").with_overrides(
        **{"avoidance.method": "none", "stop.max_rounds": 300}
    )
    r = run(s)
    assert r.contacts["robot_robot"] > 0
    assert r.contact_steps["robot_robot"] >= r.contacts["robot_robot"]
    f = run(s.with_overrides(**{"avoidance.method": "fgm"}))
    assert f.contacts["robot_robot"] == 0 and f.contact_steps["robot_robot"] == 0
    assert f.min_clearance_obstacle is not None and f.min_clearance_obstacle > 0
