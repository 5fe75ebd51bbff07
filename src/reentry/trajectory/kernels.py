"""Scalar compiled kernels (numba) of the compiled flight path: table lookups, gravity, the equations of
motion of :mod:`.eom` for one trajectory, the air data and forces of a state, and the compiled forms of
the guidance-law families that ``reentry.guidance`` builds (:class:`CompiledLaw`).

The equations are compiled copies of :mod:`.eom`'s, the law kernel a compiled copy of the laws'
``command`` (piecewise-linear schedules on speed, Mach or altitude; 003 drag tracking with its pre-entry
capture latch and lateral logic); tests check each copy against its definition on random states
(tests/trajectory/test_dynamics.py, tests/guidance/test_compiled_laws.py). This layer knows no law
class: a law gives its :class:`CompiledLaw` through a ``compiled_law()`` method.

The kernels take one flat float array ``d`` (:func:`.packing.pack`: planet and vehicle constants, the
tabulated atmosphere, the aerodynamic tables and the law, at offsets its header holds), a work array
``w`` (the law state frozen over a step and the new one, :func:`law_state`) and ``fac``, the (density,
lift, drag) multipliers (Monte Carlo dispersions; 1 for a nominal flight). Parts: ``sysp``
(:func:`.packing.system_pack`: μ, planet radius, J2, Ω, reference area, C_S, planar flag); the atmosphere
(h0 [m], dh [m], ln ρ, a on a uniform altitude grid); the aerodynamics (Mach axis, α axis [rad],
C_L, C_D tables, bilinear, clamped at the edges).

The hot callers compute a state's sines and cosines once (:func:`state_trig`) and pass them to the law
(:func:`law_command_at`) and the equations (:func:`derivative_sc`, with :func:`unpowered_eom_sc`, the
compiled path's thrust-free form of :func:`spherical_eom`): the same numbers as the plain forms. The
``_sc`` forms take or give the bank by its sine and cosine: the RK4 stages of a step hold one bank
(found once per step, the same numbers), and the adaptive stages fly drag tracking's σ = ± arccos ρ as
cos σ = ρ, sin σ = ± √((1 − ρ)(1 + ρ)) (:func:`law_command_sc`; the same to rounding).

The compiled functions use numba's numpy error model: a division by zero gives inf or NaN, as the
numpy reference path does, instead of a per-division check raising ZeroDivisionError.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit
from numba.core import cgutils
from numba.extending import intrinsic

from reentry.trajectory.jit import INLINE
from reentry.trajectory.lookup import (  # noqa: F401  (re-exported: tests and the compiled copies use them)
    _bilinear_cell,
    _find,
    _find_near,
    bilinear2,
    bilinear_near,
    interp1,
    interp_near,
)

FloatArray = np.ndarray

#: :func:`node_time_near`: a step ends this fraction of its length short of the speed where drag tracking
#: ends (a jump of the bank), the extrapolation's error smaller
JUMP_MARGIN = 1e-6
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


# Layout of the flat pack ``D`` (one float array, so a hot call carries one array, not dozens: numba
# reference-counts every array it passes): the system block, then the tables at the offsets it holds.
MU, RADIUS, J2, OMEGA, S_REF, CS, PLANAR = range(7)
ATM_H0, ATM_DH, ATM_N, ATM_LOG_RHO, ATM_SOUND = range(7, 12)
AERO_NM, AERO_NA, AERO_AT, LAW_AT = range(12, 16)
#: 1 when the law's aerodynamic tables are the vehicle's (its C_L, C_D at the flown Mach and α are reused)
SAME_AERO = 16
#: offset of the atmosphere's density at its nodes, exp(ln ρ) (:func:`air`)
ATM_RHO = 17
#: offset and count of the altitudes [m] of the atmosphere table's kinks (a layer boundary's nodes, where
#: the slope of ln ρ or a jumps: :func:`.packing.atmosphere_kinks`), nodes of :func:`node_time_near`
ATM_KINK_AT, ATM_NK = 18, 19
HEADER = 20
# Layout of the work array ``w`` of a flight (:func:`law_state`): the law state frozen over the step
# (3) and the new one (3); the Mach number, α and (C_L, C_D) of the law's last table lookup; the table
# intervals found by the last lookup on each axis (hints: the next lookup starts there and walks, a step
# or two along a trajectory, instead of bisecting)
W_MACH, W_ALPHA, W_CL, W_CD = 6, 7, 8, 9
H_AERO_M, H_AERO_A, H_LAW_M, H_LAW_A, H_SCHED, H_REF = range(10, 16)
# drag tracking's capture: W_HOLD (1: the latch held open at every command, its condition not tested: the
# adaptive path's stages before the capture, which it locates on the dense output) and W_MARGIN (the
# condition's margin at the last command, min(a_D - capture drag, ḣ - ḣ_ref): captured when >= 0)
W_HOLD, W_MARGIN = 16, 17
# the time of the last :func:`node_time_near` call (NaN: none yet) and the rates of speed, altitude and
# Mach it found there (their accelerations by a difference at the next call)
W_NODE_T, W_NODE_V, W_NODE_H, W_NODE_M = 18, 19, 20, 21
#: the interval of the last lookup on the atmosphere's kinks (a hint, as H_AERO_M…)
H_ATM = 22
#: :func:`node_time_near`'s time [s] to the nearest node it passed over (within its lead; inf: none)
W_NODE_SKIP = 23
W_SIZE = 24
# law block, from D[LAW_AT]: kind, variable, points, reference rows, gains (13), normal (3), state0 (3),
# law-aero sizes, then points, α, σ, reference speed, drag, slope, law-aero Mach, α, C_L, C_D
L_KIND, L_VAR, L_NP, L_NR, L_GAINS, L_NORMAL, L_STATE0, L_NM, L_NA, L_DATA = 0, 1, 2, 3, 4, 17, 20, 23, 24, 25


@intrinsic
def borrowed(typingctx, arr):
    """A view of the array ``arr`` that carries no reference (its meminfo is null), for the hot loops: the
    caller keeps ``arr`` alive while the view is used. Every array passed to an inlined kernel, unpacked
    from a tuple or rebound is otherwise reference-counted by an atomic increment and decrement, which
    LLVM's reference-count pruning does not remove across the kernels' branches and loops (measured:
    ~40 % of an RK4 step of the compiled path); on a view without meminfo they are a null test."""

    def codegen(context, builder, sig, args):
        src = context.make_array(sig.args[0])(context, builder, args[0])
        dst = context.make_array(sig.return_type)(context, builder)
        dst.meminfo = cgutils.get_null_value(dst.meminfo.type)
        dst.parent = cgutils.get_null_value(dst.parent.type)
        dst.nitems, dst.itemsize, dst.data = src.nitems, src.itemsize, src.data
        dst.shape, dst.strides = src.shape, src.strides
        return dst._getvalue()

    return arr(arr), codegen


#: largest |x| for which :func:`air` takes exp(x) as its Taylor polynomial to x⁵ (error x⁶/720 < 6e-18)
EXP_SMALL = 4e-3


@njit(cache=True, inline=INLINE, error_model="numpy")
def air(h, d):
    """(ρ [kg/m³], a [m/s]) at altitude h [m]: ln ρ and a linear on the uniform table, clamped. ρ is the
    node's density times exp(x), x = frac Δln ρ, by its Taylor polynomial where |x| <= :data:`EXP_SMALL`
    (5 m cells: |x| < 1e-3 below ~150 km): no library call on the stages' chain of dependent operations
    (the same ρ to rounding, ~2e-16; the sum ln ρ_i + x of the library form rounds at ~1e-15)"""
    n = int(d[ATM_N])
    s = min(max((h - d[ATM_H0]) * (1.0 / d[ATM_DH]), 0.0), n - 1.0)
    # max(…, 0): a NaN altitude passes the clamps and int(NaN) is the most negative integer, an index
    # far outside the table (a segmentation fault); node 0 then, the NaN carried on by frac
    i = max(min(int(s), n - 2), 0)
    frac = s - i
    lr, sa = int(d[ATM_LOG_RHO]) + i, int(d[ATM_SOUND]) + i
    x = frac * (d[lr + 1] - d[lr])
    if abs(x) <= EXP_SMALL:
        x2 = x * x
        rho = d[int(d[ATM_RHO]) + i] * (
            (1.0 + x) + x2 * ((0.5 + x * (1.0 / 6.0)) + x2 * (1.0 / 24.0 + x * (1.0 / 120.0)))
        )
    else:
        rho = math.exp(d[lr] + x)
    return rho, d[sa] + frac * (d[sa + 1] - d[sa])


@njit(cache=True, inline=INLINE, error_model="numpy")
def gravity(r, lat, mu, rad, j2):
    """compiled copy of :func:`.eom.gravity_components` (inward radial, northward)"""
    g = mu / (r * r)
    if j2 == 0.0:
        return g, 0.0
    k = j2 * (rad / r) ** 2
    s = math.sin(lat)
    return g * (1.0 - 1.5 * k * (3.0 * s * s - 1.0)), -3.0 * g * k * s * math.cos(lat)


@njit(cache=True, inline=INLINE, error_model="numpy")
def gravity_at(r, sl, cl, mu, rad, j2):
    """:func:`gravity` with sin λ, cos λ given (the same numbers)"""
    g = mu / (r * r)
    if j2 == 0.0:
        return g, 0.0
    k = j2 * (rad / r) ** 2
    return g * (1.0 - 1.5 * k * (3.0 * sl * sl - 1.0)), -3.0 * g * k * sl * cl


@njit(cache=True, inline=INLINE, error_model="numpy")
def state_trig(gam, psi, lat):
    """(sin γ, cos γ, sin ψ, cos ψ, sin φ, cos φ) of a state, computed once for the law and the equations"""
    return math.sin(gam), math.cos(gam), math.sin(psi), math.cos(psi), math.sin(lat), math.cos(lat)


@njit(cache=True, inline=INLINE, error_model="numpy")
def _spherical_eom_at(y, trig, lift, drag, side, axial, normal, mdot, bank, g_r, g_n, omega, out):
    """the spherical equations of :func:`.eom.spherical_derivatives` with the state's sines and cosines
    given (``trig``, :func:`state_trig`) and the thrust by its components along the velocity
    (``axial`` = T cos α) and normal to it in the lift direction (``normal`` = T sin α), into out"""
    sb, cb = math.sin(bank), math.cos(bank)
    _spherical_eom_sc(y, trig, lift, drag, side, axial, normal, mdot, sb, cb, g_r, g_n, omega, out)


@njit(cache=True, inline=INLINE, error_model="numpy")
def _spherical_eom_sc(y, trig, lift, drag, side, axial, normal, mdot, sb, cb, g_r, g_n, omega, out):
    """:func:`_spherical_eom_at` with the bank angle's sine and cosine given"""
    r, v = y[0], y[3]
    sg, cg, sp, cp, sl, cl = trig
    lift_t = lift + normal
    w2 = omega * omega
    out[0] = v * sg
    out[1] = v * cg * sp / (r * cl)
    out[2] = v * cg * cp / r
    dv = axial - drag + (-g_r * sg + g_n * cg * cp)
    out[3] = dv + w2 * r * cl * (sg * cl - cg * sl * cp)
    vg = lift_t * cb - side * sb + (-g_r * cg - g_n * sg * cp) + v * v * cg / r + 2.0 * omega * v * cl * sp
    vg = vg + w2 * r * cl * (cg * cl + sg * cp * sl)
    out[4] = vg / v
    # tan φ = sin φ / cos φ, tan γ = sin γ / cos γ: two transcendental calls fewer than eom's own form
    vcp = lift_t * sb + side * cb - g_n * sp + v * v * cg * cg * sp * (sl / cl) / r
    vcp = vcp - 2.0 * omega * v * cg * ((sg / cg) * cp * cl - sl) + w2 * r * sp * sl * cl
    out[5] = vcp / (v * cg)
    out[6] = -mdot


