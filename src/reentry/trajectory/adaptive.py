"""Compiled adaptive integrator: the Dormand–Prince 8(5,3) method of :func:`.integrate.fly_adaptive`
(Hairer, Nørsett & Wanner, *Solving ODEs I*, 2nd ed., §II.10), in numba, for one guided trajectory.

It takes the Butcher tableau, error weights and dense-output coefficients of ``scipy.integrate.DOP853``
and follows the same step-size control as SciPy's driver (initial step of Hairer's algorithm, error
norm ‖err5‖²/√(‖err5‖² + 0.01 ‖err3‖²), safety 0.9, factors within [0.2, 10], exponent −1/8), with one
difference: the piecewise-linear tables the right-hand side reads (the law's schedule, the drag
reference on speed, the aerodynamic tables on Mach and α, the atmosphere's layer boundaries on altitude:
:func:`.packing.atmosphere_kinks`) have kinks at their nodes, and a step whose error estimate spans one
is usually rejected (003 guided entry: 583 rejected steps of 1239, 430 of them across a node of the
120-node drag reference); here a step's first trial ends at the next node when its crossing falls inside
it (:func:`.kernels.node_time_near`: each table's variable extrapolated from the step's start with the
acceleration of its rate since the last step's start, a node within :data:`NODE_MIN_FRACTION` of the
step passed over for the next one of its table), so the kink lies on a step boundary; where the first
trial is rejected and a node was passed over just ahead (the last step ended short of it), the second
trial ends on that node; a tiny cut is followed by the rest of the step proposed before it
(:data:`NODE_TINY_FRACTION`). The reference's lowest speed, where drag tracking's bank drops to zero, is
a jump of the right-hand side: a step ends just short of it and the next, short, crosses it
(:data:`.kernels.JUMP_MARGIN`). Drag tracking's capture latch is located on the dense output
(:func:`_fly_loop`) instead of being resolved by rejected steps. The steps then differ from the
reference's where a node or the capture is crossed; both are solutions to the tolerance (003 to 1200 s,
rtol 1e-9: this path 9.2e-8 from a 1e-12 solution, 6.4e-8 with the linear node times and their 35 % more
RHS calls; the reference 4.7e-7: it closes the latch at the end of its first step past the crossing).
The controls at every stage are the law's command with the law state frozen over the step (as the
reference), the bank flown by its sine and cosine (:func:`.kernels.law_command_sc`: no arc cosine per
stage); the law state advances once per accepted step, at its end (from the accepted trial's last stage,
at the step's end). 003 kernel at rtol 1e-9, to the ground: 6,066 RHS calls, 387
accepted + 32 rejected steps (9,258, 529 + 120 with the linear node times, no atmosphere nodes and
every step's first trial only cut); the outputs every second take the three extra stages of the dense
output per step and the law at each output. Stops are located on the 7th-order dense output by Brent's
method to 4 ε, the accuracy of the reference's ``brentq``. The step loop runs on borrowed views of its
arrays (:func:`.kernels.borrowed`) and without the NRT (``_nrt=False``: no reference-count calls).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from scipy.integrate import DOP853

from reentry.trajectory.events import crossed, stop_values
from reentry.trajectory.jit import INLINE
from reentry.trajectory.kernels import (
    DRAG_TRACKING,
    L_KIND,
    LAW_AT,
    PLANAR,
    S_REF,
    W_HOLD,
    W_MARGIN,
    W_NODE_SKIP,
    air_data,
    borrowed,
    derivative_q,
    law_command,
    law_command_call,
    law_command_sc,
    law_state,
    node_time_near,
    state_trig,
)

#: a trial step is cut to end at the predicted crossing of a table node (:func:`.kernels.node_time_near`)
#: when that falls within the step; a node closer than this fraction of the step is passed over (the last
#: step ended just short of it: a kink that close to the start costs an error of its distance times the
#: step) and the next node of its table counts (003: 8,529 RHS calls instead of 9,258)
NODE_MIN_FRACTION = 1e-3
#: a cut step shorter than this fraction of the step proposed before the cut (the step ended just short of
#: the node the previous one was cut at, its crossing extrapolated linearly) is followed by the rest of the
#: proposed step, not by the controller's at most 10x of the tiny one (003 guided entry: 561 accepted +
#: 138 rejected steps instead of 621 + 138, the ~6 steps that grew back from each tiny one saved)
NODE_TINY_FRACTION = 0.02
#: no cut shorter than this many times the smallest step (10 ulp of t): a node that close to the start is
#: on it (000 glider: a node 1e-12 s ahead, cut to, failed the flight with a step below the smallest)
NODE_FLOOR = 1e3

_EPS4 = 4.0 * np.finfo(float).eps
_stop_values = njit(cache=True, error_model="numpy")(stop_values)
_crossed = njit(cache=True, error_model="numpy")(crossed)


def tableau() -> tuple:
    """(A, B, C, E3, E5, D, A_EXTRA, C_EXTRA, B as one row) of SciPy's DOP853 as float arrays."""
    t = DOP853
    parts = (t.A, t.B, t.C, t.E3, t.E5, t.D, t.A_EXTRA, t.C_EXTRA, np.asarray(t.B)[None, :])
    return tuple(np.ascontiguousarray(np.asarray(x, float)) for x in parts)


