"""One name for how a run was made: avoidance, discs or points, goal rule, stop criterion.

Sweep summaries, Table 1, the plots and the sweep CLI all group and label runs by it, so a
label read back gives the same mode (``Mode.parse(m.label) == m``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from controllers.avoidance import FILTERS

RULES = ("slots", "paper")
UNTIL = ("goal", "line")


@dataclass(frozen=True, order=True)
class Mode:
    avoidance: str = "fgm"
    solid: bool = True  # False: Zhou's point robots, which pass through each other
    goal_pairs: int = 1
    rule: str = "slots"
    until: str = "goal"

    @classmethod
    def of(cls, r: Mapping) -> Mode:
        """The mode of a result, a sweep CSV row (all strings) or a record's result. A
        result written before the rule was recorded is the paper's rule's."""
        return cls(
            avoidance=str(r["avoidance"]),
            solid=str(r.get("solid", True)) != "False",
            goal_pairs=int(r.get("goal_pairs") or 1),
            rule=str(r.get("rule") or "paper"),
            until=str(r.get("until") or "goal"),
        )

    @property
    def label(self) -> str:
        """Short, for tables: ``fgm``, ``point``, ``none+k4/paper``, ``fgm/paper@line``."""
        name = "point" if self.avoidance == "none" and not self.solid else self.avoidance
        if self.goal_pairs != 1:
            name += f"+k{self.goal_pairs}"
        if self.rule != "slots":
            name += f"/{self.rule}"
        if self.until != "goal":
            name += f"@{self.until}"
        return name

    @property
    def title(self) -> str:
        """Long, for plot legends."""
        if self.avoidance != "none":
            name = self.avoidance
        else:
            name = "none (solid discs)" if self.solid else "none (point robots)"
        if self.goal_pairs != 1:
            name += f", goal pairs {self.goal_pairs}"
        if self.rule != "paper":  # the figures are the paper's: its rule goes unsaid
            name += f", rule {self.rule}"
        if self.until != "goal":
            name += f", until {self.until}"
        return name

    @classmethod
    def parse(cls, label: str) -> Mode:
        """The mode a ``label`` names; ValueError saying what part it could not read."""
        rest, _, until = label.partition("@")
        rest, _, rule = rest.partition("/")
        name, plus, pairs = rest.partition("+k")
        avoidance, solid = ("none", False) if name == "point" else (name, True)
        if avoidance not in FILTERS:
            raise ValueError(f"unknown avoidance {name!r} in mode {label!r}")
        if plus and not (pairs.isdigit() and int(pairs) >= 1):
            raise ValueError(f"goal pairs {pairs!r} in mode {label!r} is not a whole number >= 1")
        if rule and rule not in RULES:
            raise ValueError(f"unknown rule {rule!r} in mode {label!r}")
        if until and until not in UNTIL:
            raise ValueError(f"unknown stop criterion {until!r} in mode {label!r}")
        mode = cls(avoidance, solid, int(pairs) if plus else 1, rule or "slots", until or "goal")
        if mode.label != label:  # e.g. "fgm+k1" or "fgm/slots": not how a mode is written
            raise ValueError(f"mode {label!r} is written {mode.label!r}")
        return mode
