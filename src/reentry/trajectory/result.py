"""The result of a simulation: time histories of states and derived quantities, why it stopped, peaks,
and files (netCDF, CSV)."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from reentry.constants import G0
from reentry.planet import Planet, downrange_crossrange
from reentry.trajectory.dynamics import Planar
from reentry.trajectory.state import Controls, EntryState
from reentry.trajectory.system import FlightSystem, hold

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Trajectory:
    """Time histories (arrays of length n, SI units, radians) and the stop reason.

    States: radius, longitude, latitude, speed (planet-relative), flight_path_angle, heading, mass.
    Derived: altitude, mach, density, dynamic_pressure, drag_acceleration, lift_acceleration,
    load_factor (total aerodynamic + thrust, in g), load_factor_normal / load_factor_axial (body axes, g),
    lift_to_drag, downrange / crossrange [m] relative to the initial great circle, heat_flux [W/m^2]
    (NaN without a heating model). Air along the path from the case's atmosphere (names as
    :class:`~reentry.atmosphere.AtmosphereState`): temperature [K], pressure [Pa], speed_of_sound [m/s],
    viscosity (dynamic) [Pa s]. Controls as flown (recorded by the integrator, not recomputed): alpha,
    bank [rad], throttle, and deflections (keyed by control name; see
    :class:`~reentry.trajectory.state.Controls` for their units).
    """

    time: FloatArray
    radius: FloatArray
    longitude: FloatArray
    latitude: FloatArray
    speed: FloatArray
    flight_path_angle: FloatArray
    heading: FloatArray
    mass: FloatArray
    altitude: FloatArray
    mach: FloatArray
    density: FloatArray
    dynamic_pressure: FloatArray
    drag_acceleration: FloatArray
    lift_acceleration: FloatArray
    load_factor: FloatArray
    load_factor_normal: FloatArray
    load_factor_axial: FloatArray
    lift_to_drag: FloatArray
    downrange: FloatArray
    crossrange: FloatArray
    heat_flux: FloatArray
    temperature: FloatArray
    pressure: FloatArray
    speed_of_sound: FloatArray
    viscosity: FloatArray
    alpha: FloatArray
    bank: FloatArray
    throttle: FloatArray
    deflections: dict[str, FloatArray] = field(default_factory=dict)
    stop_reason: str = ""

    SERIES = (
        "radius",
        "longitude",
        "latitude",
        "speed",
        "flight_path_angle",
        "heading",
        "mass",
        "altitude",
        "mach",
        "density",
        "dynamic_pressure",
        "drag_acceleration",
        "lift_acceleration",
        "load_factor",
        "load_factor_normal",
        "load_factor_axial",
        "lift_to_drag",
        "downrange",
        "crossrange",
        "heat_flux",
        "temperature",
        "pressure",
        "speed_of_sound",
        "viscosity",
        "alpha",
        "bank",
        "throttle",
    )

    def _peak(self, name: str) -> tuple[float, float]:
        v = getattr(self, name)
        if not np.any(np.isfinite(v)):
            return float("nan"), float("nan")
        i = int(np.nanargmax(v))
        return float(v[i]), float(self.time[i])

    def summary(self) -> dict:
        """Peaks with their times and the final state (keys with units in their names)."""
        g, tg = self._peak("load_factor")
        q, tq = self._peak("dynamic_pressure")
        hf, th = self._peak("heat_flux")
        return {
            "stop_reason": self.stop_reason,
            "flight_time_s": float(self.time[-1]),
            "peak_load_factor_g": g,
            "peak_load_factor_time_s": tg,
            "peak_dynamic_pressure_Pa": q,
            "peak_dynamic_pressure_time_s": tq,
            "peak_heat_flux_W_m2": hf,
            "peak_heat_flux_time_s": th,
            "downrange_m": float(self.downrange[-1]),
            "crossrange_m": float(self.crossrange[-1]),
            "final_altitude_m": float(self.altitude[-1]),
            "final_speed_m_s": float(self.speed[-1]),
            "final_mach": float(self.mach[-1]),
            "final_latitude_deg": float(np.degrees(self.latitude[-1])),
            "final_longitude_deg": float(np.degrees(self.longitude[-1])),
            "final_mass_kg": float(self.mass[-1]),
        }

    def _columns(self) -> dict[str, FloatArray]:
        cols = {"time": self.time} | {k: getattr(self, k) for k in self.SERIES}
        cols |= {f"deflection_{k}": v for k, v in self.deflections.items()}
        return cols

    def to_netcdf(self, path: str | Path) -> Path:
        import xarray as xr

        path = Path(path)
        cols = self._columns()
        ds = xr.Dataset(
            {k: ("time", v) for k, v in cols.items() if k != "time"},
            coords={"time": self.time},
            attrs={
                "stop_reason": self.stop_reason,
                "summary": json.dumps(self.summary()),
                "units": "SI, angles in radians",
            },
        )
        ds.to_netcdf(path, engine="scipy")
        return path

    def to_csv(self, path: str | Path) -> Path:
        path = Path(path)
        cols = self._columns()
        header = ",".join(cols)
        np.savetxt(
            path, np.column_stack(list(cols.values())), delimiter=",", header=header, comments="", fmt="%.10g"
        )
        return path


def stack_controls(parts: list[Controls]) -> Controls:
    """One :class:`Controls` of 1-d arrays from a sequence of controls over consecutive points."""

    def cat(xs):
        return np.concatenate([np.atleast_1d(np.asarray(x, float)) for x in xs])

    names = list(parts[0].deflections) if parts else []
    return Controls(
        cat([c.alpha for c in parts]),
        cat([c.bank for c in parts]),
        cat([c.throttle for c in parts]),
        {k: cat([c.deflections[k] for c in parts]) for k in names},
    )


def build_trajectory(
    times: FloatArray,
    ys: FloatArray,
    controls: Controls,
    reason: str,
    system: FlightSystem,
    planet: Planet,
    initial: EntryState,
    heating=None,
) -> Trajectory:
    """Air data, forces and derived quantities along integrated states ``ys`` (k, n) flown with the
    recorded ``controls`` (arrays of length n): one vectorized evaluation, no guidance re-run."""
    n = times.size
    dyn = system.dynamics
    air = system.air(dyn.altitude(ys))
    s = system.flight_state(times, ys, air)
    c = hold(controls, (n,))
    f, _ = system.forces(s, c)
    if not isinstance(dyn, Planar):
        down, cross = downrange_crossrange(
            initial.longitude, initial.latitude, initial.heading, s.longitude, s.latitude, planet.radius
        )
    else:
        down, cross = np.array(ys[0], float), np.zeros(n)
    heat = np.asarray(heating(s), float) if heating is not None else np.full(n, np.nan)
    alpha = c.alpha
    # body axes: normal N = L cos α + D sin α, axial A = D cos α − L sin α − T
    normal = f.lift * np.cos(alpha) + f.drag * np.sin(alpha)
    axial = f.drag * np.cos(alpha) - f.lift * np.sin(alpha) - f.thrust
    total = np.sqrt(normal**2 + axial**2 + f.side**2)
    with np.errstate(divide="ignore", invalid="ignore"):
        ld = np.where(f.drag > 0, f.lift / f.drag, np.nan)
    return Trajectory(
        time=np.asarray(times, float),
        radius=np.asarray(s.radius, float),
        longitude=np.asarray(s.longitude, float),
        latitude=np.asarray(s.latitude, float),
        speed=s.speed,
        flight_path_angle=s.flight_path_angle,
        heading=np.asarray(s.heading, float),
        mass=s.mass,
        altitude=s.altitude,
        mach=s.mach,
        density=s.density,
        dynamic_pressure=s.dynamic_pressure,
        drag_acceleration=f.drag,
        lift_acceleration=f.lift,
        load_factor=total / G0,
        load_factor_normal=normal / G0,
        load_factor_axial=axial / G0,
        lift_to_drag=ld,
        downrange=down,
        crossrange=cross,
        heat_flux=heat,
        temperature=np.array(np.broadcast_to(air.temperature, (n,))),
        pressure=np.array(np.broadcast_to(air.pressure, (n,))) * system.density_factor,
        speed_of_sound=np.array(np.broadcast_to(air.speed_of_sound, (n,))),
        viscosity=np.array(np.broadcast_to(air.viscosity, (n,))),
        alpha=c.alpha,
        bank=c.bank,
        throttle=c.throttle,
        deflections=dict(c.deflections),
        stop_reason=reason,
    )
