"""Seeded sweeps: every (scenario, seed, avoidance) is one independent run.

One code path for both executors: a local process pool, or a Dask cluster through
``distributed.Client.get_executor()`` (a ``concurrent.futures.Executor``). Each finished run
is written at once and atomically (``runs/<key>.json``), and the results table
(``results.csv``) is rewritten from them by rename, so a sweep killed at any moment keeps
every finished run, and running it again does only the rest.
"""

from __future__ import annotations

import csv
import io
import json
import traceback
from collections.abc import Iterable
from concurrent.futures import Executor, ProcessPoolExecutor, as_completed
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path

from controllers.avoidance import FILTERS
from sim import scenario as sc
from sim import summary
from sim.errors import ScenarioError
from sim.mode import Mode
from sim.result import write_atomic

COLUMNS = [
    "key", "scenario", "file", "seed", "avoidance", "status", "n", "solid", "converged",
    "rounds", "sorted_round", "robot_robot", "robot_obstacle", "min_clearance", "waits",
    "tree_breaks", "disconnections", "lower_bound_rounds", "tree_cycles", "error",
    "goal_pairs", "rule", "line_formed", "line_round", "line_error_max", "line_inversions",
    "contact_steps", "feasible", "travel_total",
]  # fmt: skip


@dataclass(frozen=True)
class Job:
    file: str
    seed: int
    avoidance: str
    solid: bool | None = None  # None: as the scenario says
    goal_pairs: int | None = None  # None: as the scenario says
    rule: str | None = None  # None: as the scenario says
    until: str | None = None  # None: as the scenario says

    @property
    def key(self) -> str:
        point = "__point" if self.solid is False else ""
        pairs = f"__k{self.goal_pairs}" if self.goal_pairs is not None else ""
        rule = f"__{self.rule}" if self.rule is not None else ""
        until = f"__until-{self.until}" if self.until is not None else ""
        stem = Path(self.file).stem
        return f"{stem}__s{self.seed}__{self.avoidance}{point}{pairs}{rule}{until}"

    def scenario(self) -> sc.Scenario:
        over: dict[str, object] = {"seed": self.seed, "avoidance.method": self.avoidance}
        if self.solid is not None:
            over["physics.solid"] = self.solid
        if self.goal_pairs is not None:
            over["sorting.goal_pairs"] = self.goal_pairs
        if self.rule is not None:
            over["sorting.rule"] = self.rule
        if self.until is not None:
            over["stop.until"] = self.until
        return sc.load(self.file).with_overrides(**over)


def run_job(job: Job) -> dict:
    """Run one job; never raises: a crash comes back as a failure record."""
    return run_group([job])[0]


def run_group(jobs: list[Job]) -> list[dict]:
    """Run jobs that differ only in their stop criterion (``stop.until``) as one run, as
    the run does not depend on when it stops (``Simulation.run_each``): Table 1's FGM
    column and its line column are one trajectory. Never raises: a crash comes back as
    a failure record for each job."""
    try:
        from sim.loop import Simulation

        scenarios = [j.scenario() for j in jobs]
        results = Simulation(scenarios[0]).run_each([s.stop.until for s in scenarios])
        return [
            {
                "key": j.key,
                "file": j.file,
                "status": "ok",
                "result": results[s.stop.until].to_dict(),
            }
            for j, s in zip(jobs, scenarios, strict=True)
        ]
    except Exception as exc:  # a failed run is data, not the end of the sweep
        msg = str(exc) if isinstance(exc, ScenarioError) else f"{type(exc).__name__}: {exc}"
        return [
            {
                "key": j.key,
                "file": j.file,
                "status": "failed",
                "seed": j.seed,
                "avoidance": j.avoidance,
                "error": msg,
                "traceback": traceback.format_exc(),
            }
            for j in jobs
        ]


def groups_of(jobs: list[Job]) -> list[list[Job]]:
    """Jobs grouped by everything but their stop criterion, in the order first seen."""
    by: dict[Job, list[Job]] = {}
    for j in jobs:
        by.setdefault(replace(j, until=None), []).append(j)
    return list(by.values())