@njit(cache=True, inline=INLINE, error_model="numpy")
def stage(y, d, w, fac, out):
    """dy/dt with the law's command at the state, law state frozen (the bank by its sine and cosine,
    :func:`.kernels.law_command_sc`); q S / m as ρ (V² S / 2m), one product after the density on the
    stage's chain of dependent operations"""
    r, lon, lat, v, gam, psi, m, h, rho, mach = air_data(y, d, fac)
    trig = state_trig(gam, psi, lat)
    alpha, sb, cb = law_command_sc(d, w, r, lon, lat, v, gam, psi, m, h, rho, mach, trig)
    derivative_q(y, r, v, rho * (0.5 * v * v * d[S_REF] / m), mach, alpha, sb, cb, d, w, fac, trig, out)


#: :func:`stage` as a called function (compiled once) for the sites off the trial-step loop: inlining
#: the whole law and equations at every site multiplied the compile time
_stage = njit(cache=True, error_model="numpy", _nrt=False)(stage.py_func)


@njit(cache=True, error_model="numpy", _nrt=False)
def _rms(x, y0, rtol, atol):
    """RMS of x / (atol + |y0| rtol)"""
    s = 0.0
    for i in range(x.size):
        s += (x[i] / (atol + abs(y0[i]) * rtol)) ** 2
    return math.sqrt(s / x.size)


@njit(cache=True, error_model="numpy", _nrt=False)
def _rms_diff(x, x0, y0, rtol, atol):
    """RMS of (x − x0) / (atol + |y0| rtol)"""
    s = 0.0
    for i in range(x.size):
        s += ((x[i] - x0[i]) / (atol + abs(y0[i]) * rtol)) ** 2
    return math.sqrt(s / x.size)


@njit(cache=True, error_model="numpy", _nrt=False)
def initial_step(y0, f0, t_max, d, w, fac, rtol, atol, work, f1):
    """Hairer's initial step (SciPy's ``select_initial_step``, order 7); work, f1: buffers"""
    d0, d1 = _rms(y0, y0, rtol, atol), _rms(f0, y0, rtol, atol)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, t_max)
    for i in range(y0.size):
        work[i] = y0[i] + h0 * f0[i]
    _stage(work, d, w, fac, f1)
    d2 = _rms_diff(f1, f0, y0, rtol, atol) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1.0 / 8.0)
    return min(100.0 * h0, h1, t_max)


@njit(cache=True, error_model="numpy", _nrt=False)
def _combine(K, coef, row, s, y, h, out):
    """out = y + h Σ_j<s coef[row, j] K[j], each component summed over j in order; the spherical
    state's seven sums in registers side by side (the loop over the state outermost kept one serial
    chain of additions at a time)"""
    if y.size == 7:
        a0 = a1 = a2 = a3 = a4 = a5 = a6 = 0.0
        for j in range(s):
            c = coef[row, j]
            if c == 0.0:
                continue
            a0 += K[j, 0] * c
            a1 += K[j, 1] * c
            a2 += K[j, 2] * c
            a3 += K[j, 3] * c
            a4 += K[j, 4] * c
            a5 += K[j, 5] * c
            a6 += K[j, 6] * c
        out[0], out[1], out[2], out[3] = y[0] + a0 * h, y[1] + a1 * h, y[2] + a2 * h, y[3] + a3 * h
        out[4], out[5], out[6] = y[4] + a4 * h, y[5] + a5 * h, y[6] + a6 * h
        return
    for i in range(y.size):
        acc = 0.0
        for j in range(s):
            acc += K[j, i] * coef[row, j]
        out[i] = y[i] + acc * h


