"""Collision counts must not change silently (the table is regenerated deliberately, see
sim/regress.py); rounds may drift by ROUNDS_TOLERANCE."""

import json
from pathlib import Path

import pytest

from sim.regress import CASES, ROUNDS_TOLERANCE, measure

TABLE = {
    (r["scenario"], r["seed"], r["avoidance"]): r
    for r in json.loads((Path(__file__).parent / "contacts.json").read_text())
}


def test_table_covers_every_case():
    assert set(TABLE) == set(CASES)


@pytest.mark.parametrize("case", CASES, ids=lambda c: f"{c[0]}-s{c[1]}-{c[2]}")
def test_counts_match_the_table(case):
    want = TABLE[case]
    got = measure(case)
    assert got["contacts"] == want["contacts"]
    assert got["converged"] == want["converged"]
    assert abs(got["rounds"] - want["rounds"]) <= ROUNDS_TOLERANCE * want["rounds"]
    if case[2].startswith("fgm"):
        assert got["contacts"] == {"robot_robot": 0, "robot_obstacle": 0}