@njit(cache=True, inline=INLINE, error_model="numpy")
def unpowered_eom_sc(y, lift, drag, side, alpha, sb, cb, g_r, g_n, omega, trig, out):
    """:func:`spherical_eom` without thrust or mass flow, the state's sines and cosines (:func:`state_trig`)
    and the bank angle's given: the same numbers without sin α, cos α (the thrust terms are zeros there,
    kept as 0·α so that a NaN or infinite α still makes the derivative NaN, as there)"""
    zero = 0.0 * alpha
    _spherical_eom_sc(y, trig, lift, drag, side, zero, zero, 0.0, sb, cb, g_r, g_n, omega, out)


@njit(cache=True, inline=INLINE, error_model="numpy")
def spherical_eom(y, lift, drag, side, thrust, mdot, alpha, bank, g_r, g_n, omega, out):
    """compiled copy of :func:`.eom.spherical_derivatives` (checked against it by a test), into out"""
    trig = state_trig(y[4], y[5], y[2])
    axial, normal = thrust * math.cos(alpha), thrust * math.sin(alpha)
    _spherical_eom_at(y, trig, lift, drag, side, axial, normal, mdot, bank, g_r, g_n, omega, out)


@njit(cache=True, inline=INLINE, error_model="numpy")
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


@njit(cache=True, inline=INLINE, error_model="numpy")
def air_data(y, d, fac):
    """(r, λ, φ, V, γ, ψ, m, h) of a state vector (the spherical view of :mod:`.dynamics`) and the
    (dispersed) density and Mach there"""
    rad = d[RADIUS]
    if d[PLANAR] != 0.0:
        r, lon, lat, v, gam, psi, m, h = rad + y[1], y[0] / rad, 0.0, y[2], y[3], 0.5 * math.pi, y[4], y[1]
    else:
        r, lon, lat, v, gam, psi, m, h = y[0], y[1], y[2], y[3], y[4], y[5], y[6], y[0] - rad
    rho, a = air(h, d)
    return r, lon, lat, v, gam, psi, m, h, rho * fac[0], v / a


