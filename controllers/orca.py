"""ORCA (van den Berg et al., RVO2) as a filter on one robot's desired step, through pyrvo.

The robot solves its own ORCA problem each round: itself at the origin of its own frame,
the discs it senses at their relative positions, and the walls it senses as segments.
Nobody tells it its neighbours' velocities; it estimates each one from its own successive
readings (where the disc is now, against where the nearest disc was last round, seen from
where I have moved to since). Time is counted in rounds, so velocities are steps per round
and the largest speed is the robot's step. ORCA assumes that the others solve the same
problem (reciprocity), which they do.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pyrvo

from controllers.filtered import Filtered
from controllers.params import RobotParams
from controllers.readings import Readings, Vec


@dataclass(frozen=True, slots=True)
class OrcaParams:
    """The ``avoidance.orca`` section of a scenario, in rounds and world units."""

    time_horizon: float = 3.0  # rounds ahead within which no other robot may be met
    time_horizon_obst: float = 1.5  # the same for walls
    neighbor_dist: float = 5.0  # only discs this near count (at most the sense range)
    max_neighbors: int = 10  # the nearest this many of them
    padding: float = 0.05  # added to the radius in ORCA's own problem (estimates lag a round)


class Orca:
    """One robot's ORCA filter. It has state (last round's discs, own last step), so every
    robot needs its own instance (the registry's factory makes one per call)."""

    def __init__(self, params: OrcaParams) -> None:
        self.o = params
        self._prev: np.ndarray = np.empty((0, 2))  # discs last round, own frame then
        self._last: Vec = (0.0, 0.0)  # my own commanded step last round

    def commanded(self, step: Vec) -> None:
        """The step the robot finally took (after the link guard): its own odometry."""
        self._last = step

    def velocities(self, discs: np.ndarray, speed: float) -> np.ndarray:
        """Each sensed disc's velocity, from its nearest match among last round's discs,
        seen from where my last step took me. A disc with no match within two steps is
        new to my sensors: taken as still."""
        out = np.zeros_like(discs)
        if len(self._prev) and len(discs):
            before = self._prev - np.asarray(self._last)
            d = np.hypot(*(discs[:, None, :] - before[None, :, :]).transpose(2, 0, 1))
            j = d.argmin(axis=1)
            ok = d[np.arange(len(discs)), j] <= 2 * speed
            out[ok] = discs[ok] - before[j[ok]]
        return out

    def __call__(self, step: Vec, readings: Readings, params: RobotParams) -> Filtered:
        discs = np.asarray(readings.discs, dtype=float).reshape(-1, 2)
        vel = self.velocities(discs, params.hardware.speed)
        self._prev = discs
        o = self.o
        radius = params.hardware.radius + o.padding
        sim = pyrvo.RVOSimulator(
            1.0,
            o.neighbor_dist,
            o.max_neighbors,
            o.time_horizon,
            o.time_horizon_obst,
            radius,
            params.hardware.speed,
        )
        sim.add_agent((0.0, 0.0))
        sim.set_agent_velocity(0, self._last)
        sim.set_agent_pref_velocity(0, step)
        for (x, y), (vx, vy) in zip(discs.tolist(), vel.tolist(), strict=True):
            k = sim.add_agent((x, y))
            sim.set_agent_velocity(k, (vx, vy))
            sim.set_agent_pref_velocity(k, (vx, vy))
        for seg in readings.walls:
            sim.add_obstacle([seg.a, seg.b])
        if readings.walls:
            sim.process_obstacles()
        sim.do_step()
        v = sim.get_agent_velocity(0)
        vx, vy = float(v.x), float(v.y)
        n = math.hypot(vx, vy)
        if n > params.hardware.speed:
            vx, vy = vx / n * params.hardware.speed, vy / n * params.hardware.speed
        want = math.hypot(*step)
        waited = want > 1e-3 and math.hypot(vx, vy) < 0.05 * want
        return Filtered((vx, vy), waited)
