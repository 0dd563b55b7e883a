"""Runs that lose nothing: signals stop at a round boundary; files are replaced whole."""

import json
import os
import signal
import subprocess
import sys

import pytest

from sim.result import write_atomic


@pytest.mark.parametrize("sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_signal_stops_the_run_and_writes_the_result(tmp_path, sig, code):
    out = tmp_path / "r.json"
    # the run announces each round on stderr once it is under way; the signal goes at
    # round 20, so it surely lands mid-run, whatever the machine's speed
    announce = (
        "import sys; from sim import loop, cli\n"
        "step = loop.Simulation.step\n"
        "def loud(self):\n"
        "    info = step(self)\n"
        "    print('round', info.round, file=sys.stderr, flush=True)\n"
        "    return info\n"
        "loop.Simulation.step = loud\n"
        "sys.exit(cli.main(sys.argv[1:]))\n"
    )
    p = subprocess.Popen(
        [sys.executable, "-c", announce, "run", "scenarios/paper-60.yaml", "--out", str(out)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    for line in p.stderr:
        if line.strip() == "round 20":
            break
    else:
        pytest.fail("the run ended before round 20")
    p.send_signal(sig)
    stdout, stderr = p.communicate(timeout=60)
    assert p.returncode == code, stderr
    r = json.loads(out.read_text())
    assert r["interrupted"] is True and r["converged"] is False and r["rounds"] >= 20
    assert "interrupted" in stdout and "Traceback" not in stderr


def test_existing_file_is_replaced_only_by_a_complete_one(tmp_path, monkeypatch):
    f = tmp_path / "r.json"
    f.write_text("old, complete")

    def broken_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(OSError):
        write_atomic(f, "new")
    assert f.read_text() == "old, complete"
    assert [p.name for p in tmp_path.iterdir()] == ["r.json"]  # no temporary left behind