@njit(cache=True, inline=INLINE, error_model="numpy")
def derivative_held(y, r, lat, v, m, rho, mach, alpha, sb, cb, d, w, fac, out):
    """:func:`derivative_sc` with the state's :func:`state_trig` computed here (an RK4 stage, the bank
    held by its sine and cosine)"""
    trig = state_trig(y[4], y[5], lat) if d[PLANAR] == 0.0 else (0.0, 1.0, 1.0, 0.0, 0.0, 1.0)
    return derivative_sc(y, r, v, m, rho, mach, alpha, sb, cb, d, w, fac, trig, out)


@njit(cache=True, inline=INLINE, error_model="numpy")
def derivative_sc(y, r, v, m, rho, mach, alpha, sb, cb, d, w, fac, trig, out):
    """dy/dt of (α, σ) held at a state of known air data, the state's :func:`state_trig` and the bank's
    sine and cosine given, into out; returns the (lift, drag, side) specific forces [m/s²]
    (:meth:`.system.FlightSystem.forces` for table or constant aerodynamics). Where the law has just
    looked up the same tables at this Mach number and α, its C_L, C_D are used."""
    qs_m = 0.5 * rho * v * v * d[S_REF] / m
    return derivative_q(y, r, v, qs_m, mach, alpha, sb, cb, d, w, fac, trig, out)


