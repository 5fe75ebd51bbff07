"""Point-mass (3DoF) equations of motion, written once, vectorized over a batch of trajectories.

Spherical rotating planet, geocentric spherical coordinates (Vinh, Busemann & Culp, *Hypersonic and
Planetary Entry Flight Mechanics*, 1980, eqs. 2.4–2.6, in the form of Lu, *J. Guid. Control Dyn.* 37, 2014,
with heading ψ clockwise from north): state y = (r, λ, φ, V, γ, ψ, m), V atmosphere-relative (the
atmosphere turns with the planet),

    ṙ = V sin γ,   λ̇ = V cos γ sin ψ / (r cos φ),   φ̇ = V cos γ cos ψ / r
    V̇ = (T cos α − D)/m + g·V̂ + Ω² r cos φ (sin γ cos φ − cos γ sin φ cos ψ)
    V γ̇ = (L + T sin α) cos σ / m + g·û_γ + V² cos γ / r + 2 Ω V cos φ sin ψ
          + Ω² r cos φ (cos γ cos φ + sin γ cos ψ sin φ)
    V cos γ ψ̇ = (L + T sin α) sin σ / m + g·ĥ + V² cos² γ sin ψ tan φ / r
          − 2 Ω V cos γ (tan γ cos ψ cos φ − sin φ) + Ω² r sin ψ sin φ cos φ
    ṁ = −throttle T / (g0 Isp)

with g = −g_r r̂ + g_n n̂ from the point-mass or J2 model (g·V̂ = −g_r sin γ + g_n cos γ cos ψ,
g·û_γ = −g_r cos γ − g_n sin γ cos ψ, g·ĥ = −g_n sin ψ). Side force C_S acts along ĥ rotated by σ.

Planar formulation of 002 eq. (3) (non-rotating, vertical plane): ẋ = V cos γ, ḣ = V sin γ,
V̇ = −D/m − g_a sin γ, γ̇ = (L/m − g_a cos γ)/V with g_a = μ/(R+h)² − (V cos γ)²/(R+h).

The equations are written in an array-namespace style: every function takes ``xp``, a module with
``sin``, ``cos``, ``tan`` and ``sqrt`` (``numpy``, ``math``, or ``casadi`` for a symbolic transcription),
uses only arithmetic otherwise, and returns a tuple of derivatives that the caller stacks
(``numpy.stack``, ``casadi.vertcat``). The compiled path (:mod:`.fast`) keeps a numba copy that a test
checks against these on random states.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import ModuleType
from typing import Any

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
STATE_NAMES = ("radius", "longitude", "latitude", "speed", "flight_path_angle", "heading", "mass")
PLANAR_STATE_NAMES = ("downrange", "altitude", "speed", "flight_path_angle", "mass")


@dataclass(frozen=True)
class Forces:
    """Specific forces [m/s^2] (lift, drag, side, thrust) and mass flow [kg/s], arrays over the batch
    (or symbols)."""

    lift: Any
    drag: Any
    side: Any
    thrust: Any
    mass_flow: Any


def gravity_components(mu: float, planet_radius: float, j2: float, r, lat, xp: ModuleType = np):
    """(g_r, g_n): inward radial and northward gravity [m/s^2] of the point-mass (j2 = 0) or J2 field,
    g_r = μ/r² [1 − 1.5 J2 (R/r)² (3 sin² φ − 1)], g_n = −3 μ/r² J2 (R/r)² sin φ cos φ."""
    g = mu / (r * r)
    if j2 == 0.0:
        return g + 0.0 * lat, 0.0 * lat + 0.0 * r
    k = j2 * (planet_radius / r) ** 2
    s = xp.sin(lat)
    return g * (1.0 - 1.5 * k * (3.0 * s * s - 1.0)), -3.0 * g * k * s * xp.cos(lat)


def spherical_derivatives(y, forces: Forces, alpha, bank, g_r, g_n, omega: float, xp: ModuleType = np):
    """The seven derivatives (tuple) of the module docstring's equations; ``y`` a sequence of the seven
    state rows, g_r the inward radial gravity [m/s^2]."""
    r, _, lat, v, gam, psi, _ = (y[i] for i in range(7))
    sg, cg = xp.sin(gam), xp.cos(gam)
    sp, cp = xp.sin(psi), xp.cos(psi)
    sl, cl = xp.sin(lat), xp.cos(lat)
    sb, cb = xp.sin(bank), xp.cos(bank)
    lift_t = forces.lift + forces.thrust * xp.sin(alpha)
    side = forces.side
    w2 = omega * omega
    dr = v * sg
    dlon = v * cg * sp / (r * cl)
    dlat = v * cg * cp / r
    dv = forces.thrust * xp.cos(alpha) - forces.drag + (-g_r * sg + g_n * cg * cp)
    dv = dv + w2 * r * cl * (sg * cl - cg * sl * cp)
    vg = lift_t * cb - side * sb + (-g_r * cg - g_n * sg * cp) + v * v * cg / r + 2.0 * omega * v * cl * sp
    vg = vg + w2 * r * cl * (cg * cl + sg * cp * sl)
    vcp = lift_t * sb + side * cb - g_n * sp + v * v * cg * cg * sp * xp.tan(lat) / r
    vcp = vcp - 2.0 * omega * v * cg * (xp.tan(gam) * cp * cl - sl) + w2 * r * sp * sl * cl
    return dr, dlon, dlat, dv, vg / v, vcp / (v * cg), -forces.mass_flow


def planar_derivatives(y, forces: Forces, mu: float, radius: float, xp: ModuleType = np):
    """002 eq. (3): the five derivatives (tuple) of y = (x, h, V, γ, m)."""
    _, h, v, gam, _ = (y[i] for i in range(5))
    r = radius + h
    sg, cg = xp.sin(gam), xp.cos(gam)
    ga = mu / (r * r) - (v * cg) ** 2 / r
    return v * cg, v * sg, -forces.drag - ga * sg, (forces.lift - ga * cg) / v, -forces.mass_flow


def spherical_rhs(y: FloatArray, forces: Forces, alpha, bank, g_r, g_n, omega: float) -> FloatArray:
    """dy/dt for states y of shape (7, n), numpy; g_r the inward radial gravity."""
    return np.stack(np.broadcast_arrays(*spherical_derivatives(y, forces, alpha, bank, g_r, g_n, omega)))


def planar_rhs(y: FloatArray, forces: Forces, mu: float, radius: float) -> FloatArray:
    """002 eq. (3): y = (x, h, V, γ, m), shape (5, n), numpy."""
    return np.stack(np.broadcast_arrays(*planar_derivatives(y, forces, mu, radius)))
