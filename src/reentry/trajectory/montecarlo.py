"""Monte Carlo dispersions: N trajectories integrated in lockstep with dispersed entry state, mass, lift
and drag multipliers and a density multiplier per run. Deterministic for a given seed. Runs that meet a
stop condition are frozen at the crossing.

The integrator is the one of :func:`.simulate` with ``method="RK4"`` (:func:`.integrate.fly_rk4`, the same
equations, stops and guidance-law state, vectorized over the batch), so a run without dispersions is that
simulation; the compiled path (:mod:`.fast`) runs the same RK4 step, stops and laws in numba."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from reentry.atmosphere import US76_ATMOSPHERE
from reentry.constants import G0
from reentry.planet import EARTH, Planet, downrange_crossrange
from reentry.trajectory.dynamics import SphericalRotating
from reentry.trajectory.events import STOP_REASONS, StopConditions
from reentry.trajectory.fast import compiled_batch
from reentry.trajectory.integrate import fly_rk4
from reentry.trajectory.law import as_law
from reentry.trajectory.result import wrap_over_pole
from reentry.trajectory.simulate import Guidance
from reentry.trajectory.state import EntryState, FlightState
from reentry.trajectory.system import FlightSystem
from reentry.trajectory.vehicle import VehicleModel

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Dispersions:
    """1-σ dispersions (Gaussian): entry speed [m/s], flight-path angle and heading [rad], altitude [m];
    relative (fractions) on mass, C_L, C_D and air density (one multiplier per run)."""

    speed: float = 0.0
    flight_path_angle: float = 0.0
    heading: float = 0.0
    altitude: float = 0.0
    mass: float = 0.0
    lift: float = 0.0
    drag: float = 0.0
    density: float = 0.0


@dataclass(frozen=True)
class MonteCarloResult:
    """Per-run peaks and end points (arrays of length n) and the stop reason of each run."""

    peak_load_factor: FloatArray
    peak_dynamic_pressure: FloatArray
    peak_heat_flux: FloatArray
    final_time: FloatArray
    final_altitude: FloatArray
    final_speed: FloatArray
    final_longitude: FloatArray
    final_latitude: FloatArray
    downrange: FloatArray
    crossrange: FloatArray
    stop_reason: list[str]
    samples: dict[str, FloatArray] = field(default_factory=dict)

    def statistics(self) -> dict[str, dict[str, float]]:
        """Mean, standard deviation and 1/50/99 % percentiles of each output (SI units in key names)."""
        out = {}
        for key, v in (
            ("peak_load_factor_g", self.peak_load_factor),
            ("peak_dynamic_pressure_Pa", self.peak_dynamic_pressure),
            ("peak_heat_flux_W_m2", self.peak_heat_flux),
            ("flight_time_s", self.final_time),
            ("downrange_m", self.downrange),
            ("crossrange_m", self.crossrange),
            ("final_altitude_m", self.final_altitude),
            ("final_speed_m_s", self.final_speed),
        ):
            if not np.any(np.isfinite(v)):
                continue
            p1, p50, p99 = np.nanpercentile(v, [1, 50, 99])
            out[key] = {
                "mean": float(np.nanmean(v)),
                "std": float(np.nanstd(v)),
                "p01": float(p1),
                "p50": float(p50),
                "p99": float(p99),
            }
        reasons: dict[str, int] = {}
        for r in self.stop_reason:
            reasons[r] = reasons.get(r, 0) + 1
        out["stop_reasons"] = reasons
        return out


def monte_carlo(
    vehicle: VehicleModel,
    initial: EntryState,
    guidance: Guidance,
    n: int,
    dispersions: Dispersions,
    seed: int = 0,
    planet: Planet = EARTH,
    atmosphere=US76_ATMOSPHERE,
    stop: StopConditions | None = None,
    step: float = 1.0,
    gravity: str = "point_mass",
    rotation: bool = True,
    heating: Callable[[FlightState], FloatArray] | None = None,
    compiled: bool = True,
    progress: Callable[[int], None] | None = None,
) -> MonteCarloResult:
    """Integrate ``n`` dispersed trajectories (RK4, ``step`` [s]).

    ``progress(runs_done)`` is called as runs finish: on the compiled path after each chunk of runs
    (:data:`PROGRESS_CHUNKS` chunks; the result is the same as in one batch, each run depending only on
    its own samples), on the lockstep path once at the end.

    With table or constant aerodynamics, a guidance law with a compiled form (constant, schedules, the
    000 waypoints, drag tracking with its lateral logic) and no heating model other than Sutton–Graves,
    the compiled path runs each trajectory in numba, in parallel threads (``prange``; its atmosphere is
    tabulated, see :func:`.fast.atmosphere_table`): a trajectory depends only on its own samples, so a
    seed gives the same result whatever the thread count. Otherwise all trajectories advance in
    lockstep as numpy arrays. Both use the same dispersed samples.
    """
    if n < 1:
        raise ValueError(f"number of runs must be at least 1, got {n}")
    stop = stop or StopConditions()
    dyn = SphericalRotating.of(planet, gravity, rotation)
    y, factors = _samples(dyn.initial(initial, vehicle.mass), n, dispersions, seed)
    samples = {"density_factor": factors[0], "lift_factor": factors[1], "drag_factor": factors[2]}
    if compiled and (heating is None or hasattr(heating, "nose_radius")):
        out = _compiled_chunks(
            vehicle, initial, guidance, y, factors, planet, atmosphere, stop, step, dyn, heating, progress
        )
        if out is not None:
            peak_g, peak_q, peak_h, t_end, y_end, code = out
            return _result(peak_g, peak_q, peak_h, t_end, y_end, code, initial, planet, samples, ())
    system = FlightSystem(dyn, vehicle, atmosphere, *factors)
    peak_g, peak_q = np.zeros(n), np.zeros(n)
    peak_h = np.full(n, np.nan if heating is None else 0.0)

    def peaks(t, yy, s, held, f, active):
        """peaks over the steps' starts, from the forces flown there"""
        a_tot = np.sqrt(f.lift**2 + f.drag**2 + f.side**2) / G0
        peak_g[:] = np.where(active, np.maximum(peak_g, a_tot), peak_g)
        peak_q[:] = np.where(active, np.maximum(peak_q, s.dynamic_pressure), peak_q)
        if heating is not None:
            peak_h[:] = np.where(active, np.maximum(peak_h, heating(s)), peak_h)

    limits = stop.limits(initial.altitude)
    end = fly_rk4(system, as_law(guidance), y, stop.time_max, step, limits, stop.user, peaks)
    if progress is not None:
        progress(n)
    users = tuple(name for name, _ in stop.user)
    return _result(peak_g, peak_q, peak_h, end.time, end.state, end.code, initial, planet, samples, users)


