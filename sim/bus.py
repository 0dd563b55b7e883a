"""Range-limited broadcast bus: a message reaches every robot in comm range, maybe late or lost."""

from __future__ import annotations

from collections import deque

import numpy as np

from controllers.messages import Message


class Bus:
    def __init__(self, drop: float, delay: int, rng: np.random.Generator) -> None:
        self.drop = drop
        self.delay = delay
        self.rng = rng
        # in flight: one list of (receiver id, message) per future round
        self._queue: deque[list[tuple[int, Message]]] = deque([] for _ in range(delay + 1))
        self.sent = 0
        self.delivered = 0
        self.dropped = 0

    def deliver(self) -> dict[int, list[Message]]:
        """The messages due this round, per receiver id."""
        due = self._queue.popleft()
        self._queue.append([])
        inboxes: dict[int, list[Message]] = {}
        for rid, msg in due:
            inboxes.setdefault(rid, []).append(msg)
        return inboxes

    def send(self, ids: list[int], messages: list[Message], pairs: np.ndarray) -> None:
        """Broadcast ``messages[i]`` from robot ``ids[i]`` to its comm neighbours ``pairs``.

        ``pairs`` are index pairs (i, j), i < j, of robots within comm range at send time.
        """
        self.sent += len(messages)
        if len(pairs) == 0:
            return
        src = np.concatenate([pairs[:, 0], pairs[:, 1]])
        dst = np.concatenate([pairs[:, 1], pairs[:, 0]])
        if self.drop > 0:
            keep = self.rng.random(len(src)) >= self.drop
            self.dropped += int((~keep).sum())
            src, dst = src[keep], dst[keep]
        self.delivered += len(src)
        out = self._queue[-1]
        out.extend((ids[j], messages[i]) for i, j in zip(src.tolist(), dst.tolist(), strict=True))

    def forget(self, rid: int) -> None:
        """A removed robot receives nothing more."""
        for batch in self._queue:
            batch[:] = [(r, m) for r, m in batch if r != rid]
