"""Command line: a thin layer over ``sim.scenario`` and ``sim.loop`` (SPEC §8)."""

from __future__ import annotations

import argparse
import os
import signal
import sys
from collections.abc import Sequence

from sim.errors import ScenarioError

EXIT_CONVERGED, EXIT_NOT_CONVERGED, EXIT_BAD_INPUT = 0, 1, 2


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="swarmorder", description="Decentralized collision-free sorting of a robot swarm."
    )
    sub = p.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run one scenario")
    run.add_argument("scenario")
    run.add_argument("--out", help="write the result JSON here")
    run.add_argument("--gif", help="write an animated GIF here")
    run.add_argument("--gif-every", type=int, default=5, help="a frame every K rounds")
    run.add_argument("--gif-size", type=int, default=480, help="frame width in pixels")
    run.add_argument("--png", help="write the final frame here")
    run.add_argument(
        "--camera", choices=["swarm", "world"], default="swarm",
        help="frame the swarm (following it) or the whole world",
    )  # fmt: skip
    run.add_argument("--trails", type=int, default=0, help="draw each robot's last N frames")
    run.add_argument("--seed", type=int)
    run.add_argument("--avoidance", choices=["none", "fgm", "orca"])
    run.add_argument("--max-rounds", type=int)
    run.add_argument("--goal-pairs", type=int, help="sorting.goal_pairs (1: the paper's rule)")
    run.add_argument("--rule", choices=["paper", "slots"], help="sorting.rule")
    run.add_argument("--until", choices=["goal", "line"], help="stop.until")
    run.add_argument(
        "--engine", choices=["auto", "arrays", "objects"], default="auto",
        help="arrays: one compiled call a round (paper rule, avoidance none or fgm); "
        "objects: a controller object per robot; auto: arrays where they apply",
    )  # fmt: skip
    val = sub.add_parser("validate", help="check a scenario file")
    val.add_argument("scenario")
    bench = sub.add_parser("bench", help="measure per-round cost against bare pymunk")
    bench.add_argument("--sizes", default="60,250,1000")
    bench.add_argument("--rounds", type=int, default=100)
    bench.add_argument("--avoidance", default="none,fgm", help="comma-separated: none, fgm, orca")
    bench.add_argument(
        "--physics-only", default="", help="sizes stepped by pymunk alone, e.g. 100000"
    )
    bench.add_argument("--json", help="write the rows here as JSON")
    bench.add_argument("--rule", default="slots,paper", help="comma-separated: slots, paper")
    bench.add_argument(
        "--drive", default="joint", help="physics.drive, comma-separated: joint, servo"
    )
    bench.add_argument(
        "--repeat", type=int, default=1, help="processes per row; the medians are printed"
    )
    bench.add_argument(
        "--render", action="store_true", help="instead: the cost of a GIF on paper-60, 1000 rounds"
    )
    t1 = sub.add_parser("table1", help="the paper's Table 1 with our numbers beside it")
    t1.add_argument("--seeds", type=int, default=10, help="seeds 0..N-1 per scenario and mode")
    t1.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    t1.add_argument("--out", default="out/table1", help="folder for the runs, table and plots")
    t1.add_argument("--scheduler", help="tcp://HOST:PORT of a running Dask scheduler")
    t1.add_argument(
        "--goal-pairs", type=int, default=1, help="sorting.goal_pairs (1: the paper's rule)"
    )
    t1.add_argument(
        "--rule", choices=["paper", "slots"], default="paper", help="sorting.rule (the paper's)"
    )
    ru = sub.add_parser("rules", help="sorting rules side by side on the paper scenarios")
    ru.add_argument("--seeds", default="0:20", help="A:B is seeds A..B-1")
    ru.add_argument("--sizes", default="15,30,45,60", help="paper scenarios by size")
    ru.add_argument("--out", default="out/rules", help="folder for the runs and the table")
    ru.add_argument("--workers", type=int, default=None)
    ru.add_argument("--scheduler", help="tcp://HOST:PORT of a running Dask scheduler")
    sw = sub.add_parser("sweep", help="seeded runs on a process pool or a Dask cluster")
    sw.add_argument("scenarios", nargs="+")
    sw.add_argument("--seeds", default="0:10", help="A:B is seeds A..B-1")
    sw.add_argument(
        "--avoidance",
        default="none,fgm",
        help="comma-separated: none, fgm, orca, point (no avoidance, solid: false)",
    )
    sw.add_argument(
        "--out", required=True, help="folder: runs/*.json, results.csv and results.parquet"
    )
    sw.add_argument("--workers", type=int, default=None)
    sw.add_argument("--scheduler", help="tcp://HOST:PORT of a running Dask scheduler")
    sw.add_argument(
        "--goal-pairs", help="sorting.goal_pairs, one or a comma list (default: the file's)"
    )
    sw.add_argument(
        "--rule", help="sorting.rule: paper, slots or paper,slots (default: the file's)"
    )
    cmp = sub.add_parser("compare", help="avoidance methods side by side, until the line forms")
    cmp.add_argument("scenarios", nargs="+")
    cmp.add_argument("--avoidance", default="none,fgm,orca", help="comma-separated methods")
    cmp.add_argument("--seeds", default="0:10", help="A:B is seeds A..B-1")
    cmp.add_argument("--out", required=True, help="folder: runs/*.json, results.csv/.parquet")
    cmp.add_argument("--gif", help="a side-by-side GIF of the methods on the first seed")
    cmp.add_argument("--gif-every", type=int, default=5, help="a frame every K rounds")
    cmp.add_argument("--gif-size", type=int, default=320, help="width of one panel, pixels")
    cmp.add_argument("--workers", type=int, default=None)
    cmp.add_argument("--scheduler", help="tcp://HOST:PORT of a running Dask scheduler")
    sh = sub.add_parser("shapes", help="formations (ring, square, spiral) over seeds: a table")
    sh.add_argument("scenarios", nargs="+")
    sh.add_argument("--seeds", default="0:10", help="A:B is seeds A..B-1")
    sh.add_argument("--out", required=True, help="folder: runs/*.json, results.csv/.parquet")
    sh.add_argument("--workers", type=int, default=None)
    sh.add_argument("--scheduler", help="tcp://HOST:PORT of a running Dask scheduler")
    pl = sub.add_parser("plot", help="rounds and contacts vs number of robots, from results")
    pl.add_argument("results", nargs="+", help="result JSON files or folders of them")
    pl.add_argument("--out", default="out/plots", help="folder for the PNG files")
    reg = sub.add_parser("regress", help="collision-count regression runs (see sim/regress.py)")
    reg.add_argument("--write", help="write the table here instead of printing it")
    return p


