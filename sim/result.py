"""The result record (SPEC §7) and its atomic JSON file."""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class RobotState:
    id: int
    value: float
    x: float
    y: float
    on_path: bool
    removed: bool = False


@dataclass(frozen=True)
class Result:
    scenario: str
    seed: int
    avoidance: str
    converged: bool
    rounds: int
    sorted_round: int | None
    contacts: dict[str, int]
    min_clearance: float | None
    waits: int
    travel: dict[str, float]
    messages: dict[str, int]
    tree_breaks: int
    disconnections: int
    feasible: bool
    lower_bound_rounds: int
    wall_time_s: float
    robots: list[RobotState]
    path: list[int]
    # additions beyond SPEC §7
    solid: bool = True
    goal_pairs: int = 1  # sorting.goal_pairs: 1 is the paper's midpoint rule
    n: int = 0
    election_round: int | None = None
    tree_violations: int = 0
    tree_cycles: int = 0
    parent_switches: int = 0
    goal_error: dict[str, float] = field(default_factory=dict)
    interrupted: bool = False
    warnings: list[str] = field(default_factory=list)
    # smallest robot-to-obstacle (and wall) surface distance in any physics step
    min_clearance_obstacle: float | None = None
    # physics steps in contact, summed over robot pairs (and over robots, for obstacles):
    # how long contacts last, where ``contacts`` counts how often they begin
    contact_steps: dict[str, int] = field(default_factory=dict)
    # SPEC §4.5, measured from the truth: formed, round, error_max, error_mean,
    # inversions, spacing_min, spacing_max (the last round's values; round: the first
    # round the line was formed)
    line: dict[str, Any] = field(default_factory=dict)
    rule: str = "slots"  # sorting.rule
    until: str = "goal"  # stop.until: what ended the run, and what the exit code follows

    @property
    def finished(self) -> bool:
        """Whether the stop criterion was met: converged, or the line formed."""
        return bool(self.line.get("formed")) if self.until == "line" else self.converged

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["robots"] = [{k: v for k, v in r.items() if k != "removed" or v} for r in d["robots"]]
        return d

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=1)


def write_atomic(path: str | Path, text: str) -> None:
    """Write a whole file or nothing: temp file in the same folder, then rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)  # as an ordinary open() would have made it
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