@njit(cache=True, inline=INLINE, error_model="numpy")
def derivative_q(y, r, v, qs_m, mach, alpha, sb, cb, d, w, fac, trig, out):
    """:func:`derivative_sc` with q S / m given"""
    if d[SAME_AERO] != 0.0 and mach == w[W_MACH] and alpha == w[W_ALPHA]:
        cl, cd = w[W_CL], w[W_CD]
    else:
        o, nm, na = int(d[AERO_AT]), int(d[AERO_NM]), int(d[AERO_NA])
        cl, cd = bilinear_near(mach, alpha, d, o, nm, na, w, H_AERO_M, H_AERO_A)
    lift = fac[1] * cl * qs_m
    drag = fac[2] * cd * qs_m
    side = d[CS] * qs_m
    if d[PLANAR] != 0.0:
        planar_eom(y, lift, drag, d[MU], d[RADIUS], out)
    else:
        g_r, g_n = gravity_at(r, trig[4], trig[5], d[MU], d[RADIUS], d[J2])
        unpowered_eom_sc(y, lift, drag, side, alpha, sb, cb, g_r, g_n, d[OMEGA], trig, out)
    return lift, drag, side


@njit(cache=True, inline=INLINE, error_model="numpy")
def _time_to_node(x, rate, acc, d, o, n, w, k, lead):
    """time [s] for x, moving at ``rate`` with acceleration ``acc``, to reach the first node of the axis
    d[o:o+n] ahead of where it is after ``lead`` [s] (inf when none is ahead; the root of the quadratic,
    the linear time where it has none); the interval found from the hint w[k] (:func:`_find_near`). The
    time of the nearest node passed over (within the lead) lowers w[W_NODE_SKIP]."""
    x_lead = x + rate * lead
    if rate > 0.0:
        if x_lead < d[o]:
            j = 0
        elif x_lead >= d[o + n - 1]:
            j = n
        else:
            j = _find_near(x_lead, d, o, n, w, k) + 1
        s = j - 1  # nodes in (x, x_lead] are passed over: the nearest is the first above x
        while s > 0 and d[o + s - 1] > x:
            s -= 1
        if s >= 0 and d[o + s] > x:
            w[W_NODE_SKIP] = min(w[W_NODE_SKIP], _reach_time(d[o + s] - x, rate, acc))
        if j >= n:
            return math.inf
    elif rate < 0.0:
        if x_lead <= d[o]:
            j = -1
        elif x_lead > d[o + n - 1]:
            j = n - 1
        else:
            j = _find_near(x_lead, d, o, n, w, k)
            j = j if d[o + j] < x_lead else j - 1
        s = j + 1  # nodes in [x_lead, x) are passed over: the nearest is the last below x
        while s < n - 1 and d[o + s + 1] < x:
            s += 1
        if s < n and d[o + s] < x:
            w[W_NODE_SKIP] = min(w[W_NODE_SKIP], _reach_time(d[o + s] - x, rate, acc))
        if j < 0:
            return math.inf
    else:
        return math.inf
    return _reach_time(d[o + j] - x, rate, acc)