@njit(cache=True, error_model="numpy", _nrt=False)
def try_step(t, y, h, K, tab, d, w, fac, rtol, atol, y_new, work, f):
    """One DOP853 trial step from (t, y) with K[0] = f(y): y_new, K[12] = f(y_new); the error norm"""
    a, b, e3, e5 = tab[0], tab[1], tab[3], tab[4]
    n_st = b.size
    n = y.size
    for s in range(1, n_st + 1):
        # one call site of the inlined stage (the last one at the new state)
        at = work if s < n_st else y_new
        if s < n_st:
            _combine(K, a, s, s, y, h, work)
        else:
            # int(0), not 0: numba types a literal argument Literal[int](0) and compiles the callee again
            _combine(K, tab[8], int(0), n_st, y, h, y_new)  # noqa: UP018, RUF046
        stage(at, d, w, fac, f)
        for i in range(n):
            K[s, i] = f[i]
    e5n, e3n = 0.0, 0.0
    for i in range(n):
        sc = atol + max(abs(y[i]), abs(y_new[i])) * rtol
        x5, x3 = 0.0, 0.0
        for j in range(n_st + 1):
            x5 += K[j, i] * e5[j]
            x3 += K[j, i] * e3[j]
        e5n += (x5 / sc) ** 2
        e3n += (x3 / sc) ** 2
    if e5n == 0.0 and e3n == 0.0:
        return 0.0
    return abs(h) * e5n / math.sqrt((e5n + 0.01 * e3n) * n)


@njit(cache=True, error_model="numpy", _nrt=False)
def dense_coefficients(t_old, h, y_old, y, f_old, K, tab, d, w, fac, F, work, f):
    """The 7 rows F of the dense output over the last step (three extra stages into K[13:16])"""
    dd, a_x = tab[5], tab[6]
    n_st = tab[1].size
    for e in range(a_x.shape[0]):
        s = n_st + 1 + e
        _combine(K, a_x, e, s, y_old, h, work)
        _stage(work, d, w, fac, f)
        for i in range(y.size):
            K[s, i] = f[i]
    for i in range(y.size):
        dy = y[i] - y_old[i]
        F[0, i] = dy
        F[1, i] = h * f_old[i] - dy
        F[2, i] = 2.0 * dy - h * (K[n_st, i] + f_old[i])
    for r in range(dd.shape[0]):
        _weighted_sum(K, dd, r, dd.shape[1], h, F[3 + r])


@njit(cache=True, error_model="numpy", _nrt=False)
def _weighted_sum(K, coef, row, s, h, out):
    """out = h Σ_j<s coef[row, j] K[j], each component summed over j in order (as :func:`_combine`, the
    spherical state's seven sums side by side)"""
    if out.size == 7:
        a0 = a1 = a2 = a3 = a4 = a5 = a6 = 0.0
        for j in range(s):
            c = coef[row, j]
            a0 += c * K[j, 0]
            a1 += c * K[j, 1]
            a2 += c * K[j, 2]
            a3 += c * K[j, 3]
            a4 += c * K[j, 4]
            a5 += c * K[j, 5]
            a6 += c * K[j, 6]
        out[0], out[1], out[2], out[3] = h * a0, h * a1, h * a2, h * a3
        out[4], out[5], out[6] = h * a4, h * a5, h * a6
        return
    for i in range(out.size):
        acc = 0.0
        for j in range(s):
            acc += coef[row, j] * K[j, i]
        out[i] = h * acc


