"""Sweeps: process pool and Dask agree, interruption loses nothing, failures are rows."""

import csv
import os
import signal
import subprocess
import sys
import time

import pytest

from sim.sweep import Job, Store, executor, groups_of, run_group, run_job, sweep

FAST = "scenarios/paper-15.yaml"


def _rows(out) -> list[dict]:
    with open(out / "results.csv") as f:
        return list(csv.DictReader(f))


def test_process_pool_and_dask_give_identical_rows(tmp_path):
    from distributed import LocalCluster

    with executor(2, None) as pool:
        sweep([FAST], range(2), ["none", "fgm"], tmp_path / "pool", pool, progress=False)
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True)
    with cluster, executor(None, cluster.scheduler_address) as pool:
        sweep([FAST], range(2), ["none", "fgm"], tmp_path / "dask", pool, progress=False)
    a, b = _rows(tmp_path / "pool"), _rows(tmp_path / "dask")
    assert len(a) == 4 and a == b


def test_a_failing_run_is_a_row_and_the_rest_finish(tmp_path):
    bad = tmp_path / "cramped.yaml"
    bad.write_text("world: {size: [10, 10]}\nrobots: {count: 20}\n")  # cannot fit a line
    with executor(2, None) as pool:
        counts = sweep([FAST, str(bad)], range(1), ["none"], tmp_path / "out", pool, progress=False)
    assert counts["ok"] == 1 and counts["failed"] == 1
    rows = {r["scenario"]: r for r in _rows(tmp_path / "out")}
    assert rows["paper-15"]["status"] == "ok"
    assert rows["cramped"]["status"] == "failed" and "robots.fit_line" in rows["cramped"]["error"]


def test_same_job_same_row():
    job = Job(FAST, 3, "fgm")
    from sim.sweep import row_of

    assert row_of(run_job(job)) == row_of(run_job(job))


def test_jobs_that_differ_in_their_stop_share_one_run_and_give_each_own_result():
    """Table 1's FGM column and its line column run once: each record must be the one its
    job alone gives, though the two stop in different rounds."""
    goal, line = Job(FAST, 0, "fgm", rule="paper"), Job(FAST, 0, "fgm", rule="paper", until="line")
    assert groups_of([goal, Job(FAST, 1, "fgm"), line]) == [[goal, line], [Job(FAST, 1, "fgm")]]
    shared = run_group([goal, line])
    alone = [run_job(goal), run_job(line)]
    for rec in shared + alone:
        rec["result"].pop("wall_time_s")
    assert shared == alone
    a, b = (r["result"] for r in shared)
    assert (a["until"], b["until"]) == ("goal", "line")
    assert a["converged"] and not a["line"]["formed"] and b["line"]["formed"]
    assert a["rounds"] < b["rounds"]


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGINT])
def test_killed_sweep_resumes_to_the_same_table(tmp_path, sig):
    args = [FAST, "--seeds", "0:4", "--avoidance", "none,fgm", "--workers", "2"]
    cmd = [sys.executable, "-m", "sim.cli", "sweep", *args]
    ref = tmp_path / "ref"
    subprocess.run([*cmd, "--out", str(ref)], check=True, capture_output=True)

    out = tmp_path / "cut"
    p = subprocess.Popen([*cmd, "--out", str(out)], stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL, start_new_session=True)  # fmt: skip
    deadline = time.time() + 120
    while time.time() < deadline and len(list((out / "runs").glob("*.json"))) < 2:
        time.sleep(0.05)
    os.killpg(p.pid, sig)
    p.wait(timeout=60)
    kept = Store(out).done()
    assert 0 < len(kept) < 8  # stopped part-way, with finished runs kept
    subprocess.run([*cmd, "--out", str(out)], check=True, capture_output=True)
    assert _rows(out) == _rows(ref)
    assert len({r["key"] for r in _rows(out)}) == 8


def test_table1_through_the_sweep(tmp_path):
    from sim.table1 import jobs, rows_of, table

    wanted = jobs([15], 2)
    assert len(wanted) == 8 and len({j.key for j in wanted}) == 8
    with executor(2, None) as pool:
        counts = run_jobs_quiet(wanted, tmp_path, pool)
    assert counts["ok"] == 8
    rows = rows_of(Store(tmp_path).records())
    assert {r.mode for r in rows} == {"point", "solid", "fgm", "fgm-line"}
    text = table(rows, 2)
    line = next(x for x in text.splitlines() if x.startswith("| 15 |"))
    assert "2/2 / 2/2 / 2/2" in line  # paper-15 converges in every mode
    fgm = [r for r in rows if r.mode == "fgm"]
    assert all(r.contacts == 0 for r in fgm)


def run_jobs_quiet(jobs, out, pool):
    from sim.sweep import run_jobs

    return run_jobs(jobs, out, pool, progress=False)


def test_sweep_prints_one_summary_line_per_scenario_and_mode(tmp_path):
    cmd = [sys.executable, "-m", "sim.cli", "sweep", FAST, "--seeds", "0:2"]
    cmd += ["--avoidance", "point,fgm", "--workers", "2", "--out", str(tmp_path)]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    rows = _rows(tmp_path)
    assert sorted((r["avoidance"], r["solid"]) for r in rows) == [
        ("fgm", "True"), ("fgm", "True"), ("none", "False"), ("none", "False")
    ]  # fmt: skip
    for mode, avoidance in (("point", "none"), ("fgm", "fgm")):
        line = next(x.split() for x in out.splitlines() if x.startswith("paper-15") and mode in x)
        mine = [r for r in rows if r["avoidance"] == avoidance]
        converged = sum(r["converged"] == "True" for r in mine)
        contacts = sum(int(r["robot_robot"]) for r in mine)
        assert line[1] == mode and line[2] == "2" and line[3] == f"{converged}/2"
        assert int(line[-5]) == contacts


def test_the_parquet_table_holds_the_csv_rows_and_a_torn_csv_is_rebuilt(tmp_path):
    import pyarrow.parquet as pq

    with executor(2, None) as pool:
        sweep([FAST], range(2), ["fgm"], tmp_path, pool, progress=False)
    rows = _rows(tmp_path)
    table = pq.read_table(tmp_path / "results.parquet").to_pylist()
    assert [r["key"] for r in table] == [r["key"] for r in rows]
    assert [str(r["line_round"]) for r in table] == [r["line_round"] for r in rows]
    with open(tmp_path / "results.csv", "a") as f:
        f.write("paper-15__s9__fgm,paper-1")  # what a kill mid-append leaves
    with executor(1, None) as pool:
        counts = sweep([FAST], range(2), ["fgm"], tmp_path, pool, progress=False)
    assert counts["skipped"] == 2 and _rows(tmp_path) == rows
