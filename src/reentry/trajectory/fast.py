"""Compiled flight path (numba) for table or constant aerodynamics and every guidance law that gives a
:class:`~.kernels.CompiledLaw` (constant attitude, schedules, the 000 waypoints, 003 drag tracking with
its lateral logic and capture latch), on the spherical rotating or planar equations, unpowered.

- :func:`compiled_simulate`: one trajectory, adaptive (:mod:`.adaptive`, the DOP853 of
  :func:`.integrate.fly_adaptive`) or fixed-step RK4 (the shared :func:`.integrate.rk4_step_for`
  compiled around the compiled stage, as :func:`.integrate.fly_rk4`), recorded as :func:`.simulate`
  records, with the controls as flown; :func:`.simulate` uses it by default where the inputs allow.
- :func:`compiled_batch`: Monte Carlo, one RK4 trajectory per thread (``prange``, the runs handed out
  in chunks of :data:`BATCH_CHUNK`); each trajectory depends only on its own samples, so a seed gives
  the same result whatever the thread count.

The RK4 loop (:func:`_fly_loop`) runs on borrowed views of its arrays (:func:`.kernels.borrowed`: no
atomic reference counting per kernel call), computes the state's sines and cosines once for the law and
the first stage (:func:`.kernels.state_trig`), the held bank's sine and cosine once for the step's
four stages, and takes a step's starting air data from the previous
step's stop check: the same numbers as the plain loop, bit for bit (tests/trajectory/
test_compiled_speedups.py).

The atmosphere is tabulated (:func:`atmosphere_table`: ln ρ and a, linear on a uniform 5 m grid) and
checked against the atmosphere itself at every interval's midpoint (:func:`table_error`); a table worse
than :data:`TABLE_TOLERANCE` sends :func:`.simulate` to the reference path. US76: above 86 km the
standard itself interpolates ln ρ linearly on a 5 m grid, which this grid contains (error ~1e-15);
below, ~1e-8 relative where the layers are smooth, up to ~2e-5 within 5 m of a layer boundary (where
the temperature gradient jumps), which moves the final state of an entry by ~1e-9 (test).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numba
import numpy as np
from numba import njit, prange

from reentry.arrays import kernel_arrays
from reentry.atmosphere import US76_ATMOSPHERE
from reentry.constants import G0, SUTTON_GRAVES_EARTH
from reentry.planet import EARTH, Planet
from reentry.trajectory import adaptive
from reentry.trajectory.dynamics import Planar, SphericalRotating
from reentry.trajectory.events import STOP_REASONS, StopConditions, crossed, crossing_weight, stop_values
from reentry.trajectory.integrate import rk4_step_for
from reentry.trajectory.jit import INLINE
from reentry.trajectory.kernels import (
    CompiledLaw,
    air_data,
    borrowed,
    derivative_held,
    derivative_sc,
    law_command_at,
    law_state,
    state_trig,
)
from reentry.trajectory.kernels import gravity as _gravity  # noqa: F401  (tests check the copy)
from reentry.trajectory.kernels import spherical_eom as _eom  # noqa: F401
from reentry.trajectory.packing import aero_pack, pack, side_coefficient, system_pack
from reentry.trajectory.result import Trajectory, build_trajectory
from reentry.trajectory.state import Controls, EntryState
from reentry.trajectory.system import FlightSystem
from reentry.trajectory.vehicle import VehicleModel

#: largest relative error of the tabulated density or speed of sound at the grid's midpoints accepted
#: for the compiled path of :func:`.simulate` (a thin layer at each kink of the atmosphere's profile
#: reaches it; see the module docstring)
TABLE_TOLERANCE = 1e-4
#: the tabulated atmosphere's grid step [m]
TABLE_STEP = 5.0
#: runs a thread of :func:`compiled_batch` takes at a time (``numba.parallel_chunksize``)
BATCH_CHUNK = 16


@njit(cache=True, inline=INLINE, error_model="numpy")
def _held_stage(t, y, args, out):
    """dy/dt with (α, σ) held, into out: the RK4 stage of the compiled path (``args`` holds sin σ, cos σ,
    found once per step)"""
    d, w, fac, alpha, sb, cb = args
    r, _, lat, v, _, _, m, _, rho, mach = air_data(y, d, fac)
    derivative_held(y, r, lat, v, m, rho, mach, alpha, sb, cb, d, w, fac, out)


_rk4_step = njit(cache=True, error_model="numpy", _nrt=False)(rk4_step_for(_held_stage))
_stop_values = njit(cache=True, error_model="numpy")(stop_values)
_crossed = njit(cache=True, error_model="numpy")(crossed)
_crossing_weight = njit(cache=True, error_model="numpy")(crossing_weight)


@njit(cache=True, inline=INLINE, error_model="numpy")
def _stops(y, d, fac, limits):
    _, _, _, v, _, _, _, h, _, mach = air_data(y, d, fac)
    return _stop_values(h, v, mach, limits[0], limits[1], limits[2], limits[3])


@njit(cache=True, error_model="numpy")
def _fly_one(y0, dt, t_max, out_step, d, limits, fac, heat_k, nose, record):
    """One trajectory by the shared RK4 step and stops (as :func:`.integrate.fly_rk4`): the law commanded
    once per step at its start, its law state carried, the controls held. Returns peaks over the steps'
    starts (load factor [g], q [Pa], Sutton–Graves heat flux; zero when ``record``), end time, state, stop
    code and, if ``record``, the steps' starts thinned to ``out_step`` (as :func:`.simulate`) and the end
    point with the held (α, σ)."""
    n = y0.size
    n_rec = int(t_max / min(dt, out_step)) + 3 if record else 1
    ts, ys, ctl = np.empty(n_rec), np.empty((n, n_rec)), np.empty((2, n_rec))
    y, bufs, w = y0.copy(), np.empty((6, n)), law_state(d)
    peaks, t, code, i_rec = _fly_loop(
        y, dt, t_max, out_step, d, limits, fac, heat_k, nose, record, bufs, w, ts, ys, ctl
    )
    return peaks[0], peaks[1], peaks[2], t, y, code, ts[:i_rec], ys[:, :i_rec], ctl[:, :i_rec]


@njit(cache=True, error_model="numpy", _nrt=False)
def _fly_loop(y, dt, t_max, out_step, d, limits, fac, heat_k, nose, record, bufs, w, ts, ys, ctl):
    """:func:`_fly_one`'s steps on its arrays (alive in its frame, borrowed here: :func:`.kernels.borrowed`):
    y (updated to the end state), bufs (6, n): the RK4 stages, work and new state; w: the work array.
    Returns (peaks, end time, stop code, records)."""
    y, bufs, w, d, limits = borrowed(y), borrowed(bufs), borrowed(w), borrowed(d), borrowed(limits)
    ts, ys, ctl = borrowed(ts), borrowed(ys), borrowed(ctl)
    n = y.size
    n_rec = ts.size
    y_new = bufs[5]
    k = (bufs[0], bufs[1], bufs[2], bufs[3], bufs[4])
    # the air data of the step's start: those of the last step's end, found for its stop check
    at = air_data(y, d, fac)
    g_old = _stop_values(at[7], at[3], at[9], limits[0], limits[1], limits[2], limits[3])
    peak_g, peak_q, peak_h = 0.0, 0.0, 0.0
    t, i_rec, code, last = 0.0, 0, 0, -1
    alpha, bank = 0.0, 0.0
    while t < t_max - 1e-12:
        h = min(dt, t_max - t)
        r, lon, lat, v, gam, psi, m, alt, rho, mach = at
        trig = state_trig(gam, psi, lat)
        alpha, bank = law_command_at(d, w, r, lon, lat, v, gam, psi, m, alt, rho, mach, trig)
        w[0], w[1], w[2] = w[3], w[4], w[5]
        sb, cb = math.sin(bank), math.cos(bank)
        lift, drag, side = derivative_sc(y, r, v, m, rho, mach, alpha, sb, cb, d, w, fac, trig, k[0])
        if record:
            slot = math.floor(t / out_step + 1e-9)
            if slot > last and i_rec < n_rec - 1:
                last = slot
                ts[i_rec], ctl[0, i_rec], ctl[1, i_rec] = t, alpha, bank
                for i in range(n):
                    ys[i, i_rec] = y[i]
                i_rec += 1
        else:
            peak_g = max(peak_g, math.sqrt(lift * lift + drag * drag + side * side) / G0)
            peak_q = max(peak_q, 0.5 * rho * v * v)
            if nose > 0:
                peak_h = max(peak_h, heat_k * math.sqrt(rho / nose) * v**3)
        _rk4_step(t, y, h, (d, w, fac, alpha, sb, cb), k, y_new)
        at = air_data(y_new, d, fac)
        g_new = _stop_values(at[7], at[3], at[9], limits[0], limits[1], limits[2], limits[3])
        for j in range(4):
            if _crossed(g_old[j], g_new[j]):
                frac = _crossing_weight(g_old[j], g_new[j])
                for i in range(n):
                    y[i] = y[i] + frac * (y_new[i] - y[i])
                t, code = t + frac * h, j + 1
                break
        if code:
            break
        g_old = g_new
        t += h
        for i in range(n):
            y[i] = y_new[i]
    if record and (i_rec == 0 or t > ts[i_rec - 1]):
        ts[i_rec], ctl[0, i_rec], ctl[1, i_rec] = t, alpha, bank
        for i in range(n):
            ys[i, i_rec] = y[i]
        i_rec += 1
    return (peak_g, peak_q, peak_h), t, code, i_rec


@njit(cache=True, parallel=True, error_model="numpy")
def _batch(y0s, dt, t_max, d, limits, facs, heat_k, nose):
    """Every trajectory of the batch on its own (prange): rows peak g, q, heat flux, end time, end
    state (7), stop code."""
    n = y0s.shape[1]
    out = np.empty((11, n))
    for i in prange(n):
        fac = (facs[0, i], facs[1, i], facs[2, i])
        # bool(False), not False: numba would type Literal[bool](False) and compile the flight again
        g, q, hf, te, y, code, _, _, _ = _fly_one(
            y0s[:, i].copy(),
            dt,
            t_max,
            dt,
            d,
            limits,
            fac,
            heat_k,
            nose,
            bool(False),  # noqa: UP018
        )
        out[0, i], out[1, i], out[2, i], out[3, i] = g, q, hf, te
        out[4:, i] = y
        out[10, i] = code
    return out


def compiled_law(law) -> CompiledLaw:
    """The law's :class:`CompiledLaw` (its ``compiled_law()``); TypeError when it has none."""
    make = getattr(law, "compiled_law", None)
    if make is None:
        raise TypeError(f"the compiled path has no kernel for the guidance {type(law).__name__}")
    return make()


