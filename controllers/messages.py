"""The one fixed-size record a robot broadcasts each round."""

from __future__ import annotations

from dataclasses import dataclass

from controllers.readings import Vec

Key = tuple[float, int]  # (value, serial number): the total order robots sort by

NONE = -1  # "no robot" in serial-number fields

# Topological operations (SPEC §4.2), carried in a request.
INSERT, DELETE, NAV_MIN, NAV_MAX = 1, 2, 3, 4
# ``slots`` rule only: a branch robot takes as parent a path robot it hears whose key is
# below its own, the nearest below it it hears (a navigation of many hops at once)
JUMP = 5
# ``slots`` rule only: the max, which never moves, takes another parent when it holds its
# parent back
REATTACH = 6
# the most tree neighbours a message names as holding its sender back (``Message.tug``):
# the record is of fixed size
TUG = 8

SIBLING_OPS = (INSERT, NAV_MAX)  # new parent is a child of my parent
ANCESTOR_OPS = (DELETE, NAV_MIN)  # new parent is my grandparent


@dataclass(frozen=True, slots=True)
class Message:
    sn: int
    key: Key
    # election and primary tree
    root: Key  # the minimum this robot believes in
    dist: int  # hops to that minimum along the primary tree
    parent: int  # primary parent, NONE at the root
    complete: bool  # echo: my subtree is built and agrees on the root
    go: bool  # the root has declared the tree complete
    # feedback tree
    sub_max: Key  # largest key in my primary subtree
    gmax: Key  # the global maximum, flooded down from the root
    on_path: bool
    fparent: int  # feedback parent: my path successor, NONE off the path
    # handshake
    requesting: bool  # my parent may change soon: do not build on it
    request_to: int = NONE
    request_op: int = 0
    request_id: int = 0
    accept_to: int = NONE
    accept_id: int = 0
    # fault recovery (SPEC §4.4): only the live root advances ``seq``; a new election
    # starts a new ``epoch``, and every message of an older epoch is ignored
    epoch: int = 0
    seq: int = 0  # the root's round counter, copied down the tree from parent to child
    stale: bool = False  # cut off: my seq stands still, and my parent is silent or cut off
    # ``slots`` rule (controllers/slots.py). ``theta`` turns my frame into the root's;
    # ``probe`` is my bearing to one neighbour still without a theta, so that it can
    # work out its own; the vectors are in the root's frame
    succ_key: Key | None = None  # key of my path successor (feedback parent)
    theta: float | None = None
    probe_to: int = NONE
    probe_at: Vec | None = None
    to_min: Vec | None = None  # vector to the min along the primary tree (None: unknown)
    to_max: Vec | None = None  # vector to the max along the path (None: unknown)
    length: int = 0  # robots on the main path, passed back from the max (0: not known)
    # ``slots`` rule: the tree neighbours whose edges held my step back last round; they come
    # my way, so that a chain can follow a robot out of a pocket instead of pinning it
    tug: tuple[int, ...] = ()  # in increasing order, at most ``TUG`` (the lowest)
    follows: int = NONE  # the tugger I go round a wall to this round: it leaves me room
    # the min holds me back from behind a wall: my children take my parent, and once a
    # leaf I hang from another robot and go round on my own (slots rule, sorting/detour.py);
    # also said all the way round, so that no one takes me as parent on my way
    leaving: bool = False
    need: float = 0.0  # how far my own goal is: the farther of two tuggers is followed
    # a formation other than the line (controllers/shapes.py): robots in my primary
    # subtree; robots in the tree and the shape's heading in the root's frame, as the root
    # says them and copied down the tree (0 / None: not known yet)
    size: int = 0
    count: int = 0
    heading: float | None = None
    closing: int = 0  # rounds since the path came to hold every robot, from the root
    stray_word: int = 0  # rounds left to the youngest word of a stray at or below me (0: none)
    # the largest key on the path from the root down to me (me too; None: not known). A
    # path robot below a larger key sits behind a descent (``Operations._behind``)
    top: Key | None = None
