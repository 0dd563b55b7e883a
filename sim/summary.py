"""One line per (scenario, mode) of a sweep: how many runs converged, and at what cost."""

from __future__ import annotations

import statistics
from collections import defaultdict


def mode(row: dict) -> str:
    """fgm, none (solid discs, no avoidance) or point (no avoidance, discs pass through);
    ``+k4`` and so on when the goal is not the paper's midpoint rule."""
    name = str(row["avoidance"])
    if row["avoidance"] == "none" and row.get("solid") is False:
        name = "point"
    pairs = int(row.get("goal_pairs") or 1)
    return name if pairs == 1 else f"{name}+k{pairs}"


def table(rows: list[dict]) -> str:
    groups: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for row in rows:
        groups[(str(row["scenario"]), mode(row))].append(row)
    head = (
        f"{'scenario':<24} {'mode':<9} {'runs':>4} {'converged':>9} {'sorted':>6} "
        f"{'rounds*':>14} {'contacts':>8} {'cycles':>6} {'breaks':>6} {'disconn':>7} "
        f"{'failed':>6}"
    )
    lines = [head]
    for (scenario, m), rs in sorted(groups.items()):
        ok = [r for r in rs if r["status"] == "ok"]
        conv = [r for r in ok if r["converged"]]
        srt = [r for r in ok if r.get("sorted_round") not in (None, "")]
        rounds = [int(r["rounds"]) for r in conv]
        spread = (
            f"{statistics.mean(rounds):.0f} ± {statistics.pstdev(rounds):.0f}" if rounds else "-"
        )

        def total(col: str, ok: list[dict] = ok) -> int:
            return sum(r.get(col) or 0 for r in ok)

        lines.append(
            f"{scenario:<24} {m:<9} {len(rs):>4} {len(conv):>4}/{len(ok):<4} {len(srt):>6} "
            f"{spread:>14} {total('robot_robot'):>8} {total('tree_cycles'):>6} "
            f"{total('tree_breaks'):>6} {total('disconnections'):>7} {len(rs) - len(ok):>6}"
        )
    lines.append("rounds*: mean ± sd over the converged runs; contacts: robot-robot, summed")
    return "\n".join(lines)
