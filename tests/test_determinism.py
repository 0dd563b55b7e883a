"""Same scenario and seed, same result; the truth-side measures behave."""

import numpy as np
import pytest

from sim import metrics
from sim import scenario as sc
from sim.loop import run


def _strip(d):
    d = dict(d)
    d.pop("wall_time_s")
    return d


@pytest.mark.parametrize("pairs", [1, 4])
def test_same_seed_same_result(pairs):
    s = sc.load("scenarios/paper-30.yaml").with_overrides(
        seed=3, **{"stop.max_rounds": 300, "sorting.goal_pairs": pairs}
    )
    assert _strip(run(s).to_dict()) == _strip(run(s).to_dict())


def test_other_seed_other_result():
    s = sc.load("scenarios/paper-15.yaml")
    a = run(s.with_overrides(seed=1)).to_dict()
    b = run(s.with_overrides(seed=2)).to_dict()
    assert a["robots"] != b["robots"]


def test_lower_bound_by_hand():
    # keys 0,1,2 at x = 0, 10, 3: slots at 0, 1.5, 3 -> robot 1 is 8.5 from its slot
    pos = np.array([[0.0, 0.0], [10.0, 0.0], [3.0, 0.0]])
    keys = [(0.0, 0), (1.0, 1), (2.0, 2)]
    assert metrics.lower_bound_rounds(pos, keys, speed=1.0) == 9
    assert metrics.lower_bound_rounds(pos, keys, speed=2.0) == 5


def test_main_path_and_sorted():
    keys = {0: (0.0, 0), 1: (1.0, 1), 2: (2.0, 2)}
    assert metrics.main_path({0: -1, 1: 0, 2: 1}, keys) == [0, 1, 2]
    assert metrics.is_sorted([0, 1, 2], keys)
    assert not metrics.is_sorted(metrics.main_path({0: -1, 1: 2, 2: 0}, keys), keys)
    assert not metrics.is_one_tree({0: -1, 1: 2, 2: 1})
