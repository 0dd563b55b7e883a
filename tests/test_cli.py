"""The CLI contract (SPEC §8): exit codes, one-line errors, the result file."""

import json
import subprocess
import sys

import pytest

from sim.cli import main


def test_run_writes_result_and_exits_0(tmp_path, capsys):
    out = tmp_path / "r.json"
    code = main(["run", "scenarios/paper-15.yaml", "--out", str(out), "--avoidance", "none"])
    assert code == 0
    r = json.loads(out.read_text())
    for key in (
        "scenario",
        "seed",
        "avoidance",
        "converged",
        "rounds",
        "sorted_round",
        "contacts",
        "min_clearance",
        "waits",
        "travel",
        "messages",
        "tree_breaks",
        "disconnections",
        "feasible",
        "lower_bound_rounds",
        "wall_time_s",
        "robots",
        "path",
    ):
        assert key in r
    assert r["converged"] is True and r["scenario"] == "paper-15"
    line = capsys.readouterr().out.strip()
    assert "\n" not in line and "converged" in line


def test_not_converged_exits_1(tmp_path):
    out = tmp_path / "r.json"
    assert main(["run", "scenarios/paper-30.yaml", "--max-rounds", "20", "--out", str(out)]) == 1
    assert json.loads(out.read_text())["converged"] is False


@pytest.mark.parametrize(
    "text, key",
    [("robots: {count: 5, radious: 1}\n", "robots.radious"), ("seed: [1\n", "line")],
)
def test_bad_input_one_line_exit_2_nothing_written(tmp_path, text, key):
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    out = tmp_path / "r.json"
    p = subprocess.run(
        [sys.executable, "-m", "sim.cli", "run", str(bad), "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 2
    err = p.stderr.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert str(bad) in err and key in err
    assert not out.exists()


def test_validate(capsys):
    assert main(["validate", "scenarios/paper-60.yaml"]) == 0
    assert main(["validate", "scenarios/missing.yaml"]) == 2
