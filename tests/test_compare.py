"""``swarmorder compare``: its rows are the single runs' results, and its table says so."""

import statistics
import subprocess
import sys

import imageio.v3 as iio

from sim import scenario as sc
from sim.compare import jobs, rows_for, table
from sim.loop import run
from sim.sweep import executor, run_jobs

FAST = "scenarios/paper-15.yaml"


def test_compare_rows_equal_the_single_runs(tmp_path):
    wanted = jobs([FAST], range(2), ["fgm", "orca"])
    with executor(2, None) as pool:
        run_jobs(wanted, tmp_path, pool, progress=False)
    rows = {(r["avoidance"], r["seed"]): r for r in rows_for(tmp_path, wanted)}
    assert len(rows) == 4
    rounds = {}
    for (method, seed), row in rows.items():
        s = sc.load(FAST).with_overrides(
            seed=seed, **{"avoidance.method": method, "stop.until": "line"}
        )
        r = run(s)
        assert row["line_formed"] == r.line["formed"] and row["line_round"] == r.line["round"]
        assert row["robot_robot"] == r.contacts["robot_robot"]
        assert row["min_clearance"] == r.min_clearance and row["waits"] == r.waits
        assert row["travel_total"] == r.travel["total"]
        rounds.setdefault(method, []).append(r.line["round"])
    text = table(list(rows.values()), ["fgm", "orca"])
    for method, rs in rounds.items():
        line = next(x for x in text.splitlines() if x.startswith(method + " "))
        assert line.split()[1] == "2/2"
        assert line.split()[2] == f"{statistics.median(rs):.0f}"


def test_compare_command_prints_a_block_per_scenario_and_draws_the_methods(tmp_path):
    gif = tmp_path / "side.gif"
    cmd = [sys.executable, "-m", "sim.cli", "compare", FAST, "--avoidance", "none,fgm"]
    cmd += ["--seeds", "0:1", "--out", str(tmp_path / "out"), "--gif", str(gif)]
    cmd += ["--gif-size", "200", "--gif-every", "20", "--workers", "1"]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    assert "paper-15" in out.splitlines()[0]
    assert any(x.startswith("none ") for x in out.splitlines())
    frames = iio.imread(gif, index=None)
    assert frames.shape[2] == 2 * 200 + 3  # two panels and the bar between them
    assert (tmp_path / "out" / "results.parquet").exists()


def test_compare_with_an_unknown_method_is_one_line_and_exit_2(tmp_path):
    cmd = [sys.executable, "-m", "sim.cli", "compare", FAST, "--avoidance", "fgm,rvo"]
    p = subprocess.run([*cmd, "--out", str(tmp_path)], capture_output=True, text=True)
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1
    assert "--avoidance" in p.stderr and "Traceback" not in p.stderr
