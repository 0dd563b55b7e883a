"""swarmorder: decentralized, collision-free sorting of a robot swarm into a line.

The one import for notebooks and scripts; the packages behind it (``sim``, ``controllers``,
``render``) have names too generic to import by in a user's environment.

    import swarmorder as so

    s = so.load("scenarios/paper-30.yaml")
    r = so.run(s, seed=3)                       # a Result: r.line, r.contacts, r.to_dict()
    r = so.run(s, seed=3, **{"avoidance.method": "orca"})
    so.gif(s, "paper-30.gif", seed=3, trails=8)
    rows = so.sweep(["scenarios/paper-15.yaml"], seeds=range(4), out="out/mine")
    print(so.compare(["scenarios/paper-15.yaml"], seeds=range(4), out="out/cmp"))

A loop of your own over ``so.Simulation(s).step()`` runs faster inside
``with so.collector_paused():``, as ``run`` does (Python's cycle collector waits until the
rounds are done).

Dotted keys (``"stop.until"``, ``"avoidance.method"``) override any scenario field, with the
same validation as the file: a bad value raises ``ScenarioError`` naming the key.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from sim import scenario as _scenario
from sim.errors import ScenarioError
from sim.loop import Simulation, collector_paused
from sim.result import Result
from sim.scenario import Scenario

__all__ = [
    "Result",
    "Scenario",
    "ScenarioError",
    "Simulation",
    "collector_paused",
    "compare",
    "gif",
    "load",
    "run",
    "sweep",
]


def load(source: str | Path | Mapping[str, Any], **overrides: Any) -> Scenario:
    """A scenario from a YAML file or a dict, with dotted-key ``overrides``."""
    is_dict = isinstance(source, Mapping)
    s = _scenario.from_dict(dict(source)) if is_dict else _scenario.load(source)
    return s.with_overrides(**overrides) if overrides else s


def _with(scenario: Scenario | str | Path, seed: int | None, overrides: dict) -> Scenario:
    s = scenario if isinstance(scenario, Scenario) else load(scenario)
    if seed is not None:
        overrides = {"seed": seed, **overrides}
    return s.with_overrides(**overrides) if overrides else s


def run(scenario: Scenario | str | Path, seed: int | None = None, **overrides: Any) -> Result:
    """Run to the scenario's stop criterion (or ``stop.max_rounds``); the truth comes back."""
    return Simulation(_with(scenario, seed, overrides)).run()


def gif(
    scenario: Scenario | str | Path,
    path: str | Path,
    seed: int | None = None,
    every: int = 5,
    size: int = 480,
    camera: str = "swarm",
    trails: int = 0,
    **overrides: Any,
) -> Result:
    """Run and write an animated GIF of it (a frame every ``every`` rounds); the result is
    the same as without pictures."""
    from render.gif import Recorder

    sim = Simulation(_with(scenario, seed, overrides))
    rec = Recorder(sim, every, size, True, camera, trails)
    result = sim.run(on_round=rec)
    rec.finish(sim)
    rec.write_gif(path)
    return result


def sweep(
    files: Iterable[str | Path],
    seeds: Iterable[int] = range(10),
    avoidance: Iterable[str] = ("fgm",),
    out: str | Path = "out/sweep",
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = False,
) -> list[dict]:
    """Seeded runs of every file x seed x method on a process pool (or the Dask scheduler
    at ``scheduler``), kept in ``out`` (resumable); returns the table's rows."""
    from sim import sweep as _sweep

    files = [str(f) for f in files]
    with _sweep.executor(workers, scheduler) as pool:
        _sweep.sweep(files, list(seeds), list(avoidance), out, pool, progress)
    return _sweep.Store(out).rows()


def compare(
    files: Iterable[str | Path],
    methods: Iterable[str] = ("none", "fgm", "orca"),
    seeds: Iterable[int] = range(10),
    out: str | Path = "out/compare",
    workers: int | None = None,
    scheduler: str | None = None,
) -> str:
    """Avoidance methods side by side until the line forms: the table ``swarmorder
    compare`` prints."""
    from sim import compare as _compare
    from sim.sweep import executor, run_jobs

    methods = list(methods)
    wanted = _compare.jobs([str(f) for f in files], list(seeds), methods)
    with executor(workers, scheduler) as pool:
        run_jobs(wanted, out, pool, progress=False)
    return _compare.table(_compare.rows_for(out, wanted), methods)
