"""The records a robot keeps and sends, as numpy dtypes the compiled kernels read and write.

A key ``(value, serial number)`` is two fields, ``*_v`` and ``*_s``. ``NONE`` (-1) is "no
robot", as in ``controllers/messages.py``; -1 is also "not yet" in round fields. What a
robot keeps of others (messages, places) is in 32-bit integers, as it keeps dozens of them:
serial numbers, rounds and hop counts stay far below 2**31.
"""

from __future__ import annotations

import numpy as np

from controllers.messages import NONE
from controllers.params import RobotParams

# the broadcast record, the paper rule's part of ``controllers.messages.Message``
MESSAGE = np.dtype(
    [
        ("sn", np.int32),
        ("key_v", np.float64),
        ("root_v", np.float64),
        ("root_s", np.int32),
        ("dist", np.int32),
        ("parent", np.int32),
        ("complete", np.bool_),
        ("go", np.bool_),
        ("sub_v", np.float64),
        ("sub_s", np.int32),
        ("gmax_v", np.float64),
        ("gmax_s", np.int32),
        ("on_path", np.bool_),
        ("fparent", np.int32),
        ("requesting", np.bool_),
        ("request_to", np.int32),
        ("request_op", np.int32),
        ("request_id", np.int32),
        ("accept_to", np.int32),
        ("accept_id", np.int32),
        ("epoch", np.int32),
        ("seq", np.int32),
        ("stale", np.bool_),
        ("need", np.float64),
    ]
)

# where a comm neighbour was when last heard, moved with my own steps since (``_seen``)
SEEN = np.dtype([("sn", np.int32), ("x", np.float64), ("y", np.float64), ("t", np.int32)])

# one robot's own memory, apart from its heard and seen tables
STATE = np.dtype(
    [
        ("sn", np.int64),
        ("key_v", np.float64),
        ("round", np.int64),
        ("nheard", np.int64),
        ("nseen", np.int64),
        # election / primary tree
        ("root_v", np.float64),
        ("root_s", np.int64),
        ("dist", np.int64),
        ("parent", np.int64),
        ("stable", np.int64),
        ("complete", np.bool_),
        ("go", np.bool_),
        # feedback tree
        ("sub_v", np.float64),
        ("sub_s", np.int64),
        ("gmax_v", np.float64),
        ("gmax_s", np.int64),
        ("on_path", np.bool_),
        ("fparent", np.int64),
        # handshake
        ("req", np.bool_),
        ("req_target", np.int64),
        ("req_op", np.int64),
        ("req_rid", np.int64),
        ("req_since", np.int64),
        ("acc", np.bool_),
        ("acc_child", np.int64),
        ("acc_rid", np.int64),
        ("acc_since", np.int64),
        ("quiet_until", np.int64),
        ("switches", np.int64),
        ("approach", np.int64),
        ("accepted_at", np.int64),
        # fault recovery
        ("epoch", np.int64),
        ("seq", np.int64),
        ("stale", np.bool_),
        ("lagging", np.bool_),
        ("fresh_seq", np.int64),
        ("fresh_round", np.int64),
        ("hold", np.int64),
        ("go_round", np.int64),
        # line-of-sight rule
        ("sight", np.bool_),
        ("sight_wait", np.int64),
        # motion and the jam escape (``controllers/robot.py``)
        ("need", np.float64),
        ("stuck", np.int64),
        ("escaping", np.int64),
        # the robot's own random draws (handshake back-off), taken in order
        ("draw", np.int64),
    ]
)

# what every robot is built with (``RobotParams`` and the avoidance section)
PARAMS = np.dtype(
    [
        ("radius", np.float64),
        ("speed", np.float64),
        ("sense_range", np.float64),
        ("safe_link", np.float64),
        ("clearance", np.float64),
        ("settle_rounds", np.int64),
        ("handshake_timeout", np.int64),
        ("neighbour_timeout", np.int64),
        ("neighbour_memory", np.int64),
        ("stale_rounds", np.int64),
        ("seq_margin", np.int64),
        ("standoff_extra", np.float64),
        ("beside", np.float64),
        ("line_of_sight", np.bool_),
        ("sight_patience", np.int64),
        ("goal_pairs", np.int64),
        ("fresh_rounds", np.int64),
        # avoidance: 0 none, 1 follow-the-gap
        ("fgm", np.bool_),
        ("alpha", np.float64),
        ("beta", np.float64),
        ("fov_deg", np.float64),
        ("margin", np.float64),
    ]
)


def params_record(
    p: RobotParams, method: str, alpha: float, beta: float, fov: float, margin: float
):
    """The record every robot's kernel reads its parameters from (``RobotParams`` and
    the scenario's avoidance section)."""
    P = np.zeros(1, PARAMS)
    hw, so = p.hardware, p.sorting
    for name, value in {
        "radius": hw.radius,
        "speed": hw.speed,
        "sense_range": hw.sense_range,
        "safe_link": p.safe_link,
        "clearance": p.avoidance.clearance,
        "settle_rounds": so.settle_rounds,
        "handshake_timeout": so.handshake_timeout,
        "neighbour_timeout": so.neighbour_timeout,
        "neighbour_memory": so.neighbour_memory,
        "stale_rounds": so.stale_rounds,
        "seq_margin": so.seq_margin,
        "standoff_extra": so.standoff_extra,
        "beside": so.beside,
        "line_of_sight": so.line_of_sight,
        "sight_patience": so.sight_patience,
        "goal_pairs": so.goal_pairs,
        "fresh_rounds": so.fresh_rounds,
        "fgm": method == "fgm",
        "alpha": alpha,
        "beta": beta,
        "fov_deg": fov,
        "margin": margin,
    }.items():
        P[0][name] = value
    return P


def new_state(sn: int, value: float, params: RobotParams) -> np.ndarray:
    """A robot's memory before its first round (as ``SortingController.__init__``)."""
    row = np.zeros(1, STATE)
    r = row[0]
    v = float(value)
    r["sn"], r["key_v"] = sn, v
    r["root_v"], r["root_s"], r["parent"] = v, sn, NONE
    r["sub_v"], r["sub_s"], r["gmax_v"], r["gmax_s"] = v, sn, v, sn
    r["fparent"], r["approach"], r["req_target"], r["acc_child"] = NONE, NONE, NONE, NONE
    r["go_round"], r["accepted_at"] = -1, -100
    r["sight"] = params.sorting.line_of_sight
    return row


KEYS = {"root": "root", "sub_max": "sub", "gmax": "gmax"}  # key-valued fields: *_v, *_s


def read_field(row: np.void, name: str):
    """A state field as the object controller has it: keys as (value, serial number),
    requests as (target, op) or None, the rest as Python values."""
    if name in KEYS:
        f = KEYS[name]
        return (float(row[f + "_v"]), int(row[f + "_s"]))
    if name == "key":
        return (float(row["key_v"]), int(row["sn"]))
    if name == "request":
        return (int(row["req_target"]), int(row["req_op"])) if row["req"] else None
    if name in STATE.names:
        return row[name].item()
    raise AttributeError(name)
