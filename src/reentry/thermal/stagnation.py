"""Stagnation-point convective heating.

Sutton & Graves (NASA TR R-376, 1971): q = k sqrt(ρ / R_n) V³ [W/m²], with k = 1.7415e-4 kg^0.5/m for
Earth air (the aerothermal issue's constant), cold wall.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reentry.constants import SUTTON_GRAVES_EARTH
from reentry.thermal.equilibrium_air import air_state, equilibrium_normal_shock


@dataclass(frozen=True)
class SuttonGraves:
    """Heating model ``model(state) -> q [W/m²]`` for a nose radius [m] (``state`` has density, speed)."""

    nose_radius: float
    k: float = SUTTON_GRAVES_EARTH

    def __post_init__(self) -> None:
        if not (np.isfinite(self.nose_radius) and self.nose_radius > 0):
            raise ValueError(f"nose radius must be positive, got {self.nose_radius}")

    def __call__(self, state) -> np.ndarray:
        return self.k * np.sqrt(np.asarray(state.density) / self.nose_radius) * np.asarray(state.speed) ** 3


@dataclass(frozen=True)
class FayRiddellResult:
    """Stagnation-point heat flux [W/m²] and the edge state it used: edge pressure [Pa], temperature [K],
    total enthalpy [J/kg], velocity gradient du_e/dx [1/s]."""

    heat_flux: np.ndarray
    edge_pressure: np.ndarray
    edge_temperature: np.ndarray
    total_enthalpy: np.ndarray
    velocity_gradient: np.ndarray


def fay_riddell(
    pressure,
    temperature,
    speed,
    nose_radius: float,
    wall_temperature=300.0,
    lewis: float = 1.4,
    prandtl: float = 0.71,
) -> FayRiddellResult:
    """Fay & Riddell (J. Aeronaut. Sci. 25, 1958, eq. 61 with its correlation of the equilibrium boundary
    layer) for an axisymmetric stagnation point:

        q = 0.763 Pr^-0.6 (ρ_w μ_w)^0.1 (ρ_e μ_e)^0.4 (h_0 − h_w) sqrt(du_e/dx) [1 + (Le^0.52 − 1) h_D/h_0]

    with the edge state from an equilibrium-air normal shock (``equilibrium_air``), the Newtonian velocity
    gradient du_e/dx = sqrt(2 (p_e − p∞)/ρ_e) / R_n, h_D the chemical (dissociation) enthalpy at the edge,
    the wall in equilibrium at T_w and p_e. Freestream pressure [Pa], temperature [K], speed [m/s] and
    wall temperature broadcast; valid while the edge stays below about 9,000 K (no ionization)."""
    if not (np.isfinite(nose_radius) and nose_radius > 0):
        raise ValueError(f"nose radius must be positive, got {nose_radius}")
    p, t, v, tw = np.broadcast_arrays(
        *(np.asarray(a, float) for a in (pressure, temperature, speed, wall_temperature))
    )
    shock = equilibrium_normal_shock(p, t, v)
    edge = shock.stagnation
    wall = air_state(edge.pressure, tw)
    h0 = edge.enthalpy
    due_dx = np.sqrt(2.0 * np.maximum(edge.pressure - p, 0.0) / edge.density) / nose_radius
    q = (
        0.763
        * prandtl**-0.6
        * (wall.density * wall.viscosity) ** 0.1
        * (edge.density * edge.viscosity) ** 0.4
        * (h0 - wall.enthalpy)
        * np.sqrt(due_dx)
        * (1.0 + (lewis**0.52 - 1.0) * edge.chemical_enthalpy / h0)
    )
    return FayRiddellResult(q, edge.pressure, edge.temperature, h0, due_dx)
