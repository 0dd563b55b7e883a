"""``swarmorder table1``: the paper's Table 1 with our numbers beside it.

Three modes per paper scenario: point robots without avoidance (the paper's baseline),
solid discs without avoidance, solid discs with follow-the-gap. The runs go through the
sweep (``sim.sweep``), so they are kept in ``--out`` and a second call only adds the rest.
"""

from __future__ import annotations

import statistics
from dataclasses import dataclass, replace
from pathlib import Path

from sim.errors import ScenarioError
from sim.mode import Mode
from sim.paper import PAPER
from sim.sweep import Job, Store, executor, run_jobs

MODES = {
    "point": Mode("none", solid=False),
    "solid": Mode("none"),
    "fgm": Mode("fgm"),
}  # Table 1's columns, whatever rule and goal pairs the table is run with
# and the FGM runs once more, going on until the line is straight (stop.until: line)
LINE_MODE = "fgm-line"
COLUMNS = {**MODES, LINE_MODE: Mode("fgm", until="line")}


@dataclass(frozen=True)
class Row:
    n: int
    mode: str
    seed: int
    converged: bool
    rounds: int
    contacts: int
    lower_bound: int
    line_round: int | None = None  # first round of a straight sorted line (SPEC 4.5)


def jobs(sizes: list[int], seeds: int, goal_pairs: int = 1, rule: str = "paper") -> list[Job]:
    """Table 1 reproduces the paper: its rule (``sorting.rule: paper``), named in every job,
    as the files' default is the project's own rule."""
    k = None if goal_pairs == 1 else goal_pairs
    out = []
    for n in sizes:
        f = f"scenarios/paper-{n}.yaml"
        for seed in range(seeds):
            out += [
                Job(f, seed, m.avoidance, m.solid, k, rule=rule, until=until_of(m))
                for m in COLUMNS.values()
            ]
    return out


def until_of(m: Mode) -> str | None:
    return m.until if m.until != "goal" else None  # None: as the scenario says


def mode_of(result: dict) -> str:
    """The column of Table 1 a result goes in."""
    m = replace(Mode.of(result), goal_pairs=1, rule="slots")
    return next(name for name, col in COLUMNS.items() if col == m)


def rows_of(records: list[dict]) -> list[Row]:
    rows = []
    for rec in records:
        if rec["status"] != "ok":
            continue
        r = rec["result"]
        rows.append(
            Row(r["n"], mode_of(r), r["seed"], r["converged"], r["rounds"],
                r["contacts"]["robot_robot"], r["lower_bound_rounds"],
                (r.get("line") or {}).get("round"))
        )  # fmt: skip
    return rows


def _ms(xs: list[float]) -> str:
    if not xs:
        return "-"
    sd = statistics.stdev(xs) if len(xs) > 1 else 0.0
    return f"{statistics.mean(xs):.0f} ± {sd:.0f}"


def table(rows: list[Row], seeds: int) -> str:
    head = (
        "| n | paper: no avoidance | paper: avoidance | point robots | solid, none | solid, FGM "
        "| FGM / point | converged (point / solid / FGM) | contacts (point / solid / FGM) "
        "| lower bound | straight line (FGM, until: line): formed, median round* |\n|" + "---|" * 11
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
        straight = [r for r in rows if r.n == n and r.mode == LINE_MODE]
        lr = [r.line_round if r.line_round is not None else r.rounds for r in straight]
        formed = sum(r.line_round is not None for r in straight)
        line = f"{formed}/{len(straight)}, " + (f"{statistics.median(lr):.0f}" if lr else "-")
        lines.append(
            f"| {n} | {p_none} | {p_fgm} | {_ms(rounds['point'])} | {_ms(rounds['solid'])} "
            f"| {_ms(rounds['fgm'])} | {ratio:.2f} | {conv} | {cont} | {lb} | {line} |"
        )
    lines.append(
        f"\nRounds are mean ± sd over seeds 0-{seeds - 1}; a run that does not converge counts "
        "its full length (max_rounds), so a mean with failures is a lower bound. Paper ratio "
        "FGM / no avoidance: 1.05, 1.48, 7.20, 15.10. *A run whose line never formed counts "
        "its full length."
    )
    return "\n".join(lines)


def main(
    seeds: int,
    workers: int | None,
    out: str = "out/table1",
    scheduler: str | None = None,
    goal_pairs: int = 1,
    rule: str = "paper",
) -> int:
    if goal_pairs < 1:
        raise ScenarioError("--goal-pairs", f"must be >= 1, got {goal_pairs}")
    wanted = jobs(list(PAPER), seeds, goal_pairs, rule)
    with executor(workers, scheduler) as pool:
        # the largest swarms first: their runs are the longest, and the pool's last
        # minutes are then many short runs, not one long one
        counts = run_jobs(wanted[::-1], out, pool)
    keys = {j.key for j in wanted}
    records = [r for r in Store(out).records() if r["key"] in keys]
    if goal_pairs != 1 or rule != "paper":
        print(f"sorting.rule = {rule}, sorting.goal_pairs = {goal_pairs} (the paper's: paper, 1)\n")
    print(table(rows_of(records), seeds))
    if counts["failed"]:
        print(f"\n{counts['failed']} runs failed; see {Path(out) / 'results.csv'}")
    from render.plots import plot

    runs = [Path(out) / "runs" / f"{j.key}.json" for j in wanted]
    for path in plot([p for p in runs if p.exists()], out):
        print(f"plot: {path}")
    return 0