def row_of(record: dict) -> dict:
    if record["status"] != "ok":
        return {
            "key": record["key"], "scenario": Path(record["file"]).stem, "file": record["file"],
            "seed": record["seed"], "avoidance": record["avoidance"], "status": "failed",
            "error": record["error"],
        }  # fmt: skip
    r = record["result"]
    line = r.get("line") or {}
    return {
        "key": record["key"], "scenario": r["scenario"], "file": record["file"],
        "seed": r["seed"], "avoidance": r["avoidance"], "status": "ok", "n": r["n"],
        "solid": r["solid"], "converged": r["converged"], "rounds": r["rounds"],
        "sorted_round": r["sorted_round"], "robot_robot": r["contacts"]["robot_robot"],
        "robot_obstacle": r["contacts"]["robot_obstacle"], "min_clearance": r["min_clearance"],
        "waits": r["waits"], "tree_breaks": r["tree_breaks"],
        "disconnections": r["disconnections"], "lower_bound_rounds": r["lower_bound_rounds"],
        "tree_cycles": r.get("tree_cycles", 0), "error": "",
        "goal_pairs": r.get("goal_pairs", 1), "rule": r.get("rule", "paper"),
        "line_formed": line.get("formed"), "line_round": line.get("round"),
        "line_error_max": line.get("error_max"), "line_inversions": line.get("inversions"),
        "contact_steps": r.get("contact_steps", {}).get("robot_robot"),
        "feasible": r.get("feasible"), "travel_total": r["travel"]["total"],
    }  # fmt: skip


def parse_seeds(text: str) -> range:
    """``A:B`` is seeds A..B-1; a single number N is seed N alone."""
    try:
        if ":" in text:
            a, b = text.split(":")
            seeds = range(int(a), int(b))
        else:
            seeds = range(int(text), int(text) + 1)
    except ValueError:
        raise ScenarioError("--seeds", f"expected A:B or N, got {text!r}") from None
    if len(seeds) == 0:
        raise ScenarioError("--seeds", f"{text!r} is empty")
    return seeds


def parse_methods(text: str, extra: tuple[str, ...] = ()) -> list[str]:
    """A comma list of avoidance methods (the registry's names, and ``extra`` modes such as
    ``point``); ScenarioError naming ``--avoidance`` otherwise."""
    methods = [m.strip() for m in text.split(",") if m.strip()]
    known = [*FILTERS, *extra]
    for m in methods:
        if m not in known:
            raise ScenarioError("--avoidance", f"unknown method {m!r} ({', '.join(known)})")
    if not methods:
        raise ScenarioError("--avoidance", "name at least one method")
    return methods


def parse_rules(text: str | None) -> list[str | None]:
    """``paper``, ``slots`` or ``paper,slots``; None keeps what each scenario file says."""
    if text is None:
        return [None]
    rules = [x.strip() for x in text.split(",") if x.strip()]
    bad = [r for r in rules if r not in ("paper", "slots")]
    if not rules or bad:
        raise ScenarioError("--rule", f"expected paper, slots or both, got {text!r}")
    return list(dict.fromkeys(rules))


