"""The records a robot keeps and sends, as numpy dtypes the compiled kernels read and write.

A key ``(value, serial number)`` is two fields, ``*_v`` and ``*_s``. ``NONE`` (-1) is "no
robot", as in ``controllers/messages.py``; -1 is also "not yet" in round fields. What a
robot keeps of others (messages, places), and its own memory, is in 32-bit integers, as it
keeps dozens of them: serial numbers, rounds and hop counts stay far below 2**31.
"""

from __future__ import annotations

import numpy as np

from controllers.arrays.shapes import SHAPES
from controllers.messages import NONE, TUG
from controllers.params import RobotParams

# the broadcast record, ``controllers.messages.Message``: an optional field is a ``has_*``
# flag beside its value, a vector two fields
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
        # slots rule
        ("succ", np.bool_),
        ("succ_v", np.float64),
        ("succ_s", np.int32),
        ("has_theta", np.bool_),
        ("theta", np.float64),
        ("probe_to", np.int32),
        ("has_probe", np.bool_),
        ("probe_x", np.float64),
        ("probe_y", np.float64),
        ("has_min", np.bool_),
        ("min_x", np.float64),
        ("min_y", np.float64),
        ("has_max", np.bool_),
        ("max_x", np.float64),
        ("max_y", np.float64),
        ("length", np.int32),
        ("ntug", np.int32),
        ("tug", np.int32, (TUG,)),
        ("follows", np.int32),
        ("leaving", np.bool_),
        # shapes
        ("size", np.int32),
        ("count", np.int32),
        ("has_heading", np.bool_),
        ("heading", np.float64),
        ("closing", np.int32),
        ("stray_word", np.int32),
        ("has_top", np.bool_),
        ("top_v", np.float64),
        ("top_s", np.int32),
    ]
)

# a message I heard: the sender, and where its message is in the log of messages sent
# lately (``sim.bus.RecordBus``). A message never changes once sent, so every receiver
# refers to the one copy, as the object controllers share one ``Message``; a robot in a
# crowd remembers a couple of hundred senders, and a copy of each was most of its memory.
HEARD = np.dtype(
    [
        ("sn", np.int32),
        ("at", np.int64),
        ("ix", np.int32, (2,)),  # the table's hash index (``sort.index``)
    ]
)

# where a comm neighbour was when last heard, moved with my own steps since (``_seen``)
# and, for the slots rule's alignment, where it was in last round's readings (``_last_nb``;
# ``lr``: that round, -1 if it was not among them)
SEEN = np.dtype(
    [
        ("sn", np.int32),
        ("x", np.float64),
        ("y", np.float64),
        ("t", np.int32),
        ("lx", np.float64),
        ("ly", np.float64),
        ("lr", np.int32),
        ("ix", np.int32, (2,)),  # the table's hash index (``sort.index``)
    ]
)

