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


def test_same_result_file_from_separate_processes(tmp_path):
    # two interpreters with different hash seeds (set and dict order of ints is stable,
    # of strings is not): the result files match byte for byte but for the wall time
    import json
    import os
    import subprocess
    import sys

    outs = []
    for hash_seed in ("1", "2"):
        out = tmp_path / f"r{hash_seed}.json"
        env = {**os.environ, "PYTHONHASHSEED": hash_seed}
        cmd = [sys.executable, "-m", "sim.cli", "run", "scenarios/paper-15.yaml"]
        cmd += ["--seed", "5", "--max-rounds", "200", "--out", str(out)]
        subprocess.run(cmd, env=env, check=False, capture_output=True)
        outs.append(_strip(json.loads(out.read_text())))
    assert outs[0] == outs[1]
    assert outs[0]["rounds"] > 0 and outs[0]["messages"]["sent"] > 0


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