def _range_of(atmosphere, low: float, top: float) -> tuple[float, float]:
    lo, hi = getattr(atmosphere, "altitude_range", (-np.inf, np.inf))
    low = max(math.floor(low / TABLE_STEP) * TABLE_STEP, math.ceil(lo / TABLE_STEP) * TABLE_STEP)
    return low, min(math.ceil(top / TABLE_STEP) * TABLE_STEP, hi)


def atmosphere_table(atmosphere=US76_ATMOSPHERE, top: float = 300e3, step: float = TABLE_STEP, low=0.0):
    """(h0, dh, ln ρ, a) on a uniform altitude grid from ``low`` to ``top`` [m] (within the atmosphere's
    range) for the compiled path; cached per atmosphere when it is hashable."""
    low, top = _range_of(atmosphere, low, top)
    try:
        return _table(atmosphere, low, top, step)
    except TypeError:  # an unhashable atmosphere: no cache
        return _table.__wrapped__(atmosphere, low, top, step)


@functools.lru_cache(maxsize=16)
def _table(atmosphere, low: float, top: float, step: float):
    h = low + step * np.arange(round((top - low) / step) + 1)
    s = atmosphere(h, clamp=True)
    return float(low), float(step), np.log(s.density), np.array(s.speed_of_sound, float)


