"""Compiled fast path (numba) for the common entry case: table or constant aerodynamics, constant or
scheduled α and bank, a tabulated atmosphere, point-mass or J2 gravity, rotating planet. The RK4 step
(:func:`.integrate.rk4_step`) and the stop functions (:mod:`.events`) are the shared definitions,
compiled from the same source; the right-hand side is a compiled copy of :mod:`.eom`'s, checked against
it on random states by a test. The result is the same :class:`~reentry.trajectory.result.Trajectory`.

Used for optimization loops and the performance target (one entry from orbital speed in a few ms).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from reentry.atmosphere import US76_ATMOSPHERE
from reentry.constants import G0, SUTTON_GRAVES_EARTH
from reentry.planet import EARTH, Planet
from reentry.trajectory.dynamics import SphericalRotating
from reentry.trajectory.events import STOP_REASONS, StopConditions, crossed, crossing_weight, stop_values
from reentry.trajectory.integrate import rk4_step_for
from reentry.trajectory.result import Trajectory, build_trajectory
from reentry.trajectory.state import Controls, EntryState
from reentry.trajectory.system import FlightSystem
from reentry.trajectory.vehicle import ConstantAero, TableAero, VehicleModel


@njit(cache=True)
def _interp1(x, xs, ys):
    n = xs.size
    if x <= xs[0]:
        return ys[0]
    if x >= xs[n - 1]:
        return ys[n - 1]
    i = np.searchsorted(xs, x) - 1
    w = (x - xs[i]) / (xs[i + 1] - xs[i])
    return ys[i] * (1.0 - w) + ys[i + 1] * w


@njit(cache=True, inline="always")
def _bilinear2(x, y, xs, ys, tab_a, tab_b):
    """two tables on one (x, y) grid, bilinear, clamped at the edges (one index search for both)"""
    x = min(max(x, xs[0]), xs[-1])
    y = min(max(y, ys[0]), ys[-1])
    i = min(max(np.searchsorted(xs, x) - 1, 0), xs.size - 2)
    j = min(max(np.searchsorted(ys, y) - 1, 0), ys.size - 2)
    u = (x - xs[i]) / (xs[i + 1] - xs[i])
    v = (y - ys[j]) / (ys[j + 1] - ys[j])
    w00, w10, w01, w11 = (1 - u) * (1 - v), u * (1 - v), (1 - u) * v, u * v
    a = tab_a[i, j] * w00 + tab_a[i + 1, j] * w10 + tab_a[i, j + 1] * w01 + tab_a[i + 1, j + 1] * w11
    b = tab_b[i, j] * w00 + tab_b[i + 1, j] * w10 + tab_b[i, j + 1] * w01 + tab_b[i + 1, j + 1] * w11
    return a, b


@njit(cache=True, inline="always")
def _air(h, h0, dh, log_rho, sound):
    s = (h - h0) / dh
    s = min(max(s, 0.0), log_rho.size - 1.000001)
    i = int(s)
    w = s - i
    return math.exp(log_rho[i] * (1 - w) + log_rho[i + 1] * w), sound[i] * (1 - w) + sound[i + 1] * w


@njit(cache=True, inline="always")
def _gravity(r, lat, mu, rad, j2):
    """compiled copy of :func:`.eom.gravity_components` (inward radial, northward)"""
    g = mu / (r * r)
    if j2 == 0.0:
        return g, 0.0
    k = j2 * (rad / r) ** 2
    s = math.sin(lat)
    return g * (1.0 - 1.5 * k * (3.0 * s * s - 1.0)), -3.0 * g * k * s * math.cos(lat)


@njit(cache=True, inline="always")
def _eom(y, lift, drag, side, thrust, mdot, alpha, bank, g_r, g_n, omega, out):
    """compiled copy of :func:`.eom.spherical_derivatives` (checked against it by a test), into out"""
    r, lat, v, gam, psi = y[0], y[2], y[3], y[4], y[5]
    sg, cg = math.sin(gam), math.cos(gam)
    sp, cp = math.sin(psi), math.cos(psi)
    sl, cl = math.sin(lat), math.cos(lat)
    sb, cb = math.sin(bank), math.cos(bank)
    lift_t = lift + thrust * math.sin(alpha)
    w2 = omega * omega
    out[0] = v * sg
    out[1] = v * cg * sp / (r * cl)
    out[2] = v * cg * cp / r
    dv = thrust * math.cos(alpha) - drag + (-g_r * sg + g_n * cg * cp)
    out[3] = dv + w2 * r * cl * (sg * cl - cg * sl * cp)
    vg = lift_t * cb - side * sb + (-g_r * cg - g_n * sg * cp) + v * v * cg / r + 2.0 * omega * v * cl * sp
    vg = vg + w2 * r * cl * (cg * cl + sg * cp * sl)
    out[4] = vg / v
    vcp = lift_t * sb + side * cb - g_n * sp + v * v * cg * cg * sp * math.tan(lat) / r
    vcp = vcp - 2.0 * omega * v * cg * (math.tan(gam) * cp * cl - sl) + w2 * r * sp * sl * cl
    out[5] = vcp / (v * cg)
    out[6] = -mdot


@njit(cache=True, inline="always")
def _aero_forces(y, alpha, p, atm, aero, fac):
    """(lift, drag) specific forces [m/s^2], density [kg/m^3] and Mach at the state, α held"""
    rad, s_ref = p[1], p[4]
    h0, dh, log_rho, sound = atm
    am, aa, cl_t, cd_t = aero
    v, m = y[3], y[6]
    rho, a = _air(y[0] - rad, h0, dh, log_rho, sound)
    rho *= fac[0]
    mach = v / a
    qs_m = 0.5 * rho * v * v * s_ref / m
    cl, cd = _bilinear2(mach, alpha, am, aa, cl_t, cd_t)
    lift = fac[1] * cl * qs_m
    drag = fac[2] * cd * qs_m
    return lift, drag, rho, mach


@njit(cache=True, inline="always")
def _stage(t, y, args, out):
    """dy/dt with (α, σ) held, into out: the RK4 stage of the compiled path"""
    p, atm, aero, alpha, bank, fac = args
    mu, rad, j2, omega = p[0], p[1], p[2], p[3]
    lift, drag, _, _ = _aero_forces(y, alpha, p, atm, aero, fac)
    g_r, g_n = _gravity(y[0], y[2], mu, rad, j2)
    _eom(y, lift, drag, 0.0, 0.0, 0.0, alpha, bank, g_r, g_n, omega, out)


@njit(cache=True)
def _command(y, mach, rad, law):
    """α, σ of the constant or scheduled law at the state"""
    var, pts, al, bk = law
    x = y[3] if var == 0 else (mach if var == 1 else y[0] - rad)
    return _interp1(x, pts, al), _interp1(x, pts, bk)


_rk4_step = njit(cache=True)(rk4_step_for(_stage))
_stop_values = njit(cache=True)(stop_values)
_crossed = njit(cache=True)(crossed)
_crossing_weight = njit(cache=True)(crossing_weight)


@njit(cache=True)
def _fly_one(y0, dt, t_max, p, atm, aero, law, limits, fac, heat_k, nose_radius, record):
    """One trajectory by the shared RK4 step and stops (as :func:`.integrate.fly_rk4`): the law commanded
    once per step and held. Returns peaks (g, q, Sutton–Graves heat flux; zero when ``record``), end
    time, state and stop code, and, if ``record``, every step's start and the end point with the held
    (α, σ)."""
    alt_min, skip_alt, speed_min, mach_min = limits
    n_rec = int(t_max / dt) + 2 if record else 1
    ts, ys, ctl = np.empty(n_rec), np.empty((7, n_rec)), np.empty((2, n_rec))
    y = y0.copy()
    y_new = np.empty(7)
    k = (np.empty(7), np.empty(7), np.empty(7), np.empty(7), np.empty(7))
    mach = y[3] / _air(y[0] - p[1], atm[0], atm[1], atm[2], atm[3])[1]
    g_old = _stop_values(y[0] - p[1], y[3], mach, alt_min, skip_alt, speed_min, mach_min)
    peak_g, peak_q, peak_h = 0.0, 0.0, 0.0
    t, n, code = 0.0, 0, 0
    alpha, bank = 0.0, 0.0
    while t < t_max - 1e-12:
        h = min(dt, t_max - t)
        alpha, bank = _command(y, mach, p[1], law)
        args = (p, atm, aero, alpha, bank, fac)
        lift, drag, rho, mach = _aero_forces(y, alpha, p, atm, aero, fac)
        g_r, g_n = _gravity(y[0], y[2], p[0], p[1], p[2])
        _eom(y, lift, drag, 0.0, 0.0, 0.0, alpha, bank, g_r, g_n, p[3], k[0])
        if record:
            ts[n], ys[:, n], ctl[0, n], ctl[1, n] = t, y, alpha, bank
            n += 1
        else:
            peak_g = max(peak_g, math.sqrt(lift * lift + drag * drag) / G0)
            peak_q = max(peak_q, 0.5 * rho * y[3] * y[3])
            if nose_radius > 0:
                peak_h = max(peak_h, heat_k * math.sqrt(rho / nose_radius) * y[3] ** 3)
        _rk4_step(t, y, h, args, k, y_new)
        mach = y_new[3] / _air(y_new[0] - p[1], atm[0], atm[1], atm[2], atm[3])[1]
        g_new = _stop_values(y_new[0] - p[1], y_new[3], mach, alt_min, skip_alt, speed_min, mach_min)
        for j in range(4):
            if _crossed(g_old[j], g_new[j]):
                w = _crossing_weight(g_old[j], g_new[j])
                y = y + w * (y_new - y)
                t, code = t + w * h, j + 1
                break
        if code:
            break
        g_old = g_new
        t += h
        y[:] = y_new
    if record:
        ts[n], ys[:, n], ctl[0, n], ctl[1, n] = t, y, alpha, bank
        n += 1
    return peak_g, peak_q, peak_h, t, y, code, ts[:n], ys[:, :n], ctl[:, :n]


@njit(cache=True, parallel=True)
def _batch(y0s, dt, t_max, p, atm, aero, law, limits, facs, heat_k, nose_radius):
    n = y0s.shape[1]
    out = np.empty((11, n))
    for k in prange(n):
        fac = (facs[0, k], facs[1, k], facs[2, k])
        g, q, hf, te, y, code, _, _, _ = _fly_one(
            y0s[:, k].copy(), dt, t_max, p, atm, aero, law, limits, fac, heat_k, nose_radius, False
        )
        out[0, k], out[1, k], out[2, k], out[3, k] = g, q, hf, te
        out[4:, k] = y
        out[10, k] = code
    return out


def _law_table(law):
    """(variable code, points, α, σ) of a constant or scheduled law; TypeError for any other."""
    if getattr(law, "deflections", None):
        raise TypeError("the compiled path takes constant-attitude or schedule guidance without deflections")
    if hasattr(law, "points"):
        code = {"speed": 0, "mach": 1, "altitude": 2}[law.variable]
        bank = law.bank if law.bank is not None else (0.0,) * len(law.points)
        pts = np.asarray(law.points, float)
        if pts.size == 1:
            return (
                code,
                np.array([pts[0], pts[0] + 1.0]),
                np.array(tuple(law.alpha) * 2, float),
                np.array(tuple(bank) * 2, float),
            )
        return code, pts, np.asarray(law.alpha, float), np.asarray(bank, float)
    if hasattr(law, "alpha") and hasattr(law, "bank") and not hasattr(law, "inner"):
        return 0, np.array([0.0, 1.0]), np.array([law.alpha] * 2, float), np.array([law.bank] * 2, float)
    raise TypeError("the compiled path takes constant-attitude or schedule guidance")


def _aero_table(aero):
    if isinstance(aero, ConstantAero):
        return (
            np.array([0.0, 100.0]),
            np.array([-np.pi, np.pi]),
            np.full((2, 2), aero.CL),
            np.full((2, 2), aero.CD),
        )
    if isinstance(aero, TableAero):
        return (
            np.asarray(aero.mach, float),
            np.asarray(aero.alpha, float),
            np.asarray(aero.CL, float).reshape(len(aero.mach), len(aero.alpha)),
            np.asarray(aero.CD, float).reshape(len(aero.mach), len(aero.alpha)),
        )
    raise TypeError("the compiled path takes ConstantAero or TableAero aerodynamics")


def compiled_inputs(vehicle, initial, law, planet, atmosphere, stop, gravity, rotation, tables=None):
    """(y0, planet parameters, atmosphere table, aero table, law table, stop limits, Ω) for the compiled
    integrator; TypeError when the model is not one it handles."""
    if vehicle.propulsion is not None:
        raise TypeError("the compiled path takes unpowered vehicles")
    guidance = _law_table(law)
    table = _aero_table(vehicle.aero)
    dyn = SphericalRotating.of(planet, gravity, rotation)
    atm = tables if tables is not None else atmosphere_table(atmosphere)
    p = (dyn.mu, dyn.radius, dyn.j2, dyn.omega, float(vehicle.reference_area))
    limits = stop.limits(initial.altitude)
    return dyn.initial(initial, vehicle.mass), p, atm, table, guidance, limits, dyn.omega


def compiled_batch(vehicle, initial, law, y0s, factors, planet, atmosphere, stop, step, dyn, heating):
    """Peaks, end times, end states and stop codes of a batch on the compiled path, or None when the
    model is not one it handles (Sutton–Graves heating or none)."""
    if stop.user:
        return None
    try:
        _, p, atm, table, law_t, limits, _ = compiled_inputs(
            vehicle,
            initial,
            law,
            planet,
            atmosphere,
            stop,
            "j2" if dyn.j2 else "point_mass",
            dyn.omega != 0.0,
        )
    except TypeError:
        return None
    nose = float(heating.nose_radius) if heating is not None else -1.0
    k = float(getattr(heating, "k", SUTTON_GRAVES_EARTH))
    out = _batch(y0s, step, stop.time_max, p, atm, table, law_t, limits, np.stack(factors), k, nose)
    peak_h = out[2] if heating is not None else np.full(y0s.shape[1], np.nan)
    return out[0], out[1], peak_h, out[3], out[4:10], out[10].astype(np.int64)


def atmosphere_table(atmosphere=US76_ATMOSPHERE, top: float = 300e3, step: float = 50.0):
    """(h0, dh, log ρ, a) on a uniform altitude grid for the compiled path."""
    h = np.arange(0.0, top + step, step)
    s = atmosphere(h, clamp=True)
    return 0.0, step, np.log(s.density), s.speed_of_sound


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
    """Compiled fixed-step entry. ``law``: constant attitude (attributes ``alpha``, ``bank``) or a schedule
    (``variable``, ``points``, ``alpha``, ``bank``), as reentry.guidance's ConstantAttitude and Schedule
    (recognized by their attributes: this layer does not import guidance); ``vehicle.aero``: ConstantAero
    or TableAero. Records every step's start and the end point with the (α, σ) held over each step; the
    derived quantities are then evaluated with ``atmosphere`` itself."""
    stop = stop or StopConditions()
    if stop.user:
        raise TypeError("the compiled path takes no user stop events")
    y0, p, atm, table, law_t, limits, _ = compiled_inputs(
        vehicle, initial, law, planet, atmosphere, stop, gravity, rotation, tables
    )
    *_, code, ts, ys, ctl = _fly_one(
        y0, step, stop.time_max, p, atm, table, law_t, limits, (1.0, 1.0, 1.0), 0.0, -1.0, True
    )
    system = FlightSystem(SphericalRotating.of(planet, gravity, rotation), vehicle, atmosphere)
    controls = Controls(ctl[0].copy(), ctl[1].copy(), np.zeros(ts.size))
    return build_trajectory(ts, ys, controls, STOP_REASONS[code], system, planet, initial)
