"""The entry trajectory-optimization problem of a vehicle: one phase of the 3DoF equations (the case's
planet: rotation and J2 as the simulator flies them), α(t) and σ(t) as controls with bounds and rate
limits, path limits on the stagnation heat flux (Sutton–Graves), load factor and dynamic pressure,
a terminal speed, and an objective (maximum crossrange, minimum time or minimum heat load).

Crossrange is measured from the initial great circle (the plane of the entry state's position and
heading, as :func:`reentry.planet.downrange_crossrange`): maximizing it is maximizing r̂_f · n̂, n̂ the
plane's normal, on the side of the guess's final crossrange.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from reentry.mdo.collocation.models import (
    EntryModel,
    SmoothAero,
    SmoothAtmosphere,
    entry_ode,
    guess_from_trajectory,
)
from reentry.mdo.collocation.problem import Guess, Objective, Phase, Problem
from reentry.planet import Planet, enu_to_ecef_matrix, spherical_to_ecef
from reentry.trajectory.dynamics import SphericalRotating
from reentry.trajectory.eom import STATE_NAMES
from reentry.trajectory.result import Trajectory
from reentry.trajectory.state import EntryState
from reentry.trajectory.vehicle import TableAero, VehicleModel

OBJECTIVES = ("max_crossrange", "min_time", "min_heat_load")


@dataclass(frozen=True)
class EntryLimits:
    """Limits and terminal conditions, SI and radians: heat_flux_max [W/m^2], load_factor_max [g],
    dynamic_pressure_max [Pa] (None: unconstrained); α and σ bounds; rate limits [rad/s]; final speed
    [m/s] and final altitude bounds [m]."""

    heat_flux_max: float | None = None
    load_factor_max: float | None = None
    dynamic_pressure_max: float | None = None
    alpha: tuple[float, float] = (np.radians(10.0), np.radians(45.0))
    bank: tuple[float, float] = (np.radians(-90.0), np.radians(90.0))
    alpha_rate: float | None = np.radians(2.0)
    bank_rate: float | None = np.radians(10.0)
    final_speed: float = 1500.0
    final_altitude: tuple[float, float] = (15_000.0, 45_000.0)


def plane_normal(initial: EntryState) -> np.ndarray:
    """Unit normal r̂0 × t̂0 of the initial great circle (positive crossrange to the left)."""
    r0 = spherical_to_ecef(1.0, initial.longitude, initial.latitude)
    m = enu_to_ecef_matrix(initial.longitude, initial.latitude)
    t0 = m[:, 0] * np.sin(initial.heading) + m[:, 1] * np.cos(initial.heading)
    return np.cross(r0, t0)


def crossrange_sine(x, normal: np.ndarray):
    """sin(crossrange / R) of symbolic (or float) longitude and latitude."""
    lon, lat = x["longitude"], x["latitude"]
    cl = ca.cos(lat)
    return normal[0] * cl * ca.cos(lon) + normal[1] * cl * ca.sin(lon) + normal[2] * ca.sin(lat)


def entry_problem(
    vehicle: VehicleModel,
    initial: EntryState,
    planet: Planet,
    atmosphere,
    nose_radius: float,
    limits: EntryLimits,
    guess: Trajectory,
    objective: str = "max_crossrange",
    intervals: int = 60,
    gravity: str = "j2",
    rotation: bool = True,
) -> tuple[Problem, EntryModel]:
    """The problem and the smooth model inside it; ``guess``: a simulated flight of the vehicle from
    ``initial`` (drag tracking, a constant attitude…), cut where it falls to the final speed."""
    if objective not in OBJECTIVES:
        raise ValueError(f"objective must be one of {OBJECTIVES}, got {objective!r}")
    if not isinstance(vehicle.aero, TableAero):
        raise TypeError("entry_problem needs the vehicle's aerodynamics as a TableAero")
    dyn = SphericalRotating.of(planet, gravity, rotation)
    air = SmoothAtmosphere.of(atmosphere, (-2000.0, initial.altitude + 10_000.0))
    model = EntryModel(
        dyn,
        vehicle.reference_area,
        SmoothAero.of(vehicle.aero),
        air.density,
        air.speed_of_sound,
        nose_radius,
        planet.g0,
    )
    v = np.asarray(guess.speed)
    below = np.nonzero(v <= limits.final_speed)[0]
    t_end = float(guess.time[below[0]]) if below.size else float(guess.time[-1])
    g = guess_from_trajectory(guess, until=t_end)
    # one bank side (the side of the guess's crossrange): a guided flight's bank reversals are steps
    # that no rate limit allows and that start the NLP far from a one-sided maximum-crossrange arc
    n = plane_normal(initial)
    side = np.sign(float(crossrange_sine({k: g.states[k][-1] for k in ("longitude", "latitude")}, n))) or 1.0
    g = Guess(g.time, g.states, {**g.controls, "bank": -side * np.abs(g.controls["bank"])})
    path = {}
    for name, lim in (
        ("heat_flux", limits.heat_flux_max),
        ("load_factor", limits.load_factor_max),
        ("dynamic_pressure", limits.dynamic_pressure_max),
    ):
        if lim is not None:
            path[name] = (-np.inf, lim)
    rates = {k: r for k, r in (("alpha", limits.alpha_rate), ("bank", limits.bank_rate)) if r is not None}
    r0 = planet.radius
    phase = Phase(
        name="entry",
        states=STATE_NAMES,
        controls=("alpha", "bank"),
        ode=entry_ode(model),
        duration=(0.3 * t_end, 3.0 * t_end),
        guess=g,
        initial=dict(zip(STATE_NAMES, map(float, dyn.initial(initial, vehicle.mass)), strict=True)),
        final={
            "speed": limits.final_speed,
            "radius": (r0 + limits.final_altitude[0], r0 + limits.final_altitude[1]),
        },
        state_bounds={
            "radius": (r0, r0 + initial.altitude + 20_000.0),
            "speed": (100.0, 2.0 * initial.speed),
            "flight_path_angle": (-np.pi / 3, np.pi / 6),
            "latitude": (-1.5, 1.5),
        },
        control_bounds={"alpha": limits.alpha, "bank": limits.bank},
        rate_limits=rates,
        path=path,
        scales={
            "mass": vehicle.mass,
            "longitude": 1.0,
            "latitude": 1.0,
            "heading": 1.0,
            "flight_path_angle": 0.1,
        },
        intervals=intervals,
    )
    return Problem((phase,), _objective(objective, initial, g)), model


def _objective(name: str, initial: EntryState, guess) -> Objective:
    if name == "min_time":
        return Objective(lambda e: e.final_time("entry"))
    if name == "min_heat_load":
        return Objective(lambda e: e.integral("entry", "heat_flux"), integrals=(("entry", "heat_flux"),))
    n = plane_normal(initial)
    end = {"longitude": guess.states["longitude"][-1], "latitude": guess.states["latitude"][-1]}
    side = 1.0 if float(crossrange_sine(end, n)) >= 0.0 else -1.0
    return Objective(
        lambda e: (
            side
            * crossrange_sine(
                {"longitude": e.final("entry", "longitude"), "latitude": e.final("entry", "latitude")}, n
            )
        ),
        maximize=True,
    )
