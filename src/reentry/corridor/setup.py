"""The corridor of a vehicle flying an α(V) schedule: its limits (003 §3), the heating coefficients of its
temperature points from the vehicle's nose radius, and 003's conduction-aware temperature boundary.

The glide boundary is that of the entry interface's latitude and heading on a rotating planet (003 §3
computes its envelope with the rotating-Earth model of its trajectory code).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from reentry.corridor.boundaries import Corridor, TemperatureLimit, corridor
from reentry.errors import ParameterError
from reentry.planet import Planet
from reentry.thermal.conduction import Stack, solve_conduction
from reentry.thermal.heating import laminar_plate_heat_flux, stagnation_heat_flux

FloatArray = NDArray[np.float64]

#: lowest speed of the corridor grid [m/s]
CORRIDOR_SPEED_MIN = 1500.0


@dataclass(frozen=True)
class CorridorLimits:
    """The limits that bound a corridor (``None``: not used). Temperatures [K] with the emissivity of the
    surface material at each point; the lower-surface point ``lower_surface_x`` [m] from the nose;
    ``hot_wall``: the (1 − h_w/h_0) factor at the limit temperature; ``conduction``: the stagnation
    boundary from the surface balance with conduction into ``nose_stack`` (003 §3), iterated
    ``conduction_passes`` times, starting at ``initial_temperature`` [K]."""

    max_load_factor: float | None = None
    max_dynamic_pressure: float | None = None
    stagnation_temperature: float | None = None
    stagnation_emissivity: float = 0.85
    lower_surface_temperature: float | None = None
    lower_surface_emissivity: float = 0.85
    lower_surface_x: float = 4.5
    hot_wall: bool = True
    conduction: bool = False
    nose_stack: Stack | None = None
    initial_temperature: float = 300.0
    conduction_scheme: str = "backward_euler"
    conduction_passes: int = 3


def conducted_along_boundary(
    speed: FloatArray,
    drag: FloatArray,
    stack: Stack,
    wall_temperature: float,
    initial_temperature: float,
    scheme: str = "backward_euler",
) -> FloatArray:
    """Heat flux [W/m²] conducted into ``stack`` when its surface is held at ``wall_temperature`` from
    the top of the speed grid down, the time along the boundary being t(V) = ∫ dV / a_d (drag
    deceleration of the boundary, flight-path angle neglected; no time passes where it is not finite):
    003 §3's iteration for a constant surface temperature, with the stack starting at the initial
    temperature."""
    v = np.asarray(speed, float)[::-1]
    a = np.asarray(drag, float)[::-1]
    inv = np.where(np.isfinite(a), 1.0 / np.maximum(a, 1e-3), 0.0)
    t = np.concatenate([[0.0], np.cumsum(0.5 * (inv[1:] + inv[:-1]) * (v[:-1] - v[1:]))])
    grid = np.unique(np.concatenate([[0.0], np.geomspace(0.1, max(t[-1], 1.0), 400)]))
    res = solve_conduction(
        stack,
        grid,
        surface_temperature=np.full(grid.size, wall_temperature),
        initial_temperature=initial_temperature,
        scheme=scheme,
    )
    return np.interp(t, grid, res.surface_flux[:, 0])[::-1]


def temperature_limits(
    limits: CorridorLimits, nose_radius: float | None, alpha_of: Callable[[FloatArray], FloatArray]
) -> list[TemperatureLimit]:
    """The stagnation (003 eq. 4.3 on the vehicle's nose radius) and lower-surface (laminar flat plate
    at ``lower_surface_x``) temperature limits that are set."""
    out = []
    hot = 1.0 if limits.hot_wall else 0.0
    if limits.stagnation_temperature is not None:
        if nose_radius is None:
            raise ParameterError("nose_radius_m", "the stagnation temperature boundary needs the nose radius")
        rn = nose_radius
        out.append(
            TemperatureLimit(
                "stagnation",
                limits.stagnation_temperature,
                limits.stagnation_emissivity,
                lambda v: stagnation_heat_flux(1.0, v, rn),
                hot_wall=hot,
            )
        )
    if limits.lower_surface_temperature is not None:
        x = limits.lower_surface_x
        out.append(
            TemperatureLimit(
                "lower surface",
                limits.lower_surface_temperature,
                limits.lower_surface_emissivity,
                lambda v: laminar_plate_heat_flux(1.0, v, alpha_of(v), x),
                hot_wall=hot,
            )
        )
    return out


def vehicle_corridor(
    aero,
    mass: float,
    reference_area: float,
    nose_radius: float | None,
    alpha_of: Callable[[FloatArray], FloatArray],
    atmosphere,
    planet: Planet,
    entry_speed: float,
    latitude: float,
    heading: float,
    limits: CorridorLimits,
) -> Corridor:
    """Corridor of a vehicle with aerodynamics ``aero(mach, alpha, controls) -> (C_L, C_D, C_S)`` along
    ``alpha_of(V)`` [rad], 1.5 km/s to the entry speed, each boundary with the coefficients at its own
    altitude's Mach number."""
    speed = np.linspace(CORRIDOR_SPEED_MIN, max(entry_speed, 2000.0), 120)

    def coefficients(v):
        cl, cd, _ = aero(v / 300.0, alpha_of(v), {})  # first pass: a nominal sound speed
        return cl, cd

    def coefficients_at_altitude(v, h):
        cl, cd, _ = aero(v / atmosphere(np.clip(h, 0.0, 999e3)).speed_of_sound, alpha_of(v), {})
        return cl, cd

    temps = temperature_limits(limits, nose_radius, alpha_of)

    def build():
        return corridor(
            speed, mass, reference_area, coefficients, atmosphere, planet.mu, planet.radius,
            limits.max_load_factor, limits.max_dynamic_pressure, tuple(temps), coefficients_at_altitude,
            rotation_rate=planet.rotation_rate, latitude=latitude, heading=heading,
        )  # fmt: skip

    out = build()
    if limits.conduction and limits.stagnation_temperature is not None:
        if limits.nose_stack is None:
            raise ParameterError("nose_stack", "the conduction-aware corridor needs the nose TPS stack")
        # 003 §3: the stagnation boundary keeps the surface of the conducting nose stack at the limit;
        # the time along it depends on its drag, so iterate boundary and conducted flux together
        key = temps[0].boundary
        for _ in range(limits.conduction_passes):
            q_cond = conducted_along_boundary(
                speed, out.drag[key], limits.nose_stack, limits.stagnation_temperature,
                limits.initial_temperature, limits.conduction_scheme,
            )  # fmt: skip
            temps[0] = dataclasses.replace(temps[0], conducted=lambda v, q=q_cond: np.interp(v, speed, q))
            out = build()
    return out
