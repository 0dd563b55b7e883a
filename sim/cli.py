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
    run.add_argument("--seed", type=int)
    run.add_argument("--avoidance", choices=["none", "fgm"])
    run.add_argument("--max-rounds", type=int)
    val = sub.add_parser("validate", help="check a scenario file")
    val.add_argument("scenario")
    bench = sub.add_parser("bench", help="measure per-round cost against bare pymunk")
    bench.add_argument("--sizes", default="60,250,1000")
    bench.add_argument("--rounds", type=int, default=100)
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
    return (
        f"{r.scenario} seed={r.seed} avoidance={r.avoidance} n={r.n}: {state} after "
        f"{r.rounds} rounds{sorted_at}; contacts robot-robot={r.contacts['robot_robot']} "
        f"robot-obstacle={r.contacts['robot_obstacle']}; min clearance {clear}; "
        f"lower bound {r.lower_bound_rounds}; {r.wall_time_s:.2f} s"
    )


def cmd_run(args: argparse.Namespace) -> int:
    from sim.loop import Simulation
    from sim.result import write_atomic

    s = _load(args.scenario, args)
    sim = Simulation(s, source=args.scenario)
    for w in sim.warnings:
        print(f"warning: {args.scenario}: {w}", file=sys.stderr)
    stop = _Interrupt()
    stop.install()
    result = sim.run(should_stop=lambda: stop.signum is not None)
    if args.out:
        write_atomic(args.out, result.to_json() + "\n")
    print(summary(result))
    if stop.signum is not None:
        return 128 + stop.signum
    return EXIT_CONVERGED if result.converged else EXIT_NOT_CONVERGED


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

            return bench_main([int(x) for x in args.sizes.split(",")], args.rounds)
    except ScenarioError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return 0


if __name__ == "__main__":
    sys.exit(main())
