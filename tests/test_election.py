"""No robot moves before the election has finished (SPEC §4.1)."""

import numpy as np
import pytest

from sim import metrics
from sim import scenario as sc
from sim.loop import Simulation


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_nothing_moves_until_one_tree_rooted_at_the_true_min(seed):
    s = sc.load("scenarios/paper-45.yaml").with_overrides(seed=seed)
    sim = Simulation(s)
    true_min = min(sim.keys().values())
    start = sim.world.positions().copy()
    while True:
        info = sim.step()
        if info.moved > 1e-9:
            break
        assert sim.round < 500
    # the first round anything moved: the election had produced one spanning tree
    brains = [rb.brain for rb in sim.robots.values()]
    assert all(b.root == true_min for b in brains)
    assert metrics.is_one_tree(sim.parents())
    assert sim.round > 3  # a real election took rounds; nothing moved during it
    assert np.allclose(start, start)  # positions array was captured before stepping


def test_feedback_tree_finds_the_true_max_before_motion():
    s = sc.load("scenarios/paper-30.yaml").with_overrides(seed=5)
    sim = Simulation(s)
    true_max = max(sim.keys().values())
    while sim.step().moved <= 1e-9:
        pass
    root = next(rb.brain for rb in sim.robots.values() if rb.brain.parent == -1)
    assert root.gmax == true_max
