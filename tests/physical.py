"""Checks made from positions alone, never from the controllers' opinions."""

from __future__ import annotations

import numpy as np


def order_along_minmax_line(result: dict) -> tuple[list[int], list[int]]:
    """(ids by projection on the min-max line, ids by (value, id)), for live robots."""
    robots = [r for r in result["robots"] if not r.get("removed")]
    by_key = sorted(robots, key=lambda r: (r["value"], r["id"]))
    a = np.array([by_key[0]["x"], by_key[0]["y"]])
    b = np.array([by_key[-1]["x"], by_key[-1]["y"]])
    axis = (b - a) / np.linalg.norm(b - a)
    proj = {r["id"]: float((np.array([r["x"], r["y"]]) - a) @ axis) for r in robots}
    return sorted(proj, key=proj.__getitem__), [r["id"] for r in by_key]


def ends_moved(result: dict, start: dict[int, np.ndarray]) -> float:
    """How far the min and the max ended from where they started (SPEC §4.3: they never
    move), from positions alone."""
    robots = [r for r in result["robots"] if not r.get("removed")]
    by_key = sorted(robots, key=lambda r: (r["value"], r["id"]))
    return max(
        float(np.hypot(r["x"] - start[r["id"]][0], r["y"] - start[r["id"]][1]))
        for r in (by_key[0], by_key[-1])
    )


def sorted_on_line(result: dict) -> bool:
    by_line, by_key = order_along_minmax_line(result)
    return by_line == by_key


def straight_sorted_line(result: dict, tolerance: float = 0.5, radius: float = 0.5) -> str:
    """'' if the live robots' final positions form a straight sorted line, else why not.

    From positions and values alone: every robot within ``tolerance`` of the segment
    between the min and the max, projections on it in key order, no two discs overlapping.
    """
    robots = [r for r in result["robots"] if not r.get("removed")]
    by_key = sorted(robots, key=lambda r: (r["value"], r["id"]))
    p = np.array([[r["x"], r["y"]] for r in by_key])
    a, b = p[0], p[-1]
    length = float(np.linalg.norm(b - a))
    axis = (b - a) / length
    t = (p - a) @ axis
    closest = a + np.clip(t, 0.0, length)[:, None] * axis
    off = np.linalg.norm(p - closest, axis=1)
    if off.max() > tolerance:
        return f"robot {by_key[int(off.argmax())]['id']} is {off.max():.2f} off the line"
    if np.any(np.diff(t) <= 0):
        return f"{int(np.sum(np.diff(t) <= 0))} key-adjacent pairs out of order along the line"
    gaps = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=2) + np.eye(len(p)) * 1e9
    if gaps.min() < 2 * radius - 1e-6:
        return f"two discs overlap ({gaps.min():.3f} apart)"
    return ""