def _table_error(atmosphere, table) -> tuple[float, float]:
    key = (id(table[2]), table[0], table[1])
    if key not in _ERRORS or _ERRORS[key][0] is not table[2]:
        _ERRORS[key] = (table[2], table_error(atmosphere, table))
    return _ERRORS[key][1]


_ERRORS: dict = {}


def table_error(atmosphere, table) -> tuple[float, float]:
    """Largest relative error of the table's density and speed of sound at the midpoints of its
    intervals, against the atmosphere itself."""
    h0, dh, log_rho, sound = table
    mid = h0 + dh * (np.arange(log_rho.size - 1) + 0.5)
    s = atmosphere(mid, clamp=True)
    rho = np.exp(0.5 * (log_rho[:-1] + log_rho[1:]))
    a = 0.5 * (sound[:-1] + sound[1:])
    return float(np.max(np.abs(rho / s.density - 1.0))), float(np.max(np.abs(a / s.speed_of_sound - 1.0)))


def compiled_inputs(vehicle, initial, law, planet, atmosphere, stop, dyn, tables=None):
    """(y0, the flat pack of :func:`.packing.pack`, stop limits) of the compiled path; TypeError when
    the model is not one it handles. The pack is kept for the next call with the same vehicle, law,
    atmosphere and table objects (frozen: identity means the same numbers) and the same equations."""
    if vehicle.propulsion is not None:
        raise TypeError("the compiled path takes unpowered vehicles")
    if stop.user:
        raise TypeError("the compiled path takes no user stop events")
    limits = np.array(stop.limits(initial.altitude))
    planar = isinstance(dyn, Planar)
    j2, omega = (0.0, 0.0) if planar else (dyn.j2, dyn.omega)
    top = max(limits[1], initial.altitude) + 10e3
    low = min(limits[0], 0.0) - 5e3
    key = (id(vehicle), id(law), id(atmosphere), id(tables), planar, dyn.mu, dyn.radius, j2, omega, top, low)
    hit = _PACKS.get(key)
    if hit is not None and hit[0] is vehicle and hit[1] is law and hit[2] is atmosphere and hit[3] is tables:
        return dyn.initial(initial, vehicle.mass), hit[4], limits
    claw = compiled_law(law)
    aero = aero_pack(vehicle.aero)
    cs = side_coefficient(vehicle.aero)
    sysp = system_pack(dyn.mu, dyn.radius, j2, omega, float(vehicle.reference_area), cs, planar)
    table = tables
    if table is None:
        table = atmosphere_table(atmosphere, top, low=low)
        err = max(_table_error(atmosphere, table))
        if not err <= TABLE_TOLERANCE:
            raise TypeError(f"the atmosphere's table is off by {err:.1e} (> {TABLE_TOLERANCE:.0e})")
    d = pack(sysp, table, aero, claw)
    if len(_PACKS) >= 32:
        _PACKS.pop(next(iter(_PACKS)))
    _PACKS[key] = (vehicle, law, atmosphere, tables, d)
    return dyn.initial(initial, vehicle.mass), d, limits


