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


def sorted_on_line(result: dict) -> bool:
    by_line, by_key = order_along_minmax_line(result)
    return by_line == by_key
