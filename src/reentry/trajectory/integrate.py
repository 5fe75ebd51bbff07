"""The integrators: one fixed-step RK4 (a step function numba also compiles, and a lockstep driver over a
batch) and an adaptive DOP853 driver, both carrying the guidance law's state.

Fixed step: the law is commanded once per step at the step's start; its controls are held over the
step's four stages (a guidance cycle of one step) and its new law state is carried to the next step.
The recorded controls are those held, so re-flying the recorded history reproduces the trajectory.

Adaptive (DOP853): the controls are the law's command at every stage with the law state frozen over
the step; the law state advances once per accepted step, at its end (never on rejected or trial stages).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.integrate import DOP853
from scipy.optimize import brentq

from reentry.trajectory.events import crossed, crossing_weight, stop_values
from reentry.trajectory.law import GuidanceLaw
from reentry.trajectory.state import Controls
from reentry.trajectory.system import FlightSystem, hold

FloatArray = NDArray[np.float64]
_EPS4 = 4.0 * np.finfo(float).eps  # the root tolerance of solve_ivp's event location


def rk4_step_for(stage: Callable) -> Callable:
    """The classical Runge–Kutta step ``step(t, y, h, args, k, out)`` of dy/dt = stage(t, y, args, dy)
    (the stage writes dy/dt into its last argument) from (t, y): k = (k1, k2, k3, k4, work) buffers of
    y's shape with k1 = dy/dt at (t, y) already in place; the new state goes into ``out``. Loops over
    the state's rows with arithmetic only, so the same function serves numpy batches (rows of shape
    (n,)) and, compiled by numba around its compiled stage, single trajectories without allocation (a
    closure over the stage, so numba can cache it)."""

    def rk4_step(t, y, h, args, k, out):
        k1, k2, k3, k4, work = k
        rows = y.shape[0]
        # the three stages in one loop: one call site of the stage (numba inlines it once)
        for s in range(3):
            src = k1 if s == 0 else (k2 if s == 1 else k3)
            dst = k2 if s == 0 else (k3 if s == 1 else k4)
            c = 0.5 * h if s < 2 else h
            for i in range(rows):
                work[i] = y[i] + c * src[i]
            stage(t + c, work, args, dst)
        for i in range(rows):
            out[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])

    return rk4_step


@dataclass(frozen=True)
class BatchEnd:
    """End of a lockstep integration: time [s], state (k, n), stop code (0 time limit, 1–4
    :data:`~.events.STOP_REASONS`, 5 + i the i-th user event) and the controls held over the last step."""

    time: FloatArray
    state: FloatArray
    code: NDArray[np.int64]
    controls: Controls


def _stop_matrix(system: FlightSystem, s, limits, user, t, y) -> FloatArray:
    g = np.stack(np.broadcast_arrays(*stop_values(s.altitude, s.speed, s.mach, *limits)))
    if not user:
        return g
    extra = [[g_fn(t, y[:, i]) for i in range(y.shape[1])] for _, g_fn in user]
    return np.concatenate([g, np.asarray(extra, float)])


def _crossings(g_old: FloatArray, g_new: FloatArray, n_std: int) -> NDArray[np.bool_]:
    hit = crossed(g_old, g_new)
    # user events stop on any change of sign
    hit[n_std:] = np.sign(g_old[n_std:]) != np.sign(g_new[n_std:])
    return hit


def fly_rk4(
    system: FlightSystem,
    law: GuidanceLaw,
    y0: FloatArray,
    t_max: float,
    h: float,
    limits: tuple[float, float, float, float],
    user=(),
    observer: Callable | None = None,
) -> BatchEnd:
    """Fixed-step RK4 over a batch y0 (k, n) in lockstep; a trajectory meeting a stop is frozen at the
    crossing. ``observer(t, y, state, controls, forces, active)`` sees every step's start."""
    y = np.array(y0, float)
    n = y.shape[1]
    t = 0.0
    law_state = law.initial_law_state(n)
    s = system.flight_state(t, y)
    g_old = _stop_matrix(system, s, limits, user, t, y)
    active = np.ones(n, bool)
    code = np.zeros(n, np.int64)
    t_end = np.full(n, np.nan)
    held = hold(law.command(s, law_state)[0], (n,))
    cols = np.arange(n)
    rk4_step = rk4_step_for(system.stage_into)
    bufs = tuple(np.empty_like(y) for _ in range(5))
    while t < t_max - 1e-12 and active.any():
        step = min(h, t_max - t)
        c, law_state = law.command(s, law_state)
        held = hold(c, (n,))
        k1, f = system.derivative(s, y, held)
        if observer is not None:
            observer(t, y, s, held, f, active)
        bufs[0][...] = k1
        y_new = np.empty_like(y)
        rk4_step(t, y, step, held, bufs, y_new)
        s = system.flight_state(t + step, y_new)
        g_new = _stop_matrix(system, s, limits, user, t + step, y_new)
        hits = _crossings(g_old, g_new, 4) & active[None, :]
        hit = hits.any(axis=0)
        if hit.any():
            k = np.argmax(hits, axis=0)
            w = np.where(hit, crossing_weight(g_old[k, cols], g_new[k, cols]), 1.0)
            y_new = np.where(hit[None, :], y + w[None, :] * (y_new - y), y_new)
            t_end = np.where(hit, t + w * step, t_end)
            code = np.where(hit, k + 1, code)
            active &= ~hit
        y = np.where((active | hit)[None, :], y_new, y)
        g_old = np.where(active[None, :], g_new, g_old)
        t += step
    return BatchEnd(np.where(np.isnan(t_end), t, t_end), y, code, held)


