"""The one error type a user sees for a bad input file."""

from __future__ import annotations

from reentry.errors import ReentryError


class CaseFileError(ReentryError, ValueError):
    """A case file that cannot be used: one line naming the file, the key path, the value and what was
    expected."""

    def __init__(self, source: str, key: str, message: str) -> None:
        self.source = source
        self.key = key
        self.message = message
        where = f"{source}: {key}" if key else source
        super().__init__(f"{where}: {message}")
