"""Range-limited broadcast bus: a message reaches every robot in comm range, maybe late or lost.

A message waits ``delay`` rounds in its sender's queue and then goes on air: it reaches the
robots within comm range of the sender at that moment, each copy lost with probability
``drop``. A receiver learns of a neighbour only by hearing it (SPEC §3): the relative
position of a comm neighbour is measured from the signal of a message it delivered, so a
lost message also hides where its sender is.
"""

from __future__ import annotations

from collections import deque

import numpy as np

from controllers.messages import Message


class Bus:
    def __init__(self, drop: float, delay: int, rng: np.random.Generator) -> None:
        self.drop = drop
        self.delay = delay
        self.rng = rng
        # queued: one list of (sender id, message) per future round
        self._queue: deque[list[tuple[int, Message]]] = deque([] for _ in range(delay + 1))
        self.sent = 0
        self.delivered = 0
        self.dropped = 0

    def deliver(self, ids: list[int], pairs: np.ndarray) -> dict[int, list[Message]]:
        """The messages due this round, per receiver id, over the comm pairs of now.

        ``pairs`` are index pairs (i, j), i < j, into ``ids`` of robots within comm range.
        """
        due = self._queue.popleft()
        self._queue.append([])
        inboxes: dict[int, list[Message]] = {}
        if not due or len(pairs) == 0:
            return inboxes
        where = {rid: k for k, rid in enumerate(ids)}
        msg_of: list[Message | None] = [None] * len(ids)
        for sender, msg in due:
            k = where.get(sender)
            if k is not None:
                msg_of[k] = msg
        src = np.concatenate([pairs[:, 0], pairs[:, 1]])
        dst = np.concatenate([pairs[:, 1], pairs[:, 0]])
        has = np.fromiter((m is not None for m in msg_of), dtype=bool, count=len(ids))
        src, dst = src[has[src]], dst[has[src]]
        if self.drop > 0:
            keep = self.rng.random(len(src)) >= self.drop
            self.dropped += int((~keep).sum())
            src, dst = src[keep], dst[keep]
        self.delivered += len(src)
        for i, j in zip(src.tolist(), dst.tolist(), strict=True):
            inboxes.setdefault(ids[j], []).append(msg_of[i])  # type: ignore[arg-type]
        return inboxes

    def send(self, ids: list[int], messages: list[Message]) -> None:
        """Queue ``messages[i]`` from robot ``ids[i]``; it goes on air after ``delay``."""
        self.sent += len(messages)
        self._queue[-1].extend(zip(ids, messages, strict=True))

    def forget(self, rid: int) -> None:
        """A removed robot sends and receives nothing more."""
        for batch in self._queue:
            batch[:] = [(s, m) for s, m in batch if s != rid]
