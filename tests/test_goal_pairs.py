"""sorting.goal_pairs: a wider stencil for the path robots' goal (off by default)."""

import csv
import json
import math
import subprocess
import sys

import pytest
from harness import HandSwarm
from physical import sorted_on_line

from controllers.params import RobotParams
from sim import scenario as sc
from sim.loop import run

S = 0.4  # spacing of the hand-built chains; no discs here, so it need not fit


def _chain(points: list[tuple[float, float]], pairs: int) -> HandSwarm:
    """Robots with values 0, 1, 2, ... at ``points``, each the parent of the next."""
    robots = {i: (float(i), p) for i, p in enumerate(points)}
    parents = {i: i - 1 if i else -1 for i in robots}
    sw = HandSwarm(robots, parents, RobotParams.of(goal_pairs=pairs))
    for _ in range(len(points) + 3):  # path flags and hop counts settle down the chain
        sw.step()
    return sw


def _corner() -> list[tuple[float, float]]:
    """Nine robots: four along x, the corner robot 4, four up along y."""
    return [(k * S, 0.0) for k in range(5)] + [(4 * S, k * S) for k in range(1, 5)]


@pytest.mark.usefixtures("either_engine")
def test_a_straight_evenly_spaced_line_stays_put():
    sw = _chain([(k * S, 0.0) for k in range(11)], pairs=4)
    for d in sw.decisions.values():
        assert math.hypot(*d.goal_step) < 1e-9


@pytest.mark.usefixtures("either_engine")
def test_one_pair_is_the_paper_midpoint():
    sw = _chain(_corner(), pairs=1)
    gx, gy = sw.decisions[4].goal_step  # midpoint of robots 3 and 5
    assert gx == pytest.approx(-S / 2) and gy == pytest.approx(S / 2)


@pytest.mark.usefixtures("either_engine")
def test_four_pairs_average_the_midpoints_of_the_kth_neighbours():
    sw = _chain(_corner(), pairs=4)
    assert sw.ctrl[4].on_path and sw.ctrl[4].dist == 4
    # midpoints of (3, 5), (2, 6), (1, 7), (0, 8) relative to the corner robot:
    # (-S/2, S/2), (-S, S), (-3S/2, 3S/2), (-2S, 2S); their mean is (-5S/4, 5S/4)
    gx, gy = sw.decisions[4].goal_step
    assert gx == pytest.approx(-5 * S / 4) and gy == pytest.approx(5 * S / 4)


@pytest.mark.usefixtures("either_engine")
def test_the_stencil_narrows_near_the_ends():
    one, four = _chain(_corner(), pairs=1), _chain(_corner(), pairs=4)
    # robot 1 has no robot two hops before it, so only its own neighbours count
    assert four.decisions[1].goal_step == pytest.approx(one.decisions[1].goal_step)
    # robot 3 has three pairs, (2, 4), (1, 5), (0, 6)
    gx, gy = four.decisions[3].goal_step
    mids = [((2 * S + 4 * S) / 2, 0.0), ((S + 4 * S) / 2, S / 2), ((0 + 4 * S) / 2, S)]
    ex = sum(m[0] for m in mids) / 3 - 3 * S
    ey = sum(m[1] for m in mids) / 3
    assert gx == pytest.approx(ex) and gy == pytest.approx(ey)


def test_scenario_key_reaches_the_result():
    s = sc.from_dict({"robots": {"count": 6}, "sorting": {"goal_pairs": 3}})
    assert s.sorting.goal_pairs == 3
    assert run(s.with_overrides(**{"stop.max_rounds": 5})).goal_pairs == 3