@njit(cache=True, error_model="numpy", _nrt=False)
def dense_at(t, t_old, h, y_old, F, out):
    """the dense output at t (SciPy's Dop853DenseOutput: Σ_k F[6-k] alternately times x and 1 - x, from the
    highest row, for its 7 rows)"""
    x = (t - t_old) / h
    u = 1.0 - x
    for i in range(y_old.size):
        acc = (0.0 + F[6, i]) * x
        acc = (acc + F[5, i]) * u
        acc = (acc + F[4, i]) * x
        acc = (acc + F[3, i]) * u
        acc = (acc + F[2, i]) * x
        acc = (acc + F[1, i]) * u
        acc = (acc + F[0, i]) * x
        out[i] = acc + y_old[i]


@njit(cache=True, error_model="numpy", _nrt=False)
def _g(t, j, t_old, h, y_old, F, d, fac, limits, work, w):
    dense_at(t, t_old, h, y_old, F, work)
    r, lon, lat, v, gam, psi, m, alt, rho, mach = air_data(work, d, fac)
    if j == 4:
        law_command_call(d, w, r, lon, lat, v, gam, psi, m, alt, rho, mach)
        return w[W_MARGIN]
    return _stop_values(alt, v, mach, limits[0], limits[1], limits[2], limits[3])[j]


@njit(cache=True, error_model="numpy", _nrt=False)
def brent_root(j, a, b, fa, fb, t_old, h, y_old, F, d, fac, limits, work, w):
    """Zero of stop function j (4: drag tracking's capture margin, ``W_MARGIN``) of the dense output in
    [a, b] (fa, fb of opposite signs or fb = 0), Brent's method to |Δt| ≤ 4 ε (1 + |t|)"""
    if fb == 0.0:
        return b
    c, fc = a, fa
    dx = e = b - a
    for _ in range(200):
        if (fb > 0) == (fc > 0):
            c, fc = a, fa
            dx = e = b - a
        if abs(fc) < abs(fb):
            a, b, c = b, c, b
            fa, fb, fc = fb, fc, fb
        tol = 2.0 * np.finfo(np.float64).eps * abs(b) + 0.5 * _EPS4
        m = 0.5 * (c - b)
        if abs(m) <= tol or fb == 0.0:
            return b
        if abs(e) >= tol and abs(fa) > abs(fb):
            s = fb / fa
            if a == c:
                p, q = 2.0 * m * s, 1.0 - s
            else:
                qq, r = fa / fc, fb / fc
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0))
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0)
            if p > 0:
                q = -q
            p = abs(p)
            if 2.0 * p < min(3.0 * m * q - abs(tol * q), abs(e * q)):
                e, dx = dx, p / q
            else:
                dx = e = m
        else:
            dx = e = m
        a, fa = b, fb
        b += dx if abs(dx) > tol else (tol if m > 0 else -tol)
        fb = _g(b, j, t_old, h, y_old, F, d, fac, limits, work, w)
    return b


@njit(cache=True, inline=INLINE, error_model="numpy")
def _record(k, t, y, d, w, fac, ts, ys, ctl):
    """output k: time, state and the controls flown there (the command with the frozen law state)"""
    r, lon, lat, v, gam, psi, m, h, rho, mach = air_data(y, d, fac)
    ts[k] = t
    for i in range(y.size):
        ys[i, k] = y[i]
    ctl[0, k], ctl[1, k] = law_command(d, w, r, lon, lat, v, gam, psi, m, h, rho, mach)


@njit(cache=True, error_model="numpy")
def _record_once(k, t, y, d, w, fac, ts, ys, ctl):
    """:func:`_record` called, the law called too (the first output and the stop's; :func:`_record` is
    inlined in the loop over the outputs)"""
    r, lon, lat, v, gam, psi, m, h, rho, mach = air_data(y, d, fac)
    ts[k] = t
    for i in range(y.size):
        ys[i, k] = y[i]
    ctl[0, k], ctl[1, k] = law_command_call(d, w, r, lon, lat, v, gam, psi, m, h, rho, mach)