def _load(path: str, args: argparse.Namespace | None = None):
    from sim import scenario as sc

    s = sc.load(path)
    if args is None:
        return s
    over: dict[str, object] = {}
    if args.seed is not None:
        over["seed"] = args.seed
    if args.avoidance is not None:
        over["avoidance.method"] = args.avoidance
    if args.max_rounds is not None:
        if args.max_rounds < 1:
            raise ScenarioError(path, "must be >= 1", "--max-rounds")
        over["stop.max_rounds"] = args.max_rounds
    if args.goal_pairs is not None:
        over["sorting.goal_pairs"] = args.goal_pairs
    if args.rule is not None:
        over["sorting.rule"] = args.rule
    if args.until is not None:
        over["stop.until"] = args.until
    if over:
        try:
            s = s.with_overrides(**over)
        except ScenarioError as exc:
            raise ScenarioError(path, exc.detail, exc.key) from None
    return s


class _Interrupt:
    """Turn SIGINT/SIGTERM into a flag checked at the end of each round."""

    def __init__(self) -> None:
        self.signum: int | None = None

    def __call__(self, signum: int, frame: object) -> None:
        self.signum = signum

    def install(self) -> None:
        signal.signal(signal.SIGINT, self)
        signal.signal(signal.SIGTERM, self)


def summary(r) -> str:
    state = "converged" if r.converged else ("interrupted" if r.interrupted else "did not converge")
    sorted_at = f", sorted at {r.sorted_round}" if r.sorted_round is not None else ""
    clear = f"{r.min_clearance:.3f}" if r.min_clearance is not None else "n/a"
    pairs = f" goal_pairs={r.goal_pairs}" if r.goal_pairs != 1 else ""
    line = r.line
    formed = (
        f"; line formed at {line['round']}"
        if line.get("round") is not None
        else f"; no line (off by {line.get('error_max', 0.0):.2f})"
    )
    return (
        f"{r.scenario} seed={r.seed} rule={r.rule} avoidance={r.avoidance}{pairs} n={r.n}: "
        f"{state} after {r.rounds} rounds{sorted_at}{formed}; "
        f"contacts robot-robot={r.contacts['robot_robot']} "
        f"robot-obstacle={r.contacts['robot_obstacle']}; min clearance {clear}; "
        f"lower bound {r.lower_bound_rounds}; {r.wall_time_s:.2f} s"
    )


