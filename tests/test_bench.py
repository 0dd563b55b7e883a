"""``swarmorder bench`` writes the rows of SPEC §8 (figures are not asserted: they are
timings, which a shared machine cannot promise)."""

import json

import numba

from sim.cli import main

FIELDS = {
    "n", "avoidance", "rounds", "robot_rounds_per_s", "us_per_robot_round",
    "bare_pymunk_us_per_robot_round", "ratio_to_bare", "peak_rss_mb",
}  # fmt: skip


def test_bench_rows_have_the_spec_fields(tmp_path):
    out = tmp_path / "b.json"
    args = ["bench", "--sizes", "20", "--rounds", "2", "--avoidance", "none,orca"]
    assert main([*args, "--physics-only", "50", "--json", str(out), "--rule", "slots"]) == 0
    rows = json.loads(out.read_text())
    assert [(r["n"], r["avoidance"]) for r in rows] == [
        (20, "none"),
        (20, "orca"),
        (50, "physics-only"),
    ]
    assert [r["engine"] for r in rows[:2]] == ["arrays", "objects"]  # ORCA runs on objects
    # a row has its process to itself: the arrays take every core, as a run does
    assert [r["threads"] for r in rows[:2]] == [numba.get_num_threads(), 1]
    for r in rows:
        assert set(r) >= FIELDS and r["rounds"] == 2 and r["us_per_robot_round"] > 0


def test_bench_runs_the_paper_rule_on_the_array_engine(tmp_path):
    out = tmp_path / "b.json"
    args = ["bench", "--sizes", "20", "--rounds", "2", "--avoidance", "fgm", "--rule", "paper"]
    assert main([*args, "--json", str(out)]) == 0
    (row,) = json.loads(out.read_text())
    assert row["rule"] == "paper" and row["engine"] == "arrays" and row["peak_rss_mb"] > 0


def test_bench_refuses_an_unknown_rule_with_exit_2():
    assert main(["bench", "--sizes", "20", "--rule", "midpoint"]) == 2


def test_bench_refuses_an_unknown_method_with_exit_2():
    assert main(["bench", "--sizes", "20", "--avoidance", "rvo"]) == 2


def test_bench_repeats_a_row_and_prints_its_medians(tmp_path):
    out = tmp_path / "b.json"
    args = ["bench", "--sizes", "20", "--rounds", "2", "--avoidance", "none", "--rule", "paper"]
    assert main([*args, "--repeat", "3", "--json", str(out)]) == 0
    (row,) = json.loads(out.read_text())
    assert row["repeats"] == 3 and len(row["runs"]) == 3
    per = sorted(r["us_per_robot_round"] for r in row["runs"])
    assert row["us_per_robot_round"] == round(per[1], 3)
    ratio = sorted(r["ratio_to_bare"] for r in row["runs"])
    assert row["ratio_to_bare"] == round(ratio[1], 2)


def test_bench_refuses_no_repeats_with_exit_2():
    assert main(["bench", "--sizes", "20", "--repeat", "0"]) == 2


def test_a_robot_holds_under_5_kb(tmp_path):
    """The engine issue's memory target, on what the robots hold (records, memory of
    others, the bus's log their memory refers to): counted in bytes, so not flaky."""
    out = tmp_path / "b.json"
    args = ["bench", "--sizes", "400", "--rounds", "5", "--avoidance", "fgm", "--rule", "slots"]
    assert main([*args, "--json", str(out)]) == 0
    (row,) = json.loads(out.read_text())
    assert 0.5 < row["robot_memory_kb"] < 5.0
    assert row["kb_per_robot"] > 0
