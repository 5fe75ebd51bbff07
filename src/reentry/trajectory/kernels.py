"""Scalar compiled kernels (numba) of the compiled flight path: table lookups, gravity, the equations of
motion of :mod:`.eom` for one trajectory, the air data and forces of a state, and the compiled forms of
the guidance-law families that ``reentry.guidance`` builds (:class:`CompiledLaw`).

The equations are compiled copies of :mod:`.eom`'s, the law kernel a compiled copy of the laws'
``command`` (piecewise-linear schedules on speed, Mach or altitude; 003 drag tracking with its pre-entry
capture latch and lateral logic); tests check each copy against its definition on random states
(tests/trajectory/test_dynamics.py, tests/guidance/test_compiled_laws.py). This layer knows no law
class: a law gives its :class:`CompiledLaw` through a ``compiled_law()`` method.

Packs passed to the kernels (plain arrays and tuples, so one compiled signature serves every case):

- ``sysp``: float array (mu, planet radius, J2, Ω, reference area, C_S, planar flag), :func:`system_pack`;
- ``atm``: (h0 [m], dh [m], ln ρ table, speed-of-sound table) on a uniform altitude grid;
- ``aero``: (Mach axis, α axis [rad], C_L table, C_D table), bilinear, clamped at the edges;
- ``fac``: (density, lift, drag) multipliers (Monte Carlo dispersions; 1 for a nominal flight).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

FloatArray = np.ndarray

#: law kinds of :class:`CompiledLaw`
SCHEDULE, DRAG_TRACKING = 0, 1
#: lateral modes of a drag-tracking law: none (bank on the positive side), one side, dead-band reversals
LATERAL_NONE, LATERAL_ONE_SIDE, LATERAL_DEADBAND = 0, 1, 2


class CompiledLaw(NamedTuple):
    """A guidance law as numbers. ``kind``: :data:`SCHEDULE` or :data:`DRAG_TRACKING`; ``variable``: the
    schedule's variable (0 speed [m/s], 1 Mach, 2 altitude [m]); ``points``, ``alpha``, ``bank``
    [rad]: the schedule (α_ref for drag tracking, whose bank column is unused); ``reference``: rows
    (speed [m/s], drag acceleration [m/s²], d ln a_ref/dV [s/m]); ``gains``: (k_d, k_ḣ, k_α, scale
    height [m], μ [m³/s²], Ω [rad/s], pre-entry capture drag [m/s²], the law's reference area [m²],
    lateral mode, target crossrange [m], dead-band [m], dead-band reference speed [m/s], planet radius
    [m]); ``normal``: the reference plane's unit normal (crossrange = R asin(p·n)); ``aero``: the law's
    own (Mach, α, C_L, C_D) tables; ``state0``: initial law state (tracking latch 0/1, bank side ±1,
    reversal count)."""

    kind: int
    variable: int
    points: FloatArray
    alpha: FloatArray
    bank: FloatArray
    reference: FloatArray
    gains: FloatArray
    normal: FloatArray
    aero: tuple
    state0: FloatArray


@njit(cache=True, inline="always")
def interp1(x, xs, ys):
    """np.interp: piecewise linear, held beyond the ends"""
    n = xs.size
    if x <= xs[0]:
        return ys[0]
    if x >= xs[n - 1]:
        return ys[n - 1]
    i = np.searchsorted(xs, x, side="right") - 1
    return ys[i] + (x - xs[i]) * ((ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]))


@njit(cache=True, inline="always")
def bilinear2(x, y, xs, ys, tab_a, tab_b):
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
def air(h, atm):
    """(ρ [kg/m³], a [m/s]) at altitude h [m]: ln ρ and a linear on the uniform table, clamped"""
    h0, dh, log_rho, sound = atm
    s = min(max((h - h0) / dh, 0.0), log_rho.size - 1.0)
    i = min(int(s), log_rho.size - 2)
    w = s - i
    rho = math.exp(log_rho[i] + w * (log_rho[i + 1] - log_rho[i]))
    return rho, sound[i] + w * (sound[i + 1] - sound[i])


@njit(cache=True, inline="always")
def gravity(r, lat, mu, rad, j2):
    """compiled copy of :func:`.eom.gravity_components` (inward radial, northward)"""
    g = mu / (r * r)
    if j2 == 0.0:
        return g, 0.0
    k = j2 * (rad / r) ** 2
    s = math.sin(lat)
    return g * (1.0 - 1.5 * k * (3.0 * s * s - 1.0)), -3.0 * g * k * s * math.cos(lat)


@njit(cache=True, inline="always")
def spherical_eom(y, lift, drag, side, thrust, mdot, alpha, bank, g_r, g_n, omega, out):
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
def planar_eom(y, lift, drag, mu, radius, out):
    """compiled copy of :func:`.eom.planar_derivatives` (unpowered), into out"""
    h, v, gam = y[1], y[2], y[3]
    r = radius + h
    sg, cg = math.sin(gam), math.cos(gam)
    ga = mu / (r * r) - (v * cg) ** 2 / r
    out[0] = v * cg
    out[1] = v * sg
    out[2] = -drag - ga * sg
    out[3] = (lift - ga * cg) / v
    out[4] = 0.0


@njit(cache=True, inline="always")
def view(y, sysp):
    """(r, λ, φ, V, γ, ψ, m, h) of a state vector: the spherical view of :mod:`.dynamics`"""
    rad = sysp[1]
    if sysp[6] != 0.0:
        return rad + y[1], y[0] / rad, 0.0, y[2], y[3], 0.5 * math.pi, y[4], y[1]
    return y[0], y[1], y[2], y[3], y[4], y[5], y[6], y[0] - rad


@njit(cache=True, inline="always")
def air_data(y, sysp, atm, fac):
    """the view of the state and the (dispersed) density and Mach there"""
    r, lon, lat, v, gam, psi, m, h = view(y, sysp)
    rho, a = air(h, atm)
    return r, lon, lat, v, gam, psi, m, h, rho * fac[0], v / a


@njit(cache=True, inline="always")
def derivative(y, r, lat, v, m, rho, mach, alpha, bank, sysp, aero, fac, out):
    """dy/dt of (α, σ) held at a state of known air data, into out; returns the (lift, drag, side)
    specific forces [m/s²] (:meth:`.system.FlightSystem.forces` for table or constant aerodynamics)"""
    am, aa, cl_t, cd_t = aero
    qs_m = 0.5 * rho * v * v * sysp[4] / m
    cl, cd = bilinear2(mach, alpha, am, aa, cl_t, cd_t)
    lift = fac[1] * cl * qs_m
    drag = fac[2] * cd * qs_m
    side = sysp[5] * qs_m
    if sysp[6] != 0.0:
        planar_eom(y, lift, drag, sysp[0], sysp[1], out)
    else:
        g_r, g_n = gravity(r, lat, sysp[0], sysp[1], sysp[2])
        spherical_eom(y, lift, drag, side, 0.0, 0.0, alpha, bank, g_r, g_n, sysp[3], out)
    return lift, drag, side


@njit(cache=True)
def law_command(law, state, r, lon, lat, v, gam, psi, m, h, rho, mach, new_state):
    """(α, σ) of the law at a flight state, its law state ``state`` frozen; the new law state goes into
    ``new_state``. Compiled copy of the laws' ``command`` (Schedule, ConstantAttitude, DragTracking with
    LateralLogic), checked against them by a test."""
    x = v if law.variable == 0 else (mach if law.variable == 1 else h)
    alpha0 = interp1(x, law.points, law.alpha)
    new_state[0], new_state[1], new_state[2] = state[0], state[1], state[2]
    if law.kind == SCHEDULE:
        return alpha0, interp1(x, law.points, law.bank)
    return _drag_tracking(law, state, r, lon, lat, v, gam, psi, m, rho, mach, alpha0, new_state)


@njit(cache=True, inline="always")
def _drag_tracking(law, state, r, lon, lat, v, gam, psi, m, rho, mach, alpha0, new_state):
    """003 §6(c) drag tracking (reentry.guidance.DragTracking.command), α_ref = alpha0"""
    k_d, k_h, k_a, scale_h, mu, omega, entry_drag, s_ref = law.gains[:8]
    am, aa, cl_t, cd_t = law.aero
    cl, cd = bilinear2(mach, alpha0, am, aa, cl_t, cd_t)
    a_d = cd * (0.5 * rho * v * v) * s_ref / m
    ref = law.reference
    a_ref, dln = interp1(v, ref[0], ref[1]), interp1(v, ref[0], ref[2])
    cos_lat = math.cos(lat)
    # reentry.planet.glide_gravity
    g_eff = mu / r**2 - v**2 / r - 2.0 * omega * v * cos_lat * math.sin(psi) - omega**2 * r * cos_lat**2
    ld = cl / cd if cd > 0 else 0.0
    ldv_ref = g_eff / max(a_ref, 1e-9)
    vdot = -a_ref
    hdot_ref = -scale_h * (dln * vdot - 2.0 * vdot / v)
    hdot = v * math.sin(gam)
    ldv_cmd = ldv_ref + k_d * (a_d - a_ref) - k_h * (hdot - hdot_ref)
    alpha = alpha0 + k_a * (a_d - a_ref)
    ratio = min(max(ldv_cmd / (ld if ld > 0 else 1e-9), -1.0), 1.0)
    tracking = state[0] != 0.0 or (a_d >= entry_drag and hdot >= hdot_ref)
    new_state[0] = 1.0 if tracking else 0.0
    bank = math.acos(ratio) if (tracking and v >= ref[0, 0]) else 0.0
    mode = law.gains[8]
    if mode == LATERAL_ONE_SIDE:
        bank *= state[1]
    elif mode == LATERAL_DEADBAND:
        target, band0, v_ref, radius = law.gains[9], law.gains[10], law.gains[11], law.gains[12]
        n = law.normal
        c = math.cos(lat)
        dot = c * math.cos(lon) * n[0] + c * math.sin(lon) * n[1] + math.sin(lat) * n[2]
        err = radius * math.asin(min(max(dot, -1.0), 1.0)) - target
        band = band0 * v / v_ref
        side = state[1]
        # bank right (sign +1) decreases crossrange; reverse when the error grows past the band
        if err > band and side < 0:
            side = 1.0
            new_state[2] = state[2] + 1.0
        elif err < -band and side > 0:
            side = -1.0
            new_state[2] = state[2] + 1.0
        new_state[1] = side
        bank *= side
    return alpha, bank


def aero_pack(aero) -> tuple:
    """(Mach, α, C_L, C_D) tables of a TableAero or ConstantAero (two-point axes where degenerate);
    TypeError for any other aerodynamic model."""
    cl_const = getattr(aero, "CL", None)
    if np.ndim(cl_const) == 0 and cl_const is not None and not hasattr(aero, "mach"):
        return (
            np.array([0.0, 100.0]),
            np.array([-np.pi, np.pi]),
            np.full((2, 2), float(aero.CL)),
            np.full((2, 2), float(aero.CD)),
        )
    if not all(hasattr(aero, k) for k in ("mach", "alpha", "CL", "CD")):
        raise TypeError("the compiled path takes ConstantAero or TableAero aerodynamics")
    m, a = np.asarray(aero.mach, float), np.asarray(aero.alpha, float)
    cl = np.asarray(aero.CL, float).reshape(m.size, a.size)
    cd = np.asarray(aero.CD, float).reshape(m.size, a.size)
    if m.size < 2:
        m, cl, cd = np.array([m[0], m[0] + 1.0]), np.repeat(cl, 2, 0), np.repeat(cd, 2, 0)
    if a.size < 2:
        a, cl, cd = np.array([a[0], a[0] + 1.0]), np.repeat(cl, 2, 1), np.repeat(cd, 2, 1)
    return m, a, np.ascontiguousarray(cl), np.ascontiguousarray(cd)


def side_coefficient(aero) -> float:
    """C_S of a constant model (a table has none)."""
    return float(getattr(aero, "CS", 0.0)) if not hasattr(aero, "mach") else 0.0


def system_pack(mu, radius, j2, omega, reference_area, cs, planar) -> FloatArray:
    """``sysp`` of the module docstring."""
    return np.array([mu, radius, j2, omega, reference_area, cs, 1.0 if planar else 0.0])


def schedule_law(variable: str, points, alpha, bank=None) -> CompiledLaw:
    """The :class:`CompiledLaw` of a piecewise-linear α, σ schedule (one point: held constant)."""
    code = {"speed": 0, "mach": 1, "altitude": 2}[variable]
    pts = np.atleast_1d(np.asarray(points, float))
    al = np.atleast_1d(np.asarray(alpha, float))
    bk = np.zeros_like(al) if bank is None else np.atleast_1d(np.asarray(bank, float))
    if pts.size == 1:
        pts, al, bk = np.array([pts[0], pts[0] + 1.0]), np.repeat(al, 2), np.repeat(bk, 2)
    dummy = np.zeros((3, 2))
    dummy[0] = (0.0, 1.0)
    return CompiledLaw(
        SCHEDULE, code, pts, al, bk, dummy, np.zeros(13), np.zeros(3), aero_pack_dummy(),
        np.array([0.0, 1.0, 0.0]),
    )  # fmt: skip


def aero_pack_dummy() -> tuple:
    """a constant zero table: the aero of a law that needs none"""
    return np.array([0.0, 1.0]), np.array([0.0, 1.0]), np.zeros((2, 2)), np.zeros((2, 2))