def cmd_run(args: argparse.Namespace) -> int:
    from sim.engine import EngineError
    from sim.loop import Simulation
    from sim.result import write_atomic

    s = _load(args.scenario, args)
    try:
        sim = Simulation(s, source=args.scenario, engine=args.engine)
    except EngineError as exc:
        raise ScenarioError(args.scenario, str(exc), "--engine") from None
    for w in sim.warnings:
        print(f"warning: {args.scenario}: {w}", file=sys.stderr)
    if args.gif_every < 1 or args.gif_size < 32 or args.trails < 0:
        key = "--gif-every" if args.gif_every < 1 else "--gif-size"
        key = "--trails" if args.trails < 0 else key
        raise ScenarioError(args.scenario, "must be >= 1 (size >= 32, trails >= 0)", key)
    recorder = None
    if args.gif or args.png:
        from render.gif import Recorder

        recorder = Recorder(
            sim, args.gif_every, args.gif_size, bool(args.gif), args.camera, args.trails
        )
    stop = _Interrupt()
    stop.install()
    result = sim.run(should_stop=lambda: stop.signum is not None, on_round=recorder)
    if args.out:
        write_atomic(args.out, result.to_json() + "\n")
    if recorder is not None:
        recorder.finish(sim)
        if args.gif:
            recorder.write_gif(args.gif)
        if args.png:
            recorder.write_png(args.png)
    print(summary(result))
    if stop.signum is not None:
        return 128 + stop.signum
    return EXIT_CONVERGED if result.finished else EXIT_NOT_CONVERGED


def cmd_validate(args: argparse.Namespace) -> int:
    from sim.loop import Simulation

    s = _load(args.scenario)
    sim = Simulation(s, source=args.scenario)  # placement errors surface here too
    for w in sim.warnings:
        print(f"warning: {args.scenario}: {w}", file=sys.stderr)
    print(f"{args.scenario}: ok ({s.n} robots, avoidance {s.avoidance.method})")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    args = _parser().parse_args(argv)
    try:
        if args.command == "run":
            return cmd_run(args)
        if args.command == "validate":
            return cmd_validate(args)
        if args.command == "bench":
            from sim.bench import main as bench_main
            from sim.bench import render_cost
            from sim.world import DRIVES

            if args.render:
                return render_cost()
            try:
                sizes = [int(x) for x in args.sizes.split(",")]
            except ValueError:
                raise ScenarioError("bench", "a comma list of integers", "--sizes") from None
            try:
                physics = [int(x) for x in args.physics_only.split(",") if x.strip()]
            except ValueError:
                raise ScenarioError("bench", "a comma list of integers", "--physics-only") from None
            from sim.sweep import parse_methods

            if min(sizes) < 2:
                raise ScenarioError("bench", "sizes >= 2", "--sizes")
            methods = parse_methods(args.avoidance)
            rules = [r.strip() for r in args.rule.split(",") if r.strip()]
            if not rules or not set(rules) <= {"paper", "slots"}:
                raise ScenarioError("bench", "a comma list of paper, slots", "--rule")
            if args.repeat < 1:
                raise ScenarioError("bench", "at least 1", "--repeat")
            drives = [d.strip() for d in args.drive.split(",") if d.strip()]
            if not drives or not set(drives) <= set(DRIVES):
                raise ScenarioError("bench", "a comma list of joint, servo", "--drive")
            return bench_main(
                sizes, args.rounds, methods, args.json, physics, rules, args.repeat, drives
            )
        if args.command == "table1":
            from sim.table1 import main as table1_main

            return table1_main(
                args.seeds, args.workers, args.out, args.scheduler, args.goal_pairs, args.rule
            )
        if args.command == "rules":
            from sim.rules import main as rules_main

            return rules_main(args.seeds, args.sizes, args.out, args.workers, args.scheduler)
        if args.command == "sweep":
            from sim.sweep import main as sweep_main

            return sweep_main(
                args.scenarios,
                args.seeds,
                args.avoidance,
                args.out,
                args.workers,
                args.scheduler,
                args.goal_pairs,
                args.rule,
            )
        if args.command == "shapes":
            from sim.shapes_table import main as shapes_main

            return shapes_main(args.scenarios, args.seeds, args.out, args.workers, args.scheduler)
        if args.command == "compare":
            from sim.compare import main as compare_main

            return compare_main(
                args.scenarios, args.avoidance, args.seeds, args.out, args.workers,
                args.scheduler, args.gif, args.gif_every, args.gif_size,
            )  # fmt: skip
        if args.command == "plot":
            from render.plots import plot

            try:
                for path in plot(args.results, args.out):
                    print(path)
            except (ValueError, OSError, KeyError) as exc:
                print(f"error: {' '.join(args.results)}: {exc}", file=sys.stderr)
                return EXIT_BAD_INPUT
            return 0
        if args.command == "regress":
            from sim.regress import main as regress_main

            return regress_main(args.write)
    except ScenarioError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return 0


if __name__ == "__main__":
    sys.exit(main())