@njit(cache=True, error_model="numpy", _nrt=False)
def _accepted_step(t, y, h_abs, t_max, K, tab, d, w, fac, rtol, atol, y_new, work, f):
    """SciPy's step-size loop: (t_new, next |h|, RHS calls), t_new < t when the step became too small;
    the first trial cut to end on a table node (:data:`NODE_MIN_FRACTION`)"""
    min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
    rejected, calls = False, 0
    # the piecewise-linear tables put kinks in the right-hand side, which an error estimate across one
    # rejects: the first trial ends at the next node when its crossing, extrapolated from K[0], is inside
    tau = node_time_near(t, y, K[0], d, fac, w, NODE_MIN_FRACTION * h_abs)
    h_pre = h_abs
    # a cut or a step onto a node passed over no shorter than this: a node closer than that lies on the
    # step's start (the last step ended within round-off of it), and a step below min_step fails
    floor = NODE_FLOOR * min_step
    cut = floor < tau < h_abs
    if cut:
        h_abs = tau
    # a node passed over just ahead (the last step ended short of it): where the first trial is
    # rejected, the second ends on it (a kink close to a step's start still costs an error of its
    # distance times the step, which a strong one, the α schedule's, can keep above 1 for ten retrials)
    skip = w[W_NODE_SKIP]
    while True:
        # written so that a NaN step (from a NaN error estimate) also ends the loop as a failure
        if not h_abs >= min_step:
            return t - 1.0, h_abs, calls
        t_new = min(t + h_abs, t_max)
        h = t_new - t
        h_abs = abs(h)
        err = try_step(t, y, h, K, tab, d, w, fac, rtol, atol, y_new, work, f)
        calls += 12
        if err < 1.0:
            factor = 10.0 if err == 0.0 else min(10.0, 0.9 * err ** (-1.0 / 8.0))
            if rejected:
                factor = min(1.0, factor)
            h_next = h_abs * factor
            if cut and not rejected and h_abs < NODE_TINY_FRACTION * h_pre:
                h_next = max(h_next, h_pre - h_abs)
            return t_new, h_next, calls
        if not rejected and floor < skip < h_abs:
            # a tiny cut onto the node passed over: afterwards the rest of the step proposed
            h_abs, cut, skip = skip, True, math.inf
            continue
        # a non-finite error estimate (NaN state or forces) shrinks the step like a large error
        h_abs *= max(0.2, 0.9 * err ** (-1.0 / 8.0)) if np.isfinite(err) else 0.2
        rejected = True


@njit(cache=True, error_model="numpy", _nrt=False)
def _stop_in_step(g_old, g_new, t_old, h, y_old, F, d, fac, limits, work, w):
    """(t_stop, code) of the earliest stop crossed over the step, code 0 when none"""
    t_stop, code = t_old + h, 0
    for j in range(4):
        if _crossed(g_old[j], g_new[j]):
            tj = brent_root(
                j, t_old, t_old + h, g_old[j], g_new[j], t_old, h, y_old, F, d, fac, limits, work, w
            )
            if code == 0 or tj < t_stop:
                t_stop, code = tj, j + 1
    return t_stop, code


@njit(cache=True, error_model="numpy")
def fly(y0, t_max, output_step, rtol, atol, d, fac, limits, tab):
    """One guided trajectory (as :func:`.integrate.fly_adaptive`) of the pack ``d``: output times,
    states (k, m), controls (α, σ) at each output, stop code (−1: step size underflow), RHS calls."""
    n = y0.size
    n_max = int(t_max / output_step) + 3
    ts, ys, ctl = np.empty(n_max), np.empty((n, n_max)), np.empty((2, n_max))
    K, F, bufs = np.empty((16, n)), np.empty((7, n)), np.empty((5, n))
    _copy(bufs[1], y0)
    w = law_state(d)
    n_out, code, calls = _fly_loop(
        t_max, output_step, rtol, atol, d, fac, limits, tab, K, F, bufs, w, ts, ys, ctl, np.zeros(2)
    )
    return ts[:n_out], ys[:, :n_out], ctl[:, :n_out], code, calls


@njit(cache=True, error_model="numpy", _nrt=False)
def _hold_capture(y, d, fac, w):
    """Before drag tracking's capture (the latch open at y): hold it open at every command (``W_HOLD``)
    and return the condition's margin at y (< 0); otherwise (another law, or captured) 0, nothing held"""
    if d[int(d[LAW_AT]) + L_KIND] != DRAG_TRACKING or w[0] != 0.0:
        return 0.0
    r, lon, lat, v, gam, psi, m, alt, rho, mach = air_data(y, d, fac)
    law_command_call(d, w, r, lon, lat, v, gam, psi, m, alt, rho, mach)
    if w[3] != 0.0:
        return 0.0
    w[W_HOLD] = 1.0
    return w[W_MARGIN]