def parse_goal_pairs(text: str | None) -> list[int | None]:
    """``4`` or ``1,4``; None keeps what each scenario file says."""
    if text is None:
        return [None]
    try:
        pairs = [int(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise ScenarioError("--goal-pairs", f"expected N or N,M,..., got {text!r}") from None
    if not pairs or min(pairs) < 1:
        raise ScenarioError("--goal-pairs", f"each must be >= 1, got {text!r}")
    return pairs


class Store:
    """The sweep's folder: one JSON per finished run (the record), and tables built from
    them: ``results.csv``, and ``results.parquet`` for pandas or polars.

    The CSV is rebuilt from the run files when a sweep starts and when it ends, and a row
    is appended as each run finishes: a sweep of N runs reads N files twice, not N² times.
    A kill can leave a torn last line; the next start rebuilds the table from the runs.
    """

    def __init__(self, out: str | Path) -> None:
        self.out = Path(out)
        self.runs = self.out / "runs"
        self.runs.mkdir(parents=True, exist_ok=True)
        self.csv = self.out / "results.csv"
        self.parquet = self.out / "results.parquet"

    def done(self) -> set[str]:
        return {p.stem for p in self.runs.glob("*.json")}

    def save(self, record: dict) -> None:
        write_atomic(self.runs / f"{record['key']}.json", json.dumps(record, indent=1) + "\n")

    def records(self) -> list[dict]:
        return [json.loads(p.read_text()) for p in sorted(self.runs.glob("*.json"))]

    def rows(self) -> list[dict]:
        return [row_of(rec) for rec in self.records()]

    def append(self, record: dict) -> None:
        """One finished run's row, in one write (a torn line is rebuilt on the next start)."""
        buf = io.StringIO()
        csv.DictWriter(buf, COLUMNS, lineterminator="\n").writerow(row_of(record))
        with open(self.csv, "a", encoding="utf-8") as f:
            f.write(buf.getvalue())

    def write_table(self, parquet: bool = False) -> Path:
        rows = self.rows()
        buf = io.StringIO()
        w = csv.DictWriter(buf, COLUMNS, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
        write_atomic(self.csv, buf.getvalue())
        if parquet:
            self.write_parquet(rows)
        return self.csv

    def write_parquet(self, rows: list[dict]) -> Path:
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = pa.Table.from_pylist([{c: r.get(c) for c in COLUMNS} for r in rows])
        tmp = self.parquet.with_suffix(".parquet.tmp")
        pq.write_table(table, tmp)
        tmp.replace(self.parquet)
        return self.parquet


@contextmanager
def executor(workers: int | None, scheduler: str | None):
    if scheduler:
        from distributed import Client

        with Client(scheduler) as client:
            yield client.get_executor()
    else:
        with ProcessPoolExecutor(workers) as pool:
            yield pool


def sweep(
    files: Iterable[str],
    seeds: Iterable[int],
    avoidances: Iterable[str],
    out: str | Path,
    pool: Executor,
    progress: bool = True,
    goal_pairs: Iterable[int | None] = (None,),
    rules: Iterable[str | None] = (None,),
) -> dict[str, int]:
    files = list(files)
    for f in files:
        sc.load(f)  # bad input stops the sweep before anything runs
    jobs = [
        Job(f, s, *_mode(a), goal_pairs=k, rule=rule)
        for f in files
        for s in seeds
        for a in avoidances
        for k in goal_pairs
        for rule in rules
    ]
    return run_jobs(jobs, out, pool, progress)


def _mode(avoidance: str) -> tuple[str, bool | None]:
    """A job's avoidance and discs from a mode label (``point`` is Zhou's point robots: no
    avoidance, discs that pass through each other); solid None: as the scenario says."""
    m = Mode.parse(avoidance)
    return m.avoidance, (None if m.solid else False)


def run_jobs(jobs: list[Job], out: str | Path, pool: Executor, progress: bool = True) -> dict:
    """Run what is not recorded yet; record each run the moment it finishes."""
    store = Store(out)
    store.write_table()  # rebuilt from the runs: the table of a killed sweep may be torn
    have = store.done()
    todo = [j for j in jobs if j.key not in have]
    counts = {"total": len(jobs), "skipped": len(jobs) - len(todo), "ok": 0, "failed": 0}
    bar = None
    if todo:
        from sim.engine import warm_up

        warm_up()  # compiled here, the pool's processes neither compile nor cache side by side
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(todo), unit="run", desc="sweep")
    futures = [pool.submit(run_group, g) for g in groups_of(todo)]
    for fut in as_completed(futures):
        for rec in fut.result():
            store.save(rec)
            store.append(rec)
            counts[rec["status"] if rec["status"] == "ok" else "failed"] += 1
            if bar is not None:
                bar.update(1)
                bar.set_postfix(failed=counts["failed"])
    if bar is not None:
        bar.close()
    store.write_table(parquet=True)
    return counts


def main(
    files: list[str],
    seeds: str,
    avoidance: str,
    out: str,
    workers: int | None,
    scheduler: str | None,
    goal_pairs: str | None = None,
    rule: str | None = None,
) -> int:
    methods = parse_methods(avoidance, extra=("point",))
    seed_range = parse_seeds(seeds)
    pairs = parse_goal_pairs(goal_pairs)
    rules = parse_rules(rule)
    with executor(workers, scheduler) as pool:
        counts = sweep(files, seed_range, methods, out, pool, goal_pairs=pairs, rules=rules)
    print(summary.table([row_of(r) for r in Store(out).records()]))
    print(
        f"sweep: {counts['total']} runs, {counts['skipped']} already recorded, "
        f"{counts['ok']} ran, {counts['failed']} failed; table: {Path(out) / 'results.csv'}"
    )
    return 0