@njit(cache=True, inline=INLINE, error_model="numpy")
def _reach_time(gap, rate, acc):
    """time [s] to cover ``gap`` at ``rate`` with acceleration ``acc`` (same sign as the rate): the root
    of gap = rate τ + acc τ²/2 nearer zero, in the form without cancellation; gap / rate where none"""
    disc = rate * rate + 2.0 * acc * gap
    if acc == 0.0 or not disc > 0.0:
        return gap / rate
    return 2.0 * gap / (rate + math.copysign(math.sqrt(disc), rate))


@njit(cache=True, error_model="numpy")
def node_time(y, f, d, fac):
    """Predicted time [s] from the state y, moving at dy/dt = f, to the next node of a piecewise-linear
    table the right-hand side reads (each table's variable extrapolated linearly): the atmosphere's
    kinks (altitude, :data:`ATM_KINK_AT`), the law's schedule
    (speed, Mach or altitude; its α too), the drag-tracking reference (speed) and the law's and the
    vehicle's aerodynamic tables (Mach, α; α as the schedule's α_ref, the vehicle's α axis only where
    the law flies α_ref itself). The right-hand side has a kink there; inf when none is ahead."""
    return node_time_near(0.0, y, f, d, fac, law_state(d), 0.0)


@njit(cache=True, error_model="numpy", _nrt=False)
def node_time_near(t, y, f, d, fac, w, lead):
    """:func:`node_time` at time t [s] of the first node of each table beyond the ``lead`` [s] (a node
    that close is passed over: the next one of its table counts), each variable extrapolated with the
    acceleration of its rate since the last call (``W_NODE_T``; linearly at the first), the tables'
    intervals walked from the hints of the flight's work array ``w`` (updated; the same intervals, so
    the same time, as the bisections of :func:`_find`); the law's aerodynamic tables skipped where they
    are the vehicle's (:data:`SAME_AERO`: the same nodes)"""
    if d[PLANAR] != 0.0:
        v, v_dot, h, h_dot = y[2], f[2], y[1], f[1]
    else:
        v, v_dot, h, h_dot = y[3], f[3], y[0] - d[RADIUS], f[0]
    n_atm = int(d[ATM_N])
    s = min(max((h - d[ATM_H0]) / d[ATM_DH], 0.0), n_atm - 1.0)
    i = max(min(int(s), n_atm - 2), 0)  # a NaN altitude: node 0, as in air
    sa = int(d[ATM_SOUND]) + i
    a = d[sa] + (s - i) * (d[sa + 1] - d[sa])
    a_dot = (d[sa + 1] - d[sa]) / d[ATM_DH] * h_dot
    mach, mach_dot = v / a, v_dot / a - v * a_dot / (a * a)
    # the rates' accelerations since the last call (none at the first, or after a NaN)
    dt = t - w[W_NODE_T]
    v_acc, h_acc, m_acc = 0.0, 0.0, 0.0
    if dt > 0.0:
        v_acc = (v_dot - w[W_NODE_V]) / dt
        h_acc = (h_dot - w[W_NODE_H]) / dt
        m_acc = (mach_dot - w[W_NODE_M]) / dt
        v_acc = v_acc if math.isfinite(v_acc) else 0.0
        h_acc = h_acc if math.isfinite(h_acc) else 0.0
        m_acc = m_acc if math.isfinite(m_acc) else 0.0
    w[W_NODE_T], w[W_NODE_V], w[W_NODE_H], w[W_NODE_M] = t, v_dot, h_dot, mach_dot
    w[W_NODE_SKIP] = math.inf
    o = int(d[LAW_AT])
    var, n = d[o + L_VAR], int(d[o + L_NP])
    if var == 0.0:
        x, x_dot, x_acc = v, v_dot, v_acc
    elif var == 1.0:
        x, x_dot, x_acc = mach, mach_dot, m_acc
    else:
        x, x_dot, x_acc = h, h_dot, h_acc
    p = o + L_DATA
    tau = _time_to_node(x, x_dot, x_acc, d, p, n, w, H_SCHED, lead)
    # α_ref and its rate on the schedule's interval (interp1's value, from the same interval)
    if x <= d[p] or x >= d[p + n - 1]:
        alpha0, alpha_dot, alpha_acc = interp1(x, d, p, p + n, n), 0.0, 0.0
    else:
        j = _find_near(x, d, p, n, w, H_SCHED)
        slope = (d[p + n + j + 1] - d[p + n + j]) / (d[p + j + 1] - d[p + j])
        alpha0, alpha_dot, alpha_acc = d[p + n + j] + (x - d[p + j]) * slope, slope * x_dot, slope * x_acc
    oa, nm, na = int(d[AERO_AT]), int(d[AERO_NM]), int(d[AERO_NA])
    tau = min(tau, _time_to_node(mach, mach_dot, m_acc, d, oa, nm, w, H_AERO_M, lead))
    tracking = d[o + L_KIND] == DRAG_TRACKING
    alpha_nodes = not tracking or d[o + L_GAINS + 2] == 0.0
    if alpha_nodes:
        tau = min(tau, _time_to_node(alpha0, alpha_dot, alpha_acc, d, oa + nm, na, w, H_AERO_A, lead))
    if tracking:
        nr = int(d[o + L_NR])
        ref = p + 3 * n
        tau = min(tau, _time_to_node(v, v_dot, v_acc, d, ref, nr, w, H_REF, lead))
        if w[0] != 0.0 and v > d[ref] and v_dot < 0.0:
            # the reference's lowest speed ends the tracked bank (σ = 0 below it): a jump of the
            # right-hand side, which must not lie inside a step or at its start (a step's first stage on
            # its far side is an error of the jump times the step). A step ends just short of it, the
            # next one, short, crosses it (JUMP_MARGIN)
            t_jump = _reach_time(d[ref] - v, v_dot, v_acc)
            tau = min(tau, t_jump * (1.0 - JUMP_MARGIN) if t_jump > lead else 2.0 * t_jump)
        ol, lm, la = ref + 3 * nr, int(d[o + L_NM]), int(d[o + L_NA])
        same = d[SAME_AERO] != 0.0
        if not same:
            tau = min(tau, _time_to_node(mach, mach_dot, m_acc, d, ol, lm, w, H_LAW_M, lead))
        if not (same and alpha_nodes):
            tau = min(tau, _time_to_node(alpha0, alpha_dot, alpha_acc, d, ol + lm, la, w, H_LAW_A, lead))
    n_kink = int(d[ATM_NK])
    if n_kink > 0:
        tau = min(tau, _time_to_node(h, h_dot, h_acc, d, int(d[ATM_KINK_AT]), n_kink, w, H_ATM, lead))
    return tau


