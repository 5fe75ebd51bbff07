"""The project's error types (layer 0): what a user can cause, named so that the edge can tell it from a
bug.

Core layers raise :class:`InputError` (or a subclass) for a value a caller gave that cannot be used —
an out-of-range parameter, a degenerate mesh, NaN — with a one-line message naming the value. The job
layer translates these into :class:`reentry.config.CaseFileError` with the case file's key path; the CLI
catches only :class:`ReentryError` (exit status 2) and lets anything else surface as the bug it is.
"""

from __future__ import annotations


class ReentryError(Exception):
    """Base of every error a user can cause."""


class InputError(ReentryError, ValueError):
    """A value given to the core that cannot be used. ``name`` is the parameter (``""`` if none)."""

    def __init__(self, name: str, message: str) -> None:
        self.name = name
        self.message = message
        super().__init__(f"{name}: {message}" if name else message)


class MeshError(InputError):
    """A mesh that cannot be used: open, inverted, degenerate, or not readable."""

    def __init__(self, message: str, name: str = "") -> None:
        super().__init__(name, message)


class ParameterError(InputError):
    """A model or vehicle-family parameter outside its range or of the wrong type."""