@njit(cache=True, error_model="numpy", _nrt=False)
def _capture_margin(y, d, fac, w):
    """the capture condition's margin at y, the latch free for this command (held again after it)"""
    r, lon, lat, v, gam, psi, m, alt, rho, mach = air_data(y, d, fac)
    w[W_HOLD] = 0.0
    law_command_call(d, w, r, lon, lat, v, gam, psi, m, alt, rho, mach)
    w[W_HOLD] = 1.0
    return w[W_MARGIN] if w[3] == 0.0 else max(w[W_MARGIN], 0.0)


@njit(cache=True, error_model="numpy", _nrt=False)
def _fly_loop(t_max, output_step, rtol, atol, d, fac, limits, tab, K, F, bufs, w, ts, ys, ctl, prof):
    """:func:`fly`'s steps on its arrays (alive in its frame, borrowed here: :func:`.kernels.borrowed`):
    stages K, dense output F, bufs (5, n): work, y (the initial state), y_new, f_old, f; the work array w;
    the outputs; ``prof``: accepted steps, rejected trials, then the speed at each accepted step's end
    while there is room. Returns (outputs, stop code, RHS calls).

    Drag tracking's capture latch (closed at a step's end where a_D and ḣ reach their capture levels;
    the reference tests the condition at every stage, so a step across it is rejected down to ~1e-4 s:
    003, ~50 trials) is held open at the stages before the capture, the condition tested at each step's
    end; where it holds there, the crossing of its margin is located on the step's dense output (Brent,
    4 ε), the step ends there and the latch closes."""
    K, F, bufs, w, d, limits = (
        borrowed(K),
        borrowed(F),
        borrowed(bufs),
        borrowed(w),
        borrowed(d),
        borrowed(limits),
    )
    ts, ys, ctl = borrowed(ts), borrowed(ys), borrowed(ctl)
    a, b, c, e3, e5, dd, a_x, c_x, b_row = tab
    tab = (borrowed(a), borrowed(b), borrowed(c), borrowed(e3), borrowed(e5), borrowed(dd), borrowed(a_x))
    tab = (*tab, borrowed(c_x), borrowed(b_row))
    work, y, y_new, f_old, f = bufs[0], bufs[1], bufs[2], bufs[3], bufs[4]
    prof = borrowed(prof)
    n_max, n_prof = ts.size, prof.size
    m_old = _hold_capture(y, d, fac, w)
    _stage(y, d, w, fac, f)
    _copy(K[0], f)
    _record_once(int(0), 0.0, y, d, w, fac, ts, ys, ctl)  # noqa: UP018, RUF046  (no Literal: one compile)
    h_abs = initial_step(y, f, t_max, d, w, fac, rtol, atol, work, f_old)
    calls, n_out, i_out, t, code = 2, 1, 1, 0.0, 0
    g_old = _stops(y, d, fac, limits)
    while True:
        _copy(f_old, K[0])
        t_new, h_abs, c = _accepted_step(t, y, h_abs, t_max, K, tab, d, w, fac, rtol, atol, y_new, work, f)
        calls += c
        prof[0] += 1.0
        prof[1] += c // 12 - 1
        if not t_new >= t:
            return n_out, -1, calls
        # the law state at the step's end: the accepted trial's last stage, at y_new, commanded the law
        # there (its new state in w[3:6], before the dense output's stages and the outputs overwrite it)
        new0, new1, new2 = w[3], w[4], w[5]
        hold = w[W_HOLD] != 0.0
        m_new = _capture_margin(y_new, d, fac, w) if hold else 0.0
        capture = hold and m_new >= 0.0
        if capture and not (math.isfinite(m_new) and math.isfinite(m_old)):
            # margins that cannot bracket a crossing (a non-finite reference): the latch closes at the
            # step's end, as the reference's does
            w[W_HOLD], new0, capture = 0.0, 1.0, False
        h = t_new - t
        g_new = _stops(y_new, d, fac, limits)
        finished = t_new >= t_max
        if any_crossed(g_old, g_new) or finished or capture or i_out * output_step < t_new:
            dense_coefficients(t, h, y, y_new, f_old, K, tab, d, w, fac, F, work, f)
            calls += 3
            t_stop, code = _stop_in_step(g_old, g_new, t, h, y, F, d, fac, limits, work, w)
            if capture:
                tau = brent_root(int(4), t, t_new, m_old, m_new, t, h, y, F, d, fac, limits, work, w)  # noqa: UP018, RUF046
                if not t <= tau <= t_new:
                    w[W_HOLD], new0, capture = 0.0, 1.0, False
                capture = capture and (code == 0 or tau < t_stop)
                if capture:
                    # the step ends at the capture, before any stop or the time limit
                    t_stop, code, finished = tau, 0, False
            while i_out * output_step < t_stop - 1e-12 * max(1.0, t_stop) and n_out < n_max - 1:
                dense_at(i_out * output_step, t, h, y, F, work)
                _record(int(n_out), i_out * output_step, work, d, w, fac, ts, ys, ctl)
                n_out, i_out = n_out + 1, i_out + 1
            if code or finished:
                dense_at(t_stop, t, h, y, F, work)
                _record_once(int(n_out), t_stop, work, d, w, fac, ts, ys, ctl)
                n_out += 1
        if code or finished:
            return n_out, code, calls
        if capture:
            # the state at the capture; the law there with the latch free, then closed
            dense_at(t_stop, t, h, y, F, y_new)
            t_new, g_new = t_stop, _stops(y_new, d, fac, limits)
            r, lon, lat, v, gam, psi, m, alt, rho, mach = air_data(y_new, d, fac)
            w[W_HOLD] = 0.0
            law_command_call(d, w, r, lon, lat, v, gam, psi, m, alt, rho, mach)
            new0, new1, new2 = 1.0, w[4], w[5]
            w[0], w[1], w[2] = new0, new1, new2
            _stage(y_new, d, w, fac, f)
            _copy(K[12], f)
            calls += 1
        m_old = m_new
        g_old = g_new
        if int(prof[0]) + 1 < n_prof:
            prof[int(prof[0]) + 1] = y_new[3] if d[PLANAR] == 0.0 else y_new[2]
        # the law state advances once per accepted step, at its end
        w[0], w[1], w[2] = new0, new1, new2
        t = t_new
        _copy(y, y_new)
        _copy(K[0], K[12])


