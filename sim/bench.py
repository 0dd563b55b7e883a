"""``swarmorder bench``: per-round cost against bare pymunk stepping the same discs.

Figures are wall-clock on whatever machine runs them; the ratios (per robot-round against
n = 60, and against bare pymunk in the same process) are what to compare across machines.
"""

from __future__ import annotations

import gc
import itertools
import math
import os
import time

import numba
import numpy as np

from sim import engine
from sim import scenario as sc
from sim.loop import Simulation, collector_paused
from sim.world import World


def bench_scenario(
    n: int,
    seed: int = 0,
    avoidance: str = "none",
    rule: str | None = None,
    drive: str = "joint",
) -> sc.Scenario:
    side = 100.0 * math.sqrt(n / 60.0)  # constant density: the paper's 60 robots in 100 x 100
    doc: dict = {
        "name": f"bench-{n}",
        "seed": seed,
        "world": {"size": [side, side]},
        "robots": {"count": n, "fit_line": False},
        "avoidance": {"method": avoidance},
        "physics": {"drive": drive},
    }
    if rule is not None:
        doc["sorting"] = {"rule": rule}
    return sc.from_dict(doc, source=f"bench-{n}")


def _step_bare(s: sc.Scenario, positions: dict, rounds: int, rng: np.random.Generator) -> float:
    w = World(
        s.world.size,
        s.robots.radius,
        s.physics.solid,
        s.physics.round_dt,
        s.physics.substeps,
        s.robots.speed,
        drive=s.physics.drive,
    )
    for rid, p in positions.items():
        w.add_robot(rid, p, 0.0)
    n = len(w.ids)
    w.positions()  # finds the bodies' rows in the space, for the servo
    dt = s.physics.round_dt / s.physics.substeps
    t0 = time.perf_counter()
    for _ in range(rounds):
        v = rng.uniform(-1, 1, (n, 2)) * s.robots.speed / s.physics.round_dt * 0.1
        if w.drive == "joint":
            for c, (vx, vy) in zip(w.controls, v, strict=True):
                c.velocity = (float(vx), float(vy))
        for _ in range(s.physics.substeps):
            w.drive_step(v, dt)  # the servo's forces; nothing under the joint drive
            w.space.step(dt)
    return time.perf_counter() - t0


def peak_rss_mb() -> float:
    """The process's peak resident memory so far (Linux reports KiB)."""
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def rss_mb() -> float:
    """The process's resident memory now (Linux's ``/proc/self/statm``, in pages)."""
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def kb_per_robot(peak_mb: float, base_mb: float, n: int) -> float:
    """What the process grew by, from before the world was built to its peak, a robot
    (KB of 1,000 bytes)."""
    return round((peak_mb - base_mb) * 2**20 / n / 1000, 2)


