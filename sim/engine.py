"""The array engine: every robot's memory as rows of arrays, one compiled call a round.

It runs the paper's rule with avoidance ``none`` or ``fgm`` (``controllers/arrays``), with
the same decisions as the object controllers; other rules and filters run on objects
(``controllers/robot.py``). The simulator hands it the round's messages and readings; each
robot's kernel gets only its own rows of them.
"""

from __future__ import annotations

import multiprocessing
import threading

import numba
import numpy as np

from controllers.arrays import robot as kernels
from controllers.arrays.records import HEARD, MESSAGE, SEEN, STATE, new_state, read_field
from controllers.arrays.robot import move_blocks
from controllers.params import RobotParams
from sim.bus import RecordDelivery
from sim.sensing import Sensed

DRAWS = 64  # random draws kept ahead per robot (it takes at most one a round)


def _draw(bits: np.ndarray, size: int) -> np.ndarray:
    """``size`` back-off draws (0 to 3) from a robot's generator, kept as its PCG64 state
    (``bits``: state and increment as 64-bit halves, then the buffered 32-bit draw), which
    moves on in place: a numpy ``Generator`` per robot took 0.8 KB, this takes 48 bytes,
    and the draws are the generator's own, bit for bit."""
    bg = np.random.PCG64()
    b = [int(x) for x in bits]
    bg.state = {
        "bit_generator": "PCG64",
        "state": {"state": b[0] << 64 | b[1], "inc": b[2] << 64 | b[3]},
        "has_uint32": b[4],
        "uinteger": b[5],
    }
    out = np.random.Generator(bg).integers(0, 4, size=size).astype(np.int8)
    bits[:] = _bits(bg)
    return out


def _bits(bg: np.random.BitGenerator) -> np.ndarray:
    st = bg.state
    s, inc = st["state"]["state"], st["state"]["inc"]
    m = (1 << 64) - 1
    return np.array(
        [s >> 64, s & m, inc >> 64, inc & m, st["has_uint32"], st["uinteger"]], np.uint64
    )


def on_every_core() -> bool:
    """Whether a round may use every core: only in the main thread of a process that no
    pool started. Numba's default thread pool must not be entered by two threads at once
    (a threaded Dask worker), and processes of a pool already share the cores."""
    return (
        threading.current_thread() is threading.main_thread()
        and multiprocessing.parent_process() is None
        and numba.get_num_threads() > 1
    )


class EngineError(ValueError):
    """The array engine was asked for a rule or avoidance it does not run."""


def supports(rule: str, avoidance: str, shaped: bool = False) -> bool:
    """Whether the array engine runs this rule and avoidance method: the paper's rule, or
    the slots rule on the line and on every shape."""
    return rule in ("paper", "slots") and avoidance in ("none", "fgm")