def _first_root(g_all, dense, rows, t_old: float, t_new: float) -> tuple[float, int]:
    """Earliest zero over the step of the stop functions ``rows`` on the dense output, and its code."""
    roots = [
        brentq(lambda tt, j=j: g_all(tt, dense(tt))[j], t_old, t_new, xtol=_EPS4, rtol=_EPS4) for j in rows
    ]
    i = int(np.argmin(roots))
    return roots[i], int(rows[i]) + 1


@dataclass(frozen=True)
class AdaptiveRun:
    """Output of :func:`fly_adaptive`: times, states (k, m), the controls at each output time and the
    stop code (as :class:`BatchEnd`)."""

    time: FloatArray
    state: FloatArray
    controls: list[Controls]
    code: int


def fly_adaptive(
    system: FlightSystem,
    law: GuidanceLaw,
    y0: FloatArray,
    t_max: float,
    limits,
    user,
    output_step: float,
    rtol: float,
    atol: float,
) -> AdaptiveRun:
    """DOP853 for one trajectory, output every ``output_step`` [s] and at the stop (located on the dense
    output to round-off)."""
    k = y0.size
    frozen = [law.initial_law_state(1)]

    def controls_at(t, yy):
        s = system.flight_state(t, yy)
        return s, hold(law.command(s, frozen[0])[0], (yy.shape[1],))

    def fun(t, yv):
        yy = yv.reshape(k, 1)
        s, c = controls_at(t, yy)
        return system.derivative(s, yy, c)[0].ravel()

    def g_all(t, yv, s=None):
        yy = yv.reshape(k, 1)
        s = system.flight_state(t, yy) if s is None else s
        return _stop_matrix(system, s, limits, user, t, yy)[:, 0]

    solver = DOP853(fun, 0.0, np.asarray(y0, float), t_max, rtol=rtol, atol=atol)
    times, states, ctrls = [0.0], [np.asarray(y0, float)], [controls_at(0.0, y0.reshape(k, 1))[1]]
    g_old, code, i_out = g_all(0.0, y0), 0, 1
    while solver.status == "running":
        if solver.step() is not None:
            raise RuntimeError(f"integration failed: {solver.status}")
        t_old, t_new, dense = solver.t_old, solver.t, solver.dense_output()
        s_new = system.flight_state(t_new, solver.y.reshape(k, 1))
        g_new = g_all(t_new, solver.y, s_new)
        hits = _crossings(g_old[:, None], g_new[:, None], 4)[:, 0]
        t_stop = t_new
        if hits.any():
            t_stop, code = _first_root(g_all, dense, np.flatnonzero(hits), t_old, t_new)
        out = []
        while i_out * output_step < t_stop - 1e-12 * max(1.0, t_stop):
            out.append(i_out * output_step)
            i_out += 1
        if code or solver.status == "finished":
            out.append(t_stop)
        if out:
            yy = dense(np.array(out))
            times.extend(out)
            states.extend(yy.T)
            ctrls.append(controls_at(np.array(out), yy)[1])
        if code:
            break
        g_old = g_new
        # the law state advances once per accepted step, at its end
        if not (isinstance(frozen[0], tuple) and not frozen[0]):  # a stateless law has nothing to advance
            frozen[0] = law.command(s_new, frozen[0])[1]
    return AdaptiveRun(np.array(times), np.stack(states, axis=1), ctrls, code)
