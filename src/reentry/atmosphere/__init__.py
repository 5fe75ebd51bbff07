"""Atmosphere models behind one interface: ``atmosphere(altitude) -> AtmosphereState``."""

from reentry.atmosphere.base import (
    Atmosphere,
    AtmosphereState,
    PerturbedAtmosphere,
    TabulatedMultiplier,
    sutherland_viscosity,
)
from reentry.atmosphere.simple import ExponentialAtmosphere, TabulatedAtmosphere
from reentry.atmosphere.us76 import US76, US76_ATMOSPHERE, SpeciesDensities, geopotential_height

__all__ = [
    "US76",
    "US76_ATMOSPHERE",
    "Atmosphere",
    "AtmosphereState",
    "ExponentialAtmosphere",
    "PerturbedAtmosphere",
    "SpeciesDensities",
    "TabulatedAtmosphere",
    "TabulatedMultiplier",
    "geopotential_height",
    "sutherland_viscosity",
]