# one robot's own memory, apart from its heard and seen tables
STATE = np.dtype(
    [
        ("sn", np.int32),
        ("key_v", np.float64),
        ("round", np.int32),
        ("nheard", np.int32),
        ("nseen", np.int32),
        # election / primary tree
        ("root_v", np.float64),
        ("root_s", np.int32),
        ("dist", np.int32),
        ("parent", np.int32),
        ("stable", np.int32),
        ("complete", np.bool_),
        ("go", np.bool_),
        # feedback tree
        ("sub_v", np.float64),
        ("sub_s", np.int32),
        ("gmax_v", np.float64),
        ("gmax_s", np.int32),
        ("on_path", np.bool_),
        ("fparent", np.int32),
        # handshake
        ("req", np.bool_),
        ("req_target", np.int32),
        ("req_op", np.int32),
        ("req_rid", np.int32),
        ("req_since", np.int32),
        ("acc", np.bool_),
        ("acc_child", np.int32),
        ("acc_rid", np.int32),
        ("acc_since", np.int32),
        ("quiet_until", np.int32),
        ("switches", np.int32),
        ("approach", np.int32),
        ("accepted_at", np.int32),
        # fault recovery
        ("epoch", np.int32),
        ("seq", np.int32),
        ("stale", np.bool_),
        ("lagging", np.bool_),
        ("fresh_seq", np.int32),
        ("fresh_round", np.int32),
        ("beat_best", np.int32),
        ("beat_round", np.int32),
        ("hold", np.int32),
        ("go_round", np.int32),
        # line-of-sight rule
        ("sight", np.bool_),
        ("sight_wait", np.int32),
        # motion and the jam escape (``controllers/robot.py``)
        ("need", np.float64),
        ("stuck", np.int32),
        ("escaping", np.int32),
        # the robot's own random draws (handshake back-off), taken in order
        ("draw", np.int32),
        # slots rule: the frame, and what the path told me (``controllers/sorting``)
        ("has_theta", np.bool_),
        ("theta", np.float64),
        ("troot_v", np.float64),  # the root theta refers to
        ("troot_s", np.int32),
        ("tsum_c", np.float64),
        ("tsum_s", np.float64),
        ("probe_to", np.int32),
        ("has_probe", np.bool_),
        ("probe_x", np.float64),
        ("probe_y", np.float64),
        ("succ", np.bool_),
        ("succ_v", np.float64),
        ("succ_s", np.int32),
        ("has_min", np.bool_),
        ("min_x", np.float64),
        ("min_y", np.float64),
        ("has_max", np.bool_),
        ("max_x", np.float64),
        ("max_y", np.float64),
        ("length", np.int32),
        ("span", np.int32),  # the path's length as I last knew it
        ("has_children", np.bool_),  # at the last convergecast
        # my slot, filtered, and the lane beside the line
        ("has_est", np.bool_),
        ("est_x", np.float64),
        ("est_y", np.float64),
        ("hold_n", np.int32),  # readings in it, with a noisy sensor (``_noisy_goal``)
        ("scatter", np.float64),  # their mean square distance from it
        ("lane_best", np.float64),
        ("lane_wait", np.int32),
        ("lane_from", np.float64),
        ("lane_not", np.float64),
        ("lane_rounds", np.int32),
        ("lane_side", np.float64),
        ("lane_end", np.float64),  # the end of the line I go round (-1 min, +1 max)
        ("end_trip", np.bool_),  # off the path for that way round
        ("band_end", np.float64),  # as a branch robot: the end I go round (2x: crossing)
        ("band_best", np.float64),
        ("band_wait", np.int32),
        ("band_held", np.int32),  # rounds my parent's edge held me back on that way round
        ("off_path", np.int32),
        # tugs: who held me back last round, whom I follow
        ("nheld", np.int32),
        ("held", np.int32, (TUG,)),
        ("tug_sn", np.int32),
        ("tug_until", np.int32),
        ("following", np.int32),
        ("going_round", np.int32),
        ("aim_x", np.float64),
        ("aim_y", np.float64),
        # leaving the path (``detour.py``)
        ("pinned", np.int32),
        ("roped", np.int32),
        ("rope_child", np.int32),
        ("leaving", np.int32),
        ("detour", np.int32),
        ("rejoin", np.bool_),
        ("shut_in", np.int32),
        ("rehang", np.int32),
        ("at_slot", np.int32),
        ("has_to", np.bool_),  # a branch robot's detour: where it goes (``_detour_to``)
        ("to_x", np.float64),
        ("to_y", np.float64),
        # the boundary follower (``controllers/bug.py``), and the aim it was started for
        ("f_active", np.bool_),
        ("f_side", np.float64),
        ("f_hit", np.float64),
        ("f_best", np.float64),
        ("f_waited", np.int32),
        ("f_rounds", np.int32),
        ("f_taut", np.int32),
        ("f_turns", np.int32),
        ("f_following", np.int32),
        # a formation other than the line (``controllers/sorting``)
        ("size", np.int32),
        ("count", np.int32),
        ("has_heading", np.bool_),
        ("heading", np.float64),
        ("has_kept", np.bool_),
        ("kept_heading", np.float64),
        ("has_last", np.bool_),
        ("last_x", np.float64),
        ("last_y", np.float64),
        ("has_anchor", np.bool_),
        ("anchor_x", np.float64),
        ("anchor_y", np.float64),
        ("anchor_best", np.float64),
        ("anchor_wait", np.int32),
        ("size_since", np.int32),
        ("factor", np.float64),
        ("closing", np.int32),
        ("stray_word", np.int32),
        ("top_v", np.float64),  # the largest key from the root down to me (``trees._chain``)
        ("top_s", np.int32),
        ("close_wait", np.int32),
        ("stray_best", np.float64),  # ``trees._nearing``
        ("stray_last", np.float64),
        ("stray_rank", np.int32),
        ("stray_wait", np.int32),
        ("stalled", np.int32),
        ("untugged_until", np.int32),
        ("fold_best", np.float64),
        ("fold_wait", np.int32),
        ("folded", np.bool_),
        ("far_since", np.int32),  # ``operations._shortcut``
        ("far_parent", np.int32),
    ]
)