@pytest.mark.parametrize("n, seed", [(n, s) for n in (15, 30) for s in range(4)])
def test_paper_rule_with_four_pairs_never_touches(n, seed):
    # How often the paper's rule with four pairs settles is measured by `swarmorder rules`
    # (README); here: zero contacts and an intact tree on every run, sorted where settled
    s = sc.load(f"scenarios/paper-{n}.yaml").with_overrides(
        seed=seed, **{"sorting.goal_pairs": 4, "sorting.rule": "paper", "stop.max_rounds": 1500}
    )
    r = run(s).to_dict()
    if r["converged"]:
        assert sorted_on_line(r)
    assert r["contacts"] == {"robot_robot": 0, "robot_obstacle": 0}
    assert r["min_clearance"] > 0
    assert r["tree_breaks"] == 0 and r["disconnections"] == 0 and r["tree_violations"] == 0


@pytest.mark.parametrize("seed", range(3))
def test_point_robots_converge_with_four_pairs(seed):
    s = sc.load("scenarios/paper-60.yaml").with_overrides(
        seed=seed,
        **{
            "sorting.goal_pairs": 4,
            "sorting.rule": "paper",
            "avoidance.method": "none",
            "physics.solid": False,
        },
    )
    r = run(s).to_dict()
    assert r["converged"] and sorted_on_line(r)


def test_run_flag_reaches_the_result_and_the_summary(tmp_path, capsys):
    from sim.cli import main

    out = tmp_path / "r.json"
    args = ["run", "scenarios/paper-15.yaml", "--goal-pairs", "4", "--rule", "paper"]
    assert main([*args, "--out", str(out)]) == 0
    assert json.loads(out.read_text())["goal_pairs"] == 4
    assert "goal_pairs=4" in capsys.readouterr().out


@pytest.mark.parametrize(
    "args, key",
    [
        (["run", "scenarios/paper-15.yaml", "--goal-pairs", "0"], "sorting.goal_pairs"),
        (["sweep", "scenarios/paper-15.yaml", "--goal-pairs", "4,x"], "--goal-pairs"),
        (["sweep", "scenarios/paper-15.yaml", "--goal-pairs", "0"], "--goal-pairs"),
        (["table1", "--goal-pairs", "0"], "--goal-pairs"),
    ],
)
def test_bad_goal_pairs_is_one_line_and_exit_2(tmp_path, args, key):
    cmd = [sys.executable, "-m", "sim.cli", *args]
    if args[0] != "run":
        cmd += ["--out", str(tmp_path / "out")]
    p = subprocess.run(cmd, capture_output=True, text=True)
    assert p.returncode == 2
    err = p.stderr.strip()
    assert len(err.splitlines()) == 1 and key in err and "Traceback" not in err
    assert not (tmp_path / "out" / "results.csv").exists()


def test_bad_goal_pairs_in_a_file_names_the_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("robots: {count: 5}\nsorting: {goal_pairs: 0}\n")
    with pytest.raises(sc.ScenarioError) as exc:
        sc.load(str(bad))
    assert "sorting.goal_pairs" in str(exc.value) and str(bad) in str(exc.value)


def test_sweep_keeps_each_goal_rule_apart(tmp_path):
    cmd = [sys.executable, "-m", "sim.cli", "sweep", "scenarios/paper-15.yaml", "--seeds", "0"]
    cmd += ["--avoidance", "fgm", "--goal-pairs", "1,4", "--rule", "paper", "--workers", "2"]
    cmd += ["--out", str(tmp_path)]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    with open(tmp_path / "results.csv") as f:
        rows = list(csv.DictReader(f))
    assert sorted(r["goal_pairs"] for r in rows) == ["1", "4"]
    assert len({r["key"] for r in rows}) == 2
    modes = [x.split()[1] for x in out.splitlines() if x.startswith("paper-15")]
    assert sorted(modes) == ["fgm+k4/paper", "fgm/paper"]


def test_table1_runs_name_the_paper_rule():
    from sim.table1 import jobs

    assert all(j.rule == "paper" and "__k" not in j.key for j in jobs([15], 2))
    assert all("__k4__paper" in j.key and j.goal_pairs == 4 for j in jobs([15], 2, 4))
