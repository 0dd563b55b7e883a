"""Follow-the-gap end to end: zero contacts, sorted lines, obstacles cleared."""

import numpy as np
import pytest
from physical import sorted_on_line

from sim import obstacles
from sim import scenario as sc
from sim.loop import run


def _run(name: str, seed: int = 0, max_rounds: int | None = None) -> dict:
    s = sc.load(f"scenarios/{name}.yaml").with_overrides(seed=seed)
    if max_rounds is not None:
        s = s.with_overrides(**{"stop.max_rounds": max_rounds})
    return run(s).to_dict()


def _no_contact(r: dict) -> None:
    assert r["avoidance"] == "fgm"
    assert r["contacts"] == {"robot_robot": 0, "robot_obstacle": 0}
    assert r["min_clearance"] > 0
    assert r["tree_breaks"] == 0 and r["disconnections"] == 0 and r["tree_violations"] == 0


@pytest.mark.parametrize("seed", range(10))
def test_paper_15_sorts_with_no_contact(seed):
    r = _run("paper-15", seed)
    _no_contact(r)
    assert r["converged"] and sorted_on_line(r)


@pytest.mark.parametrize(
    "name, seed",
    [("paper-30", s) for s in range(10)] + [(f"paper-{n}", s) for n in (45, 60) for s in range(5)],
)
def test_larger_swarms_never_touch(name, seed):
    # Convergence at 30+ robots is measured by `swarmorder table1`, not asserted here: dense
    # folds of the path can jam (see the README). Contacts must be zero on every run.
    r = _run(name, seed, max_rounds=1500)
    _no_contact(r)
    assert r["sorted_round"] is not None  # the topology is sorted well within 1500 rounds
    if r["converged"]:
        assert sorted_on_line(r)


@pytest.mark.parametrize("name", ["obstacle-disc", "obstacle-concave"])
def test_obstacle_scenarios_converge_clear_of_obstacles(name):
    r = _run(name)
    _no_contact(r)
    assert r["converged"] and sorted_on_line(r)
    s = sc.load(f"scenarios/{name}.yaml")
    final = np.array([[x["x"], x["y"]] for x in r["robots"]])
    assert obstacles.clearance_ok(final, s, 0.0).all()


def test_random_placement_keeps_clear_of_obstacles():
    s = sc.from_dict(
        {
            "robots": {"count": 40, "fit_line": False},
            "obstacles": [{"circle": {"center": [50, 50], "radius": 20}}],
        }
    )
    from sim.loop import Simulation

    sim = Simulation(s)
    assert obstacles.clearance_ok(sim.world.positions(), s, s.avoidance.margin).all()
