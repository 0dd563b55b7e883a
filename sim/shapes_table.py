"""``swarmorder shapes``: the formations of SPEC §10 over seeds, as one Markdown table.

The runs go through the sweep (``sim/sweep.py``: resumable, a process pool or a Dask
cluster), each with its file's stop criterion (the shipped shapes stop when the shape is
formed). Formed is the truth's verdict from final positions (``sim/formation.py``).
"""

from __future__ import annotations

import statistics
from pathlib import Path

from sim import scenario as sc
from sim.sweep import Job, Store, executor, parse_seeds, row_of, run_jobs


def med(xs: list[float], fmt: str) -> str:
    return format(statistics.median(xs), fmt) if xs else "-"


def table(rows: list[dict], scenarios: dict[str, sc.Scenario]) -> str:
    head = [
        "| scenario | shape | n | formed / runs | rounds, median | rounds / lower bound, median "
        "| contacts | wall time, median (s) | wall time / (rounds x 0.1 s) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    out = list(head)
    for f, s in scenarios.items():
        rs = [r for r in rows if r["file"] == f]
        ok = [r for r in rs if r["status"] == "ok"]
        formed = [r for r in ok if str(r["line_formed"]) == "True"]
        # a run that never formed counts its full length: the median is then a lower bound
        rounds = [int(r["line_round"] or r["rounds"]) for r in ok]
        ratios = [a / int(r["lower_bound_rounds"]) for a, r in zip(rounds, ok, strict=True)
                  if int(r["lower_bound_rounds"] or 0)]  # fmt: skip
        wall = [float(r["wall_time_s"]) for r in ok if r.get("wall_time_s") not in (None, "")]
        real = [float(r["wall_time_s"]) / (int(r["rounds"]) * s.physics.round_dt)
                for r in ok if r.get("wall_time_s") not in (None, "")]  # fmt: skip
        med = lambda xs, fmt: format(statistics.median(xs), fmt) if xs else "-"  # noqa: E731
        out.append(
            f"| {s.name} | {s.formation.shape} | {s.n} | {len(formed)} / {len(rs)} "
            f"| {med(rounds, '.0f')} | {med(ratios, '.2f')} "
            f"| {sum(int(r['robot_robot']) for r in ok)} | {med(wall, '.1f')} "
            f"| {med(real, '.2f')} |"
        )
    return "\n".join(out)


def main(files: list[str], seeds: str, out: str, workers: int | None, scheduler: str | None) -> int:
    seed_range = parse_seeds(seeds)
    scenarios = {f: sc.load(f) for f in files}  # bad input stops here, before anything runs
    wanted = [Job(f, seed, s.avoidance.method) for f, s in scenarios.items() for seed in seed_range]
    with executor(workers, scheduler) as pool:
        counts = run_jobs(wanted, out, pool)
    keys = {j.key for j in wanted}
    records = [r for r in Store(out).records() if r["key"] in keys]
    # wall time is no column of the sweep's table, whose rows repeat to the bit
    rows = [
        {**row_of(r), "wall_time_s": r["result"]["wall_time_s"] if r["status"] == "ok" else None}
        for r in records
    ]
    print(table(rows, scenarios))
    print(
        f"\nshapes: {counts['total']} runs, {counts['skipped']} already recorded, "
        f"{counts['ok']} ran, {counts['failed']} failed; runs in {Path(out) / 'runs'}; "
        "formed: sorted, every robot within a radius of the fitted shape, in key order "
        "along it, and still; rounds: the round it formed"
    )
    return 0
