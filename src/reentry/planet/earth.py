"""Earth constants and gravity models (point mass, point mass + J2).

Constants: WGS 84 (NIMA TR8350.2, 3rd ed., Tables 3.1–3.2): GM = 3.986004418e14 m^3/s^2,
a = 6378137 m, omega = 7.292115e-5 rad/s; J2 = -C20 sqrt(5) with the EGM96 normalized
C20 = -4.84165371736e-4, giving J2 = 1.08262668e-3; g0 = 9.80665 m/s^2 (standard gravity).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry import constants as c

FloatArray = NDArray[np.float64]
GravityModel = Literal["point_mass", "j2"]


@dataclass(frozen=True)
class Planet:
    """A rotating, spherical-or-J2 planet.

    mu : gravitational parameter [m^3/s^2]
    radius : equatorial radius, also the reference sphere radius for altitude [m]
    j2 : second zonal harmonic (0 for a point mass)
    rotation_rate : sidereal rotation rate [rad/s]
    g0 : standard gravity used for load factors and Isp [m/s^2]
    """

    name: str
    mu: float
    radius: float
    j2: float
    rotation_rate: float
    g0: float = c.G0

    def __post_init__(self) -> None:
        for key in ("mu", "radius", "g0"):
            v = getattr(self, key)
            if not (np.isfinite(v) and v > 0.0):
                raise ValueError(f"planet {self.name}: {key} must be positive, got {v}")
        if not (np.isfinite(self.j2) and np.isfinite(self.rotation_rate)):
            raise ValueError(f"planet {self.name}: j2 and rotation_rate must be finite")

    def surface_gravity(self) -> float:
        """Point-mass gravity at the reference radius, mu / R^2 [m/s^2]."""
        return self.mu / self.radius**2

    def circular_speed(self, altitude: ArrayLike) -> FloatArray:
        """Circular orbital speed sqrt(mu / r) at an altitude above the reference sphere [m/s]."""
        return np.sqrt(self.mu / (self.radius + np.asarray(altitude, dtype=float)))

    def non_rotating(self) -> Planet:
        """The same planet with rotation switched off (as 000 assumes)."""
        return Planet(self.name, self.mu, self.radius, self.j2, 0.0, self.g0)


EARTH = Planet(
    name="Earth", mu=3.986004418e14, radius=6_378_137.0, j2=1.08262668e-3, rotation_rate=7.292115e-5
)
#: Earth without J2 (spherical gravity), still rotating.
EARTH_SPHERICAL = Planet(
    name="Earth (spherical)", mu=EARTH.mu, radius=EARTH.radius, j2=0.0, rotation_rate=EARTH.rotation_rate
)


def gravity_spherical(
    planet: Planet, radius: ArrayLike, latitude: ArrayLike, model: GravityModel = "j2"
) -> tuple[FloatArray, FloatArray]:
    """Gravity in local spherical components: (g_r, g_north) [m/s^2], g_r < 0 pointing inward.

    Potential V = mu/r [1 - J2 (R/r)^2 P2(sin phi)], g = grad V (geocentric latitude phi):
    g_r = -mu/r^2 [1 - 1.5 J2 (R/r)^2 (3 sin^2 phi - 1)],  g_north = -3 mu J2 R^2 sin phi cos phi / r^4.
    """
    r = np.asarray(radius, dtype=float)
    lat = np.asarray(latitude, dtype=float)
    if np.any(r <= 0.0) or not np.all(np.isfinite(r)):
        raise ValueError("gravity: radius must be finite and positive")
    g0 = planet.mu / r**2
    if model == "point_mass" or planet.j2 == 0.0:
        return -g0, np.zeros(np.broadcast(r, lat).shape)
    if model != "j2":
        raise ValueError(f"gravity model must be 'point_mass' or 'j2', got {model!r}")
    k = planet.j2 * (planet.radius / r) ** 2
    s = np.sin(lat)
    g_r = -g0 * (1.0 - 1.5 * k * (3.0 * s**2 - 1.0))
    g_n = -3.0 * g0 * k * s * np.cos(lat)
    return g_r, g_n


def glide_gravity(
    mu: float,
    radius: ArrayLike,
    speed: ArrayLike,
    latitude: ArrayLike = 0.0,
    heading: ArrayLike = 0.0,
    rotation_rate: float = 0.0,
) -> FloatArray:
    """Net downward acceleration a horizontal glide at planet-relative ``speed`` must hold with lift
    [m/s^2]: the radial balance of the rotating-planet equations of motion at γ = 0 (the V γ̇ equation of
    :mod:`reentry.trajectory.eom`),

        g_eff = mu/r² − V²/r − 2 Ω V cos φ sin ψ − Ω² r cos² φ,

    ψ the heading clockwise from north: flying east (sin ψ > 0) the Coriolis term and the centrifugal
    term of the turning atmosphere relieve the lift needed — the relief an eastward entry gets from the
    planet's rotation. With Ω = 0 it is the non-rotating mu/r² − V²/r."""
    r = np.asarray(radius, dtype=float)
    v = np.asarray(speed, dtype=float)
    cos_lat = np.cos(np.asarray(latitude, dtype=float))
    coriolis = 2.0 * rotation_rate * v * cos_lat * np.sin(np.asarray(heading, dtype=float))
    return mu / r**2 - v**2 / r - coriolis - rotation_rate**2 * r * cos_lat**2


def gravity_ecef(planet: Planet, position: ArrayLike, model: GravityModel = "j2") -> FloatArray:
    """Gravity vector in ECEF (or any planet-centred frame with z on the spin axis) [m/s^2].

    position : shape (..., 3) [m]. Same potential as :func:`gravity_spherical`, Cartesian form:
    g = -mu r/|r|^3 - 1.5 J2 mu R^2/|r|^5 [x(1-5z^2/r^2), y(1-5z^2/r^2), z(3-5z^2/r^2)].
    """
    p = np.asarray(position, dtype=float)
    r2 = np.sum(p**2, axis=-1, keepdims=True)
    r = np.sqrt(r2)
    g = -planet.mu * p / (r2 * r)
    if model == "point_mass" or planet.j2 == 0.0:
        return g
    z2 = p[..., 2:3] ** 2 / r2
    k = -1.5 * planet.j2 * planet.mu * planet.radius**2 / (r2 * r2 * r)
    factor = np.concatenate([1.0 - 5.0 * z2, 1.0 - 5.0 * z2, 3.0 - 5.0 * z2], axis=-1)
    return g + k * p * factor
