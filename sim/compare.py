"""``swarmorder compare``: avoidance methods side by side on the same scenarios and seeds.

The runs go through the sweep (``sim/sweep.py``), so a comparison resumes where it was
stopped and runs on a process pool or a Dask cluster. Every run stops when its line forms
(``stop.until: line``), so rounds are rounds until a straight, sorted line.
"""

from __future__ import annotations

import statistics
from collections import defaultdict
from collections.abc import Iterable
from pathlib import Path

from sim import scenario as sc
from sim.errors import ScenarioError
from sim.summary import percentile
from sim.sweep import Job, Store, executor, parse_methods, parse_seeds, row_of, run_jobs


def jobs(files: list[str], seeds: Iterable[int], methods: list[str]) -> list[Job]:
    return [Job(f, s, m, until="line") for f in files for m in methods for s in seeds]


def _median(xs: list[float]) -> str:
    return f"{statistics.median(xs):.0f}" if xs else "-"


def table(rows: list[dict], methods: list[str]) -> str:
    """One block per scenario, one line per method.

    A run whose line never formed counts its full length in the rounds columns, so their
    median is then a lower bound (and as long as the runs)."""
    by: dict[str, dict[str, list[dict]]] = defaultdict(lambda: defaultdict(list))
    for r in rows:
        by[str(r["scenario"])][str(r["avoidance"])].append(r)
    head = (
        f"{'method':<8} {'line':>7} {'rounds':>7} {'p90':>6} {'/lb':>5} {'contacts':>8} "
        f"{'per run':>7} {'clearance':>9} {'waits':>7} {'travel':>8} {'failed':>6}"
    )
    out: list[str] = []
    for scenario in sorted(by):
        out += [f"{scenario}", head]
        for m in methods:
            rs = by[scenario].get(m, [])
            ok = [r for r in rs if r["status"] == "ok"]
            formed = [r for r in ok if str(r["line_formed"]) == "True"]
            rounds = [int(r["line_round"] or r["rounds"]) for r in ok]
            ratios = [
                a / int(r["lower_bound_rounds"])
                for a, r in zip(rounds, ok, strict=True)
                if int(r["lower_bound_rounds"] or 0)
            ]
            contacts = [int(r["robot_robot"]) for r in ok]
            clear = [float(r["min_clearance"]) for r in ok if r["min_clearance"] not in (None, "")]
            out.append(
                f"{m:<8} {len(formed):>3}/{len(ok):<3} {_median(rounds):>7} "
                f"{(f'{percentile(rounds, 0.9):.0f}' if rounds else '-'):>6} "
                f"{(f'{statistics.median(ratios):.2f}' if ratios else '-'):>5} "
                f"{sum(contacts):>8} {_median(contacts):>7} "
                f"{(f'{min(clear):.3f}' if clear else '-'):>9} "
                f"{_median([int(r['waits']) for r in ok]):>7} "
                f"{_median([float(r['travel_total']) for r in ok]):>8} {len(rs) - len(ok):>6}"
            )
        out.append("")
    out.append(
        "line: runs whose line formed / runs; rounds: median round it formed, p90 and the "
        "median of rounds / lower bound; contacts: robot-robot, summed and the median per "
        "run; clearance: the smallest surface gap in any run (negative: discs overlapped); "
        "waits and travel (total path length): medians"
    )
    return "\n".join(out)


def rows_for(out: str | Path, wanted: list[Job]) -> list[dict]:
    keys = {j.key for j in wanted}
    return [row_of(r) for r in Store(out).records() if r["key"] in keys]


def side_by_side_gif(
    file: str, seed: int, methods: list[str], path: str | Path, every: int, size: int
) -> None:
    """The methods on the same seed, one panel each, stepped together; a panel whose run
    has finished holds its last frame."""
    import imageio.v3 as iio
    import numpy as np

    from render.frame import Painter
    from render.gif import HOLD_MS
    from sim.loop import Simulation, collector_paused

    base = sc.load(file).with_overrides(seed=seed, **{"stop.until": "line"})
    sims = [Simulation(base.with_overrides(**{"avoidance.method": m})) for m in methods]
    painters = [Painter(s, size, title=m) for s, m in zip(sims, methods, strict=True)]
    last = [p.draw() for p in painters]

    def row() -> np.ndarray:
        bar = np.full((last[0].shape[0], 3, 3), 120, dtype=np.uint8)  # between panels
        parts = [last[0]]
        for frame in last[1:]:
            parts += [bar, frame]
        return np.concatenate(parts, axis=1)

    frames = [row()]
    done = [False] * len(sims)
    limit = base.stop.max_rounds
    t = 0
    with collector_paused():  # as in ``Simulation.run``
        while not all(done):
            t += 1
            for i, s in enumerate(sims):
                if done[i]:
                    continue
                info = s.step()
                done[i] = info.line_formed or s.round >= limit
                if t % every == 0 or done[i]:
                    last[i] = painters[i].draw(info)
            if t % every == 0 or all(done):
                frames.append(row())
    durations = [50.0] * (len(frames) - 1) + [HOLD_MS]
    tmp = Path(path).with_suffix(".tmp.gif")
    iio.imwrite(tmp, np.stack(frames), extension=".gif", duration=durations, loop=0)
    tmp.replace(path)


def main(
    files: list[str],
    avoidance: str,
    seeds: str,
    out: str,
    workers: int | None,
    scheduler: str | None,
    gif: str | None = None,
    gif_every: int = 5,
    gif_size: int = 320,
) -> int:
    methods = parse_methods(avoidance)
    seed_range = parse_seeds(seeds)
    for f in files:
        sc.load(f)  # bad input stops here, before anything runs
    if gif_every < 1 or gif_size < 32:
        raise ScenarioError("compare", "must be >= 1 (size >= 32)", "--gif-every / --gif-size")
    wanted = jobs(files, seed_range, methods)
    with executor(workers, scheduler) as pool:
        counts = run_jobs(wanted, out, pool)
    print(table(rows_for(out, wanted), methods))
    print(
        f"compare: {counts['total']} runs, {counts['skipped']} already recorded, "
        f"{counts['ok']} ran, {counts['failed']} failed; runs in {Path(out) / 'runs'}"
    )
    if gif:
        side_by_side_gif(files[0], seed_range[0], methods, gif, gif_every, gif_size)
        print(f"gif: {gif} ({', '.join(methods)} on {Path(files[0]).stem} seed {seed_range[0]})")
    return 0
