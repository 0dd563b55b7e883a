"""Collision-count regression table: fixed (scenario, seed, avoidance) runs and their counts.

Regenerate the checked-in table with
``swarmorder regress --write tests/regression/contacts.json`` after a deliberate change.
"""

from __future__ import annotations

import json
from concurrent.futures import ProcessPoolExecutor

from sim import scenario as sc
from sim.loop import run
from sim.result import write_atomic

CASES: list[tuple[str, int, str]] = (
    [("paper-15", s, a) for s in range(5) for a in ("none", "fgm")]
    + [("paper-30", s, a) for s in range(3) for a in ("none", "fgm")]
    + [("obstacle-disc", 0, "fgm"), ("obstacle-concave", 0, "fgm")]
    + [("paper-30", s, a) for s in range(3) for a in ("none+k4", "fgm+k4")]
    + [("paper-15", s, a) for s in range(5) for a in ("none/slots", "fgm/slots")]
    + [("paper-30", s, a) for s in range(3) for a in ("none/slots", "fgm/slots")]
    + [("paper-60", s, "fgm/slots") for s in range(2)]
    + [("obstacle-disc", 0, "fgm/slots"), ("obstacle-concave", 0, "fgm/slots")]
)  # "+k4": with sorting.goal_pairs = 4; "/slots": the default rule, else the paper's
ROUNDS_TOLERANCE = 0.10  # rounds may drift this much (relative) before the test fails


def measure(case: tuple[str, int, str]) -> dict:
    name, seed, avoidance = case
    mode, _, rule = avoidance.partition("/")
    method, _, pairs = mode.partition("+k")
    s = sc.load(f"scenarios/{name}.yaml").with_overrides(
        seed=seed,
        **{
            "avoidance.method": method,
            "sorting.goal_pairs": int(pairs or 1),
            "sorting.rule": rule or "paper",
        },
    )
    r = run(s)
    return {
        "scenario": name,
        "seed": seed,
        "avoidance": avoidance,
        "converged": r.converged,
        "rounds": r.rounds,
        "contacts": r.contacts,
    }


def measure_all(workers: int | None = None) -> list[dict]:
    with ProcessPoolExecutor(workers) as pool:
        return list(pool.map(measure, CASES))


def main(write: str | None) -> int:
    rows = measure_all()
    text = json.dumps(rows, indent=1) + "\n"
    if write:
        write_atomic(write, text)
    else:
        print(text, end="")
    return 0