def measure(
    n: int, avoidance: str, rounds: int, rule: str | None = None, drive: str = "joint"
) -> dict:
    """One row: ``rounds`` rounds after the election, and bare pymunk on the same discs.

    A row has its process to itself (``_fresh``), so the array engine takes every core, as
    in ``swarmorder run``; a pool's process would run it on one (``on_every_core``).
    """
    s = bench_scenario(n, avoidance=avoidance, rule=rule, drive=drive)
    if engine.supports(s.sorting.rule, s.avoidance.method):
        engine.warm_up()  # the kernels' code is loaded before the baseline, not counted
    base = rss_mb()
    sim = Simulation(s)
    threads = 1
    if sim.engine is not None:
        threads = numba.get_num_threads()
        sim.engine.wide = threads > 1
    with collector_paused():  # as in ``Simulation.run``
        while sim.election_round is None and sim.round < 2000:
            sim.step()
        sim.timing = dict.fromkeys(sim.timing, 0.0)
        t0 = time.perf_counter()
        nbrs = 0.0
        for _ in range(rounds):
            sim.step()
            nbrs += sim.neighbour_count / rounds
        wall = time.perf_counter() - t0
    rr = n * rounds
    per = wall / rr * 1e6
    peak = peak_rss_mb()  # the run's: taken before the reference world is built
    # what the robots hold: their records, what they remember of others and the bus's
    # log of the messages that memory refers to (the same rows every round)
    held = (sim.engine.nbytes + sim.bus.log.nbytes) / n / 1000 if sim.engine else None
    tm = sim.timing
    row = {
        "n": n,
        "avoidance": avoidance,
        "rule": sim.scenario.sorting.rule,
        "drive": drive,
        "engine": "arrays" if sim.engine is not None else "objects",
        "threads": threads,
        "rounds": rounds,
        "robot_rounds_per_s": round(rr / wall, 1),
        "us_per_robot_round": round(per, 3),
        "peak_rss_mb": round(peak, 1),
        "kb_per_robot": kb_per_robot(peak, base, n),
        "robot_memory_kb": None if held is None else round(held, 2),
        "physics_share": round(tm["physics"] / wall, 3),
        "controllers_share": round(tm["controllers"] / wall, 3),
        "neighbours": round(nbrs, 1),
    }
    scenario, positions = sim.scenario, sim.positions_by_id()
    del sim  # the reference steps the same discs, but not beside the run's own world
    gc.collect()
    bare = _step_bare(scenario, positions, rounds, np.random.default_rng(0)) / rr * 1e6
    row["bare_pymunk_us_per_robot_round"] = round(bare, 3)
    row["ratio_to_bare"] = round(per / bare, 2)
    return row


def physics_only(n: int, rounds: int, drive: str = "joint") -> dict:
    """A row for pymunk alone: ``n`` discs on a jittered grid at the paper's density, no
    controllers (the swarm's own size limit is the controllers, not the physics)."""
    s = bench_scenario(n, drive=drive)
    side = s.world.size[0]
    k = math.ceil(math.sqrt(n))
    rng = np.random.default_rng(0)
    cell = side / k
    ij = np.array([(i, j) for i in range(k) for j in range(k)][:n], dtype=float)
    pts = (ij + 0.5) * cell + rng.uniform(-0.2, 0.2, (n, 2)) * (cell - 2 * s.robots.radius)
    base = rss_mb()
    wall = _step_bare(s, dict(enumerate(pts.tolist())), rounds, rng)
    per = wall / (n * rounds) * 1e6
    peak = peak_rss_mb()
    return {
        "n": n,
        "avoidance": "physics-only",
        "drive": drive,
        "rounds": rounds,
        "robot_rounds_per_s": round(n * rounds / wall, 1),
        "us_per_robot_round": round(per, 3),
        "bare_pymunk_us_per_robot_round": round(per, 3),
        "ratio_to_bare": 1.0,
        "peak_rss_mb": round(peak, 1),
        "kb_per_robot": kb_per_robot(peak, base, n),
    }


def _fresh(fn, *args) -> dict:
    """``fn(*args)`` in a process of its own, so that each row's peak memory is its own."""
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(1, mp_context=mp.get_context("spawn")) as pool:
        return pool.submit(fn, *args).result()


def _kb(v: float | None) -> str:
    return "-" if v is None else f"{v:.1f}"


def median_row(runs: list[dict]) -> dict:
    """One row from repeated measurements of it: the median of each figure, the ratio to
    bare pymunk taken run by run (a machine that slows down for one run slows both its
    figures). ``runs`` keeps every measurement."""
    row = dict(runs[0])
    for key, v in runs[0].items():
        if isinstance(v, float) and key != "ratio_to_bare":
            row[key] = round(float(np.median([r[key] for r in runs])), 3)
    row["ratio_to_bare"] = round(float(np.median([r["ratio_to_bare"] for r in runs])), 2)
    if len(runs) > 1:
        row["repeats"] = len(runs)
        row["runs"] = runs
    return row


