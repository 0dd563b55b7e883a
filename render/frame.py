"""Draw one frame of the simulation's true state offscreen with pygame-ce.

Nothing here writes to the simulation: a frame is read from it, so a run is the same with
or without pictures.
"""

from __future__ import annotations

import os

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

import itertools
from collections import deque

import numpy as np
import pygame
from matplotlib import colormaps

from render.camera import Camera
from sim import metrics, obstacles

BACKGROUND = (250, 250, 247)
WALL = (60, 60, 60)
OBSTACLE = (150, 150, 150)
PRIMARY = (40, 90, 220)  # primary-tree edges: blue, as in the paper's figures
FEEDBACK = (0, 0, 0)  # feedback-tree edges: black
CONTACT = (230, 30, 30)
TEXT = (20, 20, 20)
CAPTION_H = 28
LABEL_MIN_PX = 5  # robots drawn smaller than this radius get no value label (it would
# cover its neighbours)
_CMAP = (np.array(colormaps["viridis"](np.linspace(0, 1, 256)))[:, :3] * 255).astype(int)


def value_colour(value: float, lo: float, hi: float) -> tuple[int, int, int]:
    """Perceptual colour (viridis) of a value within [lo, hi]."""
    t = 0.0 if hi <= lo else (value - lo) / (hi - lo)
    r, g, b = _CMAP[round(min(1.0, max(0.0, t)) * 255)]
    return int(r), int(g), int(b)


def status(sim, info) -> str:
    if info is None or info.electing:
        return "electing"
    if info.converged:
        return "converged"
    if info.line_formed:
        return "line formed"
    return "sorted" if info.sorted else "sorting"


class Painter:
    """Draws frames of one simulation at ``size`` pixels wide, framed by ``camera``
    (``render/camera.py``: ``swarm`` follows the robots, ``world`` shows it all), with
    each robot's last ``trails`` frames drawn behind it."""

    def __init__(
        self, sim, size: int = 480, camera: str = "swarm", trails: int = 0, title: str = ""
    ) -> None:
        if not pygame.font.get_init():
            pygame.font.init()
        self.sim = sim
        w, h = sim.scenario.world.size
        self.size = (size, round(h * size / w) + CAPTION_H)
        self.camera = Camera((w, h), size, self.size[1] - CAPTION_H, camera)
        self.font = pygame.font.Font(None, 16)
        self.caption_font = pygame.font.Font(None, 20)
        self.polys = obstacles.polygons(sim.scenario)
        values = list(sim.values.values())
        self.lo, self.hi = min(values), max(values)
        self.trails = trails
        self.title = title  # the caption starts with it (the method, in a comparison)
        self._trail: dict[int, deque] = {}

    @property
    def scale(self) -> float:
        return self.camera.scale

    def to_px(self, x: float, y: float) -> tuple[int, int]:
        return self.camera.to_px(x, y)

    def draw(self, info=None) -> np.ndarray:
        """The frame as an (height, width, 3) uint8 array."""
        sim = self.sim
        pos = sim.positions_by_id()
        if pos:
            self.camera.follow(np.array(list(pos.values())), sim.params.hardware.radius)
        surf = pygame.Surface(self.size)
        surf.fill(BACKGROUND)
        w, h = sim.scenario.world.size
        x0, y0 = self.to_px(0, h)
        x1, y1 = self.to_px(w, 0)
        pygame.draw.rect(surf, WALL, (x0, y0, x1 - x0, y1 - y0), 2)
        for poly in self.polys:
            pygame.draw.polygon(surf, OBSTACLE, [self.to_px(*p) for p in poly])
        if self.trails:
            self._draw_trails(surf, pos)
        parents = sim.parents()
        path = metrics.main_path(parents, sim.keys())
        on_path = set(path)
        path_edges = set(itertools.pairwise(path))
        for rid, par in parents.items():
            if par in pos:
                a, b = self.to_px(*pos[rid]), self.to_px(*pos[par])
                if (par, rid) in path_edges:
                    pygame.draw.line(surf, FEEDBACK, a, b, 3)  # main path: both trees
                else:
                    pygame.draw.line(surf, PRIMARY, a, b, 1)
        r_px = max(2, round(sim.params.hardware.radius * self.scale))
        in_contact = sim.world.in_contact
        show_values = len(pos) <= 60 and r_px >= LABEL_MIN_PX
        for rid, p in pos.items():
            c = self.to_px(*p)
            colour = value_colour(sim.values[rid], self.lo, self.hi)
            if rid in on_path:
                pygame.draw.circle(surf, colour, c, r_px)
            else:  # branch robots: a ring
                pygame.draw.circle(surf, colour, c, r_px, max(1, r_px // 3))
            if rid in in_contact:
                pygame.draw.circle(surf, CONTACT, c, r_px + 3, 2)
            if show_values:
                label = self.font.render(f"{sim.values[rid]:g}", True, TEXT)
                surf.blit(label, (c[0] + r_px + 2, c[1] - r_px - 8))
        caption = (
            f"{self.title + '   ' if self.title else ''}round {sim.round}   {status(sim, info)}   "
            f"contacts {sim.world.robot_robot + sim.world.robot_obstacle}"
        )
        y0 = self.size[1] - CAPTION_H
        pygame.draw.rect(surf, (235, 235, 230), (0, y0, self.size[0], CAPTION_H))
        surf.blit(self.caption_font.render(caption, True, TEXT), (6, y0 + 6))
        return np.ascontiguousarray(pygame.surfarray.array3d(surf).transpose(1, 0, 2))

    def _draw_trails(self, surf: pygame.Surface, pos: dict) -> None:
        """Where each robot was in the last frames: a thin line in a pale version of its
        colour (trails are of world points, so they stay put as the camera moves)."""
        for rid, p in pos.items():
            tr = self._trail.setdefault(rid, deque(maxlen=self.trails + 1))
            tr.append((float(p[0]), float(p[1])))
            if len(tr) < 2:
                continue
            c = value_colour(self.sim.values[rid], self.lo, self.hi)
            pale = tuple(int(v + (255 - v) * 0.55) for v in c)
            pygame.draw.lines(surf, pale, False, [self.to_px(*q) for q in tr], 1)
