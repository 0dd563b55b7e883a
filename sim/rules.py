"""``swarmorder rules``: the sorting rules side by side on the paper scenarios, with FGM.

Three rules: the paper's (midpoint goal), the paper's with ``goal_pairs: 4``, and the
default, ``slots``, every run going on until its line forms (``stop.until: line``) or
``stop.max_rounds``. For each, over the seeds: how many runs formed a straight sorted line
(SPEC §4.5), the median and 90th percentile of the round it formed, that round over the
centralized lower bound, contacts and waits. The runs go through the sweep (``sim.sweep``),
so they are kept in ``--out`` and a second call only adds the rest.
"""

from __future__ import annotations

import statistics
from pathlib import Path

from sim.errors import ScenarioError
from sim.summary import percentile
from sim.sweep import Job, Store, executor, parse_seeds, run_jobs

RULES = {"paper": ("paper", None), "paper+k4": ("paper", 4), "slots": ("slots", None)}


def jobs(sizes: list[int], seeds: range) -> list[Job]:
    return [
        Job(f"scenarios/paper-{n}.yaml", s, "fgm", None, k, rule=rule, until="line")
        for n in sizes
        for s in seeds
        for rule, k in RULES.values()
    ]


def table(records: list[dict], sizes: list[int], seeds: range) -> str:
    head = (
        "| rule | n | line formed | line round: median | p90 | median / lower bound "
        "| contacts | waits (median) |\n|" + "---|" * 8
    )
    lines = [head]
    for name, (rule, k) in RULES.items():
        for n in sizes:
            rs = [
                r["result"]
                for r in records
                if r["status"] == "ok"
                and r["result"]["n"] == n
                and r["result"].get("rule") == rule
                and r["result"].get("goal_pairs", 1) == (k or 1)
            ]
            if not rs:
                continue
            formed = [r for r in rs if (r.get("line") or {}).get("formed")]
            rounds = [
                (r.get("line") or {}).get("round") or r["rounds"] for r in rs
            ]  # never formed: its full length
            ratio = statistics.median(
                [a / r["lower_bound_rounds"] for a, r in zip(rounds, rs, strict=True)]
            )
            contacts = sum(r["contacts"]["robot_robot"] for r in rs)
            waits = statistics.median([r["waits"] for r in rs])
            lines.append(
                f"| {name} | {n} | {len(formed)}/{len(rs)} | {statistics.median(rounds):.0f} "
                f"| {percentile(rounds, 0.9):.0f} | {ratio:.2f} | {contacts} | {waits:.0f} |"
            )
    lines.append(
        f"\nFollow-the-gap on, seeds {seeds.start}-{seeds.stop - 1}. A run whose line never "
        "formed counts its full length (stop.max_rounds), so a median with failures is a "
        "lower bound."
    )
    return "\n".join(lines)


def main(seeds: str, sizes: str, out: str, workers: int | None, scheduler: str | None) -> int:
    seed_range = parse_seeds(seeds)
    try:
        ns = [int(x) for x in sizes.split(",")]
    except ValueError:
        raise ScenarioError(
            "--sizes", f"expected a comma list of 15, 30, 45, 60: {sizes!r}"
        ) from None
    if not ns or any(n not in (15, 30, 45, 60) for n in ns):
        raise ScenarioError("--sizes", f"paper scenarios are 15, 30, 45 and 60, got {sizes!r}")
    wanted = jobs(ns, seed_range)
    with executor(workers, scheduler) as pool:
        counts = run_jobs(wanted, out, pool)
    keys = {j.key for j in wanted}
    records = [r for r in Store(out).records() if r["key"] in keys]
    print(table(records, ns, seed_range))
    if counts["failed"]:
        print(f"\n{counts['failed']} runs failed; see {Path(out) / 'results.csv'}")
    return 0