#: packs of :func:`compiled_inputs` by the identity of their inputs (holding the inputs alive, so an id
#: is not reused while its entry exists)
_PACKS: dict = {}


def compiled_batch(vehicle, initial, law, y0s, factors, planet, atmosphere, stop, step, dyn, heating):
    """Peaks, end times, end states and stop codes of a batch on the compiled path, or None when the
    model is not one it handles (Sutton–Graves heating or none)."""
    try:
        _, d, limits = compiled_inputs(vehicle, initial, law, planet, atmosphere, stop, dyn)
    except TypeError:
        return None
    nose = float(heating.nose_radius) if heating is not None else -1.0
    k = float(getattr(heating, "k", SUTTON_GRAVES_EARTH))
    # writable C-contiguous arrays: a strided or read-only one compiles _batch again (an 'A' layout)
    y0s, facs = kernel_arrays(y0s, np.stack(factors), dtype=np.float64)
    # runs handed to the threads in chunks as they free up, not one equal share each: a thread slowed
    # by other work on its core (or a share of long runs) no longer holds the batch up
    with numba.parallel_chunksize(BATCH_CHUNK):
        out = _batch(y0s, float(step), float(stop.time_max), d, limits, facs, k, nose)
    peak_h = out[2] if heating is not None else np.full(y0s.shape[1], np.nan)
    return out[0], out[1], peak_h, out[3], out[4:10], out[10].astype(np.int64)


