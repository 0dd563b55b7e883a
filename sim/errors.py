"""The one error type that bad input raises, so the CLI can print one line and exit 2."""

from __future__ import annotations


class ScenarioError(Exception):
    """A scenario that cannot be run; the message names the file and the key."""

    def __init__(self, source: str, message: str, key: str | None = None) -> None:
        self.source = source
        self.key = key
        self.detail = message
        where = f"{source}: {key}: " if key else f"{source}: "
        super().__init__(where + message)
