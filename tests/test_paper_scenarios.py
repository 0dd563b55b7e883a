"""The paper's scenarios end to end (issue: sort a swarm end to end)."""

import pytest
from physical import sorted_on_line

from sim import scenario as sc
from sim.loop import run

SIZES = [15, 30, 45, 60]
SEEDS = range(10)


def _run(n: int, seed: int, solid: bool, max_rounds: int | None = None) -> dict:
    s = sc.load(f"scenarios/paper-{n}.yaml").with_overrides(
        seed=seed, **{"avoidance.method": "none", "physics.solid": solid}
    )
    if max_rounds is not None:
        s = s.with_overrides(**{"stop.max_rounds": max_rounds})
    return run(s).to_dict()


@pytest.mark.parametrize("n", SIZES)
@pytest.mark.parametrize("seed", SEEDS)
def test_point_robots_sort_without_avoidance(n, seed):
    r = _run(n, seed, solid=False)
    assert r["converged"], r["rounds"]
    assert sorted_on_line(r)
    assert r["path"] == [x["id"] for x in sorted(r["robots"], key=lambda x: (x["value"], x["id"]))]
    assert r["tree_breaks"] == 0 and r["disconnections"] == 0 and r["tree_violations"] == 0
    assert r["sorted_round"] <= r["rounds"]
    assert r["election_round"] < r["sorted_round"]


@pytest.mark.parametrize("seed", SEEDS)
def test_solid_discs_without_avoidance_small_swarm_sorts(seed):
    r = _run(15, seed, solid=True)
    assert r["converged"] and sorted_on_line(r)
    assert r["tree_breaks"] == 0 and r["disconnections"] == 0 and r["tree_violations"] == 0


@pytest.mark.parametrize("n", [30, 45, 60])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_solid_discs_without_avoidance_collide_and_keep_the_tree(n, seed):
    # Real discs with no avoidance bump into each other and can jam head-on (a robot on
    # the wrong side of its neighbour along the line); the tree still never breaks.
    r = _run(n, seed, solid=True, max_rounds=1500)
    assert r["contacts"]["robot_robot"] > 0
    assert r["min_clearance"] < 0
    assert r["tree_breaks"] == 0 and r["disconnections"] == 0 and r["tree_violations"] == 0
    if r["converged"]:
        assert sorted_on_line(r)
