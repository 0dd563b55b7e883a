"""Everything that runs on one robot: sorting rule, then avoidance, then the link guard."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from controllers.avoidance import FILTERS, AvoidanceFilter
from controllers.connectivity import limit_step
from controllers.messages import Message
from controllers.readings import Readings, RobotParams, Vec
from controllers.sorting import SortingController


@dataclass(frozen=True, slots=True)
class Command:
    message: Message
    step: Vec  # displacement wanted this round, own frame
    waited: bool


class Robot:
    def __init__(
        self,
        sn: int,
        value: float,
        params: RobotParams,
        avoidance: str | AvoidanceFilter,
        rng: np.random.Generator,
    ) -> None:
        self.params = params
        self.brain = SortingController(sn, value, params, rng)
        self.avoid = FILTERS[avoidance] if isinstance(avoidance, str) else avoidance

    def step(self, inbox: list[Message], readings: Readings) -> Command:
        d = self.brain.step(inbox, readings)
        f = self.avoid(d.goal_step, readings, self.params)
        step = limit_step(f.step, d.keep, self.params.safe_link, self.params.speed)
        return Command(d.message, step, f.waited)
