"""The plain data of a flight: the entry state, what guidance sees (:class:`FlightState`) and what it
commands (:class:`Controls`). SI units, radians."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class EntryState:
    """Initial state at the entry interface, SI units and radians.

    altitude [m], speed [m/s] (planet-relative), flight_path_angle [rad], heading [rad] from north
    clockwise, latitude [rad] (geocentric), longitude [rad].
    """

    altitude: float
    speed: float
    flight_path_angle: float
    heading: float
    latitude: float
    longitude: float


@dataclass(frozen=True)
class Controls:
    """Guidance output: α, bank σ [rad] (σ > 0 banks the lift to the right), throttle in [0, 1], and
    control deflections by name.

    ``deflections`` are keyed by the aerodynamic database's control axes, which are vehicle-family
    parameters: a name ending in ``_deg`` (``elevon_deg``, ``front_fin_deg``) is in degrees, as its name
    says and as the database tabulates it; any other name is in radians, except the dimensionless flag
    ``trimmed`` set by trim guidance (1 trimmed, 0 not)."""

    alpha: float | FloatArray
    bank: float | FloatArray = 0.0
    throttle: float | FloatArray = 0.0
    deflections: Mapping[str, float | FloatArray] = field(default_factory=dict)


@dataclass(frozen=True)
class FlightState:
    """What a guidance law sees (arrays over the batch, or floats): time [s], the spherical state
    (radius [m], longitude, latitude, speed [m/s], flight-path angle, heading [rad], mass [kg]) and air
    data (altitude [m], density [kg/m³], Mach, dynamic pressure [Pa])."""

    time: float
    radius: FloatArray
    longitude: FloatArray
    latitude: FloatArray
    speed: FloatArray
    flight_path_angle: FloatArray
    heading: FloatArray
    mass: FloatArray
    altitude: FloatArray
    density: FloatArray
    mach: FloatArray
    dynamic_pressure: FloatArray