@njit(cache=True, inline=INLINE, error_model="numpy")
def _copy(dst, src):
    """dst[:] = src as a loop (a slice assignment may copy through a temporary, which needs the NRT)"""
    for i in range(dst.size):
        dst[i] = src[i]


@njit(cache=True, error_model="numpy", _nrt=False)
def _stops(y, d, fac, limits):
    _, _, _, v, _, _, _, h, _, mach = air_data(y, d, fac)
    return _stop_values(h, v, mach, limits[0], limits[1], limits[2], limits[3])


@njit(cache=True, error_model="numpy", _nrt=False)
def any_crossed(g_old, g_new):
    for j in range(4):
        if _crossed(g_old[j], g_new[j]):
            return True
    return False


def step_profile(y0, d, limits, t_max, rtol, atol) -> tuple[int, int, np.ndarray]:
    """(accepted steps, rejected trials, speed [m/s] at every accepted step's end but the last) of
    :func:`fly`'s flight at output step ``t_max`` (for benchmarks and tests that count what the
    integrator does; :func:`fly` itself returns only the RHS calls)."""
    prof = _profile(y0, t_max, rtol, atol, d, (1.0, 1.0, 1.0), limits, tableau())
    acc = int(prof[0])
    return acc, int(prof[1]), prof[2 : 2 + acc - 1].copy()


@njit(cache=True, error_model="numpy")
def _profile(y0, t_max, rtol, atol, d, fac, limits, tab):
    n = y0.size
    ts, ys, ctl = np.empty(3), np.empty((n, 3)), np.empty((2, 3))
    K, F, bufs = np.empty((16, n)), np.empty((7, n)), np.empty((5, n))
    _copy(bufs[1], y0)
    w = law_state(d)
    prof = np.zeros(2 + int(1e6))
    _fly_loop(t_max, t_max, rtol, atol, d, fac, limits, tab, K, F, bufs, w, ts, ys, ctl, prof)
    return prof
