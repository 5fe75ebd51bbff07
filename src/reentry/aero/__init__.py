"""Aerodynamics: local-surface-inclination pressure methods, skin friction, forces and moments,
aerodynamic databases, trim and stability.

The names below load their modules on first use (PEP 562), so that ``reentry.aero.names`` — the
registry of method names the command line and the case-file schema validate against — can be read
without importing numpy and scipy.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "AeroCoefficients": "reentry.aero.coefficients",
    "FlightConditions": "reentry.aero.coefficients",
    "inclination_coefficients": "reentry.aero.inclination",
    "pressure_coefficients": "reentry.aero.inclination",
    "FrictionModel": "reentry.aero.model",
    "PressureModel": "reentry.aero.model",
    "SurfaceMethods": "reentry.aero.model",
    "sim_preset": "reentry.aero.model",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name not in _EXPORTS:
        raise AttributeError(f"module 'reentry.aero' has no attribute {name!r}")
    return getattr(importlib.import_module(_EXPORTS[name]), name)
