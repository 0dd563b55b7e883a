"""``swarmorder bench``: per-round cost against bare pymunk stepping the same discs.

Figures are wall-clock on whatever machine runs them; the ratios (per robot-round against
n = 60, and against bare pymunk in the same process) are what to compare across machines.
"""

from __future__ import annotations

import math
import time

import numpy as np

from sim import scenario as sc
from sim.loop import Simulation
from sim.world import World


def bench_scenario(n: int, seed: int = 0) -> sc.Scenario:
    side = 100.0 * math.sqrt(n / 60.0)  # constant density: the paper's 60 robots in 100 x 100
    return sc.from_dict(
        {
            "name": f"bench-{n}",
            "seed": seed,
            "world": {"size": [side, side]},
            "robots": {"count": n, "fit_line": False},
            "avoidance": {"method": "none"},
        },
        source=f"bench-{n}",
    )


def bare_pymunk(sim: Simulation, rounds: int, rng: np.random.Generator) -> float:
    """Seconds for pymunk alone to step the same discs for ``rounds`` rounds."""
    s = sim.scenario
    w = World(
        s.world.size,
        s.robots.radius,
        s.physics.solid,
        s.physics.round_dt,
        s.physics.substeps,
        s.robots.speed,
    )
    for rid, p in sim.positions_by_id().items():
        w.add_robot(rid, p, 0.0)
    n = len(w.ids)
    dt = s.physics.round_dt / s.physics.substeps
    t0 = time.perf_counter()
    for _ in range(rounds):
        v = rng.uniform(-1, 1, (n, 2)) * s.robots.speed / s.physics.round_dt * 0.1
        for c, (vx, vy) in zip(w.controls, v, strict=True):
            c.velocity = (float(vx), float(vy))
        for _ in range(s.physics.substeps):
            w.space.step(dt)
    return time.perf_counter() - t0


def main(sizes: list[int], rounds: int) -> int:
    print(f"rounds per size: {rounds} (after the election, so robots move)")
    print(
        f"{'n':>6} {'robot-rounds/s':>15} {'us/robot-round':>15} {'vs n=' + str(sizes[0]):>8} "
        f"{'physics':>8} {'controllers':>12} {'bare pymunk us/rr':>18} {'ratio':>6} "
        f"{'neighbours':>10}"
    )
    base = None
    for n in sizes:
        sim = Simulation(bench_scenario(n))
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
        base = base or per
        bare = bare_pymunk(sim, rounds, np.random.default_rng(0)) / rr * 1e6
        tm = sim.timing
        print(
            f"{n:>6} {rr / wall:>15.0f} {per:>15.1f} {per / base:>8.2f} "
            f"{tm['physics'] / wall:>8.0%} {tm['controllers'] / wall:>12.0%} "
            f"{bare:>18.2f} {per / bare:>6.1f} {nbrs:>10.1f}"
        )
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
