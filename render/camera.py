"""Which part of the world a frame shows, and where a world point lands in pixels.

``world`` shows the whole world, always the same way. ``swarm`` frames the robots with
some padding and follows them: a 100-unit world at 480 px draws a robot 5 px across, while
the swarm it shows often fills a fifth of it. The box keeps the frame's aspect ratio,
eases toward the swarm from frame to frame (a jumpy view is hard to watch), and jumps
only when a robot would otherwise leave it, so every robot is always in the picture.
"""

from __future__ import annotations

import numpy as np

MODES = ("swarm", "world")
EASE = 0.3  # each frame moves this much of the way to the swarm's box
PAD = 0.1  # padding on each side, as a fraction of the swarm's extent
MIN_PAD = 3.0  # and at least this much, in world units
MIN_WIDTH = 12.0  # never zoom in further than this many world units across


class Camera:
    def __init__(
        self, world: tuple[float, float], width_px: int, height_px: int, mode: str = "swarm"
    ) -> None:
        if mode not in MODES:
            raise ValueError(f"unknown camera {mode!r} (one of {', '.join(MODES)})")
        self.world = (float(world[0]), float(world[1]))
        self.px = (width_px, height_px)
        self.mode = mode
        self.aspect = height_px / width_px
        # the box: centre and half-width (the half-height follows from the aspect)
        self.cx, self.cy = self.world[0] / 2, self.world[1] / 2
        self.half = self._world_half()
        self._fresh = True

    def _world_half(self) -> float:
        w, h = self.world
        return max(w / 2, h / 2 / self.aspect)

    @property
    def scale(self) -> float:
        """Pixels per world unit."""
        return self.px[0] / (2 * self.half)

    @property
    def box(self) -> tuple[float, float, float, float]:
        """x0, y0, x1, y1 of what the frame shows, in world units."""
        hh = self.half * self.aspect
        return (self.cx - self.half, self.cy - hh, self.cx + self.half, self.cy + hh)

    def follow(self, points: np.ndarray, margin: float = 0.0) -> None:
        """Move toward the box around ``points`` (n, 2), padded; ``margin``: a robot's radius."""
        if self.mode == "world" or len(points) == 0:
            return
        lo, hi = points.min(axis=0) - margin, points.max(axis=0) + margin
        span = hi - lo
        pad = max(MIN_PAD, PAD * float(span.max()))
        tx, ty = (lo + hi) / 2
        half = max((span[0] + 2 * pad) / 2, (span[1] + 2 * pad) / 2 / self.aspect, MIN_WIDTH / 2)
        half = min(half, self._world_half())
        if self._fresh:
            self.cx, self.cy, self.half, self._fresh = tx, ty, half, False
            return
        cx = self.cx + EASE * (tx - self.cx)
        cy = self.cy + EASE * (ty - self.cy)
        h = self.half + EASE * (half - self.half)
        hh = h * self.aspect
        inside = lo[0] >= cx - h and hi[0] <= cx + h and lo[1] >= cy - hh and hi[1] <= cy + hh
        self.cx, self.cy, self.half = (cx, cy, h) if inside else (tx, ty, half)

    def to_px(self, x: float, y: float) -> tuple[int, int]:
        x0, _, _, y1 = self.box
        s = self.scale
        return round((x - x0) * s), round((y1 - y) * s)
