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
    for _ in range(500):
        before = sim.world.positions().copy()
        sim.step()
        moved = np.hypot(*(sim.world.positions() - before).T) > 1e-9
        if moved.any():
            break
        # nothing moved this round: every position is still where the run began
        assert np.allclose(sim.world.positions(), start, atol=1e-9)
    else:
        pytest.fail("no robot moved in 500 rounds")
    # the first round anything moved: the root had declared the tree complete, and only
    # robots that had heard "go" moved
    brains = [rb.brain for rb in sim.robots.values()]
    root = [b for b in brains if b.parent == -1]
    assert len(root) == 1 and root[0].go and root[0].key == true_min
    ids = list(sim.world.ids)
    assert all(sim.robots[ids[i]].brain.go for i in np.flatnonzero(moved))
    assert all(b.root == true_min for b in brains)
    assert metrics.is_one_tree(sim.parents())
    assert sim.round > 3  # a real election took rounds


def test_feedback_tree_finds_the_true_max_before_motion():
    s = sc.load("scenarios/paper-30.yaml").with_overrides(seed=5)
    sim = Simulation(s)
    true_max = max(sim.keys().values())
    for _ in range(500):
        if sim.step().moved > 1e-9:
            break
    else:
        pytest.fail("no robot moved in 500 rounds")
    root = next(rb.brain for rb in sim.robots.values() if rb.brain.parent == -1)
    assert root.gmax == true_max
