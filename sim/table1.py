"""``swarmorder table1``: the paper's Table 1 with our numbers beside it.

Three modes per paper scenario: point robots without avoidance (the paper's baseline),
solid discs without avoidance, solid discs with follow-the-gap. Runs go to a local
process pool; each run is independent and seeded.
"""

from __future__ import annotations

import statistics
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

from sim import scenario as sc
from sim.loop import run

PAPER = {15: (132, 138), 30: (155, 230), 45: (174, 1252), 60: (196, 2960)}
MODES = {
    "point": {"physics.solid": False, "avoidance.method": "none"},
    "solid": {"physics.solid": True, "avoidance.method": "none"},
    "fgm": {"physics.solid": True, "avoidance.method": "fgm"},
}


@dataclass(frozen=True)
class Row:
    n: int
    mode: str
    seed: int
    converged: bool
    rounds: int
    contacts: int
    lower_bound: int


def one(job: tuple[int, str, int]) -> Row:
    n, mode, seed = job
    s = sc.load(f"scenarios/paper-{n}.yaml").with_overrides(seed=seed, **MODES[mode])
    r = run(s)
    return Row(
        n, mode, seed, r.converged, r.rounds, r.contacts["robot_robot"], r.lower_bound_rounds
    )


def _ms(xs: list[float]) -> str:
    if not xs:
        return "-"
    sd = statistics.stdev(xs) if len(xs) > 1 else 0.0
    return f"{statistics.mean(xs):.0f} ± {sd:.0f}"


def table(rows: list[Row], seeds: int) -> str:
    head = (
        "| n | paper: no avoidance | paper: avoidance | point robots | solid, none | solid, FGM "
        "| FGM / point | converged (point / solid / FGM) | contacts (point / solid / FGM) "
        "| lower bound |\n|" + "---|" * 10
    )
    lines = [head]
    for n, (p_none, p_fgm) in PAPER.items():
        by = {m: [r for r in rows if r.n == n and r.mode == m] for m in MODES}
        rounds = {m: [r.rounds for r in by[m]] for m in MODES}
        conv = " / ".join(f"{sum(r.converged for r in by[m])}/{len(by[m])}" for m in MODES)
        cont = " / ".join(_ms([r.contacts for r in by[m]]) for m in MODES)
        ratio = (
            statistics.mean(rounds["fgm"]) / statistics.mean(rounds["point"])
            if rounds["fgm"] and rounds["point"]
            else float("nan")
        )
        lb = _ms([r.lower_bound for r in by["fgm"]])
        lines.append(
            f"| {n} | {p_none} | {p_fgm} | {_ms(rounds['point'])} | {_ms(rounds['solid'])} "
            f"| {_ms(rounds['fgm'])} | {ratio:.2f} | {conv} | {cont} | {lb} |"
        )
    lines.append(
        f"\nRounds are mean ± sd over seeds 0-{seeds - 1}; a run that does not converge counts "
        "its full length (max_rounds), so a mean with failures is a lower bound. Paper ratio "
        "FGM / no avoidance: 1.05, 1.48, 7.20, 15.10."
    )
    return "\n".join(lines)


def main(seeds: int, workers: int | None, sizes: list[int] | None = None) -> int:
    sizes = sizes or list(PAPER)
    jobs = [(n, m, s) for n in sizes for m in MODES for s in range(seeds)]
    with ProcessPoolExecutor(workers) as pool:
        rows = list(pool.map(one, jobs))
    print(table(rows, seeds))
    return 0
