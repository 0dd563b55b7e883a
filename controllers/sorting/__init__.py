"""Zhou et al.'s topological sorting, as it runs on one robot (SPEC §4), one file per phase.

The controller is built from its own serial number, value and parameters, and is called
with only its inbox and its own sensor readings. Everything else it knows, it was told.
"""

from controllers.sorting.controller import Decision, SortingController
from controllers.sorting.motion import FOLLOW_GIVE, GO_HOLD, TUG_MEMORY, TUG_SLACK

__all__ = [
    "FOLLOW_GIVE",
    "GO_HOLD",
    "TUG_MEMORY",
    "TUG_SLACK",
    "Decision",
    "SortingController",
]
