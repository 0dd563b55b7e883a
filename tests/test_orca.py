"""ORCA through pyrvo (SPEC §12): built from one robot's own readings, deterministic, and
its contacts counted from the physics like every other method's."""

import math

import numpy as np
import pytest

from controllers.avoidance import make_filter
from controllers.orca import Orca, OrcaParams
from controllers.params import RobotParams
from controllers.readings import Readings, Segment
from sim import scenario as sc
from sim.errors import ScenarioError
from sim.loop import run

P = RobotParams()


def test_a_disc_ahead_turns_the_step_aside():
    orca = Orca(OrcaParams())
    ahead = Readings({}, np.array([[1.5, 0.0]]))
    out = orca((1.0, 0.0), ahead, P).step
    assert out[0] < 1.0 - 1e-3 or abs(out[1]) > 1e-3  # not straight into it
    free = Orca(OrcaParams())((1.0, 0.0), Readings({}), P).step
    assert free == pytest.approx((1.0, 0.0), abs=1e-5)  # nothing sensed: the step as asked


def test_velocity_estimates_come_from_successive_readings():
    orca = Orca(OrcaParams())
    orca((0.0, 0.0), Readings({}, np.array([[3.0, 0.0]])), P)
    orca.commanded((0.5, 0.0))  # I moved half a unit toward it
    # it is now 2.0 away: it moved 0.5 toward me as well
    v = orca.velocities(np.array([[2.0, 0.0]]), P.hardware.speed)
    assert v[0] == pytest.approx((-0.5, 0.0))
    # a disc with no match within two steps is new: still
    assert orca.velocities(np.array([[-4.0, 0.0]]), P.hardware.speed)[0] == pytest.approx(
        (0.0, 0.0)
    )


def _sensing(rel: np.ndarray) -> Readings:
    near = np.hypot(*rel) <= P.hardware.sense_range
    return Readings({}, rel.reshape(1, 2) if near else np.empty((0, 2)))


def test_two_robots_head_on_pass_without_touching():
    # both run ORCA on their own readings (no noise, no ids), straight at each other
    a, b = np.array([0.0, 0.0]), np.array([6.0, 0.05])
    fa, fb = Orca(OrcaParams()), Orca(OrcaParams())
    closest = math.inf
    for _ in range(14):
        sa = fa((1.0, 0.0), _sensing(b - a), P).step
        sb = fb((-1.0, 0.0), _sensing(a - b), P).step
        fa.commanded(sa)
        fb.commanded(sb)
        for t in np.linspace(0, 1, 11):  # the straight moves within the round
            closest = min(closest, float(np.hypot(*(b + t * np.array(sb) - a - t * np.array(sa)))))
        a, b = a + sa, b + sb
    assert closest >= 2 * P.hardware.radius
    assert a[0] > 6.0 and b[0] < 0.0  # and both got past


def test_a_wall_ahead_is_not_crossed():
    orca = make_filter("orca")
    wall = Readings({}, walls=(Segment((1.0, -3.0), (1.0, 3.0)),))
    out = orca((1.0, 0.0), wall, P).step
    assert out[0] <= 1.0 - P.hardware.radius + 1e-3


def test_each_robot_gets_its_own_filter():
    assert make_filter("orca") is not make_filter("orca")


def test_orca_runs_are_deterministic_and_their_contacts_counted():
    s = sc.load("scenarios/paper-30.yaml").with_overrides(
        seed=2, **{"avoidance.method": "orca", "stop.max_rounds": 400}
    )
    a, b = run(s).to_dict(), run(s).to_dict()
    a.pop("wall_time_s")
    b.pop("wall_time_s")
    assert a == b
    assert a["avoidance"] == "orca"
    assert a["line"]["formed"]
    # the same physics counts contacts for every method: ORCA's are what they are, and
    # they are not hidden (no-avoidance runs of the same scenario make many more)
    none = run(s.with_overrides(**{"avoidance.method": "none"})).contacts["robot_robot"]
    assert a["contacts"]["robot_robot"] < none


@pytest.mark.parametrize(
    "over, key",
    [
        ({"time_horizon": 0}, "avoidance.orca.time_horizon"),
        ({"max_neighbors": 0}, "avoidance.orca.max_neighbors"),
        ({"neighbor_dist": 9.0}, "avoidance.orca.neighbor_dist"),
        ({"horizon": 2}, "avoidance.orca.horizon"),
    ],
)
def test_bad_orca_parameters_name_their_key(over, key):
    doc = {"robots": {"count": 5}, "avoidance": {"method": "orca", "orca": over}}
    with pytest.raises(ScenarioError) as e:
        sc.from_dict(doc, source="t.yaml")
    assert e.value.key == key and str(e.value).startswith("t.yaml: ")


def test_a_short_sensing_range_is_refused_only_for_a_run_of_orca():
    # ORCA's neighbour distance (5 by default) may not pass the sensing range; a file for
    # follow-the-gap with a sensing range of 3 was refused over that unused default
    doc = {"robots": {"count": 5, "sense_range": 3.0}, "avoidance": {"method": "fgm"}}
    s = sc.from_dict(doc, source="t.yaml")
    assert s.robots.sense_range == 3.0
    with pytest.raises(ScenarioError) as e:
        s.with_overrides(**{"avoidance.method": "orca"})
    assert e.value.key == "avoidance.orca.neighbor_dist"