def compiled_simulate(
    vehicle: VehicleModel,
    initial: EntryState,
    law,
    planet: Planet,
    atmosphere,
    stop: StopConditions,
    options,
    dyn,
    heating=None,
    tables=None,
) -> Trajectory:
    """:func:`.simulate` on the compiled path; ``options``: a :class:`.simulate.SimulationOptions`
    (method DOP853 or RK4, rtol, atol, step, output_step). TypeError when the inputs are not ones it
    handles. The derived quantities are evaluated with ``atmosphere`` itself."""
    y0, d, limits = compiled_inputs(vehicle, initial, law, planet, atmosphere, stop, dyn, tables)
    # floats throughout (an int from a case file would compile the kernels again for its type)
    fac, t_max, out_step = (1.0, 1.0, 1.0), float(stop.time_max), float(options.output_step)
    if options.method == "DOP853":
        ts, ys, ctl, code, _ = adaptive.fly(
            y0, t_max, out_step, float(options.rtol), float(options.atol), d, fac, limits, _tableau(),
        )  # fmt: skip
        if code < 0:
            raise RuntimeError("integration failed: the step size became too small")
    else:
        *_, code, ts, ys, ctl = _fly_one(
            y0, float(options.step), t_max, out_step, d, limits, fac, 0.0, -1.0, True,
        )  # fmt: skip
    system = FlightSystem(dyn, vehicle, atmosphere)
    controls = Controls(ctl[0].copy(), ctl[1].copy(), np.zeros(ts.size))
    return build_trajectory(
        ts.copy(), ys.copy(), controls, STOP_REASONS[code], system, planet, initial, heating
    )


@dataclass(frozen=True)
class _RK4Options:
    step: float
    method: str = "RK4"
    rtol: float = 0.0
    atol: float = 0.0

    @property
    def output_step(self) -> float:
        return self.step


@functools.cache
def _tableau():
    return adaptive.tableau()


def fast_simulate(
    vehicle: VehicleModel,
    initial: EntryState,
    law,
    planet: Planet = EARTH,
    atmosphere=US76_ATMOSPHERE,
    stop: StopConditions | None = None,
    step: float = 1.0,
    gravity: str = "point_mass",
    rotation: bool = True,
    tables=None,
) -> Trajectory:
    """Compiled fixed-step RK4 entry recording every step's start and the end point with the (α, σ)
    held over each step (:func:`compiled_simulate` with ``method="RK4"``, output every step)."""
    opt = _RK4Options(step)
    dyn = SphericalRotating.of(planet, gravity, rotation)
    return compiled_simulate(
        vehicle, initial, law, planet, atmosphere, stop or StopConditions(), opt, dyn, tables=tables
    )
