"""Result fields recomputed from the result's own robot positions."""

import numpy as np

from sim import scenario as sc
from sim.loop import run


def _errors_from_positions(r: dict) -> np.ndarray:
    pos = {x["id"]: np.array([x["x"], x["y"]]) for x in r["robots"] if not x.get("removed")}
    p = np.array([pos[i] for i in r["path"]])
    return np.hypot(*(p[1:-1] - (p[:-2] + p[2:]) / 2).T)


def test_goal_error_says_how_far_from_settled():
    s = sc.load("scenarios/paper-15.yaml")
    done = run(s).to_dict()
    cut = run(s.with_overrides(**{"stop.max_rounds": 60})).to_dict()
    assert done["converged"] and not cut["converged"]
    tol = s.stop.tolerance
    for r in (done, cut):
        errs = _errors_from_positions(r)
        assert abs(r["goal_error"]["max"] - errs.max()) < 1e-3
        assert abs(r["goal_error"]["mean"] - errs.mean()) < 1e-3
    assert done["goal_error"]["max"] <= tol < cut["goal_error"]["max"]
