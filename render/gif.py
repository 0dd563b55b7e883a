"""Collect frames during a run and write them as a GIF (imageio) or the last as a PNG."""

from __future__ import annotations

from pathlib import Path

import imageio.v3 as iio
import numpy as np

from render.frame import Painter

HOLD_MS = 2500  # the last frame stays this long, so a viewer sees the sorted line


class Recorder:
    """Use as ``Simulation.run(on_round=recorder)``: takes a frame every ``every`` rounds."""

    def __init__(
        self,
        sim,
        every: int = 5,
        size: int = 480,
        keep_frames: bool = True,
        camera: str = "swarm",
        trails: int = 0,
    ) -> None:
        self.painter = Painter(sim, size, camera, trails)
        self.every = every
        self.keep = keep_frames
        self.frames: list[np.ndarray] = []
        self.last: np.ndarray | None = None
        self._last_round = -1
        self._info = None  # the latest round's RoundInfo, for the caption of a final frame
        if keep_frames:
            self.frames.append(self.painter.draw())  # the start, before round 1

    def __call__(self, sim, info) -> None:
        self._info = info
        if sim.round % self.every == 0 or info.converged:
            self._take(sim, info)

    def _take(self, sim, info) -> None:
        frame = self.painter.draw(info)
        self.last = frame
        self._last_round = sim.round
        if self.keep:
            self.frames.append(frame)

    def finish(self, sim) -> None:
        """Make sure the final state is the last frame."""
        if self._last_round != sim.round:
            self._take(sim, self._info)

    def write_gif(self, path: str | Path, fps: float = 20.0) -> None:
        durations = [1000 / fps] * (len(self.frames) - 1) + [HOLD_MS]
        tmp = Path(path).with_suffix(".tmp.gif")
        iio.imwrite(tmp, np.stack(self.frames), extension=".gif", duration=durations, loop=0)
        tmp.replace(path)

    def write_png(self, path: str | Path) -> None:
        tmp = Path(path).with_suffix(".tmp.png")
        iio.imwrite(tmp, self.last, extension=".png")
        tmp.replace(path)
