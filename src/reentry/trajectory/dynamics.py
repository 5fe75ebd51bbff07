"""One definition per equation set behind the :class:`Dynamics` protocol, used by :func:`.simulate`,
Monte Carlo (:mod:`.montecarlo`), the compiled path (:mod:`.fast`, checked against it by a test) and,
later, collocation.

A dynamics object names its states, gives the right-hand side for given specific forces and attitude
(in the array-namespace style of :mod:`.eom`: pass ``xp=casadi`` and a list of symbols to transcribe it),
and maps its state vector to altitude, speed and the spherical view a guidance law sees. Implemented:
:class:`SphericalRotating` (3DoF point mass, spherical rotating planet) and :class:`Planar` (002's
vertical plane). A 6DoF set adds attitude and body rates to ``state_names`` and takes moments through
the same ``derivatives`` signature (its forces object then carries them).
"""

from __future__ import annotations

from dataclasses import dataclass
from types import ModuleType
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from reentry.planet import Planet
from reentry.trajectory.eom import (
    PLANAR_STATE_NAMES,
    STATE_NAMES,
    Forces,
    gravity_components,
    planar_derivatives,
    spherical_derivatives,
)
from reentry.trajectory.state import EntryState

FloatArray = NDArray[np.float64]


@runtime_checkable
class Dynamics(Protocol):
    """An equation set: ``state_names``; ``derivatives(y, forces, alpha, bank, xp)`` → tuple of dy/dt
    rows (y a sequence of state rows, arrays over a batch or symbols); accessors on numpy states of
    shape (k, n) or (k,)."""

    state_names: tuple[str, ...]

    def derivatives(self, y, forces: Forces, alpha, bank, xp: ModuleType = np) -> tuple: ...

    def altitude(self, y): ...

    def speed(self, y): ...

    def spherical(self, y) -> tuple:
        """(radius, longitude, latitude, speed, flight_path_angle, heading, mass)."""
        ...

    def initial(self, entry: EntryState, mass: float) -> FloatArray: ...


def rhs(dynamics: Dynamics, y: FloatArray, forces: Forces, alpha, bank) -> FloatArray:
    """dy/dt as one numpy array of the shape of ``y``."""
    d = dynamics.derivatives(y, forces, alpha, bank, np)
    try:
        return np.stack(d)
    except ValueError:  # a row that is a scalar (e.g. no mass flow): broadcast to the batch
        return np.stack(np.broadcast_arrays(*d))


@dataclass(frozen=True)
class SphericalRotating:
    """3DoF point mass over a spherical planet turning at ``omega`` [rad/s], point-mass or J2 gravity
    (``j2`` = 0 for point mass): :func:`.eom.spherical_derivatives`. State (r, λ, φ, V, γ, ψ, m)."""

    mu: float
    radius: float
    j2: float = 0.0
    omega: float = 0.0
    state_names: tuple[str, ...] = STATE_NAMES

    @classmethod
    def of(cls, planet: Planet, gravity: str = "point_mass", rotation: bool = True) -> SphericalRotating:
        if gravity not in ("point_mass", "j2"):
            raise ValueError(f"gravity model must be 'point_mass' or 'j2', got {gravity!r}")
        j2 = planet.j2 if gravity == "j2" else 0.0
        return cls(planet.mu, planet.radius, j2, planet.rotation_rate if rotation else 0.0)

    def gravity(self, r, lat, xp: ModuleType = np):
        """(inward radial, northward) gravity [m/s^2]."""
        return gravity_components(self.mu, self.radius, self.j2, r, lat, xp)

    def derivatives(self, y, forces: Forces, alpha, bank, xp: ModuleType = np) -> tuple:
        g_r, g_n = self.gravity(y[0], y[2], xp)
        return spherical_derivatives(y, forces, alpha, bank, g_r, g_n, self.omega, xp)

    def altitude(self, y):
        return y[0] - self.radius

    def speed(self, y):
        return y[3]

    def spherical(self, y) -> tuple:
        return tuple(y[i] for i in range(7))

    def initial(self, entry: EntryState, mass: float) -> FloatArray:
        e = entry
        return np.array(
            [self.radius + e.altitude, e.longitude, e.latitude, e.speed, e.flight_path_angle, e.heading, mass]
        )


@dataclass(frozen=True)
class Planar:
    """002 eq. (3): non-rotating vertical plane over a spherical planet, state (x, h, V, γ, m); seen as
    a spherical state along the equator heading east (λ = x / R)."""

    mu: float
    radius: float
    state_names: tuple[str, ...] = PLANAR_STATE_NAMES

    @classmethod
    def of(cls, planet: Planet) -> Planar:
        return cls(planet.mu, planet.radius)

    def derivatives(self, y, forces: Forces, alpha, bank, xp: ModuleType = np) -> tuple:
        return planar_derivatives(y, forces, self.mu, self.radius, xp)

    def altitude(self, y):
        return y[1]

    def speed(self, y):
        return y[2]

    def spherical(self, y) -> tuple:
        x, h, v, gam, m = (y[i] for i in range(5))
        zero = np.zeros_like(np.asarray(h, float))
        return self.radius + h, x / self.radius, zero, v, gam, zero + np.pi / 2, m

    def initial(self, entry: EntryState, mass: float) -> FloatArray:
        return np.array([0.0, entry.altitude, entry.speed, entry.flight_path_angle, mass])


def dynamics_for(planet: Planet, gravity: str = "point_mass", rotation: bool = True, planar: bool = False):
    """The equation set of the simulation options."""
    return Planar.of(planet) if planar else SphericalRotating.of(planet, gravity, rotation)