@njit(cache=True, inline=INLINE, error_model="numpy")
def law_command(d, w, r, lon, lat, v, gam, psi, m, h, rho, mach):
    """(α, σ) of the law at a flight state, its law state w[0:3] frozen; the new law state goes into
    w[3:6]. Compiled copy of the laws' ``command`` (Schedule, ConstantAttitude, DragTracking with
    LateralLogic), checked against them by a test."""
    trig = state_trig(gam, psi, lat)
    return law_command_at(d, w, r, lon, lat, v, gam, psi, m, h, rho, mach, trig)


@njit(cache=True, inline=INLINE, error_model="numpy")
def _scheduled(d, w, v, h, mach):
    """(the law's offset in ``d``, the schedule's α and σ at the state): the start of every law's
    command; the law state w[0:3] copied to w[3:6], where the command writes its new one"""
    o = int(d[LAW_AT])
    var, n = d[o + L_VAR], int(d[o + L_NP])
    x = v if var == 0.0 else (mach if var == 1.0 else h)
    p = o + L_DATA
    alpha0, bank0 = interp_near(x, d, p, p + n, n, w, H_SCHED, p + 2 * n)
    w[3], w[4], w[5] = w[0], w[1], w[2]
    return o, alpha0, bank0


@njit(cache=True, inline=INLINE, error_model="numpy")
def law_command_at(d, w, r, lon, lat, v, gam, psi, m, h, rho, mach, trig):
    """:func:`law_command` with the state's :func:`state_trig` given (the same numbers)"""
    o, alpha0, bank0 = _scheduled(d, w, v, h, mach)
    if d[o + L_KIND] == SCHEDULE:
        return alpha0, bank0
    alpha, ratio, on, sign = _drag_tracking(d, o, w, r, lon, lat, v, gam, psi, m, rho, mach, alpha0, trig)
    return alpha, (math.acos(ratio) if on else 0.0) * sign


