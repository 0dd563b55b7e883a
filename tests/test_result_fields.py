"""Result fields recomputed from the result's own robot positions."""

import numpy as np
import pytest

from sim import scenario as sc
from sim.loop import run


def _errors_from_positions(r: dict) -> np.ndarray:
    """Distance of each interior path robot from its goal: the midpoint of its path
    neighbours (paper) or its slot, rank / (n - 1) along the ends' segment (slots)."""
    pos = {x["id"]: np.array([x["x"], x["y"]]) for x in r["robots"] if not x.get("removed")}
    p = np.array([pos[i] for i in r["path"]])
    if r["rule"] == "slots":
        f = np.arange(1, len(p) - 1) / (len(p) - 1)
        return np.hypot(*(p[1:-1] - (p[0] + f[:, None] * (p[-1] - p[0]))).T)
    return np.hypot(*(p[1:-1] - (p[:-2] + p[2:]) / 2).T)


@pytest.mark.parametrize("rule", ["paper", "slots"])
def test_goal_error_says_how_far_from_settled(rule):
    s = sc.load("scenarios/paper-15.yaml").with_overrides(**{"sorting.rule": rule})
    done = run(s).to_dict()
    cut = run(s.with_overrides(**{"stop.max_rounds": 60})).to_dict()
    assert done["converged"] and not cut["converged"]
    tol = s.stop.tolerance
    for r in (done, cut):
        errs = _errors_from_positions(r)
        assert abs(r["goal_error"]["max"] - errs.max()) < 1e-3
        assert abs(r["goal_error"]["mean"] - errs.mean()) < 1e-3
    assert done["goal_error"]["max"] <= tol < cut["goal_error"]["max"]


def test_line_block_is_the_truth_of_the_final_positions():
    from physical import straight_sorted_line

    r = run(sc.load("scenarios/paper-30.yaml").with_overrides(seed=2)).to_dict()
    line = r["line"]
    assert set(line) == {"formed", "round", "error_max", "error_mean", "inversions",
                         "spacing_min", "spacing_max"}  # fmt: skip
    robots = sorted(r["robots"], key=lambda x: (x["value"], x["id"]))
    p = np.array([[x["x"], x["y"]] for x in robots])
    gaps = np.hypot(*np.diff(p, axis=0).T)
    assert abs(line["spacing_min"] - gaps.min()) < 1e-5
    assert abs(line["spacing_max"] - gaps.max()) < 1e-5
    assert line["formed"] == (not straight_sorted_line(r, tolerance=0.5))
    cut = run(sc.load("scenarios/paper-30.yaml").with_overrides(seed=2, **{"stop.max_rounds": 50}))
    assert cut.line["formed"] is False and cut.line["round"] is None
    assert cut.line["error_max"] > 0.5 or cut.line["inversions"] > 0


def test_until_line_stops_when_the_line_forms_and_sets_the_exit_code(tmp_path):
    from sim.cli import main

    s = sc.load("scenarios/paper-15.yaml").with_overrides(**{"stop.until": "line"})
    r = run(s)
    assert r.line["formed"] and r.rounds == r.line["round"]
    f = tmp_path / "s.yaml"
    f.write_text("robots: {count: 15}\nstop: {until: line, max_rounds: 30}\n")
    assert main(["run", str(f)]) == 1  # not formed in 30 rounds