class ArrayEngine:
    """Rows in the order of ``ids``; robots come and go between rounds.

    What a robot remembers of others (heard messages, neighbours' places) lives in a block
    of a shared pool, as long as that robot needs: a robot in a crowd hears a hundred
    senders in a neighbour timeout, one on the edge a handful. A block that fills up moves
    to the end of the pool, a quarter larger than it needs; the pool is packed again when
    a ninth of it is left behind. (Blocks that doubled, and a pool packed at a third left
    behind, held 2.3 slots for each one in use at 10,000 robots; this holds 1.5.)
    """

    def __init__(self, params: RobotParams, P: np.ndarray, capacity: int = 16) -> None:
        self.params = params
        self.P = P
        self.first = capacity
        self.ids: list[int] = []
        self.state = np.zeros(0, STATE)
        self.draws = np.zeros((0, DRAWS), np.int8)
        self.bits = np.zeros((0, 6), np.uint64)  # each robot's generator (``_draw``)
        self.out = np.zeros(0, MESSAGE)
        self.start = np.zeros(0, np.int64)  # each robot's block in the pool
        self.cap = np.zeros(0, np.int64)
        self.heard = np.zeros(0, HEARD)  # the pool: heard messages (in the bus's log) ...
        self.heard_t = np.zeros(0, np.int32)  # ... the rounds they were heard ...
        self.seen = np.zeros(0, SEEN)  # ... and neighbours' last known places
        self.end = 0  # the pool is used up to here
        self._new: list[tuple[np.ndarray, ...]] = []  # rows added since last round
        self.moves = self.packs = 0  # blocks moved to the end, and times the pool was packed
        self.wide: bool | None = None  # every core (None: where ``on_every_core``)

    # ---------------------------------------------------------------- rows
    def add(self, rid: int, value: float, rng: np.random.Generator) -> None:
        row = new_state(rid, value, self.params)
        self.ids.append(rid)
        if not isinstance(rng.bit_generator, np.random.PCG64):
            raise TypeError("a robot's generator must be numpy's default (PCG64)")
        bits = _bits(rng.bit_generator)
        draws = _draw(bits, DRAWS)
        self._new.append((row, draws[None, :], bits[None, :]))

    def _flush(self) -> None:
        """Rows added since the last round join the arrays in one go."""
        if not self._new:
            return
        rows, draws, bits = zip(*self._new, strict=True)
        k = len(rows)
        self._new = []
        self.state = np.concatenate([self.state, *rows])
        self.draws = np.concatenate([self.draws, *draws])
        self.bits = np.concatenate([self.bits, *bits])
        self.start = np.concatenate([self.start, np.full(k, -1, np.int64)])
        self.cap = np.concatenate([self.cap, np.zeros(k, np.int64)])
        self.out = np.zeros(len(self.ids), MESSAGE)
        fresh = np.arange(len(self.ids) - k, len(self.ids))
        self._place(fresh, np.full(k, self.first, np.int64))

    def remove(self, rid: int) -> None:
        self._flush()
        k = self.ids.index(rid)
        del self.ids[k]
        for name in ("state", "draws", "bits", "start", "cap"):
            setattr(self, name, np.delete(getattr(self, name), k, axis=0))
        self.out = np.zeros(len(self.ids), MESSAGE)

    def _place(self, rows: np.ndarray, caps: np.ndarray) -> None:
        """New blocks of ``caps`` slots for ``rows`` at the end of the pool, with what
        they held; the pool is packed first when a ninth of it is left behind."""
        live = int(self.cap.sum()) - int(self.cap[rows].sum())
        if 8 * self.end > 9 * (live + int(caps.sum())) and self.end > 64:
            self._pack()
        need = self.end + int(caps.sum())
        if need > len(self.heard):
            size = max(need, len(self.heard) * 5 // 4)
            for name in ("heard", "heard_t", "seen"):
                # in place: the allocator can extend the block without a second copy
                # of the pool beside it (nothing else holds a view of it between rounds)
                getattr(self, name).resize(size, refcheck=False)
        starts = self.end + np.concatenate([[0], np.cumsum(caps)[:-1]])
        move_blocks(self.heard, self.heard_t, self.seen, self.start[rows], starts, self.cap[rows])
        self.moves += int((self.start[rows] >= 0).sum())
        self.start[rows] = starts
        self.cap[rows] = caps
        self.end = need

    def _pack(self) -> None:
        """Blocks moved down to close the gaps, in the order they lie: each lands at or
        below where it was, after the ones below it have moved, so nothing is overwritten
        before it is copied and no second pool is needed."""
        order = np.argsort(self.start, kind="stable")
        caps = self.cap[order]
        starts = np.concatenate([[0], np.cumsum(caps)[:-1]]).astype(np.int64)
        move_blocks(self.heard, self.heard_t, self.seen, self.start[order], starts, caps)
        self.start[order] = starts
        self.end = int(self.cap.sum())
        self.packs += 1

    # --------------------------------------------------------------- round
    def round(
        self,
        ids: list[int],
        delivery: RecordDelivery,
        sensed: Sensed,
        walls: np.ndarray,
        wall_ptr: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Every robot's commanded step (own frame) and whether it waited; the messages
        they send are then in ``out``."""
        self._flush()
        if ids != self.ids:
            raise RuntimeError("engine rows out of step with the world's robots")
        n = len(ids)
        st = self.state
        wide = on_every_core() if self.wide is None else self.wide
        locate_all = kernels.locate_all_parallel if wide else kernels.locate_all
        swarm_round = kernels.swarm_round_parallel if wide else kernels.swarm_round
        heard_at = np.empty(len(delivery.inbox), np.int64)
        seen_at = np.empty(len(sensed.nb_ids), np.int64)
        need = locate_all(
            st,
            delivery.log,
            self.heard,
            self.seen,
            self.start,
            delivery.inbox,
            delivery.ptr,
            sensed.nb_ids,
            sensed.nb_ptr,
            heard_at,
            seen_at,
        )
        full = np.flatnonzero(need > self.cap)
        if len(full):  # blocks move, but what they hold keeps its place within them
            self._place(full, need[full] + need[full] // 4 + 4)
        for k in np.flatnonzero(st["draw"] >= DRAWS).tolist():
            self.draws[k] = _draw(self.bits[k], DRAWS)
            st["draw"][k] = 0
        steps = np.zeros((n, 2))
        waited = np.zeros(n, dtype=np.bool_)
        swarm_round(
            st,
            delivery.log,
            self.heard,
            self.heard_t,
            self.seen,
            self.start,
            self.cap,
            self.P,
            delivery.inbox,
            delivery.ptr,
            sensed.nb_ids,
            sensed.nb_xy,
            sensed.nb_ptr,
            sensed.discs,
            sensed.disc_ptr,
            walls,
            wall_ptr,
            self.draws,
            self.out,
            steps,
            waited,
            heard_at,
            seen_at,
        )
        return steps, waited

    def column(self, name: str) -> np.ndarray:
        """One field of every robot's state, rows in the order of ``ids`` (robots added
        since the last round included)."""
        self._flush()
        return self.state[name]

    @property
    def nbytes(self) -> int:
        """Memory the engine holds: state, pool and draws (the messages its pool refers to
        are in the bus's log)."""
        arrays = (self.state, self.heard, self.heard_t, self.seen, self.draws, self.bits)
        return sum(a.nbytes for a in (*arrays, self.out, self.start, self.cap))


class RowView:
    """One robot of the array engine, read as a controller is read (``sim.robots[rid].brain``)."""

    def __init__(self, engine: ArrayEngine, rid: int) -> None:
        self._engine = engine
        self.sn = rid

    @property
    def brain(self) -> RowView:
        return self

    def _row(self):
        self._engine._flush()
        return self._engine.state[self._engine.ids.index(self.sn)]

    def __getattr__(self, name: str):
        return read_field(self._row(), name)


def warm_up() -> None:
    """Compile every kernel, on one core and on all, and cache it, before processes start
    that would otherwise compile them side by side (a test run, a sweep's pool): numba's
    cache of multi-core kernels is not safe to write from two processes at once."""
    from controllers.arrays import one
    from controllers.readings import Readings
    from sim import scenario as sc
    from sim.loop import Simulation

    s = sc.from_dict(
        {"robots": {"count": 6}, "sorting": {"rule": "paper"}, "avoidance": {"method": "fgm"}}
    )
    for wide in (False, True):
        sim = Simulation(s, engine="arrays")
        assert sim.engine is not None
        sim.engine.first = 1  # blocks fill, move and are packed
        sim.engine.wide = wide
        for _ in range(3):
            sim.step()
    robot = one.OneRobot(0, 1.0, sim.params, np.random.default_rng(0))
    robot.step([], Readings({}))
    robot.command([], Readings({}))
