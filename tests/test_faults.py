"""Faults the swarm survives: message loss, latency, sensing noise (scenarios/faults/)."""

import pytest
from physical import sorted_on_line

from sim import scenario as sc
from sim.loop import run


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


@pytest.mark.parametrize("seed", range(5))
def test_noisy_sensing_still_no_contact(seed):
    r = run(sc.load("scenarios/faults/noise-0.02.yaml").with_overrides(seed=seed)).to_dict()
    _check(r)
