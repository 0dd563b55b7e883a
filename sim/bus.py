"""Range-limited broadcast bus: a message reaches every robot in comm range, maybe late or lost.

A message waits ``delay`` rounds in its sender's queue and then goes on air: it reaches the
robots within comm range of the sender at that moment, each copy lost with probability
``drop``. A receiver learns of a neighbour only by hearing it (SPEC §3): the relative
position of a comm neighbour is measured from the signal of a message it delivered, so a
lost message also hides where its sender is.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from controllers.messages import Message
from sim.sensing import grouped


@dataclass(frozen=True)
class Delivery:
    inboxes: list[list[Message]]  # per index into the round's ids
    src: np.ndarray  # delivered copies: sender index ...
    dst: np.ndarray  # ... and receiver index
    # ... and which way along which comm pair: k < len(pairs) is pairs[k, 0] -> pairs[k, 1],
    # len(pairs) + k the other way
    edges: np.ndarray = field(default_factory=lambda: np.empty(0, dtype=np.intp))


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
        has = np.fromiter((m is not None for m in msg_of), dtype=bool, count=n)
        src, dst, edges = self._on_air(has, pairs)
        # grouped by receiver; a stable sort keeps each inbox in the order it was sent in
        order = np.argsort(dst, kind="stable")
        ordered = [msg_of[i] for i in src[order].tolist()]
        bounds = np.searchsorted(dst[order], np.arange(n + 1)).tolist()
        inboxes = [ordered[bounds[j] : bounds[j + 1]] for j in range(n)]
        return Delivery(inboxes, src, dst, edges)  # type: ignore[arg-type]

    def _on_air(self, has: np.ndarray, pairs: np.ndarray) -> tuple[np.ndarray, ...]:
        """The copies delivered this round, both ways along each comm pair from senders
        with a message due, less the copies lost: sender and receiver indices, and the
        directed edges they went along (see ``Delivery.edges``)."""
        src = np.concatenate([pairs[:, 0], pairs[:, 1]])
        dst = np.concatenate([pairs[:, 1], pairs[:, 0]])
        edges = np.flatnonzero(has[src])
        if self.drop > 0:
            keep = self.rng.random(len(edges)) >= self.drop
            self.dropped += int((~keep).sum())
            edges = edges[keep]
        self.delivered += len(edges)
        return src[edges], dst[edges], edges

    def send(self, ids: list[int], messages: list[Message]) -> None:
        """Queue ``messages[i]`` from robot ``ids[i]``; it goes on air after ``delay``."""
        self.sent += len(messages)
        self._queue[-1].extend(zip(ids, messages, strict=True))

    def forget(self, rid: int) -> None:
        """A removed robot sends and receives nothing more."""
        for batch in self._queue:
            batch[:] = [(s, m) for s, m in batch if s != rid]


def _raw(records: np.ndarray) -> np.ndarray:
    """Rows of records as rows of bytes, a view."""
    return records.view(np.uint8).reshape(len(records), records.dtype.itemsize)


@dataclass(frozen=True)
class RecordDelivery:
    inbox: np.ndarray  # every delivered copy as its row in ``log``, grouped by receiver index
    ptr: np.ndarray  # receiver j's copies are inbox[ptr[j]:ptr[j + 1]]
    src: np.ndarray
    dst: np.ndarray
    edges: np.ndarray  # as in ``Delivery``
    log: np.ndarray  # the messages sent lately, and those still referred to (``RecordBus``)


PACK = 8  # rounds between packings of the log's archive


class RecordBus(Bus):
    """The same bus for messages that are rows of a structured array (``controllers/arrays``):
    the same copies are delivered and lost, with the same random draws.

    A copy is delivered as the row of its message in ``log``: a receiver refers to the
    message rather than copying it (``records.HEARD``), as the object controllers share
    one ``Message``. The log keeps what was sent in each of the last ``delay + 2`` rounds,
    a slot of ``width`` rows a round, and after the slots an archive: before a slot is
    sent into again, the messages in it that some robot still refers to move to the
    archive (``keep``), which is packed every ``PACK`` rounds. A robot remembers a sender
    for the neighbour timeout, but hears most of its senders every round, so the archive
    holds a few messages a robot where thirty rounds of messages would be thirty.
    """

    def __init__(self, drop: float, delay: int, rng: np.random.Generator, dtype: np.dtype):
        super().__init__(drop, delay, rng)
        self.dtype = dtype
        self.slots = delay + 2
        self.width = 0
        self.archived = 0  # rows of the archive in use
        self.log = np.zeros(0, dtype)
        self._senders = [np.empty(0, np.int64) for _ in range(self.slots)]
        self._sent = np.full(self.slots, -1, np.int64)  # the round each slot was sent in
        self._round = 0  # rounds delivered

    @property
    def _base(self) -> int:
        return self.slots * self.width

    def deliver_records(self, ids: list[int], pairs: np.ndarray) -> RecordDelivery:
        self._round += 1
        due = self._round - 1 - self.delay
        slot = due % self.slots
        n = len(ids)
        none = np.empty(0, dtype=np.intp)
        senders = self._senders[slot] if due >= 0 and self._sent[slot] == due else none
        if len(senders) == 0 or len(pairs) == 0:
            return RecordDelivery(
                none.astype(np.int64), np.zeros(n + 1, np.intp), none, none, none, self.log
            )
        id_arr = np.asarray(ids, dtype=np.int64)
        if np.array_equal(senders, id_arr):  # the robots that sent are the robots here
            has, row = np.ones(n, dtype=bool), np.arange(n)
        else:
            order = np.argsort(senders, kind="stable")
            at = np.searchsorted(senders[order], id_arr)
            at = np.minimum(at, len(senders) - 1)
            has = senders[order][at] == id_arr
            row = np.where(has, order[at], -1)
        if self.drop > 0:
            src, dst, edges = self._on_air(has, pairs)
            by, ptr = grouped(dst, n)
            inbox = slot * self.width + row[src[by]].astype(np.int64)
        else:  # nothing drawn, nothing lost: the same arrays in one compiled pass
            src, dst, edges, inbox, ptr = _lossless(pairs, has, row, n, slot * self.width)
            self.delivered += len(edges)
        return RecordDelivery(inbox, ptr, src, dst, edges, self.log)

    def keep(self, refs: np.ndarray, start: np.ndarray, count: np.ndarray, sending: int) -> None:
        """Before ``sending`` messages go into the next slot: the messages robots still
        refer to (``refs[start[k]:start[k] + count[k]]`` for each robot ``k``, rewritten
        in place) stay in the log, moved where the log has grown or they are archived."""
        if sending > self.width:
            self._widen(max(sending, 2 * self.width), refs, start, count)
        slot = self._round % self.slots
        if self._sent[slot] < 0 or self.width == 0:
            return
        lo = slot * self.width
        moving = _referenced(refs, start, count, lo, lo + self.width)
        if len(self.log) - self._base - self.archived < moving:
            # room for what moves now and a quarter more: a reserve of a whole slot (a
            # message a robot) was the largest part of the log at 10,000 robots
            self._grow((self.archived + moving) * 5 // 4)
        self.archived = _archive(
            refs, start, count, self.log, lo, lo + self.width, self._base, self.archived
        )
        if self._round % PACK == 0:
            self.archived = _pack(refs, start, count, self.log, self._base, self.archived)

    def send_records(self, ids: list[int], records: np.ndarray) -> None:
        self.sent += len(records)
        if len(records) > self.width:
            raise ValueError("keep() widens the log for the messages about to be sent")
        slot = self._round % self.slots
        rows = self.log[slot * self.width : slot * self.width + len(records)]
        _raw(rows)[:] = _raw(records)  # as bytes: numpy copies records field by field
        self._senders[slot] = np.asarray(ids, dtype=np.int64)
        self._sent[slot] = self._round

    def _grow(self, archive: int) -> None:
        log = np.zeros(self._base + archive, self.dtype)
        _raw(log)[: len(self.log)] = _raw(self.log)
        self.log = log

    def _widen(self, width: int, refs, start, count) -> None:
        old, base = self.width, self._base
        self.width = width
        log = np.zeros(self.slots * width + self.archived * 5 // 4, self.dtype)
        if old > 0:  # each slot's rows, then the archive, where they now begin
            for k in range(self.slots):
                _raw(log)[k * width : k * width + old] = _raw(self.log)[k * old : (k + 1) * old]
            archive = _raw(self.log)[base : base + self.archived]
            _raw(log)[self._base : self._base + self.archived] = archive
            _moved(refs, start, count, old, width, base, self._base)
        self.log = log

    def forget(self, rid: int) -> None:
        self._senders = [np.where(s == rid, -1, s) for s in self._senders]


@njit(cache=True)
def _lossless(pairs, has, row, n: int, base: int):
    """``_on_air`` on a bus that loses nothing, then its copies grouped by receiver
    (``grouped``) as rows of the log: (src, dst, edges, inbox, ptr)."""
    p = len(pairs)
    count = 0
    for e in range(2 * p):
        if has[pairs[e, 0] if e < p else pairs[e - p, 1]]:
            count += 1
    src = np.empty(count, pairs.dtype)
    dst = np.empty(count, pairs.dtype)
    edges = np.empty(count, np.intp)
    k = 0
    for e in range(2 * p):
        a, b = (pairs[e, 0], pairs[e, 1]) if e < p else (pairs[e - p, 1], pairs[e - p, 0])
        if has[a]:
            src[k], dst[k], edges[k] = a, b, e
            k += 1
    by, ptr = grouped(dst, n)
    inbox = np.empty(count, np.int64)
    for k in range(count):
        inbox[k] = base + row[src[by[k]]]
    return src, dst, edges, inbox, ptr


@njit(cache=True)
def _referenced(refs, start, count, lo: int, hi: int) -> int:
    """How many of the messages in rows ``lo:hi`` some live reference names."""
    named = np.zeros(hi - lo, np.bool_)
    k = 0
    for r in range(len(start)):
        for e in range(start[r], start[r] + count[r]):
            a = refs[e]
            if lo <= a < hi and not named[a - lo]:
                named[a - lo] = True
                k += 1
    return k


@njit(cache=True)
def _archive(refs, start, count, log, lo: int, hi: int, base: int, used: int) -> int:
    """Messages in rows ``lo:hi`` that live references name, copied once each to the end
    of the archive (``log[base:base + used]``); the references follow. Returns ``used``."""
    to = np.full(hi - lo, -1, np.int64)
    for k in range(len(start)):
        for e in range(start[k], start[k] + count[k]):
            a = refs[e]
            if lo <= a < hi:
                if to[a - lo] < 0:
                    to[a - lo] = base + used
                    log[base + used] = log[a]
                    used += 1
                refs[e] = to[a - lo]
    return used


@njit(cache=True)
def _pack(refs, start, count, log, base: int, used: int) -> int:
    """The archive's rows that no live reference names are dropped, the rest moved down
    in order; the references follow. Returns the rows in use."""
    live = np.zeros(used, np.bool_)
    for k in range(len(start)):
        for e in range(start[k], start[k] + count[k]):
            if refs[e] >= base:
                live[refs[e] - base] = True
    to = np.empty(used, np.int64)
    w = 0
    for j in range(used):
        if live[j]:
            if w != j:
                log[base + w] = log[base + j]
            to[j] = base + w
            w += 1
    for k in range(len(start)):
        for e in range(start[k], start[k] + count[k]):
            if refs[e] >= base:
                refs[e] = to[refs[e] - base]
    return w


@njit(cache=True)
def _moved(refs, start, count, old: int, new: int, base: int, new_base: int) -> None:
    """Live references into a log ``old`` wide, rewritten for one ``new`` wide."""
    for k in range(len(start)):
        for e in range(start[k], start[k] + count[k]):
            a = refs[e]
            refs[e] = a - base + new_base if a >= base else a // old * new + a % old