@njit(cache=True, inline=INLINE, error_model="numpy")
def law_command_sc(d, w, r, lon, lat, v, gam, psi, m, h, rho, mach, trig):
    """(α, sin σ, cos σ) of :func:`law_command_at`: for drag tracking, whose bank is ± arccos of the
    commanded ratio ρ, cos σ = ρ and sin σ = ± √((1 − ρ)(1 + ρ)) without the arc cosine and its sine
    and cosine (the same to rounding; the adaptive path's stages, which fly the bank they command)"""
    o, alpha0, bank0 = _scheduled(d, w, v, h, mach)
    if d[o + L_KIND] == SCHEDULE:
        return alpha0, math.sin(bank0), math.cos(bank0)
    alpha, ratio, on, sign = _drag_tracking(d, o, w, r, lon, lat, v, gam, psi, m, rho, mach, alpha0, trig)
    if on:
        return alpha, sign * math.sqrt((1.0 - ratio) * (1.0 + ratio)), ratio
    return alpha, sign * 0.0, 1.0


@njit(cache=True, inline=INLINE, error_model="numpy")
def _drag_tracking(d, o, w, r, lon, lat, v, gam, psi, m, rho, mach, alpha0, trig):
    """003 §6(c) drag tracking (reentry.guidance.DragTracking.command), α_ref = alpha0: (α, the ratio
    ρ = (L/D)_v,cmd / (L/D) clipped to [−1, 1], whether the bank is flown (tracking and within the
    reference's speeds), the bank's sign): σ = sign · arccos ρ where flown, else sign · 0"""
    g = o + L_GAINS
    k_d, k_h, k_a, scale_h = d[g], d[g + 1], d[g + 2], d[g + 3]
    mu, omega, entry_drag, s_ref = d[g + 4], d[g + 5], d[g + 6], d[g + 7]
    n, nr = int(d[o + L_NP]), int(d[o + L_NR])
    ref = o + L_DATA + 3 * n
    cl, cd = bilinear_near(
        mach, alpha0, d, ref + 3 * nr, int(d[o + L_NM]), int(d[o + L_NA]), w, H_LAW_M, H_LAW_A
    )
    w[W_MACH], w[W_ALPHA], w[W_CL], w[W_CD] = mach, alpha0, cl, cd
    a_d = cd * (rho * (0.5 * v * v * s_ref / m))
    a_ref, dln = interp_near(v, d, ref, ref + nr, nr, w, H_REF, ref + 2 * nr)
    sin_gam, sin_psi, sin_lat, cos_lat = trig[0], trig[2], trig[4], trig[5]
    # reentry.planet.glide_gravity
    g_eff = mu / r**2 - v**2 / r - 2.0 * omega * v * cos_lat * sin_psi - omega**2 * r * cos_lat**2
    ldv_ref = g_eff / max(a_ref, 1e-9)
    vdot = -a_ref
    hdot_ref = -scale_h * (dln * vdot - 2.0 * vdot / v)
    hdot = v * sin_gam
    ldv_cmd = ldv_ref + k_d * (a_d - a_ref) - k_h * (hdot - hdot_ref)
    alpha = alpha0 + k_a * (a_d - a_ref)
    w[W_ALPHA] = alpha0 if alpha == alpha0 else math.nan  # the coefficients are those at α0
    # ρ = (L/D)_v,cmd / (L/D) as a product with D/L (1e9 where L/D <= 0, as the quotient by 1e-9 there):
    # one division fewer after the coefficients on the stages' chain
    inv_ld = cd / cl if (cd > 0.0 and cl > 0.0) else 1e9
    ratio = min(max(ldv_cmd * inv_ld, -1.0), 1.0)
    w[W_MARGIN] = min(a_d - entry_drag, hdot - hdot_ref)
    tracking = w[0] != 0.0 or (w[W_HOLD] == 0.0 and a_d >= entry_drag and hdot >= hdot_ref)
    w[3] = 1.0 if tracking else 0.0
    on = tracking and v >= d[ref]
    sign = 1.0
    mode = d[g + 8]
    if mode == LATERAL_ONE_SIDE:
        sign = w[1]
    elif mode == LATERAL_DEADBAND:
        nv = o + L_NORMAL
        c = cos_lat
        dot = c * math.cos(lon) * d[nv] + c * math.sin(lon) * d[nv + 1] + sin_lat * d[nv + 2]
        err = d[g + 12] * math.asin(min(max(dot, -1.0), 1.0)) - d[g + 9]
        band = d[g + 10] * v / d[g + 11]
        side = w[1]
        # bank right (sign +1) decreases crossrange; reverse when the error grows past the band
        if err > band and side < 0:
            side = 1.0
            w[5] = w[2] + 1.0
        elif err < -band and side > 0:
            side = -1.0
            w[5] = w[2] + 1.0
        w[4] = side
        sign = side
    return alpha, ratio, on, sign


#: :func:`law_command` as a called function, compiled once for the sites off the hot loops (each inlined
#: copy of the law costs its compile again)
law_command_call = njit(cache=True, error_model="numpy", _nrt=False)(law_command.py_func)


@njit(cache=True, error_model="numpy")
def command(d, w, r, lon, lat, v, gam, psi, m, h, rho, mach):
    """:func:`law_command` callable from Python (tests); ``w`` may be the law state alone (6 values)"""
    full = law_state(d)
    full[:6] = w[:6]
    out = law_command_call(d, full, r, lon, lat, v, gam, psi, m, h, rho, mach)
    w[:6] = full[:6]
    return out


@njit(cache=True, error_model="numpy")
def law_state(d):
    """The work array ``w`` of a flight (layout at :data:`W_SIZE`): the initial law state, no lookup."""
    o = int(d[LAW_AT]) + L_STATE0
    w = np.zeros(W_SIZE)
    for i in range(3):
        w[i] = w[3 + i] = d[o + i]
    w[W_MACH] = w[W_ALPHA] = w[W_NODE_T] = math.nan
    return w
