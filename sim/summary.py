"""One line per (scenario, mode) of a sweep: how many runs formed their line, and at what cost."""

from __future__ import annotations

import statistics
from collections import defaultdict

from sim.mode import Mode


def mode(row: dict) -> str:
    """The run's mode label (``sim/mode.py``): ``fgm``, ``point``, ``none+k4/paper``..."""
    return Mode.of(row).label


def _true(v) -> bool:
    return v is True or str(v) == "True"


def percentile(xs: list[int], q: float) -> float:
    """The q-quantile by linear interpolation (numpy's default)."""
    s = sorted(xs)
    if not s:
        return float("nan")
    k = (len(s) - 1) * q
    lo = int(k)
    hi = min(lo + 1, len(s) - 1)
    return s[lo] + (s[hi] - s[lo]) * (k - lo)


def table(rows: list[dict]) -> str:
    groups: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for row in rows:
        groups[(str(row["scenario"]), mode(row))].append(row)
    head = (
        f"{'scenario':<24} {'mode':<14} {'runs':>4} {'line':>9} {'converged':>9} "
        f"{'sorted':>6} {'line round':>10} {'p90':>5} {'/lb':>5} {'contacts':>8} "
        f"{'cycles':>6} {'breaks':>6} {'disconn':>7} {'failed':>6}"
    )
    lines = [head]
    for (scenario, m), rs in sorted(groups.items()):
        ok = [r for r in rs if r["status"] == "ok"]
        conv = [r for r in ok if _true(r["converged"])]
        formed = [r for r in ok if _true(r.get("line_formed"))]
        srt = [r for r in ok if r.get("sorted_round") not in (None, "")]
        # a run whose line never formed counts its full length: the median is then a
        # lower bound, and says so by being as long as the runs
        rounds = [
            int(r["line_round"]) if r.get("line_round") not in (None, "") else int(r["rounds"])
            for r in ok
        ]
        lbs = [int(r["lower_bound_rounds"]) for r in ok]
        med = f"{statistics.median(rounds):.0f}" if rounds else "-"
        p90 = f"{percentile(rounds, 0.9):.0f}" if rounds else "-"
        ratio = (
            f"{statistics.median([a / b for a, b in zip(rounds, lbs, strict=True) if b]):.2f}"
            if rounds and any(lbs)
            else "-"
        )

        def total(col: str, ok: list[dict] = ok) -> int:
            return sum(int(r.get(col) or 0) for r in ok)

        lines.append(
            f"{scenario:<24} {m:<14} {len(rs):>4} {len(formed):>4}/{len(ok):<4} "
            f"{len(conv):>4}/{len(ok):<4} {len(srt):>6} {med:>10} {p90:>5} {ratio:>5} "
            f"{total('robot_robot'):>8} {total('tree_cycles'):>6} "
            f"{total('tree_breaks'):>6} {total('disconnections'):>7} {len(rs) - len(ok):>6}"
        )
    lines.append(
        "line: runs whose line formed (SPEC 4.5); line round: median round it formed (a run "
        "that never formed counts its full length), p90, and the median of line round / "
        "lower bound; contacts: robot-robot, summed"
    )
    return "\n".join(lines)
