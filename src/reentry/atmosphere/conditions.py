"""Free-stream flight conditions at one point of an entry: density, dynamic pressure, Mach, Reynolds and
Knudsen numbers on a reference length, gravity and circular speed, and the altitudes where the flow
around that length leaves the free-molecular regime (Kn = 10) and becomes continuum (Kn = 0.01)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reentry.atmosphere.base import Atmosphere
from reentry.planet import Planet, gravity_spherical

#: Knudsen numbers bounding the transitional regime (free-molecular above, continuum below)
FREE_MOLECULAR_KN = 10.0
CONTINUUM_KN = 0.01


@dataclass(frozen=True)
class EntryConditions:
    """Flight conditions at the entry interface (SI; names carry the units for the JSON summary)."""

    altitude_m: float
    speed_m_s: float
    density_kg_m3: float
    temperature_K: float
    dynamic_pressure_Pa: float
    mach: float
    unit_reynolds_1_m: float
    reference_length_m: float
    reynolds: float
    knudsen: float
    gravity_m_s2: float
    circular_speed_m_s: float
    speed_over_circular: float
    free_molecular_above_altitude_m: float
    continuum_below_altitude_m: float


def knudsen_crossing(z: np.ndarray, kn: np.ndarray, level: float) -> float:
    """Lowest altitude where Kn(z) (increasing with z) reaches ``level``; NaN if it never does."""
    above = np.nonzero(kn >= level)[0]
    if above.size == 0:
        return float("nan")
    i = above[0]
    if i == 0:
        return float(z[0])
    # log-linear between the bracketing samples
    f = (np.log(level) - np.log(kn[i - 1])) / (np.log(kn[i]) - np.log(kn[i - 1]))
    return float(z[i - 1] + f * (z[i] - z[i - 1]))


def entry_conditions(
    atmosphere: Atmosphere,
    planet: Planet,
    gravity_model: str,
    altitude: float,
    speed: float,
    latitude: float,
    reference_length: float,
    profile_altitude: np.ndarray,
) -> EntryConditions:
    """Conditions at ``altitude`` [m] and ``speed`` [m/s] (planet-relative) at ``latitude`` [rad], with the
    Knudsen-regime altitudes found on the ``profile_altitude`` grid [m]."""
    s = atmosphere(altitude)
    rho = float(s.density)
    g_r, _ = gravity_spherical(planet, planet.radius + altitude, latitude, gravity_model)
    vc = float(planet.circular_speed(altitude))
    re_unit = rho * speed / float(s.viscosity)
    kn = atmosphere(profile_altitude).mean_free_path / reference_length
    return EntryConditions(
        altitude_m=altitude,
        speed_m_s=speed,
        density_kg_m3=rho,
        temperature_K=float(s.temperature),
        dynamic_pressure_Pa=0.5 * rho * speed**2,
        mach=speed / float(s.speed_of_sound),
        unit_reynolds_1_m=re_unit,
        reference_length_m=reference_length,
        reynolds=re_unit * reference_length,
        knudsen=float(s.mean_free_path) / reference_length,
        gravity_m_s2=float(-g_r),
        circular_speed_m_s=vc,
        speed_over_circular=speed / vc,
        free_molecular_above_altitude_m=knudsen_crossing(profile_altitude, kn, FREE_MOLECULAR_KN),
        continuum_below_altitude_m=knudsen_crossing(profile_altitude, kn, CONTINUUM_KN),
    )
