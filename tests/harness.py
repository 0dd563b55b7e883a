"""Drive real controllers by hand: static positions, all-to-all radio within range, no world.

``KIND`` picks the controller: "objects" (``SortingController``) or "arrays" (the array
engine's ``OneRobot``, the paper's rule only); the ``either_engine`` fixture runs a test
on both."""

from __future__ import annotations

import math

import numpy as np

from controllers.messages import NONE, Message
from controllers.params import RobotParams
from controllers.readings import Readings
from controllers.sorting import SortingController

KIND = "objects"


def controller(sn: int, value: float, params: RobotParams, rng: np.random.Generator):
    if KIND == "arrays":
        import pytest

        from controllers.arrays.one import OneRobot

        if params.sorting.rule != "paper":
            pytest.skip("the array engine runs the paper rule only")
        return OneRobot(sn, value, params, rng)
    return SortingController(sn, value, params, rng)


class HandSwarm:
    def __init__(
        self,
        robots: dict[int, tuple[float, tuple[float, float]]],  # sn -> (value, position)
        parents: dict[int, int] | None = None,
        params: RobotParams | None = None,
    ) -> None:
        self.params = params or RobotParams()
        self.pos = {sn: p for sn, (_, p) in robots.items()}
        self.ctrl = {
            sn: controller(sn, v, self.params, np.random.default_rng(sn))
            for sn, (v, _) in robots.items()
        }
        if parents is not None:  # a hand-built tree, election already over
            root = min(c.key for c in self.ctrl.values())
            for sn, c in self.ctrl.items():
                c.parent, c.go, c.root = parents[sn], True, root
        self.outbox: dict[int, Message] = {sn: c._message() for sn, c in self.ctrl.items()}
        self.decisions = {}

    def readings(self, sn: int) -> Readings:
        x, y = self.pos[sn]
        nb = {
            o: (p[0] - x, p[1] - y)
            for o, p in self.pos.items()
            if o != sn and math.dist(p, (x, y)) <= self.params.hardware.comm_range
        }
        return Readings(nb)

    def step(self) -> None:
        inbox = {
            sn: [m for o, m in self.outbox.items() if o in self.readings(sn).neighbours]
            for sn in self.ctrl
        }
        self.decisions = {sn: c.step(inbox[sn], self.readings(sn)) for sn, c in self.ctrl.items()}
        self.outbox = {sn: c._message() for sn, c in self.ctrl.items()}  # after the step

    def parents(self) -> dict[int, int]:
        return {sn: c.parent for sn, c in self.ctrl.items()}

    def run_until_change(self, rounds: int = 30) -> tuple[int, int, int] | None:
        """Step until some parent pointer changes; return (sn, old, new)."""
        before = self.parents()
        for _ in range(rounds):
            self.step()
            now = self.parents()
            for sn in now:
                if now[sn] != before[sn]:
                    return sn, before[sn], now[sn]
        return None


__all__ = ["NONE", "HandSwarm"]
