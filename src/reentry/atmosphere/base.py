"""The atmosphere interface shared by every model.

Every later module takes "an atmosphere": any object callable as ``atmosphere(altitude)`` that returns an
:class:`AtmosphereState`, and that states its valid altitude range. Models here: the U.S. Standard
Atmosphere 1976 (:mod:`.us76`), an exponential atmosphere and a tabulated atmosphere (:mod:`.simple`),
and :class:`PerturbedAtmosphere`, a density-multiplier wrapper for Monte Carlo dispersions.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry import constants as c
from reentry.errors import InputError

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class AtmosphereState:
    """Thermodynamic and transport state of the air at a set of altitudes.

    Every field has the shape of the altitude passed in (0-d for a scalar).

    altitude : geometric altitude [m]
    temperature : kinetic temperature [K]
    pressure : [Pa]
    density : [kg/m^3]
    speed_of_sound : sqrt(gamma R T / M) [m/s]
    viscosity : dynamic viscosity by Sutherland's law [Pa s]
    molar_mass : mean molar mass [kg/mol]
    number_density : [1/m^3]
    mean_free_path : [m]
    """

    altitude: FloatArray
    temperature: FloatArray
    pressure: FloatArray
    density: FloatArray
    speed_of_sound: FloatArray
    viscosity: FloatArray
    molar_mass: FloatArray
    number_density: FloatArray
    mean_free_path: FloatArray

    #: field names in a fixed order, for tables and files
    FIELDS = (
        "altitude",
        "temperature",
        "pressure",
        "density",
        "speed_of_sound",
        "viscosity",
        "molar_mass",
        "number_density",
        "mean_free_path",
    )

    def kinematic_viscosity(self) -> FloatArray:
        """nu = mu / rho [m^2/s]."""
        return self.viscosity / self.density


@runtime_checkable
class Atmosphere(Protocol):
    """Anything that maps geometric altitude [m] to an :class:`AtmosphereState`."""

    @property
    def altitude_range(self) -> tuple[float, float]:
        """Valid geometric altitude range (min, max) [m]."""
        ...

    def __call__(self, altitude: ArrayLike, *, clamp: bool = False) -> AtmosphereState: ...


def checked_altitude(altitude: ArrayLike, bounds: tuple[float, float], model: str, clamp: bool) -> FloatArray:
    """Return ``altitude`` as a float array, refusing NaN and values outside ``bounds``.

    With ``clamp=True`` out-of-range values are clamped into ``bounds`` (NaN is still refused).
    """
    z = np.asarray(altitude, dtype=float)
    lo, hi = bounds
    if z.size == 0:
        return z
    if not np.all(np.isfinite(z)):
        bad = z[~np.isfinite(z)].flat[0]
        raise InputError(
            "", f"altitude {bad} is not a finite number; {model} is valid from {lo:g} m to {hi:g} m"
        )
    if clamp:
        return np.clip(z, lo, hi)
    outside = (z < lo) | (z > hi)
    if np.any(outside):
        bad = float(z[outside].flat[0])
        raise InputError(
            "",
            f"altitude {bad:g} m ({bad / 1000.0:g} km) is outside the valid range of {model}: "
            f"{lo:g} m to {hi:g} m ({lo / 1000.0:g} to {hi / 1000.0:g} km)",
        )
    return z


def sutherland_viscosity(temperature: ArrayLike) -> FloatArray:
    """Dynamic viscosity of air [Pa s] by Sutherland's law, US76 eq. (51).

    mu = beta T^1.5 / (T + S), beta = 1.458e-6 kg/(s m K^0.5), S = 110.4 K. The standard tabulates it
    only below 86 km; above, it is the same law extrapolated (composition effects are ignored).
    """
    t = np.asarray(temperature, dtype=float)
    return c.SUTHERLAND_BETA * t**1.5 / (t + c.SUTHERLAND_S)


def state_from_thermo(
    altitude: FloatArray,
    temperature: FloatArray,
    pressure: FloatArray,
    molar_mass: FloatArray,
    gamma: float = c.US76_GAMMA,
    density: FloatArray | None = None,
) -> AtmosphereState:
    """Complete an :class:`AtmosphereState` from T, p and M with the US76 relations.

    rho = p M / (R* T) unless given; n = N_A p / (R* T) (eq. 17); a = sqrt(gamma R* T / M) (eq. 50);
    mean free path L = 1 / (sqrt(2) pi sigma^2 n) (eq. 21); Sutherland viscosity.
    """
    t = np.asarray(temperature, dtype=float)
    p = np.asarray(pressure, dtype=float)
    m = np.broadcast_to(np.asarray(molar_mass, dtype=float), t.shape)
    rho = p * m / (c.US76_GAS_CONSTANT * t) if density is None else np.asarray(density, dtype=float)
    n = c.US76_AVOGADRO * p / (c.US76_GAS_CONSTANT * t)
    return AtmosphereState(
        altitude=np.asarray(altitude, dtype=float),
        temperature=t,
        pressure=p,
        density=rho,
        speed_of_sound=np.sqrt(gamma * c.US76_GAS_CONSTANT * t / m),
        viscosity=sutherland_viscosity(t),
        molar_mass=np.array(m, dtype=float),
        number_density=n,
        mean_free_path=1.0 / (np.sqrt(2.0) * np.pi * c.US76_COLLISION_DIAMETER**2 * n),
    )


@dataclass(frozen=True)
class PerturbedAtmosphere:
    """A base atmosphere with density scaled by a multiplier profile, for Monte Carlo dispersions.

    ``multiplier(altitude) -> factor`` (vectorized, factor > 0). Temperature, molar mass and so speed of
    sound are kept; pressure and number density scale with density (the ideal-gas law still holds) and
    the mean free path scales inversely.
    """

    base: Atmosphere
    multiplier: Callable[[FloatArray], ArrayLike]

    @property
    def altitude_range(self) -> tuple[float, float]:
        return self.base.altitude_range

    def __call__(self, altitude: ArrayLike, *, clamp: bool = False) -> AtmosphereState:
        s = self.base(altitude, clamp=clamp)
        f = np.broadcast_to(np.asarray(self.multiplier(s.altitude), dtype=float), s.altitude.shape)
        if not np.all(np.isfinite(f)) or np.any(f <= 0.0):
            raise InputError("", "density multiplier must be finite and positive at every altitude")
        return AtmosphereState(
            altitude=s.altitude,
            temperature=s.temperature,
            pressure=s.pressure * f,
            density=s.density * f,
            speed_of_sound=s.speed_of_sound,
            viscosity=s.viscosity,
            molar_mass=s.molar_mass,
            number_density=s.number_density * f,
            mean_free_path=s.mean_free_path / f,
        )


@dataclass(frozen=True)
class TabulatedMultiplier:
    """A density-multiplier profile linear in altitude between points, constant beyond the ends."""

    altitude: FloatArray
    factor: FloatArray

    def __post_init__(self) -> None:
        z = np.asarray(self.altitude, dtype=float)
        f = np.asarray(self.factor, dtype=float)
        if z.ndim != 1 or z.shape != f.shape or z.size < 1:
            raise InputError("", "multiplier profile needs 1-D altitude and factor arrays of equal length")
        if not (np.all(np.isfinite(z)) and np.all(np.isfinite(f))):
            raise InputError("", "multiplier profile contains NaN or inf")
        if np.any(np.diff(z) <= 0.0):
            raise InputError("", "multiplier profile altitudes must be strictly increasing")
        if np.any(f <= 0.0):
            raise InputError("", "multiplier profile factors must be positive")
        object.__setattr__(self, "altitude", z)
        object.__setattr__(self, "factor", f)

    def __call__(self, altitude: FloatArray) -> FloatArray:
        return np.interp(altitude, self.altitude, self.factor)
