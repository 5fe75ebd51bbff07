"""Case files (TOML) parsed into validated, immutable objects.

The core never parses files: the CLI and the study runners call :func:`load_case`, which validates a
file once and returns a :class:`CaseFile`; the builders of the job layer (:mod:`reentry.cases.build`)
turn its parts into physics objects.
"""

from reentry.config.errors import CaseFileError
from reentry.config.loader import load_case, parse_case, validation_error
from reentry.config.plausibility import plausibility_warnings
from reentry.config.schema import (
    FAMILIES,
    AeroSpec,
    AtmosphereSpec,
    CaseFile,
    EntrySpec,
    GridSpec,
    MissionSpec,
    PlanetSpec,
    StudySpec,
    VehicleSpec,
)

__all__ = [
    "FAMILIES",
    "AeroSpec",
    "AtmosphereSpec",
    "CaseFile",
    "CaseFileError",
    "EntrySpec",
    "GridSpec",
    "MissionSpec",
    "PlanetSpec",
    "StudySpec",
    "VehicleSpec",
    "load_case",
    "parse_case",
    "plausibility_warnings",
    "validation_error",
]