#: an RK4 step [s] at which the Monte Carlo of the 003 guided entry keeps the statistics of a 0.25 s step
#: within 0.5 % (peak load factor, dynamic pressure and heat flux, flight time, range, final speed; the
#: 1 s step within 0.13 %) and every run's stop reason (tests/trajectory/test_montecarlo_convergence.py):
#: half the work of the 1 s step, for campaigns that accept that tolerance
CONVERGED_STEP = 2.0

#: chunks of runs a compiled batch is flown in when progress is reported (each at least 64 runs)
PROGRESS_CHUNKS = 20


def _compiled_chunks(vehicle, initial, guidance, y, factors, planet, atmosphere, stop, step, dyn, heating,
                     progress):  # fmt: skip
    """:func:`.fast.compiled_batch` over the runs, in chunks when ``progress`` is given (None: not a
    model the compiled path handles)."""
    n = y.shape[1]
    size = n if progress is None else max(64, -(-n // PROGRESS_CHUNKS))
    parts = []
    for lo in range(0, n, size):
        cut = slice(lo, min(n, lo + size))
        out = compiled_batch(
            vehicle, initial, guidance, y[:, cut], tuple(f[cut] for f in factors), planet, atmosphere,
            stop, step, dyn, heating,
        )  # fmt: skip
        if out is None:
            return None
        parts.append(out)
        if progress is not None:
            progress(cut.stop)
    if len(parts) == 1:
        return parts[0]
    return tuple(np.concatenate([p[k] for p in parts], axis=-1) for k in range(len(parts[0])))


def _samples(y0: FloatArray, n: int, d: Dispersions, seed: int) -> tuple[FloatArray, tuple]:
    """Dispersed initial states (7, n) and the (density, lift, drag) multipliers, in a fixed order."""
    rng = np.random.default_rng(seed)
    y = np.repeat(y0[:, None], n, axis=1)
    y[0] += d.altitude * rng.standard_normal(n)
    y[3] += d.speed * rng.standard_normal(n)
    y[4] += d.flight_path_angle * rng.standard_normal(n)
    y[5] += d.heading * rng.standard_normal(n)
    y[6] *= 1.0 + d.mass * rng.standard_normal(n)
    f_l = 1.0 + d.lift * rng.standard_normal(n)
    f_d = 1.0 + d.drag * rng.standard_normal(n)
    f_rho = np.maximum(1.0 + d.density * rng.standard_normal(n), 0.05)
    return y, (f_rho, f_l, f_d)


def _result(peak_g, peak_q, peak_h, t_end, y, code, initial, planet, samples, users) -> MonteCarloResult:
    down, cross = downrange_crossrange(
        initial.longitude, initial.latitude, initial.heading, y[1], y[2], planet.radius
    )
    names = STOP_REASONS + users
    # latitude within ±90° for runs that flew over a pole (as a single flight's outputs)
    lon, lat, _ = wrap_over_pole(y[1], y[2], y[5])
    return MonteCarloResult(
        peak_g,
        peak_q,
        peak_h,
        np.asarray(t_end, float),
        y[0] - planet.radius,
        y[3],
        lon,
        lat,
        down,
        cross,
        [names[int(c)] for c in code],
        samples,
    )