# what every robot is built with (``RobotParams`` and the avoidance section)
PARAMS = np.dtype(
    [
        ("radius", np.float64),
        ("speed", np.float64),
        ("sense_range", np.float64),
        ("noise", np.float64),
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
        # the slots rule
        ("slots", np.bool_),
        ("still", np.float64),
        ("goal_jump", np.float64),
        ("goal_smoothing", np.float64),
        ("jump_lock", np.int64),
        ("lane", np.float64),
        ("lane_patience", np.int64),
        ("lane_progress", np.float64),
        ("lane_rounds", np.int64),
        ("seek", np.float64),
        ("deadband", np.float64),
        ("shape", np.int64),  # ``controllers/arrays/shapes.SHAPES``, 0 the line
        ("spacing", np.float64),
        ("shaped", np.bool_),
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
        "noise": hw.noise,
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
        "slots": so.rule == "slots",
        "still": so.still,
        "goal_jump": so.goal_jump,
        "goal_smoothing": so.goal_smoothing,
        "jump_lock": so.jump_lock,
        "lane": so.lane,
        "lane_patience": so.lane_patience,
        "lane_progress": so.lane_progress,
        "lane_rounds": so.lane_rounds,
        "seek": so.seek,
        "deadband": so.deadband,
        "shape": SHAPES[so.shape],
        "spacing": so.spacing,
        "shaped": so.rule == "slots" and so.shape != "line",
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
    r["troot_v"], r["troot_s"] = v, sn
    r["top_v"], r["top_s"] = v, sn
    r["probe_to"], r["tug_sn"], r["following"], r["going_round"] = NONE, NONE, NONE, NONE
    r["rope_child"], r["far_since"], r["far_parent"] = NONE, -1, NONE
    r["lane_best"] = r["lane_from"] = r["band_best"] = np.inf
    r["f_side"], r["f_hit"], r["f_best"], r["f_following"] = 1.0, np.inf, np.inf, NONE
    r["size"], r["factor"], r["fold_best"] = 1, 1.0, np.inf
    r["stray_best"] = r["stray_last"] = np.inf
    r["stray_rank"] = NONE
    return row


KEYS = {
    "root": "root",
    "sub_max": "sub",
    "gmax": "gmax",
    "top": "top",
}  # key-valued fields: *_v, *_s
# the slots rule's optional fields, under the object controller's names: (flag, fields)
OPTIONAL = {
    "theta": ("has_theta", ("theta",)),
    "to_min": ("has_min", ("min_x", "min_y")),
    "to_max": ("has_max", ("max_x", "max_y")),
    "probe_at": ("has_probe", ("probe_x", "probe_y")),
    "succ_key": ("succ", ("succ_v", "succ_s")),
    "_goal_est": ("has_est", ("est_x", "est_y")),
    "_detour_to": ("has_to", ("to_x", "to_y")),
    "heading": ("has_heading", ("heading",)),
    "kept_heading": ("has_kept", ("kept_heading",)),
    "last_min": ("has_last", ("last_x", "last_y")),
    "kept_anchor": ("has_anchor", ("anchor_x", "anchor_y")),
    "top": ("has_top", ("top_v", "top_s")),
}


def optional(row: np.void, name: str):
    """An optional field (``OPTIONAL``) of a state or message record: None, a value, or a
    tuple of values."""
    flag, fields = OPTIONAL[name]
    if not row[flag]:
        return None
    values = tuple(row[f].item() for f in fields)
    return values[0] if len(values) == 1 else values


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
    if name in OPTIONAL:
        return optional(row, name)
    if name == "held_by":
        return tuple(int(x) for x in row["held"][: int(row["nheld"])])
    if name in STATE.names:
        return row[name].item()
    raise AttributeError(name)
