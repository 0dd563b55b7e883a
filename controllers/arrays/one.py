"""One robot of the array engine, driven by hand: the same kernels on its own rows.

``OneRobot`` reads and answers like ``SortingController`` (``step`` gives the sort's
``Decision``, ``_message`` its broadcast) and ``Robot`` (``command``), so that the
hand-driven tests run on either; the conversions between ``Message`` objects and records
are here too.
"""

from __future__ import annotations

import numpy as np

from controllers.arrays import records
from controllers.arrays.records import (
    HEARD,
    KEYS,
    MESSAGE,
    SEEN,
    STATE,
    TUG,
    new_state,
    params_record,
    read_field,
)
from controllers.arrays.robot import broadcast, locate, robot_round, sort_round
from controllers.messages import Message
from controllers.params import RobotParams
from controllers.readings import Readings
from controllers.robot import Command
from controllers.sorting.controller import Decision

# the optional fields a ``Message`` has: the record's flag, and its value fields
OPTIONAL = {k: v for k, v in records.OPTIONAL.items() if v[0] in MESSAGE.names}
_KEYED = ("key_v", "root_v", "root_s", "sub_v", "sub_s", "gmax_v", "gmax_s")
_RECORD_ONLY = {f for flag, fields in OPTIONAL.values() for f in (flag, *fields)} | {"ntug"}


def to_record(m: Message) -> np.void:
    r = np.zeros(1, MESSAGE)[0]
    r["sn"], r["key_v"] = m.sn, m.key[0]
    r["root_v"], r["root_s"] = m.root
    r["sub_v"], r["sub_s"] = m.sub_max
    r["gmax_v"], r["gmax_s"] = m.gmax
    for name in MESSAGE.names:
        if name in _RECORD_ONLY or name in ("sn", "tug") or not hasattr(m, name):
            continue
        r[name] = getattr(m, name)
    for name, (flag, fields) in OPTIONAL.items():
        v = getattr(m, name)
        r[flag] = v is not None
        if v is not None:
            for f, x in zip(fields, (v,) if len(fields) == 1 else v, strict=True):
                r[f] = x
    if len(m.tug) > TUG:
        raise ValueError(f"a message names {len(m.tug)} tuggers; a record holds {TUG}")
    r["ntug"] = len(m.tug)
    r["tug"][: len(m.tug)] = m.tug
    return r


def to_message(r: np.void) -> Message:
    sn = int(r["sn"])
    plain = {
        name: r[name].item()
        for name in MESSAGE.names
        if name not in _KEYED and name not in _RECORD_ONLY and name != "tug"
    }
    for name in OPTIONAL:
        plain[name] = records.optional(r, name)
    plain["tug"] = tuple(int(x) for x in r["tug"][: int(r["ntug"])])
    return Message(
        key=(float(r["key_v"]), sn),
        root=(float(r["root_v"]), int(r["root_s"])),
        sub_max=(float(r["sub_v"]), int(r["sub_s"])),
        gmax=(float(r["gmax_v"]), int(r["gmax_s"])),
        **plain,
    )


class OneRobot:
    """The paper's rule on one robot's own rows, for tests and notebooks."""

    def __init__(
        self,
        sn: int,
        value: float,
        params: RobotParams,
        rng: np.random.Generator,
        P: np.ndarray | None = None,
        capacity: int = 64,
    ) -> None:
        s = self.__dict__
        s["sn"], s["params"], s["rng"] = sn, params, rng
        s["P"] = P if P is not None else params_record(params, "none", 1.0, 1.0, 180.0, 0.1)
        s["row"] = new_state(sn, value, params)
        s["heard"] = np.zeros(capacity, HEARD)
        s["log"] = np.zeros(0, MESSAGE)  # the messages my heard table refers to
        s["heard_t"] = np.zeros(capacity, np.int32)
        s["seen"] = np.zeros(capacity, SEEN)
        s["draws"] = rng.integers(0, 4, size=256).astype(np.int8)
        s["out"] = np.zeros(1, MESSAGE)
        s["out"][0] = self._record_now()

    # --------------------------------------------------------------- state
    def __getattr__(self, name: str):
        return read_field(self.__dict__["row"][0], name)

    def __setattr__(self, name: str, value) -> None:
        r = self.row[0]
        if name in KEYS:
            f = KEYS[name]
            r[f + "_v"], r[f + "_s"] = value
        elif name in STATE.names:
            r[name] = value
        else:
            raise AttributeError(f"OneRobot has no field {name!r}")

    def _record_now(self) -> np.void:
        out = np.zeros(1, MESSAGE)
        broadcast(self.row[0], self.P[0], out[0])
        return out[0]

    def _message(self) -> Message:
        """The message I would send now (as ``SortingController._message``)."""
        return to_message(self._record_now())

    # --------------------------------------------------------------- round
    def _inputs(self, inbox: list[Message], readings: Readings):
        """The round's inputs; my log is rebuilt from what my heard table refers to and
        the inbox, so that it holds no more than I remember."""
        box = np.zeros(len(inbox), MESSAGE)
        for k, m in enumerate(inbox):
            box[k] = to_record(m)
        live = self.heard[: self.nheard]
        self.__dict__["log"] = np.concatenate([self.log[live["at"]], box])
        live["at"] = np.arange(len(live))
        refs = np.arange(len(live), len(live) + len(box), dtype=np.int64)
        nb = readings.neighbours
        nb_sn = np.array(list(nb), dtype=np.int64)
        nb_xy = np.array(list(nb.values()), dtype=float).reshape(-1, 2)
        discs = np.asarray(readings.discs, dtype=float).reshape(-1, 2)
        walls = np.array([(*w.a, *w.b) for w in readings.walls], dtype=float).reshape(-1, 4)
        need = self.nheard + len(inbox) + len(nb)
        if need > len(self.heard):  # room for everyone I may hear (a hand swarm is small)
            for name in ("heard", "heard_t", "seen"):
                old = self.__dict__[name]
                new = np.zeros(2 * need, old.dtype)
                new[: len(old)] = old
                self.__dict__[name] = new
        return refs, nb_sn, nb_xy, discs, walls

    def step(self, inbox: list[Message], readings: Readings) -> Decision:
        """The sort alone (``SortingController.step``)."""
        refs, nb_sn, nb_xy, _, walls = self._inputs(inbox, readings)
        gx, gy, keep, kept = sort_round(
            self.row[0], self.log, self.heard, self.heard_t, self.seen, self.P[0], refs, nb_sn,
            nb_xy, walls, self.draws,
        )  # fmt: skip
        keep_t = tuple(tuple(float(v) for v in q) for q in keep)
        return Decision((gx, gy), keep_t, tuple(int(sn) for sn in kept))

    def command(self, inbox: list[Message], readings: Readings) -> Command:
        """The whole robot: sort, avoidance, link guard (``Robot.step``)."""
        refs, nb_sn, nb_xy, discs, walls = self._inputs(inbox, readings)
        heard_at, seen_at = np.empty(len(refs), np.int64), np.empty(len(nb_sn), np.int64)
        locate(self.row[0], self.log, self.heard, self.seen, refs, nb_sn, heard_at, seen_at)
        sx, sy, waited = robot_round(
            self.row[0], self.log, self.heard, self.heard_t, self.seen, self.P[0], refs, nb_sn,
            nb_xy, discs, walls, self.draws, self.out[0], heard_at, seen_at,
        )  # fmt: skip
        return Command(to_message(self.out[0]), (sx, sy), bool(waited))