def main(
    sizes: list[int],
    rounds: int,
    avoidances: list[str] | None = None,
    json_out: str | None = None,
    physics: list[int] | None = None,
    rules: list[str] | None = None,
    repeat: int = 1,
    drives: list[str] | None = None,
) -> int:
    avoidances = avoidances or ["none", "fgm"]
    rules = rules or ["slots", "paper"]
    drives = drives or ["joint"]
    each = f"the median of {repeat} processes per row" if repeat > 1 else "a process per row"
    print(f"rounds per size: {rounds} (after the election, so robots move); {each}")
    print(
        f"{'n':>6} {'rule':>5} {'avoidance':>9} {'drive':>5} {'engine':>7} {'threads':>7} "
        f"{'robot-rounds/s':>15} {'us/robot-round':>15} {'vs n=' + str(sizes[0]):>8} "
        f"{'physics':>8} {'controllers':>12} {'bare pymunk us/rr':>18} {'ratio':>6} "
        f"{'neighbours':>10} {'peak MB':>8} {'KB/robot':>8} {'robot KB':>8}"
    )
    rows = []
    for drive, rule, avoidance in itertools.product(drives, rules, avoidances):
        base = None
        for n in sizes:
            row = median_row(
                [_fresh(measure, n, avoidance, rounds, rule, drive) for _ in range(repeat)]
            )
            rows.append(row)
            per = row["us_per_robot_round"]
            base = base or per
            print(
                f"{n:>6} {rule:>5} {avoidance:>9} {drive:>5} {row['engine']:>7} "
                f"{row['threads']:>7} "
                f"{row['robot_rounds_per_s']:>15.0f} {per:>15.1f} {per / base:>8.2f} "
                f"{row['physics_share']:>8.0%} {row['controllers_share']:>12.0%} "
                f"{row['bare_pymunk_us_per_robot_round']:>18.2f} "
                f"{row['ratio_to_bare']:>6.1f} {row['neighbours']:>10.1f} "
                f"{row['peak_rss_mb']:>8.0f} {row['kb_per_robot']:>8.1f} "
                f"{_kb(row['robot_memory_kb']):>8}",
                flush=True,
            )
    for drive, n in itertools.product(drives, physics or []):
        row = median_row([_fresh(physics_only, n, rounds, drive) for _ in range(repeat)])
        rows.append(row)
        print(
            f"{n:>6} {'physics':>9} {drive:>5} {row['robot_rounds_per_s']:>15.0f} "
            f"{row['us_per_robot_round']:>15.2f}   (pymunk alone, no controllers) "
            f"{row['peak_rss_mb']:>8.0f} MB {row['kb_per_robot']:>8.1f} KB/robot"
        )
    if json_out:
        import json

        from sim.result import write_atomic

        write_atomic(json_out, json.dumps(rows, indent=1) + "\n")
    return 0


def render_cost(rounds: int = 1000, every: int = 5) -> int:
    """Wall time of paper-60 for ``rounds`` rounds, without and with a GIF (every ``every``)."""
    import tempfile
    from pathlib import Path

    from render.gif import Recorder

    s = sc.load("scenarios/paper-60.yaml").with_overrides(**{"stop.max_rounds": rounds})
    t0 = time.perf_counter()
    plain = Simulation(s).run(max_rounds=rounds)
    bare = time.perf_counter() - t0
    t0 = time.perf_counter()
    sim = Simulation(s)
    rec = Recorder(sim, every=every)
    drawn = sim.run(max_rounds=rounds, on_round=rec)
    rec.finish(sim)
    with tempfile.TemporaryDirectory() as d:
        rec.write_gif(Path(d) / "bench.gif")
    with_gif = time.perf_counter() - t0
    print(f"paper-60, {plain.rounds} rounds (run again: {drawn.rounds}), a frame every {every}:")
    print(f"  without GIF {bare:.2f} s, with GIF {with_gif:.2f} s, ratio {with_gif / bare:.2f}")
    return 0
