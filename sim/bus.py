"""Range-limited broadcast bus: a message reaches every robot in comm range, maybe late or lost.

A message waits ``delay`` rounds in its sender's queue and then goes on air: it reaches the
robots within comm range of the sender at that moment, each copy lost with probability
``drop``. A receiver learns of a neighbour only by hearing it (SPEC §3): the relative
position of a comm neighbour is measured from the signal of a message it delivered, so a
lost message also hides where its sender is.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from controllers.messages import Message


@dataclass(frozen=True)
class Delivery:
    inboxes: list[list[Message]]  # per index into the round's ids
    src: np.ndarray  # delivered copies: sender index ...
    dst: np.ndarray  # ... and receiver index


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
        d = self.deliver_edges(ids, pairs)
        return {ids[j]: box for j, box in enumerate(d.inboxes) if box}

    def deliver_edges(self, ids: list[int], pairs: np.ndarray) -> Delivery:
        """As ``deliver``, as arrays: one inbox per index into ``ids`` and the delivered
        (sender, receiver) index pairs, so no per-receiver dict is built on the way."""
        due = self._queue.popleft()
        self._queue.append([])
        n = len(ids)
        none = np.empty(0, dtype=np.intp)
        if not due or len(pairs) == 0:
            return Delivery([[] for _ in range(n)], none, none)
        where = {rid: k for k, rid in enumerate(ids)}
        msg_of: list[Message | None] = [None] * n
        for sender, msg in due:
            k = where.get(sender)
            if k is not None:
                msg_of[k] = msg
        src = np.concatenate([pairs[:, 0], pairs[:, 1]])
        dst = np.concatenate([pairs[:, 1], pairs[:, 0]])
        has = np.fromiter((m is not None for m in msg_of), dtype=bool, count=n)
        src, dst = src[has[src]], dst[has[src]]
        if self.drop > 0:
            keep = self.rng.random(len(src)) >= self.drop
            self.dropped += int((~keep).sum())
            src, dst = src[keep], dst[keep]
        self.delivered += len(src)
        # grouped by receiver; a stable sort keeps each inbox in the order it was sent in
        order = np.argsort(dst, kind="stable")
        ordered = [msg_of[i] for i in src[order].tolist()]
        bounds = np.searchsorted(dst[order], np.arange(n + 1)).tolist()
        inboxes = [ordered[bounds[j] : bounds[j + 1]] for j in range(n)]
        return Delivery(inboxes, src, dst)  # type: ignore[arg-type]

    def send(self, ids: list[int], messages: list[Message]) -> None:
        """Queue ``messages[i]`` from robot ``ids[i]``; it goes on air after ``delay``."""
        self.sent += len(messages)
        self._queue[-1].extend(zip(ids, messages, strict=True))

    def forget(self, rid: int) -> None:
        """A removed robot sends and receives nothing more."""
        for batch in self._queue:
            batch[:] = [(s, m) for s, m in batch if s != rid]
